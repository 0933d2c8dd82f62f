/*
 * toon: cel shading. The diffuse term is quantized into bands, the highlight is a hard
 * disc, and a dark ink line is drawn where the surface turns away from the eye.
 */
//! test run
//! light: key
surface toon(
    float bands = 3, inkwidth = 0.3, highlight = 0.92;
    color basecolor = color(0.9, 0.4, 0.2), inkcolor = color(0.05, 0.02, 0.02),
          highlightcolor = 1)
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    float lit = 0, hot = 0;
    illuminance(P, Nf, PI / 2) {
        vector Ln = normalize(L);
        lit = max(lit, Nf . Ln);
        hot = max(hot, normalize(Ln + V) . Nf);
    }
    float band = floor(lit * bands + 0.5) / bands;
    color c = basecolor * (0.25 + 0.75 * band);
    if (hot > highlight)
        c = highlightcolor;
    float edge = 1 - smoothstep(inkwidth - 0.05, inkwidth + 0.05, abs(Nf . V));
    Oi = Os;
    Ci = Os * mix(c, inkcolor, edge);
}

light key(float intensity = 1; point from = point(-1, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
