// Built-ins that run per lane (noise, cellnoise, spline, random, transforms): every backend
// reproduces the interpreter lane by lane, random() included (same seed, point, call site).
//! test run
//! grid: 11x3
//! vars: Ci,Oi
surface builtins_lanes(float freq = 3) {
    point p = transform("object", P) * freq;
    float n = noise(p) + cellnoise(s * 5, t * 5);
    color c = spline(clamp(n * 0.5, 0, 1), color(0), color(1, 0, 0), color(0, 1, 0), color(1));
    Ci = c * (0.5 + 0.5 * random());
    Oi = color "hsv" (mod(n, 1), 0.5, 1);
}
