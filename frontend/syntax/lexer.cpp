// The SL lexer: keywords, identifiers, numbers, strings with C escapes, operators.
#include "frontend/syntax/lexer.h"

#include "frontend/preprocess/preprocess.h"

#include <array>
#include <charconv>
#include <cstdlib>
#include <optional>

namespace sljit {

const char* token_kind_name(TokenKind kind) {
    static const char* const kNames[] = {
        "end of file", "identifier", "number", "string",
        "float", "point", "vector", "normal", "color", "string", "matrix", "void",
        "uniform", "varying", "output", "extern",
        "surface", "displacement", "light", "volume", "imager", "transformation",
        "if", "else", "while", "for", "break", "continue", "return",
        "illuminance", "illuminate", "solar",
        "(", ")", "{", "}", "[", "]", ",", ";", "?", ":", ".", "^",
        "+", "-", "*", "/", "%", "!",
        "=", "+=", "-=", "*=", "/=",
        "++", "--", "->",
        "==", "!=", "<", "<=", ">", ">=", "&&", "||",
        "invalid token",
    };
    static_assert(sizeof(kNames) / sizeof(kNames[0]) == size_t(TokenKind::Invalid) + 1);
    return kNames[size_t(kind)];
}

namespace {

// Keyword lookup without hashing: a word is compared only with the keywords that share
// its first letter (at most four), found through a table by letter.
struct Keyword {
    std::string_view text;
    TokenKind kind;
};

// Sorted by first letter.
constexpr Keyword kKeywords[] = {
    {"break", TokenKind::KwBreak},
    {"color", TokenKind::KwColor},
    {"continue", TokenKind::KwContinue},
    {"displacement", TokenKind::KwDisplacement},
    {"else", TokenKind::KwElse},
    {"extern", TokenKind::KwExtern},
    {"float", TokenKind::KwFloat},
    {"for", TokenKind::KwFor},
    {"if", TokenKind::KwIf},
    {"illuminance", TokenKind::KwIlluminance},
    {"illuminate", TokenKind::KwIlluminate},
    {"imager", TokenKind::KwImager},
    {"light", TokenKind::KwLight},
    {"matrix", TokenKind::KwMatrix},
    {"normal", TokenKind::KwNormal},
    {"output", TokenKind::KwOutput},
    {"point", TokenKind::KwPoint},
    {"return", TokenKind::KwReturn},
    {"solar", TokenKind::KwSolar},
    {"string", TokenKind::KwString},
    {"surface", TokenKind::KwSurface},
    {"transformation", TokenKind::KwTransformation},
    {"uniform", TokenKind::KwUniform},
    {"varying", TokenKind::KwVarying},
    {"vector", TokenKind::KwVector},
    {"void", TokenKind::KwVoid},
    {"volume", TokenKind::KwVolume},
    {"while", TokenKind::KwWhile},
};

// kFirstWith[c - 'a'] .. kFirstWith[c - 'a' + 1]: the keywords starting with letter c.
constexpr auto kFirstWith = [] {
    std::array<uint8_t, 27> first{};
    size_t k = 0;
    for (int letter = 0; letter < 26; ++letter) {
        first[letter] = static_cast<uint8_t>(k);
        while (k < std::size(kKeywords) && kKeywords[k].text[0] == 'a' + letter) ++k;
    }
    first[26] = static_cast<uint8_t>(k);
    return first;
}();
static_assert(kFirstWith[26] == std::size(kKeywords), "kKeywords must be sorted by first letter");

TokenKind keyword_kind(std::string_view w) {
    if (w.size() < 2 || w[0] < 'a' || w[0] > 'z') return TokenKind::Identifier;
    int letter = w[0] - 'a';
    for (size_t k = kFirstWith[letter]; k < kFirstWith[letter + 1]; ++k)
        if (kKeywords[k].text == w) return kKeywords[k].kind;
    return TokenKind::Identifier;
}

// Character classes by byte: the lexer asks for every character, and one load is cheaper
// than the range tests.
enum CharClass : uint8_t {
    kBlank = 1,      // space, tab, CR, form feed, vertical tab, and 0x1a (the DOS end-of-file
                     // mark some old shader files still end with); not the newline
    kIdentStart = 2, // letters and '_'
    kDigit = 4,
};
constexpr std::array<uint8_t, 256> kCharClasses = [] {
    std::array<uint8_t, 256> t{};
    for (int c = 0; c < 256; ++c) {
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == '\x1a')
            t[c] = kBlank;
        if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_') t[c] = kIdentStart;
        if (c >= '0' && c <= '9') t[c] = kDigit;
    }
    return t;
}();
uint8_t char_class(char c) { return kCharClasses[static_cast<unsigned char>(c)]; }

bool is_ident_start(char c) { return char_class(c) & kIdentStart; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

class Lexer {
public:
    Lexer(std::string_view text, uint32_t file, const LineMap* map, Diagnostics& diags)
        : text_(text), file_(file), diags_(diags) {
        if (map) map_.emplace(*map);
    }

    std::vector<Token> run() {
        std::vector<Token> tokens;
        // Macro output makes SL dense: up to about a token per three characters.
        tokens.reserve(text_.size() / 3 + 16);
        for (;;) {
            skip_space();
            Token& t = tokens.emplace_back(); // made in place; dropped if nothing is lexed
            t.loc = here();
            if (pos_ >= text_.size()) {
                t.kind = TokenKind::End;
                return tokens;
            }
            if (!lex_one(t)) tokens.pop_back();
        }
    }

private:
    SourceLoc here() {
        if (map_) return map_->origin(line_, column_);
        return SourceLoc{file_, line_, column_};
    }

    char peek(size_t ahead = 0) const {
        return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
    }

    void advance() {
        if (text_[pos_] == '\n') {
            ++line_;
            column_ = 1;
        } else {
            ++column_;
        }
        ++pos_;
    }

    // Moves past the characters from pos_ up to `end`, none of which is a newline.
    void advance_within_line(size_t end) {
        column_ += static_cast<uint32_t>(end - pos_);
        pos_ = end;
    }

    size_t end_of_digits(size_t from) const {
        while (from < text_.size() && is_digit(text_[from])) ++from;
        return from;
    }

    void skip_space() {
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            if (char_class(c) & kBlank) {
                ++column_;
                ++pos_;
            } else if (c == '\n') {
                advance();
            } else if (c == '/' && peek(1) == '/') {
                // The preprocessor removes comments; plain text given to lex() may keep them.
                while (pos_ < text_.size() && text_[pos_] != '\n') advance();
            } else if (c == '/' && peek(1) == '*') {
                SourceLoc start = here();
                advance();
                advance();
                while (pos_ < text_.size() && !(text_[pos_] == '*' && peek(1) == '/')) advance();
                if (pos_ >= text_.size()) {
                    diags_.error(start, "unterminated comment");
                    return;
                }
                advance();
                advance();
            } else if (c == '#') {
                skip_line_directive();
            } else {
                return;
            }
        }
    }

    // `# N "file"` and `#line N "file"` markers (from an external cpp) move the location;
    // any other directive left in the text is reported once and skipped.
    void skip_line_directive() {
        SourceLoc start = here();
        size_t begin = pos_;
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
        std::string_view line = text_.substr(begin + 1, pos_ - begin - 1);
        size_t i = line.find_first_not_of(" \t");
        if (i != std::string_view::npos && line.substr(i, 4) == "line") i += 4;
        i = i == std::string_view::npos ? line.size() : line.find_first_not_of(" \t", i);
        if (i == std::string_view::npos || !is_digit(line[i])) {
            diags_.error(start, "preprocessor directive in preprocessed text");
            return;
        }
        uint32_t n = 0;
        while (i < line.size() && is_digit(line[i]) && n < 100000000) n = n * 10 + (line[i++] - '0');
        if (n > 0) line_ = n - 1; // the newline that ends this directive advances to n
    }

    bool lex_one(Token& t) {
        char c = peek();
        if (is_ident_start(c)) {
            size_t end = pos_ + 1;
            while (end < text_.size() && (char_class(text_[end]) & (kIdentStart | kDigit))) ++end;
            std::string_view word = text_.substr(pos_, end - pos_);
            advance_within_line(end);
            t.kind = keyword_kind(word);
            t.text.assign(word);
            return true;
        }
        if (is_digit(c) || (c == '.' && is_digit(peek(1)))) return lex_number(t);
        if (c == '"') return lex_string(t);
        return lex_punct(t);
    }

    bool lex_number(Token& t) {
        size_t begin = pos_;
        advance_within_line(end_of_digits(pos_));
        if (peek() == '.') advance_within_line(end_of_digits(pos_ + 1));
        if ((peek() == 'e' || peek() == 'E') &&
            (is_digit(peek(1)) || ((peek(1) == '+' || peek(1) == '-') && is_digit(peek(2))))) {
            advance_within_line(end_of_digits(pos_ + (is_digit(peek(1)) ? 1 : 2)));
        }
        std::string_view digits = text_.substr(begin, pos_ - begin);
        // C-style suffixes (1.0f) appear in shaders ported from C; accept and ignore them.
        if (peek() == 'f' || peek() == 'F') advance();
        t.kind = TokenKind::Number;
        t.text.assign(text_.substr(begin, pos_ - begin));
        t.number = to_double(digits);
        if (is_ident_start(peek())) {
            diags_.error(here(), "invalid suffix on number \"" + t.text + "\"");
            while (is_ident_start(peek()) || is_digit(peek())) advance();
        }
        return true;
    }

    // Correctly rounded, as strtod; out of range as strtod too (infinity, or 0 for an
    // underflow), where from_chars would leave the value unset.
    static double to_double(std::string_view digits) {
        double value = 0;
        auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (error == std::errc() && end == digits.data() + digits.size()) return value;
        return std::strtod(std::string(digits).c_str(), nullptr);
    }

    bool lex_string(Token& t) {
        SourceLoc start = here();
        advance(); // opening quote
        std::string value;
        for (;;) {
            if (pos_ >= text_.size() || peek() == '\n') {
                diags_.error(start, "unterminated string");
                break;
            }
            char c = peek();
            advance();
            if (c == '"') break;
            if (c != '\\') {
                value += c;
                continue;
            }
            if (pos_ >= text_.size()) continue;
            char e = peek();
            advance();
            switch (e) {
            case 'n': value += '\n'; break;
            case 't': value += '\t'; break;
            case 'r': value += '\r'; break;
            case '\\': value += '\\'; break;
            case '"': value += '"'; break;
            case '\'': value += '\''; break;
            case '\n': break; // line continuation inside a string
            default:
                value += '\\';
                value += e;
            }
        }
        t.kind = TokenKind::String;
        t.text = std::move(value);
        return true;
    }

    bool lex_punct(Token& t) {
        char c = peek();
        char n = peek(1);
        auto two = [&](TokenKind k) {
            advance();
            advance();
            t.kind = k;
            return true;
        };
        auto one = [&](TokenKind k) {
            advance();
            t.kind = k;
            return true;
        };
        switch (c) {
        case '(': return one(TokenKind::LParen);
        case ')': return one(TokenKind::RParen);
        case '{': return one(TokenKind::LBrace);
        case '}': return one(TokenKind::RBrace);
        case '[': return one(TokenKind::LBracket);
        case ']': return one(TokenKind::RBracket);
        case ',': return one(TokenKind::Comma);
        case ';': return one(TokenKind::Semicolon);
        case '?': return one(TokenKind::Question);
        case ':': return one(TokenKind::Colon);
        case '.': return one(TokenKind::Dot);
        case '^': return one(TokenKind::Caret);
        case '%': return one(TokenKind::Percent);
        case '+':
            if (n == '+') return two(TokenKind::PlusPlus);
            return n == '=' ? two(TokenKind::PlusAssign) : one(TokenKind::Plus);
        case '-':
            if (n == '-') return two(TokenKind::MinusMinus);
            if (n == '>') return two(TokenKind::Arrow);
            return n == '=' ? two(TokenKind::MinusAssign) : one(TokenKind::Minus);
        case '*': return n == '=' ? two(TokenKind::StarAssign) : one(TokenKind::Star);
        case '/': return n == '=' ? two(TokenKind::SlashAssign) : one(TokenKind::Slash);
        case '=': return n == '=' ? two(TokenKind::Eq) : one(TokenKind::Assign);
        case '!': return n == '=' ? two(TokenKind::Ne) : one(TokenKind::Bang);
        case '<': return n == '=' ? two(TokenKind::Le) : one(TokenKind::Lt);
        case '>': return n == '=' ? two(TokenKind::Ge) : one(TokenKind::Gt);
        case '&':
            if (n == '&') return two(TokenKind::AndAnd);
            break;
        case '|':
            if (n == '|') return two(TokenKind::OrOr);
            break;
        default: break;
        }
        SourceLoc loc = here();
        unsigned char uc = static_cast<unsigned char>(c);
        std::string shown = uc >= 32 && uc < 127 ? std::string(1, c) : "\\x" + hex(uc);
        // One diagnostic per run of bad bytes: binary garbage should not flood the output.
        if (!(last_bad_.line == loc.line && last_bad_.file == loc.file && pos_ == last_bad_pos_))
            diags_.error(loc, "unexpected character '" + shown + "'");
        advance();
        last_bad_ = loc;
        last_bad_pos_ = pos_;
        return false;
    }

    static std::string hex(unsigned v) {
        const char* digits = "0123456789abcdef";
        return {digits[v >> 4], digits[v & 15]};
    }

    std::string_view text_;
    uint32_t file_;
    std::optional<LineMap::Cursor> map_; // tokens come in order: the cursor moves forward
    Diagnostics& diags_;
    size_t pos_ = 0;
    uint32_t line_ = 1;
    uint32_t column_ = 1;
    SourceLoc last_bad_;
    size_t last_bad_pos_ = SIZE_MAX;
};

} // namespace

std::vector<Token> lex(std::string_view text, uint32_t file, const LineMap* map,
                       Diagnostics& diags) {
    return Lexer(text, file, map, diags).run();
}

} // namespace sljit
