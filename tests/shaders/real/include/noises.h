/*
 * noises.h: signed noises, noises that fade out before they alias, and fractal sums of
 * them (fBm, vector fBm, turbulence, ridged multifractal), the kind of header the classic
 * collections share between their shaders. Written for these tests.
 */
#ifndef NOISES_H
#define NOISES_H 1

#include "filterwidth.h"

#define snoise(x) (2 * noise(x) - 1)
#define snoisexy(x, y) (2 * noise(x, y) - 1)
#define vsnoise(p) (2 * (vector noise(p)) - 1)

/* Signed noise that fades to its mean, 0, as the filter width reaches a feature. */
#define filteredsnoise(p, width) (snoise(p) * (1 - smoothstep(0.2, 0.75, width)))
#define filteredvsnoise(p, width) (vsnoise(p) * (1 - smoothstep(0.2, 0.75, width)))

/* Fractional Brownian motion: octaves of signed noise, each `lacunarity` times finer and
 * `gain` times weaker, stopped once an octave would be finer than the filter. */
float fBm(point p; float filtwidth; uniform float octaves, lacunarity, gain)
{
    uniform float amp = 1;
    varying point pp = p;
    varying float sum = 0, fw = filtwidth;
    uniform float i;
    for (i = 0; i < octaves; i += 1) {
        if (fw >= 0.75)
            break;
        sum += amp * filteredsnoise(pp, fw);
        amp *= gain;
        pp *= lacunarity;
        fw *= lacunarity;
    }
    return sum;
}

vector vfBm(point p; float filtwidth; uniform float octaves, lacunarity, gain)
{
    uniform float amp = 1;
    varying point pp = p;
    varying vector sum = 0;
    varying float fw = filtwidth;
    uniform float i;
    for (i = 0; i < octaves; i += 1) {
        sum += amp * filteredvsnoise(pp, fw);
        amp *= gain;
        pp *= lacunarity;
        fw *= lacunarity;
    }
    return sum;
}

/* Turbulence: fBm of |snoise|, which creases where the noise crosses zero. */
float turbulence(point p; float filtwidth; uniform float octaves, lacunarity, gain)
{
    uniform float amp = 1;
    varying point pp = p;
    varying float sum = 0, fw = filtwidth;
    uniform float i;
    for (i = 0; i < octaves; i += 1) {
        float n = filteredabs(filteredsnoise(pp, fw), 2 * fw);
        sum += n * amp;
        amp *= gain;
        pp *= lacunarity;
        fw *= lacunarity;
        if (fw > 1)
            break;
    }
    return sum;
}

/* Ridged multifractal: each octave is 1 - |snoise| squared, weighted by the one before. */
float ridged(point p; uniform float octaves, lacunarity, gain, offset)
{
    float sum = 0, weight = 1, amp = 1;
    point pp = p;
    uniform float i;
    for (i = 0; i < octaves; i += 1) {
        float sig = offset - abs(snoise(pp));
        sig *= sig * weight;
        weight = clamp(sig * gain, 0, 1);
        sum += sig * amp;
        amp *= 0.5;
        pp *= lacunarity;
    }
    return sum;
}

#endif /* NOISES_H */
