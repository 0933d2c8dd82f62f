/*
 * matrixcheck: a checkerboard in a space rotated and scaled by a matrix the shader builds
 * itself (rotate and scale of a matrix, its inverse by division), with the check size
 * antialiased by the filter width of the rotated coordinates, and a border read from the
 * matrix's components.
 */
//! test run
//! args: -I include
//! light: top
#include "notes.h"

surface matrixcheck(
    float Ka = 0.2, Kd = 0.8, frequency = 8, angle = 30;
    color colorA = color(0.9, 0.9, 0.85), colorB = color(0.15, 0.2, 0.3))
{
    matrix m = rotate(matrix 1, radians(angle), vector(0, 0, 1));
    m = scale(m, vector(frequency, frequency, 1));
    point Pr = transform(m, point(s, t, 0));
    matrix back = 1 / m;
    point roundtrip = transform(back, Pr);
    float ss = xcomp(Pr), tt = ycomp(Pr);
    float fs = fwidth(ss), ft = fwidth(tt);
    /* Filtered squares: the product of two pulse trains of duty 1/2. */
    float ps = filtered_train(0.5, ss, fs), pt = filtered_train(0.5, tt, ft);
    float check = ps * pt + (1 - ps) * (1 - pt);
    float err = distance(roundtrip, point(s, t, 0));
    color base = mix(colorB, colorA, check) + color(err, 0, 0) * comp(m, 3, 3);
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * base * (Ka * ambient() + Kd * diffuse(Nf));
}

light top(float intensity = 1; point from = point(0, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
