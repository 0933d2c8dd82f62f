/*
 * carpaint: metallic car paint: a base coat whose colour shifts with the viewing angle
 * (a catmull-rom colour spline of the facing ratio), metal flakes from cellnoise that
 * sparkle with their own jittered normals, and a clear coat with a sharp highlight.
 */
//! test run
//! light: lamp
//! light: lamp from=-1,0.5,-0.5 intensity=0.5
surface carpaint(float Ka = 0.1, Kd = 0.6, Ksflake = 0.6, Kscoat = 1;
                 float flakefreq = 200, flakedensity = 0.3, flakerough = 0.2, coatrough = 0.02;
                 color c0 = color(0.5, 0, 0.05), c1 = color(0.6, 0.05, 0.1),
                 c2 = color(0.4, 0.1, 0.3), c3 = color(0.1, 0.05, 0.2))
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    float facing = clamp(Nf . V, 0, 1);
    color base = color spline("catmull-rom", 1 - facing, c0, c0, c1, c2, c3, c3);

    /* Flakes: in some cells a normal tilted at random. */
    point cell = point(s, t, 0) * flakefreq;
    float isflake = step(1 - flakedensity, float cellnoise(cell));
    vector tilt = 0.4 * (vector cellnoise(cell + vector(17, 5, 3)) - 0.5);
    normal Nflake = normalize(Nf + tilt);
    color flakes = isflake * Ksflake * specular(Nflake, V, flakerough);

    Oi = Os;
    Ci = Os * (base * (Ka * ambient() + Kd * diffuse(Nf)) + base * flakes
               + Kscoat * specular(Nf, V, coatrough));
}

light lamp(float intensity = 1; point from = point(0.5, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
