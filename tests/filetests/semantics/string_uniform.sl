// Strings are always uniform: a string built from a varying value is an error.
//! test check
surface string_uniform() {
    string msg = format("%f", s);
    Ci = 1;
}

//! expect: "string_uniform.sl", line 4: shader "string_uniform" - error: strings are uniform: format() would give a different string from point to point here (it depends on a varying value)
