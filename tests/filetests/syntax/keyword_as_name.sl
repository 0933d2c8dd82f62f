// A shader-kind or statement word used as a parameter name (`color light = …`): the error
// says the word is a keyword, not just that a name was expected.
//! test check
surface keyword_as_name(color light = 1) {
    Ci = 1;
}

//! expect: "keyword_as_name.sl", line 4: error: "light" is a keyword and cannot name a variable
