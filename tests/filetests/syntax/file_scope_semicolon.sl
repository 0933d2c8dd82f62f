// A ';' after a function body at file scope is accepted with a warning.
//! test check
float twice(float x) {
    return 2 * x;
};
surface file_scope_semicolon() { Ci = twice(s); }

//! expect: "file_scope_semicolon.sl", line 5: warning: extra ';' at file scope
