// A shading global that the shader's kind does not have is named as such: imagers see the
// pixel (P, Ci, Oi, alpha, and BMRT's and Aqsis's u, v, s, t), never a surface's N or Cs.
//! test check
imager global_of_other_kind() {
    Ci *= 1 - 0.1 * float noise(s, t);
    Ci += Cs * (N . N);
    Oi = undeclared_name;
}

//! expect: "global_of_other_kind.sl", line 6: shader "global_of_other_kind" - error: "Cs" is not a global variable of imager shaders
//! expect: "global_of_other_kind.sl", line 6: shader "global_of_other_kind" - error: "N" is not a global variable of imager shaders
//! expect: "global_of_other_kind.sl", line 6: shader "global_of_other_kind" - error: "N" is not a global variable of imager shaders
//! expect: "global_of_other_kind.sl", line 7: shader "global_of_other_kind" - error: undefined variable "undeclared_name"
