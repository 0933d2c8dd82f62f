// arraylength() of a fixed-length array (PRMan 13) is its length, a uniform constant:
// here 5 + 3 = 8 everywhere. (An unsized array parameter's length is the caller's: not
// folded, an error.)
//! test run
//! grid: 3x2
//! at: 2,1 Ci = 8, 8, 8
surface arraylength_fixed() {
    float knots[5] = {0, 1, 2, 3, 4};
    uniform color c[3] = {1, 2, 3};
    uniform float n = arraylength(c);
    Ci = arraylength(knots) + n;
}
