// ++ and -- need a variable or an array element, as assignments do.
//! test check
surface increment_target() {
    float a = 1;
    float b = (a + 1)++;
    Ci = b;
}

//! expect: "increment_target.sl", line 5: error: the operand of '++' must be a variable or array element
