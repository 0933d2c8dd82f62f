// BMRT's ray queries in the empty world the other ray lookups see: ray level 0, not a
// shadow ray, nothing occluded (visibility 1), and fulltrace misses (returns 0, hit
// distance 1e30, the miss ray is the traced one). Ci = (0 + 0 + 1, 1, 1e30 >= 1e10).
//! test run
//! grid: 3x2
//! vars: Ci,Oi
//! at: 1,1 Ci = 1, 1, 1
//! at: 1,1 Oi = 0, 0, 1
surface bmrt_rays() {
    color hit; float dist; point Phit, Pmiss; vector Nhit, Rmiss;
    float got = fulltrace(P, vector(0, 0, 1), hit, dist, Phit, Nhit, Pmiss, Rmiss);
    color vis = visibility(P, P + N);
    Ci = color(raylevel() + isshadowray() + comp(vis, 0), comp(vis, 2), dist >= 1e10 ? 1 : 0);
    Oi = color(got, comp(hit, 0), zcomp(Rmiss));
}
