// Preprocessor macro tests: definitions, arguments, # and ##, rescanning and its recursion
// guard, calls across lines, and the limits that stop runaway expansion.
#include "frontend/preprocess/preprocess_test_util.h"

#include <random>
#include <utility>
#include <vector>

namespace sljit {
namespace {

using pp_test::PpRun;

std::string expand(const std::string& text) {
    PpRun r;
    r.run(text);
    EXPECT_EQ(r.messages(), "") << text;
    return r.squashed();
}

TEST(Preprocess, ObjectLikeMacrosFromRealShaders) {
    EXPECT_EQ(expand("#define MINFILTWIDTH 1.0e-6\n"
                     "#define filterwidth(x) max(abs(Du(x)*du) + abs(Dv(x)*dv), MINFILTWIDTH)\n"
                     "float fw = filterwidth(ss);\n"),
              "float fw = max(abs(Du(ss)*du) + abs(Dv(ss)*dv), 1.0e-6);");
    EXPECT_EQ(expand("#define repeat(x,freq) (mod((x) * (freq), 1.0))\nss = repeat(s, 4);\n"),
              "ss = (mod((s) * (4), 1.0));");
}

TEST(Preprocess, FunctionLikeNameWithoutParenthesesIsLeftAlone) {
    EXPECT_EQ(expand("#define F(x) [x]\nF + F (1) F\n"), "F + [1] F");
    EXPECT_EQ(expand("#define F (x) x\nF\n"), "(x) x"); // a space makes it object-like
}

TEST(Preprocess, EmptyAndZeroParameterArguments) {
    EXPECT_EQ(expand("#define Z() zero\n#define ONE(a) <a>\n#define TWO(a,b) <a|b>\n"
                     "Z() ONE() TWO(,) TWO( , x)\n"),
              "zero <> <|> <|x>");
}

TEST(Preprocess, ArgumentsWithParenthesesAndCommasInLiterals) {
    EXPECT_EQ(expand("#define TWO(a,b) {a}{b}\nTWO((1,2), \"x,y)\") TWO(',', f(g(), h))\n"),
              "{(1,2)}{\"x,y)\"} {','}{f(g(), h)}");
}

TEST(Preprocess, WrongArgumentCount) {
    PpRun r;
    r.run("#define F(a,b) a b\n#define G(a) a\n#define V(a,...) a\nF(1,2,3)\nF(1)\nG(1,2)\nV()\n"
          "#define N() n\nN(1)\n");
    EXPECT_EQ(r.messages(), "\"main.sl\", line 4: error: macro \"F\" expects 2 arguments, got 3\n"
                            "\"main.sl\", line 5: error: macro \"F\" expects 2 arguments, got 1\n"
                            "\"main.sl\", line 6: error: macro \"G\" expects 1 argument, got 2\n"
                            "\"main.sl\", line 9: error: macro \"N\" expects 0 arguments, got 1\n");
}

TEST(Preprocess, Stringize) {
    EXPECT_EQ(expand("#define S(x) #x\nS(  a   +  b  ) S(\"q\\\"\" '\\\\') S() S(x /* c */ y)\n"),
              "\"a + b\" \"\\\"q\\\\\\\"\\\" '\\\\\\\\'\" \"\" \"x y\"");
}

TEST(Preprocess, StringizeDoesNotExpandButOuterCallDoes) {
    EXPECT_EQ(expand("#define V 42\n#define S(x) #x\n#define XS(x) S(x)\nS(V) XS(V)\n"),
              "\"V\" \"42\"");
}

TEST(Preprocess, TokenPaste) {
    EXPECT_EQ(expand("#define CAT(a,b) a##b\n#define V 1\nCAT(x, y) CAT(x, V) CAT(1, 2.5) "
                     "CAT(+, =) CAT(, r) CAT(l, ) CAT(,)\n"),
              "xy xV 12.5 += r l");
    EXPECT_EQ(expand("#define OBJ left ## right\nOBJ\n"), "leftright");
    EXPECT_EQ(expand("#define M3(a,b,c) a ## b ## c\nM3(p, q, r) M3(, , r) M3(1,,2)\n"),
              "pqr r 12");
}

TEST(Preprocess, PasteResultIsRescanned) {
    EXPECT_EQ(expand("#define CAT(a,b) a##b\n#define xy done\n#define XCAT(a,b) CAT(a,b)\n"
                     "#define A x\nCAT(x,y) CAT(A,y) XCAT(A,y)\n"),
              "done Ay done");
}

TEST(Preprocess, InvalidPasteIsAnError) {
    PpRun r;
    r.run("#define CAT(a,b) a##b\nCAT(., +)\n");
    EXPECT_EQ(r.messages(), "\"main.sl\", line 2: error: pasting \".\" and \"+\" does not give "
                            "a valid preprocessing token\n");
    EXPECT_EQ(r.squashed(), ".+");
}

TEST(Preprocess, MalformedDefinitions) {
    PpRun r;
    r.run("#define\n#define 3 x\n#define defined 1\n#define F(a,a) a\n#define G(a b) a\n"
          "#define H(a) #b\n#define P ## x\n#define Q x ##\n#define OK #not_an_operator\nOK\n");
    EXPECT_EQ(
        r.messages(),
        "\"main.sl\", line 1: error: macro name missing in #define\n"
        "\"main.sl\", line 2: error: macro names must be identifiers\n"
        "\"main.sl\", line 3: error: \"defined\" cannot be used as a macro name\n"
        "\"main.sl\", line 4: error: duplicate macro parameter \"a\"\n"
        "\"main.sl\", line 5: error: invalid parameter list in definition of macro \"G\"\n"
        "\"main.sl\", line 6: error: '#' is not followed by a macro parameter\n"
        "\"main.sl\", line 7: error: '##' cannot appear at either end of a macro expansion\n"
        "\"main.sl\", line 8: error: '##' cannot appear at either end of a macro expansion\n");
    EXPECT_EQ(r.squashed(), "#not_an_operator");
}

TEST(Preprocess, VariadicMacros) {
    EXPECT_EQ(expand("#define P(fmt, ...) printf(fmt, __VA_ARGS__)\n"
                     "#define Q(fmt, ...) printf(fmt , ## __VA_ARGS__)\n"
                     "#define ALL(...) [__VA_ARGS__] #__VA_ARGS__\n"
                     "P(\"%d %d\", 1, (2, 3)) Q(\"x\") Q(\"y\", 1, 2) ALL(a, b , c) ALL()\n"),
              "printf(\"%d %d\", 1, (2, 3)) printf(\"x\") printf(\"y\" , 1, 2) "
              "[a, b , c] \"a, b , c\" [] \"\"");
}

TEST(Preprocess, SelfReferenceDoesNotRecurse) {
    EXPECT_EQ(expand("#define foo foo + 1\nfoo\n"), "foo + 1");
    EXPECT_EQ(expand("#define A B\n#define B A\nA B\n"), "A B");
    EXPECT_EQ(expand("#define f(x) x + f(x)\nf(f(1))\n"), "1 + f(1) + f(1 + f(1))");
}

TEST(Preprocess, PaintedNamesStayPaintedThroughArguments) {
    // C11 6.10.3.5 example 3 style: g's own name inside its arguments stays unexpanded.
    EXPECT_EQ(expand("#define g(x) x\n#define h g(h)\nh\n"), "h");
    EXPECT_EQ(expand("#define f(a) a*g\n#define g(a) f(a)\nf(2)(9)\n"), "2*9*g");
}

TEST(Preprocess, NestedCallsAndRescanning) {
    EXPECT_EQ(expand("#define ADD(a,b) ((a)+(b))\n#define TWICE(x) ADD(x,x)\n"
                     "#define ID(x) x\n#define CALL ADD\n"
                     "TWICE(ADD(1,2)) ID(ID)(3) CALL(4,5) ID(ADD)(6,7)\n"),
              "((((1)+(2)))+(((1)+(2)))) ID(3) ((4)+(5)) ((6)+(7))");
}

TEST(Preprocess, ExpansionDoesNotGlueTokens) {
    EXPECT_EQ(expand("#define P +\n#define E\n#define N 1\na = +P; b = -E-x; c = N.5; d = N+E+N; e "
                     "= 1E+E+1;\n"),
              "a = + +; b = - -x; c = 1 .5; d = 1+ +1; e = 1E+E+1;");
}

TEST(Preprocess, PredefinedMacros) {
    PpRun r;
    r.files["dir/inc.h"] = "__FILE__ __LINE__\n";
    r.run("__SLJIT__\n#include \"inc.h\"\n#define WHERE __LINE__\n\nWHERE __FILE__\n",
          "dir/a\"b.sl");
    EXPECT_EQ(r.squashed(), "1|\"dir/inc.h\" 1|5 \"dir/a\\\"b.sl\"");
}

TEST(Preprocess, RedefinitionWarnsOnlyWhenDifferent) {
    PpRun r;
    r.run("#define A 1 + 2\n#define A 1 + 2\n#define A 1+2\n#undef A\n#define A x\nA\n");
    EXPECT_EQ(r.messages(), "\"main.sl\", line 3: warning: macro \"A\" redefined\n"
                            "\"main.sl\", line 2: note: previous definition is here\n");
    EXPECT_EQ(r.squashed(), "x");
}

TEST(Preprocess, Undef) {
    PpRun r;
    r.run("#define A 1\nA\n#undef A\nA\n#undef NEVER\n#undef\n#undef 3\n");
    EXPECT_EQ(r.squashed(), "1|A");
    EXPECT_EQ(r.messages(), "\"main.sl\", line 6: error: macro name missing in #undef\n"
                            "\"main.sl\", line 7: error: macro names must be identifiers\n");
}

TEST(Preprocess, CallSpanningLines) {
    PpRun r;
    r.run("#define ADD(a,b) (a + b)\nx = ADD(1,\n        2) + y;\nz;\n");
    EXPECT_EQ(r.line(2), "x = (1 + 2) + y;");
    EXPECT_EQ(r.line(3), "z;");
    EXPECT_EQ(r.origin_of(2, "("), "main.sl:2:5");  // macro text maps to the call
    EXPECT_EQ(r.origin_of(2, "y"), "main.sl:3:14"); // what follows maps exactly
    EXPECT_EQ(r.origin_of(2, "2"), "main.sl:3:9");  // and so do argument tokens
    EXPECT_EQ(r.origin_of(3, "z"), "main.sl:4:1");
}

TEST(Preprocess, NameAndParenthesisOnDifferentLines) {
    PpRun r;
    r.run("#define F(x) <x>\nF\n\n  (1) F\nnext\n#define G 1\nF\n#if 1\n#endif\n");
    EXPECT_EQ(r.squashed(), "<1> F|next|F");
    EXPECT_EQ(r.origin_of(3, "next"), "main.sl:5:1");
    EXPECT_EQ(r.messages(), "");
}

TEST(Preprocess, DirectivesInsideAMultiLineCall) {
    PpRun r;
    r.run("#define F(a,b) a/b\nF(1,\n#ifdef NOPE\n 2\n#else\n 3\n#endif\n)\nafter\n");
    EXPECT_EQ(r.squashed(), "1/3|after");
    EXPECT_EQ(r.messages(), "");
}

TEST(Preprocess, UndefInsideACallKeepsTokensAlive) {
    // The call started inside M's expansion; M's body tokens are still in the arguments
    // when M is undefined and its definition would otherwise be freed.
    EXPECT_EQ(expand("#define F(x) [x]\n#define M F(a_body_token_long_enough_to_allocate\nM\n"
                     "#undef M\n#define M redefined\n)\nM\n"),
              "[a_body_token_long_enough_to_allocate]|redefined");
}

TEST(Preprocess, UnterminatedCall) {
    PpRun r;
    r.run("#define F(x) x\nok\n  F(1, (2)\n3;\n");
    EXPECT_EQ(r.messages(), "\"main.sl\", line 3: error: unterminated call to macro \"F\"\n");
    EXPECT_EQ(r.diags.all()[0].loc.column, 3u);
    PpRun d;
    d.run("#define F(x) x\n#if F(1\n#endif\n");
    EXPECT_EQ(d.diags.all()[0].message, "unterminated call to macro \"F\"");
}

TEST(Preprocess, StatementBlockMacroOverContinuedLines) {
    PpRun r;
    r.run("#define LAYER(c, op) \\\n    {                  \\\n        float t = op;  \\\n"
          "        c = mix(c, Cs, t); \\\n    }\nLAYER(Ci, noise(P, 2))\nend;\n");
    EXPECT_EQ(r.squashed(), "{ float t = noise(P, 2); Ci = mix(Ci, Cs, t); }|end;");
    // The definition is one logical line, so one output line.
    EXPECT_EQ(r.origin_of(2, "mix"), "main.sl:6:1");
    EXPECT_EQ(r.origin_of(3, "end"), "main.sl:7:1");
}

TEST(Preprocess, MacrosAreNotExpandedInsideLiterals) {
    EXPECT_EQ(expand("#define X 1\n\"X\" 'X' X\n"), "\"X\" 'X' 1");
}

TEST(Preprocess, ExponentialExpansionStopsWithAnError) {
    std::string text = "#define A0 x x\n";
    for (int i = 1; i <= 40; ++i)
        text += "#define A" + std::to_string(i) + " A" + std::to_string(i - 1) + " A" +
                std::to_string(i - 1) + "\n";
    text += "A40\n";
    PpRun r;
    r.run(text);
    EXPECT_EQ(r.messages(), "\"main.sl\", line 42: error: macro expansion too large\n");
}

std::string nested_calls(int depth) {
    std::string text = "#define F(x) x\n";
    for (int i = 0; i < depth; ++i)
        text += "F(";
    return text + "1" + std::string(static_cast<size_t>(depth), ')') + "\nnext\n";
}

TEST(Preprocess, DeeplyNestedArgumentsStop) {
    PpRun ok;
    ok.run(nested_calls(150));
    EXPECT_EQ(ok.squashed(), "1|next");
    PpRun r;
    r.run(nested_calls(300));
    EXPECT_EQ(r.messages(), "\"main.sl\", line 2: error: macro arguments nested too deeply\n");
    EXPECT_EQ(r.line(3), "next"); // only that line is given up
    PpRun huge;
    huge.run(nested_calls(10000));
    EXPECT_EQ(huge.diags.error_count(), 1);
}

TEST(Preprocess, StringizeGrowthIsBounded) {
    std::string text = "#define S(x) #x\n#define T(x) S(x) S(x)\n";
    std::string call = "x";
    for (int i = 0; i < 40; ++i)
        call = "T(" + call + ")";
    PpRun r;
    r.run(text + call + "\n");
    EXPECT_TRUE(r.diags.has_errors());
}

TEST(Preprocess, ManyUsesOfALargeArgumentAreBounded) {
    std::string body;
    for (int i = 0; i < 1000; ++i)
        body += " x";
    PpRun r;
    r.run("#define F(x)" + body + "\nF(F(F(1)))\n");
    EXPECT_EQ(r.messages(), "\"main.sl\", line 2: error: macro expansion too large\n");
}

TEST(Preprocess, OutputLimitStopsTheRun) {
    PpRun r;
    r.options.max_output_bytes = 4000;
    std::string text = "#define X " + std::string(100, 'a') + "\n";
    for (int i = 0; i < 1000; ++i)
        text += "X X X\n";
    r.run(text);
    EXPECT_EQ(r.messages(),
              "\"main.sl\", line 13: error: preprocessed output exceeds 4000 bytes\n");
    EXPECT_LT(r.result.text.size(), 4000u);
}

TEST(Preprocess, IncludeInsideMacroArgumentsIsAnError) {
    PpRun r;
    r.files["a.h"] = "a\n";
    r.run("#define F(x) [x]\nF(1\n#include \"a.h\"\n)\n");
    EXPECT_EQ(r.messages(), "\"main.sl\", line 3: error: #include inside macro arguments\n");
    EXPECT_EQ(r.squashed(), "[1]");
}

TEST(Preprocess, LineNumbersInsideAMultiLineCall) {
    PpRun r;
    r.run("#define F(a, b) a b __LINE__\nF(__LINE__,\n  __LINE__)\n__LINE__\n");
    EXPECT_EQ(r.squashed(), "2 3 2|4");
}

TEST(Preprocess, ExpansionAtTheStartOfALineMapsToTheCall) {
    PpRun r;
    r.run("#define ONE 1.0\n  ONE + ONE;\n");
    EXPECT_EQ(r.line(2), " 1.0 + 1.0;"); // macro output keeps one space, not the indent
    EXPECT_EQ(r.origin(2, 2), "main.sl:2:3");
    EXPECT_EQ(r.origin(2, 4), "main.sl:2:3"); // inside the expansion: still the call
    EXPECT_EQ(r.origin(2, 6), "main.sl:2:7"); // "+" is copied
    EXPECT_EQ(r.origin(2, 8), "main.sl:2:9");
}

TEST(Preprocess, RandomInputNeverBreaksTheMap) {
    std::mt19937 rng(1234);
    const std::string pieces[] = {"#define F(x,...) x ## __VA_ARGS__ #x\n",
                                  "#if ",
                                  "#else\n",
                                  "#endif\n",
                                  "F(",
                                  ")",
                                  ",",
                                  "\"",
                                  "'",
                                  "/*",
                                  "*/",
                                  "//",
                                  "\\\n",
                                  "\n",
                                  "#include \"a.h\"\n",
                                  "(",
                                  "F",
                                  "G",
                                  "##",
                                  "#",
                                  " ",
                                  "1",
                                  "\0",
                                  "\xff",
                                  "#define G G F(G)\n",
                                  "defined"};
    for (int round = 0; round < 120; ++round) {
        std::string text;
        int n = static_cast<int>(rng() % 60);
        for (int i = 0; i < n; ++i) {
            const std::string& p = pieces[rng() % std::size(pieces)];
            text += p.empty() ? std::string(1, '\0') : p;
        }
        PpRun r;
        r.files["a.h"] = text.substr(0, text.size() / 2);
        r.run(text);
        for (uint32_t line = 1; line <= r.result.map.lines.size(); ++line)
            EXPECT_NE(r.result.map.origin(line, 1).line, 0u);
    }
}

bool same_loc(SourceLoc a, SourceLoc b) {
    return a.file == b.file && a.line == b.line && a.column == b.column;
}

// The lexer's cursor answers as origin() does, whether asked in order (as the lexer asks),
// backwards (after a `#line`), or jumping over a long line of macro output.
TEST(Preprocess, CursorAgreesWithOrigin) {
    PpRun r;
    r.files["a.h"] = "#define TWICE(x) (x) + (x)\nfloat h = TWICE(2);\n";
    r.run("#define ONE 1.0\n#include \"a.h\"\n  ONE + ONE; TWICE(TWICE(ONE)) x;\n"
          "#line 40\nfloat y = TWICE(3) + 4;\n");
    const LineMap& map = r.result.map;
    std::vector<std::pair<uint32_t, uint32_t>> positions;
    for (uint32_t line = 0; line <= map.lines.size() + 1; ++line)
        for (uint32_t column = 0; column < 60; ++column) positions.emplace_back(line, column);
    LineMap::Cursor forward(map);
    for (auto [line, column] : positions)
        EXPECT_TRUE(same_loc(forward.origin(line, column), map.origin(line, column)))
            << line << ":" << column;
    LineMap::Cursor backward(map);
    for (auto it = positions.rbegin(); it != positions.rend(); ++it)
        EXPECT_TRUE(same_loc(backward.origin(it->first, it->second),
                             map.origin(it->first, it->second)))
            << it->first << ":" << it->second;
    LineMap::Cursor jumping(map);
    for (size_t k = 0; k < positions.size(); k += 37) {
        auto [line, column] = positions[(k * 7919) % positions.size()];
        EXPECT_TRUE(same_loc(jumping.origin(line, column), map.origin(line, column)))
            << line << ":" << column;
    }
}

} // namespace
} // namespace sljit
