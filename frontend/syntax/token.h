// Tokens of the Shading Language.
#pragma once

#include "frontend/source.h"

#include <string>

namespace sljit {

// ORDER TokenKind: keep in step with token_kind_name() in lexer.cpp.
enum class TokenKind : uint8_t {
    End,
    Identifier,
    Number,
    String,
    // Keywords
    KwFloat, KwPoint, KwVector, KwNormal, KwColor, KwString, KwMatrix, KwVoid,
    KwUniform, KwVarying, KwOutput, KwExtern,
    KwSurface, KwDisplacement, KwLight, KwVolume, KwImager, KwTransformation,
    KwIf, KwElse, KwWhile, KwFor, KwBreak, KwContinue, KwReturn,
    KwIlluminance, KwIlluminate, KwSolar,
    // Punctuation
    LParen, RParen, LBrace, RBrace, LBracket, RBracket,
    Comma, Semicolon, Question, Colon, Dot, Caret,
    Plus, Minus, Star, Slash, Percent, Bang,
    Assign, PlusAssign, MinusAssign, StarAssign, SlashAssign,
    PlusPlus, MinusMinus, // ++ --: not RI Spec SL, accepted as later compilers do
    Arrow,                // ->: RSL 2 method calls, parsed only to report them
    Eq, Ne, Lt, Le, Gt, Ge, AndAnd, OrOr,
    Invalid,
};

struct Token {
    TokenKind kind = TokenKind::End;
    SourceLoc loc;
    std::string text; // identifier name, string contents (escapes resolved), number spelling
    double number = 0;
};

const char* token_kind_name(TokenKind kind);

} // namespace sljit
