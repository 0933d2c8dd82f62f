/*
 * velvet: backscatter and a grazing-angle sheen. The sheen grows where the light is behind
 * the surface relative to the viewer (retro-reflection off fibres) and at the silhouette;
 * the diffuse part is a plain Lambert term under a deep base colour.
 */
//! test run
//! light: back
surface velvet(
    float Ka = 0.05, Kd = 0.3, Ks = 0.6, backscatter = 0.25, edginess = 8, roughness = 0.1;
    color sheen = color(0.9, 0.5, 0.6), basecolor = color(0.35, 0.02, 0.08))
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    color shiny = 0;
    illuminance(P, Nf, PI / 2) {
        vector Ln = normalize(L);
        float cosine = max(-Ln . V, 0);
        shiny += Cl * pow(cosine, 1 / roughness) * backscatter;
        float sine = sqrt(max(0, 1 - pow(Nf . V, 2)));
        shiny += Cl * pow(sine, edginess) * (Ln . Nf);
    }
    Oi = Os;
    Ci = Os * (basecolor * (Ka * ambient() + Kd * diffuse(Nf)) + Ks * sheen * shiny);
}

light back(float intensity = 1; point from = point(0, 0.5, 3))
{
    illuminate(from)
        Cl = intensity;
}
