// printf's text comes out point by point, each point's lines in the order its statements
// ran, whatever a backend's width: every backend must print the interpreter's text exactly
// (the runner compares it). Varying loop trip counts, a varying if inside the loop, a
// varying return, a uniform printf (once per batch, as the first point's line), on a grid
// wider than 16 lanes with a tail.
//! test run
//! grid: 37x2
//! at: 36,1 Ci = 0, 0, 0
surface printf_order(float n = 1) {
    printf("batch\n");
    float i;
    for (i = 0; i < n + floor(s * 3); i += 1) {
        if (t > 0.5) printf("p %g %g %g\n", s, t, i);
        else printf("q %g %g\n", s, i);
    }
    if (s > 0.7) return;
    printf("end %g %g\n", s, t);
    Ci = s;
}
