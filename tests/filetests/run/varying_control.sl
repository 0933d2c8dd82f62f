// Varying if, loops with break and continue, and return, nested three deep: masks agree.
//! test run
//! grid: 17x5
//! vars: Ci
surface varying_control(float n = 7) {
    float acc = 0, i, j;
    for (i = 0; i < n; i += 1) {
        if (s * 8 < i) break;
        for (j = 0; j < 4; j += 1) {
            if (mod(i + j, 3) == 0 && t > 0.3) continue;
            acc += s * j + t;
            if (acc > 5 + 3 * s) {
                Ci = color(acc, -1, i);
                return;
            }
        }
    }
    Ci = color(acc, i, j);
}
