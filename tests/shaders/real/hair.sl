/*
 * hair: Kajiya-Kay shading of a strand running along v (the tangent is dPdv). Diffuse
 * falls off with the sine of the angle between light and tangent; the highlight peaks
 * where the view and light make equal angles with the strand. Colour darkens toward the
 * root (v = 0) and gains a little per-strand variation.
 */
//! test run
//! light: rim
surface hair(
    float Ka = 0.05, Kd = 0.6, Ks = 0.35, shininess = 40;
    color rootcolor = color(0.12, 0.07, 0.04), tipcolor = color(0.55, 0.38, 0.2);
    color specularcolor = color(1, 0.95, 0.85))
{
    vector T = normalize(dPdv);
    vector V = -normalize(I);
    float tv = T . V;
    color diff = 0, spec = 0;
    illuminance(P) {
        vector Ln = normalize(L);
        float tl = T . Ln;
        float sin_tl = sqrt(max(0, 1 - tl * tl));
        float sin_tv = sqrt(max(0, 1 - tv * tv));
        diff += Cl * sin_tl;
        spec += Cl * pow(max(0, tl * tv + sin_tl * sin_tv), shininess);
    }
    float strand = float cellnoise(s * 200);
    color base = mix(rootcolor, tipcolor, smoothstep(0, 1, v)) * (0.8 + 0.4 * strand);
    Oi = Os;
    Ci = Os * (base * (Ka * ambient() + Kd * diff) + Ks * specularcolor * spec);
}

light rim(float intensity = 1; point from = point(0.5, 1, 2))
{
    illuminate(from)
        Cl = intensity;
}
