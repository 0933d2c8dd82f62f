/*
 * wood: concentric growth rings around the shader-space z axis, perturbed by low-frequency
 * noise so the rings wander, with fine grain streaks along the trunk. Ring colour comes
 * from a smooth function of the ring position that is sharper on the latewood side.
 */
//! test run
//! args: -I include
//! light: sun
#include "notes.h"

surface wood(
    float Ka = 0.2, Kd = 0.7, Ks = 0.3, roughness = 0.15;
    float ringscale = 12, wobble = 0.8, grain = 0.4, grainfreq = 40;
    color lightwood = color(0.72, 0.52, 0.3), darkwood = color(0.38, 0.2, 0.08))
{
    point PP = transform("shader", P) + point(0.1, 0.3, 2.0);
    point Pw = PP + wobble * 0.1 * vsnoise(PP * 2);
    float r = sqrt(xcomp(Pw) * xcomp(Pw) + ycomp(Pw) * ycomp(Pw)) * ringscale;
    r += noise(zcomp(Pw) * 0.5);
    float ring = mod(r, 1);
    /* Earlywood to latewood: a slow rise, then a quick fall back. */
    float late = smoothstep(0.0, 0.8, ring) - smoothstep(0.83, 1.0, ring);
    float streak = grain * smoothstep(0.4, 0.9, noise(point(xcomp(PP) * grainfreq,
                                                            ycomp(PP) * grainfreq,
                                                            zcomp(PP) * 2)));
    color base = mix(lightwood, darkwood, clamp(late + streak * (1 - late), 0, 1));

    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    Oi = Os;
    Ci = Os * plasticlook(Nf, V, base, Ka, Kd, Ks * (1 - 0.5 * late), roughness, color 1);
}

light sun(float intensity = 1; color lightcolor = 1; point from = point(0, 0, 0), to = point(0.2, -0.3, 1))
{
    solar(to - from, 0)
        Cl = intensity * lightcolor;
}
