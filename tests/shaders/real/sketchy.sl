/*
 * sketchy: a cartoon look: banded diffuse from the lights that are not of the
 * "environment" category (selected in illuminance by category), a hard highlight from the
 * lights that do not set __nonspecular, a dark silhouette edge, and hatching in the
 * shadowed bands.
 */
//! test run
//! light: keylight
//! light: keylight from=1,0,-1 intensity=0.5 nonspec=1
//! light: envlight
//! expect: "sketchy.sl", line 32: shader "sketchy" - warning: a relation used as a float (1 or 0); RI Spec SL does not allow this
surface sketchy(float bands = 3, edgewidth = 0.3, hatchfreq = 60, Ks = 1, size = 0.9;
                color inkcolor = 0, paper = color(1, 0.97, 0.9), basecolor = color(0.9, 0.5, 0.3))
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    float diff = 0, spec = 0;
    illuminance("-environment", P, Nf, PI / 2) {
        vector Ln = normalize(L);
        float lum = comp(Cl, 0) * 0.3 + comp(Cl, 1) * 0.59 + comp(Cl, 2) * 0.11;
        diff += lum * (Ln . Nf);
        float nonspec = 0;
        lightsource("__nonspecular", nonspec);
        if (nonspec == 0 && normalize(Ln + V) . Nf > size)
            spec = 1;
    }
    color amb = 0;
    illuminance("environment", P)
        amb += Cl;
    float band = floor(clamp(diff, 0, 0.999) * bands) / (bands - 1);
    float edge = 1 - smoothstep(edgewidth * 0.5, edgewidth, abs(Nf . V));
    float hatch = (band < 0.5) * step(0.5, mod((s + t) * hatchfreq, 1));
    color c = paper * (amb + mix(basecolor * 0.4, basecolor, band)) + Ks * spec;
    c = mix(c, inkcolor, max(edge, 0.5 * hatch));
    Ci = c;
}

light keylight(float intensity = 1, nonspec = 0; point from = point(-1, 1, -1);
               output float __nonspecular = 0)
{
    __nonspecular = nonspec;
    illuminate(from)
        Cl = intensity;
}

light envlight(float intensity = 0.2; string __category = "environment")
{
    solar()
        Cl = intensity * color(0.8, 0.9, 1);
}
