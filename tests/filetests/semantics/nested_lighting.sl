// Lighting loops do not nest: an illuminance inside another one is an error, written so or
// reached through a call (diffuse() runs its own illuminance). The error is at the call.
//! test check
color twice(normal n) { return 2 * diffuse(n); }
surface nested_lighting() {
    normal Nf = faceforward(normalize(N), I);
    color c = 0;
    illuminance (P, Nf, PI / 2) {
        c += Cl * diffuse(Nf);
    }
    illuminance (P) c += twice(Nf);
    illuminance (P) { illuminance (P) c += Cl; }
    Ci = c + diffuse(Nf);
}

//! expect: "nested_lighting.sl", line 9: shader "nested_lighting" - error: this call runs illuminance inside illuminance, and lighting loops cannot nest
//! expect: "nested_lighting.sl", line 11: shader "nested_lighting" - error: this call runs illuminance inside illuminance, and lighting loops cannot nest
//! expect: "nested_lighting.sl", line 12: shader "nested_lighting" - error: illuminance inside illuminance, and lighting loops cannot nest
