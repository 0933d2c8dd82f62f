// clamp(x, min, max) is "min if x < min, max if x > max, else x" (RI Spec 3.2 §15.1), so
// when the bounds cross, x below min gives min: a ray march ends its loop on that (ARMan's
// smoke.sl: ss = clamp(ss, 0.005, end - d)). The derivative follows the branch taken.
// At (0,0) s = 1/26: below min 0.5, so 0.5; at (12,0) s = 25/26: above max 0.25, so 0.25.
//! test run
//! grid: 13x7
//! vars: Ci,Oi
//! at: 0,0 Ci = 0.5, 0.5, 0
//! at: 12,0 Ci = 0.25, 0.25, 0
//! at: 0,0 Oi = 0, 0, 0
surface clamp_crossed() {
    float c = clamp(s, 0.5, 0.25);
    Ci = color(c, clamp(s, 0.5, 0.25), 0);
    Oi = Du(c);
}
