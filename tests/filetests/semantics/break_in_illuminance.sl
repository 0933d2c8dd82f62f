// break and continue cannot leave a lighting body: the loop over lights is not a loop of
// the shader (it was an internal compiler error). Loops inside the body are ordinary.
//! test check
surface break_in_illuminance() {
    color c = 0;
    float i, j;
    for (i = 0; i < 3; i += 1) {
        illuminance(P, N, PI/2) {
            if (i > 1) break;
            for (j = 0; j < 2; j += 1)
                if (j > 0) continue;
            c += Cl;
        }
    }
    illuminance(P) {
        continue;
    }
    Ci = c;
}

//! expect: "break_in_illuminance.sl", line 9: shader "break_in_illuminance" - error: break cannot leave an illuminance, illuminate or solar body (not supported)
//! expect: "break_in_illuminance.sl", line 16: shader "break_in_illuminance" - error: continue cannot leave an illuminance, illuminate or solar body (not supported)
