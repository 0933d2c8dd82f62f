/*
 * notes.h: pattern-building macros and functions in the style of the course-notes headers
 * that many collected shaders include (pulses, layering operators, tiling, 2-D rotation,
 * filter widths, fractal sums), written for these tests.
 */
#ifndef NOTES_H
#define NOTES_H

#define MINWIDTH 1e-6
#define fwidth(x) max(abs(Du(x) * du) + abs(Dv(x) * dv), MINWIDTH)

/* Layering: compose a layer of colour `lc` with opacity `la` over colour `c`. */
#define blend(a, b, x) ((a) * (1 - (x)) + (b) * (x))
#define layer_over(c, lc, la) blend((c), (lc), (la))

/* Set operations on coverage values in [0, 1]. */
#define union(a, b) ((a) + (b) - (a) * (b))
#define intersection(a, b) ((a) * (b))
#define difference(a, b) ((a) - (a) * (b))
#define complement(a) (1 - (a))

/* Steps and pulses. */
#define pulse(a, b, x) (step((a), (x)) - step((b), (x)))
#define smoothpulse(e0, e1, e2, e3, x) (smoothstep((e0), (e1), (x)) - smoothstep((e2), (e3), (x)))
#define clampstep(a, b, x) clamp(((x) - (a)) / ((b) - (a)), 0, 1)

/* Tiling: where in its tile x lies, and which tile. */
#define repeat(x, freq) mod((x) * (freq), 1)
#define whichtile(x, freq) floor((x) * (freq))
#define odd(x) (mod((x), 2) == 1)

/* Rotate (x, y) by rad about (ox, oy) into (rx, ry). A statement macro. */
#define rotate2d(x, y, rad, ox, oy, rx, ry) \
    rx = ((x) - (ox)) * cos(rad) - ((y) - (oy)) * sin(rad) + (ox); \
    ry = ((x) - (ox)) * sin(rad) + ((y) - (oy)) * cos(rad) + (oy)

/* Polar coordinates of (x, y) about the origin. */
#define topolar2d(x, y, r, theta) { r = sqrt((x) * (x) + (y) * (y)); theta = atan((y), (x)); }

#define snoise(p) (2 * noise(p) - 1)
#define vsnoise(p) (2 * vector noise(p) - 1)

/* A pulse train averaged over a box of width w: the integral of the unit train is
 * floor(x) * duty + min(frac(x), duty). */
float filtered_train(float duty, x, w)
{
    float x0 = x - w / 2, x1 = x0 + w;
    float i0 = floor(x0) * duty + min(x0 - floor(x0), duty);
    float i1 = floor(x1) * duty + min(x1 - floor(x1), duty);
    return (i1 - i0) / max(w, MINWIDTH);
}

/* Fractional Brownian motion, octaves stopped where they would alias (filter width fw). */
float fbm(point p; float fw, octaves, lacunarity, gain)
{
    uniform float i;
    float sum = 0, amp = 1, freq = 1;
    for (i = 0; i < octaves && freq * fw < 0.5; i += 1) {
        sum += amp * snoise(p * freq);
        amp *= gain;
        freq *= lacunarity;
    }
    return sum;
}

/* Turbulence: the sum of |noise| over octaves, each fading out as it nears aliasing. */
float turbulence(point p; float fw, octaves)
{
    float t = 0, f, fade;
    for (f = 1; f < pow(2, octaves); f *= 2) {
        fade = clamp(2 - 2 * f * fw, 0, 1);
        t += fade * abs(snoise(p * f)) / f;
    }
    return t;
}

color plasticlook(normal Nf; vector V; color base; float Ka, Kd, Ks, roughness; color speccolor)
{
    return base * (Ka * ambient() + Kd * diffuse(Nf)) + speccolor * Ks * specular(Nf, V, roughness);
}

#endif
