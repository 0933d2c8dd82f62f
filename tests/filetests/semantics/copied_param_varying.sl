// A parameter written with a per-point value (random(), a loop over a varying counter)
// makes the call's result varying whatever the arguments are: a clear error when it
// initializes a uniform, where the lowering used to fail.
//! test check
float counted(float x) { float i; for (i = 0; i < 3; i += 1) x *= 2; return x; }
float jitter(float x) { x = random(); return x; }
surface copied_param_varying() {
    uniform float d = counted(1);
    uniform float e = jitter(0);
    float ok = counted(1) + jitter(0);
    Ci = d + e + ok;
}

//! expect: "copied_param_varying.sl", line 5: function "counted" - warning: "x" readonly but modified
//! expect: "copied_param_varying.sl", line 6: function "jitter" - warning: "x" readonly but modified
//! expect: "copied_param_varying.sl", line 8: shader "copied_param_varying" - error: cannot initialize uniform "d" with a varying value
//! expect: "copied_param_varying.sl", line 9: shader "copied_param_varying" - error: cannot initialize uniform "e" with a varying value
