// Strings are uniform, so a string array cannot be indexed by a varying value (this reached
// the IR verifier as an internal error); a uniform index is fine.
surface string_array_varying_index(string names[2] = {"a", "b"}; float k = 1) {
    Ci = names[s * 2] == "b" ? 1 : 0;
    Oi = names[k] == "b" ? 1 : 0;
}

//! expect: "string_array_varying_index.sl", line 4: shader "string_array_varying_index" - error: a string array needs a uniform index: strings are the same on every point, and this index varies
