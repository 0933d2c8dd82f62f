// A uniform store after a varying return runs once when any lane is live (IR.md section 9),
// so not at all when every lane has returned, as lane by lane. u >= 0 holds at every point
// but is varying, so the return is masked: out_u keeps its default 0, as when the
// condition folds and the return is uniform (it was 1, and the unoptimized IR differed from
// the optimized: randgen seed 8102744).
//! test run
//! grid: 3x2
//! vars: out_u
//! at: 0,0 out_u = 0
//! at: 2,1 out_u = 0
surface uniform_store_after_every_lane_returned(output uniform float out_u = 0) {
    if (u >= 0) return;
    out_u = 1;
}
