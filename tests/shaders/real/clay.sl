/*
 * clay: unglazed terracotta: Oren-Nayar rough diffuse (material.h's nested-function
 * version) over a base colour mottled by fBm, with a dusty lighter tint in the crevices of
 * a turbulence pattern.
 */
//! test run
//! args: -I include
//! light: keyfill
//! light: keyfill intensity=0.3 from=1,-1,-1
#include "noises.h"
#include "material.h"

surface clay(float Ka = 1, Kd = 0.9, roughness = 0.6, mottlefreq = 6;
             color basecolor = color(0.7, 0.35, 0.2), dustcolor = color(0.8, 0.7, 0.6))
{
    point PP = transform("shader", P) * mottlefreq;
    float fw = filterwidthp(PP);
    float mottle = 0.5 + 0.5 * fBm(PP, fw, 4, 2, 0.5);
    float crevice = 1 - smoothstep(0, 0.25, turbulence(PP * 2, fw * 2, 3, 2, 0.5));
    color c = basecolor * (0.8 + 0.4 * mottle);
    c = mix(c, dustcolor, 0.5 * crevice);
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * MaterialClay(Nf, c, Ka, Kd, roughness);
}

light keyfill(float intensity = 1; point from = point(-1, 1, -1))
{
    illuminate(from)
        Cl = intensity / (L . L);
}
