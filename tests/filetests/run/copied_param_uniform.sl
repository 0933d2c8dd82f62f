// A user function that writes its own (non-output) parameter: the parameter takes its
// argument's detail, so with uniform arguments the inlined copy is uniform and the call can
// initialize a uniform variable (this was an internal compiler error: the copy was always
// varying). With a varying argument, or a write the checker sees vary (a varying loop
// condition), the copy stays per point: stepper(0, 5u) counts each point to its own limit.
// At (0,0) of 13x7, u = 1/26: k = 1 + 2 = 3, h = halve(8) = 1, o = 1 + 2 = 3;
// stepper(0, 0.1923) = 1 and twice(1, u) = 1.03846.
//! test run
//! grid: 13x7
//! at: 0,0 Ci = 7, 2.03846169, 2.03846169
float twice(float x, float y) { x = x + y; return x; }
float halve(float x) { while (x > 1) x /= 2; return x; }
float stepper(float x, float lim) { while (x < lim) x += 1; return x; }
float outer(float a) {
    float inner(float b) { b += a; return b; }
    return inner(1);
}
surface copied_param_uniform(uniform float q = 2) {
    uniform float k = twice(1, q);
    uniform float h = halve(8);
    uniform float o = outer(q);
    float a = twice(1, u) + stepper(0, u * 5);
    Ci = color(k + h + o, a, a);
}

//! expect: "copied_param_uniform.sl", line 11: function "twice" - warning: "x" readonly but modified
//! expect: "copied_param_uniform.sl", line 12: function "halve" - warning: "x" readonly but modified
//! expect: "copied_param_uniform.sl", line 13: function "stepper" - warning: "x" readonly but modified
//! expect: "copied_param_uniform.sl", line 15: function "inner" - warning: "b" readonly but modified
