/*
 * mountains: a ridged-multifractal terrain for a ground plane: noises.h's ridged sum,
 * raised to sharpen the peaks, with a sea level below which the ground stays flat, and an
 * output parameter with the altitude for the surface shader's snow line.
 */
//! test run
//! vars: P,N,altitude
//! args: -I include
#include "noises.h"

displacement mountains(float Km = 0.3, freq = 2, octaves = 6, lacunarity = 2.1, gain = 2;
                       float offset = 1, sharpness = 1.5, sealevel = 0.2;
                       output varying float altitude = 0)
{
    point PP = transform("shader", P) * freq;
    float h = ridged(PP, octaves, lacunarity, gain, offset) / 2;
    h = pow(clamp(h, 0, 2), sharpness);
    altitude = max(h, sealevel);
    P += Km * (altitude - sealevel) * normalize(N);
    N = calculatenormal(P);
}
