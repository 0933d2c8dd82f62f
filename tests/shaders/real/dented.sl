/*
 * dented: a hammered, dented surface. Turbulence in shader space (scaled so the dents keep
 * their size as the object is transformed) pushed to the third power for sharp dents; the
 * displacement is measured in shader units through vtransform of the normal, and only the
 * normal is bent unless truedisp is set.
 */
//! test run
//! vars: P,N
//! args: -I include
#include "notes.h"

displacement dented(float Km = 0.05, frequency = 2, octaves = 6, truedisp = 1)
{
    point PP = transform("shader", P) * frequency;
    float fw = max(sqrt(area(PP)), MINWIDTH);
    float dent = pow(turbulence(PP, fw, octaves), 3);
    normal Nn = normalize(N);
    vector Nshader = vtransform("shader", Nn);
    float scale = 1 / max(length(Nshader), 1e-6);
    point Pd = P - Km * dent * scale * Nn;
    if (truedisp > 0)
        P = Pd;
    N = calculatenormal(Pd);
}
