// A shader-kind or statement word used as a parameter or variable name (`color light = …`,
// `float surface = 1;`): the error says the word is a keyword, not that a name or an
// expression was expected.
//! test check
surface keyword_as_name(color light = 1) {
    float surface = 1, illuminance;
    Ci = surface;
}

//! expect: "keyword_as_name.sl", line 5: error: "light" is a keyword and cannot name a variable
//! expect: "keyword_as_name.sl", line 6: error: "surface" is a keyword and cannot name a variable
//! expect: "keyword_as_name.sl", line 7: error: expected an expression before 'surface'
