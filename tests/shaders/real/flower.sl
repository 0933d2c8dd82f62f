/*
 * flower: a layered 2-D pattern built the course-notes way: polar coordinates about the
 * centre of each tile, petals as a smoothed pulse in angle-modulated radius, a centre disc,
 * combined with the union/difference operators and composited layer by layer.
 */
//! test run
//! args: -I include
//! light: key
#include "notes.h"

surface flower(
    float Ka = 0.2, Kd = 0.8, tiles = 3, petals = 5, fuzz = 0.03;
    color groundcolor = color(0.2, 0.45, 0.15), petalcolor = color(0.95, 0.8, 0.2),
          centercolor = color(0.45, 0.2, 0.05))
{
    float ss = repeat(s, tiles) - 0.5, tt = repeat(t, tiles) - 0.5;
    float tile = whichtile(s, tiles) + 10 * whichtile(t, tiles);
    float rs, rt;
    rotate2d(ss, tt, 2 * PI * float cellnoise(tile), 0, 0, rs, rt);
    float r, theta;
    topolar2d(rs, rt, r, theta);
    float petalr = 0.3 + 0.12 * cos(petals * theta);
    float petal = 1 - smoothstep(petalr - fuzz, petalr + fuzz, r);
    float disc = 1 - smoothstep(0.08 - fuzz, 0.08 + fuzz, r);
    float ring = smoothpulse(0.085, 0.1, 0.11, 0.125, r);
    float petalonly = difference(petal, union(disc, ring));
    color c = groundcolor;
    c = layer_over(c, petalcolor, petalonly);
    c = layer_over(c, centercolor * 1.5, ring);
    c = layer_over(c, centercolor, disc);
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * c * (Ka * ambient() + Kd * diffuse(Nf));
}

light key(float intensity = 1; point from = point(0, 0, -1))
{
    illuminate(from)
        Cl = intensity;
}
