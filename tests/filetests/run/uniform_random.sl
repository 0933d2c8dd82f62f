// PRMan's `uniform float random()`: random() whose value goes into a uniform variable is the
// uniform form (it was rejected as a varying value), one value for all points and a fresh
// one at each call, on every backend alike: a hash of the call site and of how many uniform
// random() calls ran before it (see frontend/lower/lower_random.cpp). A default value, an
// assignment, arithmetic around the call, point and color forms, a loop and a function
// called twice (each call its own values) all take it.
// Checked here: each value lies in [0, 1) and successive calls differ, so Ci = (1, 1, 1);
// Oi is the sum of the values, which every backend must give bit for bit.
//! test run
//! grid: 13x7
//! vars: Ci,Oi
//! at: 0,0 Ci = 1, 1, 1
//! at: 12,6 Ci = 1, 1, 1
float in_unit(float x) { return x >= 0 && x < 1 ? 1 : 0; }
float coin() { uniform float r = random(); return r; }
surface uniform_random(float jitter = random()) {
    uniform float r = random();
    uniform float k;
    k = 2 * random() - 1;
    uniform point p = random();
    uniform color c = random();
    uniform float prev = -1, fresh = 1, i;
    for (i = 0; i < 4; i += 1) {
        uniform float x = random();
        fresh *= in_unit(x) * (x != prev ? 1 : 0);
        prev = x;
    }
    uniform float c1 = coin(), c2 = coin();
    float ok = in_unit(c1) * in_unit(c2) * (c1 != c2 ? 1 : 0) * in_unit(jitter) * in_unit(r) * in_unit((k + 1) / 2) * in_unit(xcomp(p)) *
               in_unit(comp(c, 2)) * fresh * (r != (k + 1) / 2 ? 1 : 0);
    Ci = ok;
    Oi = color(r + k + jitter, ycomp(p) + comp(c, 0), prev);
}
