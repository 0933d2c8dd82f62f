// Calls of later renderers' functions are named as such.
//! test check
surface foreign_functions(string m = "") {
    Ci = ptexture(m, 0, 0) + bsdf(normalize(I), normalize(N), "bsdf", "oren-nayar");
}

//! expect: "foreign_functions.sl", line 4: shader "foreign_functions" - error: unknown function "ptexture" (PRMan 15 Ptex: not supported)
//! expect: "foreign_functions.sl", line 4: shader "foreign_functions" - error: unknown function "bsdf" (3Delight BSDFs: not supported)
