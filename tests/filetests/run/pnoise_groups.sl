// pnoise(P, period) calls group as noise(P) calls do (pnoise3.f.pppppp, pnoise2.f.pppp), each
// with its own period, varying ones too; a noise(P) between them is of another family: it
// groups with its own kind, and the pnoise calls around it still group. Every backend must
// give the interpreter's bits.
//! test run
surface pgroups(float period = 4) {
    point p = P * 6;
    float a = pnoise(p, point(period));
    float n = noise(p * 1.5);
    float b = pnoise(p * 2 + vector(0.5, 0, 0), point(2, 3, 5));
    float m = noise(p * 2.5 + 1);
    float c = pnoise(p * 4, point(s * 8 + 1, 7, 0.5));
    float d = pnoise(p * 3 + c, point(period));
    float e = pnoise(p * 5, point(16));
    Ci = color(a + b * 0.5 + c * 0.25, d - e, n + m);
}
