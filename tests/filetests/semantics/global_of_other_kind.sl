// A shading global that the shader's kind does not have is named as such (Aqsis lets
// imagers read s and t; RI Spec imagers have neither).
//! test check
imager global_of_other_kind() {
    Ci *= 1 - 0.1 * float noise(s, t);
    Oi = undeclared_name;
}

//! expect: "global_of_other_kind.sl", line 5: shader "global_of_other_kind" - error: "s" is not a global variable of imager shaders
//! expect: "global_of_other_kind.sl", line 5: shader "global_of_other_kind" - error: "t" is not a global variable of imager shaders
//! expect: "global_of_other_kind.sl", line 6: shader "global_of_other_kind" - error: undefined variable "undeclared_name"
