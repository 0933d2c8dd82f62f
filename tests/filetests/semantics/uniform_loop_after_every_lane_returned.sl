// A uniform loop after a varying return that every lane takes does not run, as lane by
// lane: the mask pass guards the whole loop, not only its counter's store, which would
// leave the loop spinning (randgen seed 45 hit max_loop_iterations). out_u keeps its 0.
//! test run
//! grid: 3x2
//! vars: out_u
//! at: 0,0 out_u = 0
//! at: 2,1 out_u = 0
surface uniform_loop_after_every_lane_returned(output uniform float out_u = 0) {
    if (u >= 0) return;
    uniform float i = 0;
    while (i < 3)
        i += 1;
    out_u = i;
}
