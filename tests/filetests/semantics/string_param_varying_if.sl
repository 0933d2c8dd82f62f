// A function that writes its string parameter under a condition on another parameter: with
// a uniform argument the string stays uniform; where the call passes a varying one, the
// string would differ per point, which strings cannot (PRMan 3.6): an error at that call.
//! test check
float tagged(string tag, float x) {
    if (x > 0.5)
        tag = "hi";
    return tag == "hi" ? 1 : 0;
}
surface string_param_varying_if() {
    Ci = tagged("lo", 0.7);
    Ci += tagged("lo", u);
}

//! expect: "string_param_varying_if.sl", line 7: function "tagged" - warning: "tag" readonly but modified
//! expect: "string_param_varying_if.sl", line 12: shader "string_param_varying_if" - error: strings are uniform: tagged() assigns its string "tag" under a condition that varies here
