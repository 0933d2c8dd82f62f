// A shader parameter without a default value (3Delight and PRMan 13 AOV outputs are often
// written so) is accepted with a warning and starts at zero, or at "" for a string.
//! test run
//! grid: 3x2
//! vars: Ci,Oi
//! at: 1,1 Ci = 0, 0, 0
//! at: 1,1 Oi = 1, 1, 1
surface param_no_default(float Kd; string name; output varying color aov) {
    Ci = Kd;
    Oi = name == "" ? 1 : 0;
    aov = Ci;
}

//! expect: "param_no_default.sl", line 8: warning: shader parameter "Kd" has no default value; 0 is assumed
//! expect: "param_no_default.sl", line 8: warning: shader parameter "name" has no default value; "" is assumed
//! expect: "param_no_default.sl", line 8: warning: shader parameter "aov" has no default value; 0 is assumed
