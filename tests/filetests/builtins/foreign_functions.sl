// Calls of later renderers' functions are named as such.
//! test check
surface foreign_functions(string m = "") {
    float depth = 0;
    rayinfo("depth", depth);
    Ci = ptexture(m, 0, 0) + depth;
}

//! expect: "foreign_functions.sl", line 5: shader "foreign_functions" - error: unknown function "rayinfo" (PRMan 13 ray tracing: not supported)
//! expect: "foreign_functions.sl", line 6: shader "foreign_functions" - error: unknown function "ptexture" (PRMan 15 Ptex: not supported)
