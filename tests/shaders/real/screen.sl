/*
 * screen: a wire-mesh screen. The wires are box-filtered pulse trains in s and t; where
 * there is no wire the surface is transparent, so Oi carries the coverage. A metal look
 * on the wires.
 */
//! test run
//! vars: Ci,Oi
//! args: -I include
//! light: lamp
#include "filterwidth.h"
#include "material.h"

surface screen(float Ka = 1, Kd = 0.75, Ks = 0.4, roughness = 0.1;
               float density = 0.25, frequency = 20)
{
    normal Nf = faceforward(normalize(N), I);
    float ss = s * frequency, tt = t * frequency;
    float ds = filterwidth(ss), dt = filterwidth(tt);
    /* Wire where either train is on. */
    float ws = filteredpulsetrain(density, 1, ss, ds);
    float wt = filteredpulsetrain(density, 1, tt, dt);
    float wire = ws + wt - ws * wt;
    Oi = wire * Os;
    Ci = Oi * MaterialRoughMetal(Nf, Cs, Ka, Kd, Ks, roughness);
}

light lamp(float intensity = 0.8; color lightcolor = 1; point from = point(-1, 1, -2))
{
    illuminate(from)
        Cl = intensity * lightcolor;
}
