/*
 * poolfloor: tiles at the bottom of a pool under moving water: a ray cast up to the water
 * with BMRT's rayhittest (nothing there, in this world, so its distance is used only while
 * it is finite), caustics from caustic() when the renderer has them, and a fake caustic
 * network (thresholded cell distances) otherwise.
 */
//! test run
//! args: -I include
//! light: sun
#include "patterns.h"

surface poolfloor(float Ka = 0.3, Kd = 0.8, tilefreq = 8, causticfreq = 5, causticgain = 1.5;
                  float waterdepth = 1; color tilecolor = color(0.6, 0.85, 0.9),
                  groutcolor = color(0.3, 0.4, 0.45))
{
    point Phit;
    vector Nhit;
    float dist = rayhittest(P, vector(0, 1, 0), Phit, Nhit);
    float depthtowater = dist < 1e20 ? dist : waterdepth;
    color real = caustic(P, normalize(N));
    color fake = 0;
    if (comp(real, 0) + comp(real, 1) + comp(real, 2) == 0) {
        float f1, f2;
        point c1;
        voronoi_f1f2(point(s, t, 0) * causticfreq + vector(0, 0, depthtowater), 0.9, f1, c1, f2);
        fake = causticgain * (1 - smoothstep(0, 0.12, f2 - f1));
    }
    float ss = repeat(s, tilefreq), tt = repeat(t, tilefreq);
    float grout = 1 - intersection(pulse(0.05, 0.95, ss), pulse(0.05, 0.95, tt));
    color c = mix(tilecolor, groutcolor, grout);
    normal Nf = faceforward(normalize(N), I);
    Ci = c * (Ka * ambient() + Kd * diffuse(Nf) * (1 + fake + real));
}

light sun(float intensity = 1)
{
    solar(vector(0.2, -1, 0.5), 0)
        Cl = intensity;
}
