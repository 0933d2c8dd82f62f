/*
 * oak: oak grain. Rings are a distorted distance from the trunk's axis (z in shader
 * space), run through a sawtooth with late wood darker; a fine grain of stretched noise
 * pores breaks the rings up. Filtered so that rings and pores fade when too small.
 */
//! test run
//! args: -I include
//! light: sun
#include "noises.h"
#include "material.h"

surface oak(float Ka = 1, Kd = 1, Ks = 0.25, roughness = 0.15;
            float ringfreq = 8, ringunevenness = 0.5, ringnoise = 0.02, ringnoisefreq = 1;
            float grainfreq = 25, trunkwobble = 0.15, trunkwobblefreq = 0.025;
            float angularwobble = 1, angularwobblefreq = 1.5, divotdepth = 0.05;
            color Clightwood = color(0.5, 0.2, 0.067), Cdarkwood = color(0.15, 0.077, 0.028);
            float ringy = 1, grainy = 1;
            string shadingspace = "shader")
{
    point Pshad = transform(shadingspace, P) + point(0.4, 0.3, 0);
    float dPshad = filterwidthp(Pshad);

    /* Wobble the trunk's axis, then the distance from it. */
    point offset = vfBm(zcomp(Pshad) * trunkwobblefreq * point(0, 0, 1), dPshad, 2, 4, 0.5);
    point Pring = Pshad + trunkwobble * offset;
    Pring += angularwobble * vfBm(Pring * angularwobblefreq, dPshad * angularwobblefreq, 2, 4, 0.5);
    float r = sqrt(xcomp(Pring) * xcomp(Pring) + ycomp(Pring) * ycomp(Pring)) * ringfreq;
    r += ringnoise * filteredsnoise(Pring * ringnoisefreq, dPshad * ringnoisefreq);
    float dr = filterwidth(r);
    float inring = smoothstep(0, 0.5, mod(r, 1)) - smoothstep(0.5, 1 - ringunevenness / 2, mod(r, 1));
    inring = fadeout(inring, 0.5, 1, dr) * ringy;

    /* Pores: noise stretched along the trunk, thresholded. */
    point Pgrain = Pshad * grainfreq * point(1, 1, 0.05);
    float dPgrain = filterwidthp(Pgrain);
    float grain = 0, amp = 1;
    uniform float i;
    for (i = 0; i < 2; i += 1) {
        float g = 1 - smoothstep(0.2, 0.6, noise(Pgrain));
        g = fadeout(g, 0.2, 1, dPgrain);
        grain = max(grain, g * amp);
        Pgrain *= 2; dPgrain *= 2; amp *= 0.5;
    }
    grain *= grainy * (0.5 + 0.5 * inring);

    color Cwood = mix(Clightwood, Cdarkwood, clamp(inring + grain, 0, 1));
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * MaterialPlastic(Nf, Cwood, Ka, Kd, Ks * (1 - 0.5 * grain), roughness);
}

light sun(float intensity = 1; color lightcolor = color(1, 0.95, 0.9);
          point from = point(0, 0, 0), to = point(0.3, -0.5, 1))
{
    solar(to - from, 0)
        Cl = intensity * lightcolor;
}
