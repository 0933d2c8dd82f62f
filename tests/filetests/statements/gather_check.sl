// gather's diagnostics: its five arguments' types, "name", variable pairs (an output needs
// a variable of its type; unknown names warn), its categories, and the hit statement, which
// is checked even though no ray ever hits in this renderer.
//! test check
surface gather_check() {
    color hitc = 0;
    float dist = 0;
    string s = "x";
    gather ("illuminance", P, N, PI / 2, 8, "ray:length", hitc, "surface:Ci", 1,
            "shadow:blur", dist) {
        dist = s;
    } else {
        Ci += 1;
    }
    gather (1, P, s, PI, 8) ;
    gather ("nosuch", P, N, PI, 8, "ray:direction", dist) ;
    gather ("samplepattern", P, N, PI, 8) ;
    gather ("illuminance", P, N, PI) ;
}

//! expect: "gather_check.sl", line 9: shader "gather_check" - error: gather output "ray:length" is float, not color
//! expect: "gather_check.sl", line 9: shader "gather_check" - error: gather output "surface:Ci" needs a variable to set
//! expect: "gather_check.sl", line 10: shader "gather_check" - warning: unknown gather parameter "shadow:blur" (known: surface:…, displacement:…, primitive:…, attribute:…, ray:length, ray:direction, ray:origin, environment:color, environment:direction, bias, maxdist, samplebase, distribution, label, subset, hitmode, hitsides, environmentmap, environmentspace)
//! expect: "gather_check.sl", line 11: shader "gather_check" - error: cannot assign string to float "dist"
//! expect: "gather_check.sl", line 15: shader "gather_check" - error: the category of gather must be a string, not float
//! expect: "gather_check.sl", line 15: shader "gather_check" - error: the direction of gather must be a point or vector, not string
//! expect: "gather_check.sl", line 16: shader "gather_check" - warning: unknown gather category "nosuch" (known: illuminance, environment); its rays miss too
//! expect: "gather_check.sl", line 16: shader "gather_check" - error: gather output "ray:direction" is vector, not float
//! expect: "gather_check.sl", line 17: shader "gather_check" - error: gather's "samplepattern" category (PRMan 13: every sample runs the hit statement, untraced) is not supported
//! expect: "gather_check.sl", line 18: shader "gather_check" - error: gather takes (category, position, direction, angle, samples) and then "name", variable pairs
