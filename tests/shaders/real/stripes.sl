/*
 * stripes: antialiased stripes, written for two preprocessor configurations as shaders of
 * the collections were: with FILTERSTEP defined they use the built-in filterstep with its
 * filter parameters; otherwise a box-filtered pulse of the header's macros. The stripe
 * axis wobbles with noise.
 */
//! test run
//! args: -I include -DFILTERSTEP
//! light: key
#include "notes.h"

#ifndef STRIPE_FILTER
#define STRIPE_FILTER "gaussian"
#endif

surface stripes(
    float Ka = 0.2, Kd = 0.8, frequency = 10, duty = 0.5, wobble = 0.05;
    color stripecolor = color(0.8, 0.1, 0.1), backcolor = color(0.95, 0.95, 0.9))
{
    float x = (s + wobble * snoise(point(t * 4, 0, 0))) * frequency;
    float f = mod(x, 1);
#ifdef FILTERSTEP
    float w = fwidth(x);
    float inside = filterstep(0, f, f + w, "filter", STRIPE_FILTER) -
                   filterstep(duty, f, f + w, "filter", STRIPE_FILTER, "width", 1);
#else
    float inside = filtered_train(duty, x, fwidth(x));
#endif
    color base = mix(backcolor, stripecolor, clamp(inside, 0, 1));
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * base * (Ka * ambient() + Kd * diffuse(Nf));
}

light key(float intensity = 1; point from = point(0, 0, -1))
{
    illuminate(from)
        Cl = intensity;
}
