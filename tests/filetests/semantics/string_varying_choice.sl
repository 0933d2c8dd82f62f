// Strings are uniform in PRMan 3.6 SL: a string chosen per point — a ?: with a varying
// condition, an element of a string array assigned under a varying if — is a clear error
// where it arises (these were internal compiler errors), not at every use. A string chosen
// under a uniform condition, or declared inside the varying if, is fine.
//! test check
surface string_varying_choice(string mapname = "") {
    string pick = (u > 0.5) ? "a.tx" : "b.tx";
    Ci = ((v > 0.5 ? "x" : "y") == "x") ? 1 : 0;
    string names[2] = {"c", "d"};
    if (u > 0.5)
        names[0] = "e";
    string chosen = mapname != "" ? mapname : "default.tx";
    if (u > 0.25) {
        string local = "inside";
        printf("%s %s\n", local, chosen);
    }
}

//! expect: "string_varying_choice.sl", line 7: shader "string_varying_choice" - error: strings are uniform: this ?: would choose a different string from point to point (its condition varies)
//! expect: "string_varying_choice.sl", line 8: shader "string_varying_choice" - error: strings are uniform: this ?: would choose a different string from point to point (its condition varies)
//! expect: "string_varying_choice.sl", line 11: shader "string_varying_choice" - error: strings are uniform: string "names" cannot be assigned under varying control flow (declare it inside the if, or choose it by a uniform condition)
