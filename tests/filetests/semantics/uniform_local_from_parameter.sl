// A uniform local of a function takes a value computed from the function's parameters,
// which take their argument's detail: with uniform arguments that is fine; where a call
// passes a varying one the store cannot be uniform. That is an error naming the variable
// and the call (it was an internal compiler error), directly or through an output argument
// of a built-in (fresnel's kr, kt).
//! test check
float f(float x) { uniform float y = x; return y; }
float g(float x) { uniform float y; y = x * 2; return y; }
float h(point p) {
    uniform float kr, kt;
    fresnel(normalize(p), normal(0, 0, 1), 0.7, kr, kt);
    return kr;
}
surface uniform_local_from_parameter() {
    Ci = f(1) + g(2) + h(point(0, 0, 1));
    Ci += f(u) + g(v) + h(P);
}

//! expect: "uniform_local_from_parameter.sl", line 7: shader "uniform_local_from_parameter" - error: "y" is uniform, but the value stored here varies from point to point, in the call of f() on line 16 (declare "y" varying)
//! expect: "uniform_local_from_parameter.sl", line 8: shader "uniform_local_from_parameter" - error: "y" is uniform, but the value stored here varies from point to point, in the call of g() on line 16 (declare "y" varying)
//! expect: "uniform_local_from_parameter.sl", line 11: shader "uniform_local_from_parameter" - error: "kr" is uniform, but fresnel() writes a value here that varies from point to point, in the call of h() on line 16 (declare "kr" varying)
//! expect: "uniform_local_from_parameter.sl", line 11: shader "uniform_local_from_parameter" - error: "kt" is uniform, but fresnel() writes a value here that varies from point to point, in the call of h() on line 16 (declare "kt" varying)
