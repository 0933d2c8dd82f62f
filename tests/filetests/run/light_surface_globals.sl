// A light reads the lit surface's shading normal as Ns and its view vector as I (light
// globals of Aqsis and later PRMan): the surface's N as it is when its illuminance runs (it
// tilts N first), on every backend. At (6,3) P = I = (0, 0, 1) and the tilt is 0, so
// N = Ns = (0, 0, -1), facing = Ns . -normalize(I) = 1 and Ci = Cl = (1, 0.5, 0.25).
//! test run
//! light: facinglight
//! at: 6,3 Ci = 1, 0.5, 0.25 tol 1e-6
light facinglight(float intensity = 1; point from = point(0, 0, -1)) {
    illuminate (from) {
        float facing = max(0, normalize(Ns) . -normalize(I));
        Cl = intensity * facing * color(1, 0.5, 0.25);
    }
}
surface tiltedmatte() {
    N = normalize(N + vector(s - 0.5, 0, 0));
    Ci = 0;
    illuminance (P)
        Ci += Cl;
}
