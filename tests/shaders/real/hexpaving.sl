/*
 * hexpaving: hexagonal paving stones: patterns.h's hextile finds the stone and its centre,
 * each stone gets its own colour and a slight tilt of its normal, and the gaps between
 * stones are dark sand. Edges are softened by the filter width.
 */
//! test run
//! args: -I include
//! light: lamp
#include "patterns.h"
#include "filterwidth.h"

surface hexpaving(float Ka = 1, Kd = 0.8, freq = 6, gap = 0.06, tilt = 0.15;
                  color stone = color(0.55, 0.5, 0.45), sand = color(0.25, 0.22, 0.18))
{
    float x = s * freq, y = t * freq;
    float cx, cy;
    float d = hextile(x, y, cx, cy);
    float fw = filterwidth(x);
    /* Centres are 1 apart, so the mid-line between two stones is at 0.5; an unused copy
     * of the centre, as tuning sessions leave behind. */
    float cx2 = cx, cy2 = cy;
    float edge = 1 - smoothstep(0.5 - gap - fw, 0.5 - gap + fw, d);
    point id = point(cx, cy, 0);
    color c = stone * (0.7 + 0.6 * color cellnoise(id));
    c = mix(sand, c, edge);
    vector wob = tilt * (vector cellnoise(id + vector(1, 2, 3)) - 0.5);
    normal Nf = faceforward(normalize(N + edge * wob), I);
    Oi = Os;
    Ci = Os * c * (Ka * ambient() + Kd * diffuse(Nf));
}

light lamp(float intensity = 1; point from = point(0.3, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
