/*
 * matrixwarp: a checker in a coordinate frame built by hand: a matrix from sixteen
 * numbers, then rotated, scaled and translated, applied with transform(); its determinant
 * tells how much it scales area (to widen the filter), comp() and setcomp() read and
 * shear it, and the normal goes through the inverse's transpose with ntransform.
 */
//! test run
//! light: lamp
surface matrixwarp(float Ka = 1, Kd = 0.8, angle = 30, squash = 0.5, freq = 4, shear = 0.3;
                   color c1 = color(0.9, 0.9, 0.85), c2 = color(0.2, 0.25, 0.3))
{
    matrix M = matrix(1, 0, 0, 0,
                      0, 1, 0, 0,
                      0, 0, 1, 0,
                      0, 0, 0, 1);
    M = rotate(M, radians(angle), vector(0, 0, 1));
    M = scale(M, point(1, squash, 1));
    M = translate(M, vector(0.1, 0.2, 0));
    /* Shear x by y: the (1, 0) element of a row-vector matrix. */
    setcomp(M, 1, 0, comp(M, 1, 0) + shear);
    point Pw = transform(M, point(s, t, 0)) * freq;
    float areascale = abs(determinant(M));
    float fw = max(abs(Du(xcomp(Pw)) * du) + abs(Dv(xcomp(Pw)) * dv), 1e-6) * sqrt(areascale);
    float cs = mod(floor(xcomp(Pw)) + floor(ycomp(Pw)), 2);
    float soft = smoothstep(0, 1, fw);
    color c = mix(mix(c1, c2, cs), (c1 + c2) / 2, soft);
    matrix Minv = 1 / M;
    normal Nm = normalize(ntransform(Minv, N));
    normal Nf = faceforward(Nm, I);
    Ci = c * (Ka * ambient() + Kd * diffuse(Nf));
}

light lamp(float intensity = 1; point from = point(0, 0.5, -1))
{
    illuminate(from)
        Cl = intensity;
}
