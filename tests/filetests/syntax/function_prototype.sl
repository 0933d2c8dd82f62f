// A prototype (a C habit) is reported once and dropped: no missing-return warning for
// it, and the definition that follows is the function the shader calls.
//! test check
float halve(float x);
float halve(float x) { return x / 2; }
surface function_prototype() {
    void helper();
    Ci = halve(s);
}

//! expect: "function_prototype.sl", line 4: error: function prototypes are not part of SL: define "halve" before its first use
//! expect: "function_prototype.sl", line 7: error: function prototypes are not part of SL: define "helper" before its first use
