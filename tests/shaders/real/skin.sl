/*
 * skin: a wrapped diffuse term that lets light bleed past the terminator (a cheap stand-in
 * for subsurface scattering), a red tint in the wrap zone, a Fresnel-boosted oily sheen and
 * pores from cellnoise bumps. The lighting loop is written out with illuminance.
 */
//! test run
//! light: key
color skinlight(normal Nf; vector V; float wrap; color bleed, sheencolor; float sheen, roughness)
{
    color diff = 0, spec = 0, rim = 0;
    illuminance(P, Nf, PI) {
        vector Ln = normalize(L);
        float ndl = Nf . Ln;
        float wrapped = max(0, (ndl + wrap) / (1 + wrap));
        float terminator = smoothstep(0, wrap, ndl + wrap) * (1 - smoothstep(0, 0.3, ndl));
        diff += Cl * (wrapped + terminator * bleed);
        vector H = normalize(Ln + V);
        float kr, kt;
        fresnel(-V, Nf, 1 / 1.4, kr, kt);
        spec += Cl * kr * pow(max(0, Nf . H), 1 / roughness) * max(0, ndl);
        rim += Cl * pow(1 - max(0, Nf . V), 4) * max(0, ndl + 0.2);
    }
    return diff + sheen * sheencolor * spec + 0.2 * rim;
}

surface skin(
    float Kd = 0.8, sheen = 0.6, roughness = 0.1, wrap = 0.35;
    float porefreq = 80, poredepth = 0.002;
    color skincolor = color(0.85, 0.6, 0.5), bleedcolor = color(0.6, 0.1, 0.05))
{
    point Ps = transform("shader", P) * porefreq;
    point cell = point(floor(xcomp(Ps)) + 0.5, floor(ycomp(Ps)) + 0.5, floor(zcomp(Ps)) + 0.5);
    float d = distance(Ps, cell + (vector cellnoise(cell) - 0.5) * 0.6);
    float pore = 1 - smoothstep(0.05, 0.25, d);
    normal Nn = normalize(N);
    point Pd = P - poredepth * pore * Nn;
    normal Nf = faceforward(normalize(calculatenormal(Pd)), I);
    vector V = -normalize(I);
    Oi = Os;
    Ci = Os * Kd * skincolor * skinlight(Nf, V, wrap, bleedcolor, color(1, 0.95, 0.9), sheen, roughness);
}

light key(float intensity = 1.5; color lightcolor = color(1, 0.97, 0.9); point from = point(-1, 0.5, -1))
{
    illuminate(from)
        Cl = intensity * lightcolor;
}
