/*
 * clouds: a sky of fBm clouds. Colour comes through a B-spline over an array of knots;
 * coverage thresholds the noise, and the cloud tops are brightened toward an assumed sun
 * direction by sampling the noise a little way toward it.
 */
//! test run
//! args: -I include
#include "notes.h"

surface clouds(
    float coverage = 0.45, softness = 0.2, frequency = 3, octaves = 6;
    color skytop = color(0.15, 0.35, 0.8), skyhorizon = color(0.6, 0.75, 0.95);
    vector sundir = vector(0.5, 0.6, -0.3))
{
    color ramp[6] = { color(0.45, 0.48, 0.55), color(0.45, 0.48, 0.55), color(0.7, 0.72, 0.78),
                      color(0.92, 0.92, 0.95), color(1, 1, 1), color(1, 1, 1) };
    point PP = transform("shader", P) * frequency;
    float fw = max(sqrt(area(PP)), MINWIDTH);
    float density = 0.5 + 0.5 * fbm(PP, fw, octaves, 2, 0.5);
    float ahead = 0.5 + 0.5 * fbm(PP + normalize(sundir) * 0.15, fw, octaves, 2, 0.5);
    float lightness = clamp(0.5 + 2 * (density - ahead), 0, 1);
    color cloud = spline("bspline", lightness, ramp);
    float amount = smoothstep(coverage - softness, coverage + softness, density);
    color sky = mix(skytop, skyhorizon, pow(1 - t, 3));
    Oi = 1;
    Ci = mix(sky, cloud, amount);
}
