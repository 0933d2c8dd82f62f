/*
 * bluemarble: marble in the manner of the RenderMan Companion's example: turbulence (a
 * sum of |noise| over octaves, scaled by frequency) warps a sine of one coordinate, and
 * the result runs through a colour spline of many knots written out in the call; written
 * the old way, with the colours promoted from floats and point noise used as a vector.
 */
//! test run
//! light: lamp
surface bluemarble(float Ka = 1, Kd = 0.9, Ks = 0.4, roughness = 0.1, txtscale = 1;
                   color specularcolor = 1)
{
    point PP = transform("shader", P) * txtscale * 4;
    float width = abs(Du(xcomp(PP)) * du) + abs(Dv(xcomp(PP)) * dv);
    float cutoff = clamp(0.5 / max(width, 1e-6), 0, 64);
    float turb = 0, f;
    for (f = 1; f < cutoff; f *= 2)
        turb += abs(noise(PP * f) - 0.5) / f;
    /* Fade the last octave in rather than popping it. */
    float fade = clamp(2 * (cutoff - f) / cutoff, 0, 1);
    turb += fade * abs(noise(PP * f) - 0.5) / f;
    float csp = clamp(0.75 * (sin(zcomp(PP) * 2 + 8 * turb) + 1) / 2, 0, 1);
    color Ct = spline(csp,
        color(0.25, 0.25, 0.35), color(0.25, 0.25, 0.35), color(0.20, 0.20, 0.30),
        color(0.20, 0.20, 0.30), color(0.20, 0.20, 0.30), color(0.25, 0.25, 0.35),
        color(0.25, 0.25, 0.35), color(0.15, 0.15, 0.26), color(0.15, 0.15, 0.26),
        color(0.10, 0.10, 0.20), color(0.10, 0.10, 0.20), color(0.25, 0.25, 0.35),
        color(0.10, 0.10, 0.20));
    vector wobble = noise(PP);
    normal Nf = faceforward(normalize(N + 0.05 * (wobble - 0.5)), I);
    Oi = 1;
    Ci = Ct * (Ka * ambient() + Kd * diffuse(Nf)) +
         specularcolor * Ks * specular(Nf, -normalize(I), roughness);
}

light lamp(float intensity = 1; point from = point(-1, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
