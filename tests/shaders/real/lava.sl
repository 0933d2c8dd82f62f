/*
 * lava: molten rock: turbulence with the time-free flow of a vector fBm offset, mapped
 * through an array of colours passed to spline (black crust to yellow-white cracks), with
 * the hottest parts glowing (emitting, so not shaded).
 */
//! test run
//! args: -I include
//! light: lamp
#include "noises.h"

surface lava(float Ka = 0.2, Kd = 0.6, freq = 3, glow = 1.5, flow = 0.3)
{
    color ramp[6] = { color(0.05, 0.02, 0.02), color(0.1, 0.03, 0.02), color(0.5, 0.05, 0),
                      color(0.9, 0.25, 0), color(1, 0.7, 0.1), color(1, 1, 0.6) };
    point PP = transform("shader", P) * freq;
    float fw = filterwidthp(PP);
    PP += flow * vfBm(PP, fw, 3, 2, 0.5);
    /* Cracks: where turbulence is small. */
    float crack = 1 - clamp(turbulence(PP, fw, 5, 2, 0.5) * 1.5, 0, 1);
    crack = pow(crack, 3);
    color c = spline(crack, ramp);
    float hot = smoothstep(0.4, 0.9, crack);
    normal Nf = faceforward(normalize(N), I);
    Oi = 1;
    Ci = (1 - hot) * c * (Ka * ambient() + Kd * diffuse(Nf)) + hot * glow * c;
}

light lamp(float intensity = 0.7; point from = point(0, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
