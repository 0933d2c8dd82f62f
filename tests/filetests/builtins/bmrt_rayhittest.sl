// BMRT's rayhittest and caustic in the empty world of the other ray queries: the ray hits
// nothing (distance 1e30, hit point where it left, normal 0) and no caustic light arrives.
// At grid point (1, 1) of 3x2, P = (0, 0, 1): Ci = (1e30 >= 1e10, zcomp(Phit), |Nhit|) and
// Oi = the caustic's red.
//! test run
//! grid: 3x2
//! vars: Ci,Oi
//! at: 1,1 Ci = 1, 1, 0
//! at: 1,1 Oi = 0, 0, 0
surface bmrt_rayhittest() {
    point Phit;
    vector Nhit;
    float dist = rayhittest(P, vector(0, 0, 1), Phit, Nhit);
    color c = caustic(P, N);
    Ci = color(dist >= 1e10 ? 1 : 0, zcomp(Phit), length(Nhit));
    Oi = c;
}
