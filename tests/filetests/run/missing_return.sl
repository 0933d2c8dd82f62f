// A non-void function with a path that falls off its end: PRMan's compiler reported it, so
// this is a diagnostic, but a warning, not an error — shaders of the old collections have
// such functions whose callers never take that path, and they compiled. On that path the
// result is 0 on every backend. Paths that all return (if/else, a loop only a return
// leaves) are not reported. At (0,0) of 13x7, u = 1/26 and v = 1/14: above(u) = 0,
// either(u) = 2, count_up(u) = u + 2 = 2.03846, tint(v) = 0, so Ci = 4.03846.
//! test run
//! grid: 13x7
//! at: 0,0 Ci = 4.03846169, 4.03846169, 4.03846169
float above(float x) { if (x > 0.5) return 1; }
float either(float x) { if (x > 0.5) return 1; else return 2; }
float count_up(float x) {
    float y = x;
    while (1) {
        if (y > 2) return y;
        y += 1;
    }
}
color tint(float x) {
    if (x > 0.5) {
        return color(1, 0, 0);
    }
}
surface missing_return() {
    Ci = above(u) + either(u) + count_up(u) + tint(v);
}

//! expect: "missing_return.sl", line 10: function "above" - warning: function "above" can reach its end without returning float (the result is then 0)
//! expect: "missing_return.sl", line 14: function "count_up" - warning: a float as the condition of while (treated as != 0); RI Spec SL wants a relation
//! expect: "missing_return.sl", line 19: function "tint" - warning: function "tint" can reach its end without returning color (the result is then 0)
