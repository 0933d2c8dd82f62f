// A statement word used as a variable name (`float illuminance;`): the error says the word is
// a keyword, not that a name or an expression was expected. The shader-kind words are
// names there (kind_word_as_name.sl).
//! test check
surface keyword_as_name(float Kd = 1) {
    float illuminance = Kd;
    Ci = Kd;
}

//! expect: "keyword_as_name.sl", line 6: error: "illuminance" is a keyword and cannot name a variable
