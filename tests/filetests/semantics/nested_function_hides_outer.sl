// A function defined inside another hides a file-scope function of the same signature
// (ARMan's locillum.h and patterns.h both define float sqr(float)). Inside twice(), sqr
// is the nested 3x; elsewhere the file-scope x*x: Ci = sqr(2) + twice(2) = 4 + 12 = 16.
//! test run
//! grid: 3x2
//! at: 1,1 Ci = 16, 16, 16
float sqr(float x) { return x * x; }
float twice(float x) {
    float sqr(float y) { return 3 * y; }
    return 2 * sqr(x);
}
surface nested_function_hides_outer() {
    Ci = sqr(2) + twice(2);
}
