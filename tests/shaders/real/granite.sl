/*
 * granite: speckles from a sum of |noise| over octaves (a loop whose step doubles the
 * frequency), thresholded into three minerals: dark mica, pink feldspar and grey quartz.
 */
//! test run
//! args: -I include
//! light: overhead
#include "notes.h"

surface granite(
    float Ka = 0.2, Kd = 0.8, Ks = 0.2, roughness = 0.25;
    float scale = 30;
    color quartz = color(0.7, 0.7, 0.68), feldspar = color(0.75, 0.5, 0.45),
          mica = color(0.1, 0.1, 0.1))
{
    point PP = transform("shader", P) * scale;
    float sum = 0, freq;
    for (freq = 1.0; freq < 9.0; freq *= 2.0)
        sum += abs(0.5 - noise(PP * freq)) / freq;
    float grains = float cellnoise(PP * 1.5);
    color base = quartz;
    if (grains > 0.65)
        base = feldspar;
    base = mix(base, mica, smoothstep(0.5, 0.7, sum * 2.2));
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * plasticlook(Nf, -normalize(I), base, Ka, Kd, Ks, roughness, color 1);
}

light overhead(float intensity = 1; point from = point(0, 2, 0), to = point(0, 0, 1);
               float coneangle = 1.2)
{
    illuminate(from, to - from, coneangle)
        Cl = intensity * 4 / (L . L);
}
