/*
 * rimlight: a back light that only lights the silhouette: it asks the surface being lit
 * how wide a rim it wants (surface() message passing, with a default when the surface has
 * no such parameter) and softens its own edge by it, and marks itself __nondiffuse so that
 * diffuse() leaves it to the surface's rim term, which lights grazing angles only.
 */
//! test run
//! light: rimlight
//! light: key
light rimlight(float intensity = 1.5; color rimcolor = color(0.8, 0.9, 1);
               point from = point(0, 0.5, 3); float defaultwidth = 0.3;
               output float __nondiffuse = 1)
{
    float width = defaultwidth;
    if (surface("rimwidth", width) == 0)
        width = defaultwidth;
    /* The wider the rim, the softer the light's own edge toward its axis. */
    vector axis = normalize(point(0, 0, 1) - from);
    illuminate(from, axis, PI / 2) {
        float cosangle = normalize(L) . axis;
        Cl = intensity * rimcolor * smoothstep(0, width, cosangle);
    }
}

light key(float intensity = 0.8; point from = point(-1, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}

surface rimmed(float Kd = 0.8, Krim = 1, rimwidth = 0.9; color basecolor = color(0.7, 0.5, 0.4))
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    float edge = 1 - smoothstep(0, rimwidth, Nf . V);
    color rim = 0;
    illuminance(P) {
        float nondiff = 0;
        lightsource("__nondiffuse", nondiff);
        if (nondiff != 0)
            rim += Cl * edge;
    }
    /* The grid faces the eye head-on, so a little of the rim is everywhere. */
    Ci = basecolor * Kd * diffuse(Nf) + Krim * rim * (0.2 + edge);
}
