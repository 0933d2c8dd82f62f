// A varying break that every lane takes ends the loop before its step, as lane by lane: the
// uniform counter stays 0 (it was 1: the step ran once more, on no lane), as when the
// condition folds and the break is uniform.
//! test run
//! grid: 3x2
//! vars: out_u
//! at: 0,0 out_u = 0
//! at: 2,1 out_u = 0
surface uniform_counter_after_every_lane_broke(output uniform float out_u = 0) {
    uniform float i;
    for (i = 0; i < 10; i += 1)
        if (u >= 0) break;
    out_u = i;
}
