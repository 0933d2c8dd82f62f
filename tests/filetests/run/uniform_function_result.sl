// A user function's value is uniform where the checker proves it so, and may initialize a
// uniform variable or decide a uniform assignment (ARMan's reflections.h under -DBMRT:
// uniform float nrays = (raylevel() == 0 ? samples : 1)). At (0,0) s = 1/26: k = 2, m = 1,
// 3 + (s + 1).
//! test run
//! grid: 13x7
//! at: 0,0 Ci = 4.03846169, 4.03846169, 4.03846169
float zero() { return 0; }
float inc(output float x) { x += 1; return x; }
float pick(float a) { if (a > 0) return 1; return 2; }
surface uniform_function_result(uniform float q = 2) {
    uniform float one = 1;
    uniform float k = inc(one);
    uniform float m = pick(q);
    if (zero() > 0) k = 7;
    float v = s;
    Ci = k + m + inc(v);
}
