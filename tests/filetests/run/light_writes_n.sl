// A light may write its N (BMRT's arealight.sl normalizes it: N = normalize(N)); the write
// is the light's own copy, so the lit surface's N stays as it was. Here the light doubles
// the N it sees, (0, 0, -1) at (6,3), into Cl = (0, 0.5, 2), and the surface adds a tenth of
// its own, unchanged N: Ci = (0, 0.5, 2 - 0.1).
//! test run
//! light: doublenormal
//! at: 6,3 Ci = 0, 0.5, 1.9 tol 1e-6
light doublenormal(float intensity = 1) {
    N = normalize(N) * 2;
    illuminate (point(0, 0, -1))
        Cl = intensity * color(xcomp(N), ycomp(N) + 0.5, -zcomp(N));
}
surface ownnormal() {
    Ci = 0;
    illuminance (P)
        Ci += Cl;
    Ci += 0.1 * color(N);
}
