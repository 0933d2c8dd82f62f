// Ci is not a global of light shaders.
//! test check
light light_globals() {
    Cl = 1;
    Ci = 1;
}

//! expect: "light_globals.sl", line 5: shader "light_globals" - error: "Ci" is not a global variable of light shaders
