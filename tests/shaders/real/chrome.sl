/*
 * chrome: a mirror. Reflections come from ray tracing while the ray depth allows, from an
 * environment map after that, and a smooth highlight is added. The reflection is blurred
 * with the environment's four-vector form, the direction's derivatives giving the spread.
 */
//! test run
//! light: lamp
surface chrome(float Ks = 1, Kr = 0.9, roughness = 0.05, maxdepth = 2;
               string envname = "chrome.env"; color tint = color(0.95, 0.95, 1))
{
    normal Nf = faceforward(normalize(N), I);
    vector In = normalize(I);
    vector R = reflect(In, Nf);
    color refl;
    if (raylevel() < maxdepth && envname == "raytrace")
        refl = trace(P, R);
    else {
        vector dRu = Du(R) * du, dRv = Dv(R) * dv;
        refl = color environment(envname, R - dRu / 2 - dRv / 2, R + dRu / 2 - dRv / 2,
                                 R - dRu / 2 + dRv / 2, R + dRu / 2 + dRv / 2, "fill", 0.3);
    }
    Oi = Os;
    Ci = Os * tint * (Kr * refl + Ks * specular(Nf, -In, roughness));
}

light lamp(float intensity = 1; point from = point(-0.5, 0.5, -1))
{
    illuminate(from)
        Cl = intensity;
}
