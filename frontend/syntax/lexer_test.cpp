// The lexer: keywords against identifiers, number values as strtod reads them, and token
// locations in plain text.
#include "frontend/syntax/lexer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace sljit {
namespace {

std::vector<Token> lex_text(const std::string& text) {
    SourceManager sources;
    Diagnostics diags(sources);
    uint32_t file = sources.add("t.sl", text);
    std::vector<Token> tokens = lex(text, file, nullptr, diags);
    EXPECT_FALSE(diags.has_errors()) << text;
    return tokens;
}

// Every keyword lexes as itself; a word one letter off, longer or capitalised does not.
TEST(Lexer, KeywordsAndNearMisses) {
    for (int k = static_cast<int>(TokenKind::KwFloat); k <= static_cast<int>(TokenKind::KwSolar);
         ++k) {
        TokenKind kind = static_cast<TokenKind>(k);
        std::string word = token_kind_name(kind);
        std::vector<Token> t = lex_text(word + " " + word + "s " + word.substr(0, word.size() - 1) +
                                        " X" + word.substr(1));
        ASSERT_EQ(t.size(), 5u) << word;
        EXPECT_EQ(t[0].kind, kind) << word;
        EXPECT_EQ(t[0].text, word);
        for (int i = 1; i < 4; ++i) EXPECT_EQ(t[i].kind, TokenKind::Identifier) << t[i].text;
    }
}

TEST(Lexer, NumbersReadAsStrtodReadsThem) {
    for (std::string n : {"0", "1", "1.5", ".25", "3.", "1e5", "2.5E-3", "1e+2", "0.1",
                          "1e999", "1e-400", "16777217"}) {
        std::vector<Token> t = lex_text(n + " " + n + "f");
        ASSERT_EQ(t.size(), 3u) << n;
        EXPECT_EQ(t[0].kind, TokenKind::Number);
        EXPECT_EQ(t[0].text, n);
        EXPECT_EQ(t[1].text, n + "f");
        double expected = std::strtod(n.c_str(), nullptr);
        EXPECT_EQ(t[0].number, expected) << n;
        EXPECT_EQ(t[1].number, expected) << n;
    }
    EXPECT_TRUE(std::isinf(lex_text("1e999")[0].number));
}

TEST(Lexer, LocationsCountLinesAndColumns) {
    std::vector<Token> t = lex_text("float x\n  = 1.5;\n\"s\" y2");
    ASSERT_EQ(t.size(), 8u);
    auto at = [&](size_t k) {
        return std::to_string(t[k].loc.line) + ":" + std::to_string(t[k].loc.column);
    };
    EXPECT_EQ(at(0), "1:1");
    EXPECT_EQ(at(1), "1:7");
    EXPECT_EQ(at(2), "2:3");
    EXPECT_EQ(at(3), "2:5");
    EXPECT_EQ(at(4), "2:8");
    EXPECT_EQ(at(5), "3:1");
    EXPECT_EQ(at(6), "3:5");
    EXPECT_EQ(t[7].kind, TokenKind::End);
}

} // namespace
} // namespace sljit
