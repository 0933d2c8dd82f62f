// comp and setcomp on points, vectors and normals (PRMan, 3Delight), with constant and
// run-time indices. At (0,0) on the default 13x7 grid s = 0.5/13 = 0.0384615, t = 0.5/7.
// The loop copies p = (s, t, 3) component by component into q, so Ci = (s, t, 3);
// setcomp(v, 1, 7) then comp(v, 1) gives 7, comp(n, 4 + s) clamps to z = 2.
//! test run
//! vars: Ci,Oi
//! at: 0,0 Ci = 0.0384615399, 0.0714285746, 3
//! at: 0,0 Oi = 7, 2, 1
surface comp_triple() {
    point p = point(s, t, 3);
    point q = 0;
    float i;
    for (i = 0; i < 3; i += 1)
        setcomp(q, i, comp(p, i));
    vector v = vector(1, 2, 3);
    setcomp(v, 1, 7);
    normal n = normal(0, 1, 2);
    Ci = color(xcomp(q), ycomp(q), zcomp(q));
    Oi = color(comp(v, 1), comp(n, 4 + s), comp(vector(1, 1, 1), 0));
}
