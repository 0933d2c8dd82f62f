/*
 * ceramic: a glazed tile: a clear glaze over a coloured body. The glaze's reflection comes
 * from an environment map's first channel (channel selection) weighted by Fresnel; the
 * body is seen through it with Kt. Tiny pits in the glaze from cellnoise.
 */
//! test run
//! args: -I include
//! light: lamp
#include "material.h"

surface ceramic(float Ka = 0.5, Kd = 0.8, Ks = 0.8, roughness = 0.03, eta = 1.5;
                color bodycolor = color(0.15, 0.35, 0.6);
                string envname = "studio.env", reflspace = "world";
                float pitting = 0.05, pitfreq = 40)
{
    normal Nf = faceforward(normalize(N), I);
    vector In = normalize(I);
    float Kr, Kt;
    color refl = ReflectionFresnel(Nf, In, 1 / eta, "", Kr, Kt);
    /* A grey reflection from the map's red channel alone. */
    vector R = vtransform(reflspace, reflect(In, Nf));
    float grey = float environment(envname[0], R, "fill", 0.2, "blur", 0.02);
    refl += grey;
    float pit = step(1 - pitting, float cellnoise(point(s, t, 0) * pitfreq));
    color body = bodycolor * (Ka * ambient() + Kd * diffuse(Nf));
    Oi = Os;
    Ci = Os * (Kt * body + (1 - pit) * (Kr * refl + Ks * specular(Nf, -In, roughness)));
}

light lamp(float intensity = 1; point from = point(0.5, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
