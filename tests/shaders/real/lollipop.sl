/*
 * lollipop: a spiral candy swirl: polar coordinates about the centre of (s, t), the angle
 * plus a multiple of the radius gives an Archimedean spiral, its stripes a filtered pulse
 * train; a wobble of noise and a glossy coat.
 */
//! test run
//! args: -I include
//! light: lamp
#include "filterwidth.h"

#define topolar(x, y, r, theta) { r = sqrt((x) * (x) + (y) * (y)); theta = atan((y), (x)); }

surface lollipop(float Ka = 1, Kd = 0.8, Ks = 0.8, roughness = 0.05;
                 float arms = 3, twist = 12, duty = 0.5, wobble = 0.05;
                 color c1 = color(0.95, 0.1, 0.3), c2 = color(1, 0.95, 0.95))
{
    float r, theta;
    topolar(s - 0.5, t - 0.5, r, theta);
    float x = arms * (theta / (2 * PI)) + twist * r + wobble * (2 * noise(s * 8, t * 8) - 1);
    float stripe = filteredpulsetrain(duty, 1, x, filterwidth(x));
    color c = mix(c2, c1, stripe);
    normal Nf = faceforward(normalize(N), I);
    Ci = c * (Ka * ambient() + Kd * diffuse(Nf)) + Ks * specular(Nf, -normalize(I), roughness);
    Ci *= 1 - smoothstep(0.48, 0.5, r);
    Oi = 1 - smoothstep(0.48, 0.5, r);
}

light lamp(float intensity = 1; point from = point(0, 0, -1))
{
    illuminate(from)
        Cl = intensity;
}
