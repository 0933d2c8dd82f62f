// PRMan 13 illuminance parameters ("lightcache", "send:light:…") are ignored with a
// warning; the loop itself is the ordinary one.
//! test check
surface illuminance_params() {
    color c = 0;
    illuminance(P, N, PI/2, "lightcache", "refresh") { c += Cl; }
    illuminance("-environment", P, N, PI/2, "send:light:__foo", 1, "lightcache", "reuse") {
        c += Cl;
    }
    illuminance(P, "lightcache", "refresh") { c += Cl; }
    Ci = c;
}

//! expect: "illuminance_params.sl", line 6: warning: illuminance parameters (PRMan 13) are ignored: "lightcache"
//! expect: "illuminance_params.sl", line 7: warning: illuminance parameters (PRMan 13) are ignored: "send:light:__foo" and the rest
//! expect: "illuminance_params.sl", line 10: warning: illuminance parameters (PRMan 13) are ignored: "lightcache"
