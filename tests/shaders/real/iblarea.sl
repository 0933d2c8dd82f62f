/*
 * iblarea: a plastic lit by image-based gathering and a BMRT-style area light. The surface
 * gathers the sky the way PRMan 13 shaders did: each missed ray's "environment:color",
 * weighted by the cosine of its "environment:direction" to the normal (the empty world sends
 * no ray, so they keep the sky tone and the normal they start from). The light normalizes
 * its own N, as BMRT's arealight.sl does (turned to face the card), for a cosine falloff
 * from the lamp's face.
 */
//! test run
//! vars: Ci,Oi
//! light: facearea intensity=3
surface iblarea(float Kd = 0.6, Ks = 0.4, roughness = 0.2, samples = 8;
                color skytone = color(0.4, 0.5, 0.7); string envmap = "sky.tex")
{
    normal Nf = faceforward(normalize(N), I);
    color hitc = 0, envc = skytone, sky = 0;
    vector envdir = Nf;
    gather ("illuminance", P, Nf, PI / 2, samples, "surface:Ci", hitc,
            "environment:color", envc, "environment:direction", envdir,
            "environmentmap", envmap) {
        sky += hitc;
    } else {
        sky += envc * max(0, normalize(envdir) . Nf);
    }
    sky /= samples;
    Oi = Os;
    Ci = Os * (Cs * (sky + Kd * diffuse(Nf)) + Ks * specular(Nf, -normalize(I), roughness));
}

light facearea(float intensity = 1; color lightcolor = 1; point from = point(0.3, 0.2, -1))
{
    N = -normalize(N);
    illuminate (from, N, PI / 2)
        Cl = intensity * lightcolor * (N . normalize(L)) / (L . L);
}
