/*
 * rust: weathered painted metal: paint, with rust showing where an fBm mask exceeds a
 * threshold, the paint flaking (a difference of two masks) at the rust's edge, and rough
 * rust bumping the normal. Layered with the layering macros of patterns.h.
 */
//! test run
//! args: -I include
//! light: lamp
#include "patterns.h"
#include "noises.h"
#include "material.h"

surface rust(float Ka = 1, Kd = 0.7, Ks = 0.5, roughness = 0.15;
             float rustamount = 0.45, rustfreq = 4, flakewidth = 0.08, bumpamp = 0.02;
             color paintcolor = color(0.2, 0.35, 0.25), rustcolor = color(0.45, 0.2, 0.08),
             metalcolor = color(0.5, 0.5, 0.52))
{
    point PP = transform("shader", P) * rustfreq;
    float fw = filterwidthp(PP);
    float n = 0.5 + 0.5 * fBm(PP, fw, 5, 2, 0.55);
    float rusty = smoothstep(1 - rustamount - 0.03, 1 - rustamount + 0.03, n);
    float nearrust = smoothstep(1 - rustamount - flakewidth, 1 - rustamount, n);
    /* Flaked paint: near the rust but not rust, bare metal shows. */
    float flaked = difference(nearrust, rusty);
    float paint = 1 - union(rusty, flaked);
    float roughrust = turbulence(PP * 8, fw * 8, 3, 2, 0.5);
    normal Nn = normalize(N);
    normal Nb = normalize(calculatenormal(P + Nn * bumpamp * rusty * roughrust));
    normal Nf = faceforward(Nb, I);
    color Cpaint = MaterialPlastic(Nf, paintcolor, Ka, Kd, Ks, roughness);
    color Crust = MaterialClay(Nf, rustcolor * (0.7 + 0.6 * roughrust), Ka, Kd, 0.8);
    color Cmetal = MaterialRoughMetal(Nf, metalcolor, Ka, 0.2, 0.8, 0.2);
    Oi = Os;
    Ci = Os * (paint * Cpaint + rusty * Crust + flaked * Cmetal);
}

light lamp(float intensity = 1; point from = point(-1, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
