/*
 * aachecker: an antialiased checkerboard that filters with the derivatives directly:
 * Deriv() of the checker coordinates with respect to s and t, the micropolygon's area()
 * for the filter width of the fade, Du/Dv of the colour to shade edges, and a bump from
 * calculatenormal of a point displaced by the checker's coverage.
 */
//! test run
//! light: lamp
surface aachecker(float freq = 8, Kd = 1, bumpheight = 0.002;
                  color black = color(0.05, 0.05, 0.05), white = color(0.95, 0.95, 0.95))
{
    float ss = s * freq, tt = t * freq;
    float dss = abs(Deriv(ss, s)) * du + abs(Deriv(tt, s)) * du;
    float dtt = abs(Deriv(tt, t)) * dv + abs(Deriv(ss, t)) * dv;
    /* The integral of the square wave of period 2 is a triangle wave. */
    float tri(float x) { return 2 * abs(x / 2 - floor(x / 2 + 0.5)); }
    float bx = (tri(ss + dss / 2) - tri(ss - dss / 2)) / max(dss, 1e-6);
    float by = (tri(tt + dtt / 2) - tri(tt - dtt / 2)) / max(dtt, 1e-6);
    float check = 0.5 - 0.5 * bx * by;
    float fade = smoothstep(0.5, 1, sqrt(area(P)) * freq);
    check = mix(check, 0.5, fade);
    color c = mix(black, white, check);
    color edgecolor = Du(c) * du + Dv(c) * dv;
    point Pb = P + bumpheight * check * normalize(N);
    normal Nf = faceforward(normalize(calculatenormal(Pb)), I);
    Ci = (c + 0.1 * edgecolor) * Kd * diffuse(Nf);
}

light lamp(float intensity = 1; point from = point(0, 0, -1))
{
    illuminate(from)
        Cl = intensity;
}
