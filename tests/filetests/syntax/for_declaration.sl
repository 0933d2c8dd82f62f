// A declaration as the initializer of a for loop is scoped to the loop, as in C99.
//! test check
surface for_declaration() {
    float sum = 0;
    for (float k = 0; k < 3; k += 1)
        sum += k;
    for (uniform float k = 0, m = 2; k < m; k += 1)
        sum += k * m;
    Ci = k + sum;
}

//! expect: "for_declaration.sl", line 9: shader "for_declaration" - error: undefined variable "k"
