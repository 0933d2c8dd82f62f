/*
 * marble: veins from a sine of one shader-space axis displaced by turbulence, mapped
 * through a colour spline of several knots (repeated end knots, as spline wants), under a
 * glossy coat.
 */
//! test run
//! args: -I include
//! light: lamp
#include "notes.h"

surface marble(
    float Ka = 0.1, Kd = 0.75, Ks = 0.5, roughness = 0.08;
    float veinfreq = 4, sharpness = 3, turbscale = 5, octaves = 6;
    color speccolor = 1)
{
    point PP = transform("shader", P) * turbscale;
    float fw = max(sqrt(area(PP)), MINWIDTH);
    float turb = turbulence(PP, fw, octaves);
    float vein = 0.5 + 0.5 * sin((xcomp(PP) * veinfreq / turbscale + 2.5 * turb) * PI);
    vein = pow(vein, sharpness);
    color base = spline(vein,
                        color(0.9, 0.88, 0.84), color(0.9, 0.88, 0.84),
                        color(0.78, 0.76, 0.74), color(0.55, 0.5, 0.5),
                        color(0.3, 0.28, 0.3), color(0.12, 0.1, 0.12),
                        color(0.12, 0.1, 0.12));
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    Oi = Os;
    Ci = Os * plasticlook(Nf, V, base, Ka, Kd, Ks, roughness, speccolor);
}

light lamp(float intensity = 3; color lightcolor = 1; point from = point(-0.5, 0.5, -1))
{
    illuminate(from)
        Cl = intensity * lightcolor / (L . L);
}
