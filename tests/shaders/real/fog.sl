/*
 * fog: a ray-marched volume. From the eye to the surface it steps through a density that
 * thins with height and is broken up by fBm, attenuating the surface colour and adding the
 * fog colour in proportion (Beer's law per step). The march stops once nearly opaque.
 */
//! test run
//! vars: Ci,Oi
//! args: -I include
#include "notes.h"

volume fog(
    float density = 0.8, stepsize = 0.1, heightfalloff = 1.5, noisefreq = 3, noiseamp = 0.6;
    color fogcolor = color(0.7, 0.75, 0.8))
{
    point origin = E;
    vector dir = I;
    float len = length(dir);
    vector step1 = dir / max(len, 1e-6) * stepsize;
    float trans = 1, travelled = 0;
    color scattered = 0;
    point Pm = origin + step1 / 2;
    while (travelled < len && trans > 0.01) {
        float h = ycomp(Pm);
        float d = density * exp(-heightfalloff * max(h, 0));
        d *= max(0, 1 + noiseamp * fbm(Pm * noisefreq, stepsize * noisefreq, 4, 2, 0.5));
        float ds = min(stepsize, len - travelled);
        float a = 1 - exp(-d * ds);
        scattered += trans * a * fogcolor;
        trans *= 1 - a;
        travelled += stepsize;
        Pm += step1;
    }
    Ci = Ci * trans + scattered;
    Oi = Oi * trans + (1 - trans);
}
