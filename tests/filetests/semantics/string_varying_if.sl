// A string assigned under a varying condition is an error, since strings are uniform.
//! test check
surface string_varying_if() {
    string name = "a.tx";
    if (s > 0.5)
        name = "b.tx";
    Ci = texture(name, s, t);
}

//! expect: "string_varying_if.sl", line 6: shader "string_varying_if" - error: strings are uniform: string "name" cannot be assigned under varying control flow (declare it inside the if, or choose it by a uniform condition)
