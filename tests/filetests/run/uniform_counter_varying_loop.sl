// A counter declared uniform in a loop whose condition varies counts each point's own
// iterations, so every backend agrees whatever block of points it runs together. On the
// 13x7 grid s = (x + 0.5)/13: the loop runs ceil((1 - s) / 0.1) times.
//! test run
//! at: 0,0 Ci = 10, 10, 10
//! at: 12,0 Ci = 1, 1, 1
surface uniform_counter_varying_loop() {
    uniform float n = 0;
    float x = s;
    while (x < 1) {
        x += 0.1;
        n += 1;
    }
    Ci = n;
}
