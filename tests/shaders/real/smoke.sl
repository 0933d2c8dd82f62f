/*
 * smoke: a volume shader that ray-marches the segment from the eye to the surface, with a
 * density of turbulent noise, accumulating colour and opacity front to back. The march is
 * a uniform loop with a varying break once the ray is opaque.
 */
//! test run
//! vars: Ci,Oi
//! args: -I include
#include "noises.h"

volume smoke(float density = 4, integstart = 0, integend = 3, stepsize = 0.25;
             float freq = 2, octaves = 3, smokevary = 1;
             color smokecolor = color(0.6, 0.6, 0.65); float lightscale = 1)
{
    point Worigin = P - I;
    vector dir = normalize(I);
    float dtau, last_dtau;
    color li = 0, last_li;
    float end = min(length(I), integend) - 0.0001;
    float d = integstart;
    color Cv = 0, Ov = 0;
    point Psmoke = Worigin + d * dir;
    last_dtau = density * (1 + smokevary * fBm(Psmoke * freq, 0, octaves, 2, 0.5));
    last_li = lightscale * smokecolor;
    float ss = stepsize;
    while (d <= end) {
        /* The last step ends on the surface; past it the bounds cross and give 0.005. */
        ss = clamp(ss, 0.005, end - d);
        d += ss;
        Psmoke = Worigin + d * dir;
        dtau = density * clamp(1 + smokevary * fBm(Psmoke * freq, 0, octaves, 2, 0.5), 0, 10);
        li = lightscale * smokecolor * (0.5 + 0.5 * noise(Psmoke));
        /* Trapezoid rule over the step. */
        color Ostep = 1 - exp(-ss * (dtau + last_dtau) / 2);
        Cv += (1 - Ov) * Ostep * (li + last_li) / 2;
        Ov += (1 - Ov) * Ostep;
        last_dtau = dtau;
        last_li = li;
        if (comp(Ov, 0) > 0.999)
            break;
    }
    Ci = Cv + (1 - Ov) * Ci;
    Oi = Ov + (1 - Ov) * Oi;
}
