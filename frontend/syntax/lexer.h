// Turns preprocessed SL text into tokens whose locations point at the original source.
#pragma once

#include "frontend/diagnostics.h"
#include "frontend/syntax/token.h"

#include <string_view>
#include <vector>

namespace sljit {

struct LineMap; // frontend/preprocess/preprocess.h

// Lexes all of `text`; always ends with an End token. Bad characters are reported and skipped.
// Token locations go through `map` (the preprocessor's, mapping the lexed text back to the
// original files) or, when it is null, are positions in `text` of file `file`.
std::vector<Token> lex(std::string_view text, uint32_t file, const LineMap* map,
                       Diagnostics& diags);

} // namespace sljit
