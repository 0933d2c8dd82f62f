// A surface lit by lights of the same file (//! light:), run as a group on every backend and
// compared lane by lane: illuminance with a cone and a category, lightsource(), ambient(),
// diffuse() and specular() over a point light, a spotlight with a cone, a solar light and an
// ambient one. At (6,3) the point is (0, 0, 1) seen head-on (N = (0, 0, -1)): the key
// light at (0, 0, -1) is 2 away, so its Cl is 0.5 / (1 + 4) = 0.1, and L . Nf = 1.
//! test run
//! vars: Ci,Oi
//! light: key intensity=0.5 from=0,0,-1
//! light: rim
//! light: sun intensity=0.25
//! light: fill intensity=0.125
//! at: 6,3 Oi = 0.1, 0.1, 0.1 tol 1e-6
light key(float intensity = 1; point from = point(0, 1, 0); string __category = "key") {
    illuminate (from) Cl = intensity / (1 + L . L);
}
light rim(point from = point(1, 1, 2), to = point(0, 0, 1); float coneangle = 0.5;
          float __nonspecular = 1; string __category = "rim") {
    illuminate (from, to - from, coneangle) Cl = color(0.2, 0.3, 0.4);
}
light sun(float intensity = 1; vector direction = vector(0.3, -0.2, 1)) {
    solar (direction, 0) Cl = intensity;
}
light fill(float intensity = 0.1) {
    Cl = intensity;
}
surface lit_group() {
    normal Nf = faceforward(normalize(N), I);
    color keyed = 0, others = 0;
    illuminance ("key", P, Nf, PI / 2)
        keyed += Cl * (normalize(L) . Nf);
    illuminance ("-key", P) {
        float ns = 0;
        lightsource("__nonspecular", ns);
        others += Cl * (1 - ns) + 0.5 * Cl * ns;
    }
    Ci = diffuse(Nf) + specular(Nf, -normalize(I), 0.2) + ambient() + others;
    Oi = keyed;
}
