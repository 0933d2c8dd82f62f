// arraylength() needs an array.
//! test check
surface arraylength_not_array() {
    float x = 3;
    Ci = arraylength(x);
}

//! expect: "arraylength_not_array.sl", line 5: shader "arraylength_not_array" - error: arraylength() needs an array of fixed length, not float
