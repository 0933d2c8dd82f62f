// A local array without a length is PRMan 13's resizable array: reported, not supported.
//! test check
surface resizable_array() {
    float knots[] = {0, 1, 2};
    Ci = knots[1];
}

//! expect: "resizable_array.sl", line 4: error: resizable arrays (x[], PRMan 13) are not supported here: give the length
