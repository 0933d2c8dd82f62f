// Internals shared by the preprocessor's source files (preprocess*.cpp): tokens, logical
// lines, macros, the output writer and the Preprocessor state. Nothing else includes this.
#pragma once

#include "frontend/preprocess/preprocess.h"

#include <bitset>
#include <deque>
#include <memory>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

namespace sljit::pp {

// Limits that keep hostile input from exhausting time, memory or stack.
constexpr size_t kMaxLineTokens = size_t{1} << 19; // tokens one line's expansion may create
constexpr size_t kMaxLineBytes = size_t{16} << 20; // bytes of pasted/stringized spellings
constexpr size_t kMaxContexts = 10000;             // macros being rescanned at once
constexpr int kMaxArgNesting = 200;                // macro calls nested inside arguments
constexpr int kMaxExprDepth = 256;                 // parentheses / unary operators in #if
constexpr size_t kMaxFileBytes = size_t{1} << 30;
constexpr size_t kMaxIncludes = 10000; // files entered in one run; stops include bombs
constexpr size_t kLineCost = 32;       // map bytes per output line (one entry, about one span)

enum class TokKind : uint8_t {
    Ident,
    Number,
    String,
    Char,
    Punct,
    Other,       // any other byte, including NUL and non-ASCII
    Break,       // an output line starts here (multi-line comment or a line read for a macro call)
    Placemarker, // empty macro argument next to ##; never leaves substitution
};

// Token::flags bits.
constexpr uint8_t kSpaceBefore = 1;
constexpr uint8_t kNoExpand = 2; // painted blue: names a macro that may not expand here
constexpr uint8_t kDirect = 4; // straight from a source line: its whitespace precedes it in memory
constexpr uint8_t kExact = 8;  // loc is where this very spelling sits in the source

struct Token {
    std::string_view text;
    SourceLoc loc;
    uint32_t ws_len = 0; // direct tokens: whitespace length right before text
    TokKind kind = TokKind::Other;
    uint8_t flags = 0;

    bool is_punct(char c) const {
        return kind == TokKind::Punct && text.size() == 1 && text[0] == c;
    }
    bool is_punct(std::string_view s) const { return kind == TokKind::Punct && text == s; }
};

// One logical line: splices removed, comments replaced by a space. A block comment that
// spans lines leaves a break, so the output keeps the original line structure.
struct LogicalLine {
    struct Span { // text from offset on comes from (line, column), contiguously
        uint32_t offset, line, column;
    };
    struct Break { // an output line starting at offset, on original line `line`
        uint32_t offset, line;
    };
    std::string text;
    std::vector<Span> spans;
    std::vector<Break> breaks;
    uint32_t file = 0;     // presumed file (after #line)
    uint32_t line = 0;     // presumed line it starts on
    SourceLoc bad_literal; // where an unterminated string or character literal starts
    char bad_quote = 0;    // its quote, or 0 when there is none
    bool directive = false;

    void clear();
};

// One file being read; files nest through #include.
struct FileState {
    uint32_t file = 0; // SourceManager index of the real file
    const std::string* text = nullptr;
    std::string dir; // where "..." includes are searched first
    size_t pos = 0;
    uint32_t line = 1; // physical line at pos
    uint32_t presumed_file = 0;
    int64_t line_delta = 0;    // presumed line minus physical line, set by #line
    size_t cond_base = 0;      // conditional stack depth on entry
    bool has_pushback = false; // a directive line read too early while looking for '('
    LogicalLine pushback;

    uint32_t presumed(uint32_t physical) const;
};

inline bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r';
}
// Length and kind of the token at s[i], which is not blank.
size_t lex_token(std::string_view s, size_t i, TokKind& kind);
// Reads the next logical line; false at the end of the file.
bool read_logical_line(FileState& f, LogicalLine& out, Diagnostics& diags);
// Appends the tokens of a line (with Break tokens when `breaks`), pointing into line.text.
void tokenize_line(const LogicalLine& line, std::vector<Token>& out, bool breaks);
// Appends the tokens of a bare spelling (a paste result, a -D value); all located at loc.
void tokenize_text(std::string_view text, SourceLoc loc, std::vector<Token>& out);

enum class MacroOp : uint8_t { None, Stringize, Paste };

struct MacroTok {
    Token tok;
    int32_t param = -1; // index into Macro::params, or -1
    MacroOp op = MacroOp::None;
};

struct Macro {
    enum class Builtin : uint8_t { None, File, Line };
    std::string name;
    std::string storage;                  // the spellings the body and params point into
    std::vector<std::string_view> params; // "__VA_ARGS__" last when variadic
    std::vector<MacroTok> body;
    SourceLoc loc;
    Builtin builtin = Builtin::None;
    bool function_like = false;
    bool variadic = false;
    bool disabled = false; // being rescanned: its name is painted instead of expanded

    bool same_definition(const Macro& other) const;
};

// Parses what follows "#define" (toks[0] is the name); null after a diagnostic.
std::shared_ptr<Macro> parse_define(const std::vector<Token>& toks, Diagnostics& diags);

// Evaluates a macro-expanded #if expression; a malformed one is diagnosed and false.
bool evaluate_condition(const std::vector<Token>& toks, SourceLoc where, std::string_view directive,
                        Diagnostics& diags);

// Writes output text and the line map.
class Emitter {
public:
    void begin_line(SourceLoc loc);
    void end_line();
    void put(const Token& t);
    // Copies a whole line that needs no expansion, with its spans.
    void put_line(const LogicalLine& line);
    // Bytes of output including the line map, which dominates for runs of empty lines.
    size_t size() const { return text_.size() + map_.lines.size() * kLineCost; }
    void reserve(size_t bytes, size_t lines);
    PreprocessResult take() { return {std::move(text_), std::move(map_)}; }

private:
    void add_span(SourceLoc loc, bool exact);

    std::string text_;
    LineMap map_;
    uint32_t line_ = 0;   // current output line, 1-based
    uint32_t column_ = 1; // column of the next character
    // The previous token on this line, to keep two tokens from running together.
    const char* prev_end_ = nullptr;
    char prev_last_ = 0;
    TokKind prev_kind_ = TokKind::Other;
    bool prev_direct_ = false;
    bool line_empty_ = true;
};

// A quick "certainly not a macro" for identifiers: one bit per (length, first and last
// character) of every name ever defined. Most identifiers of a shader miss and skip the
// hash lookup. An undefined name keeps its bit: it only filters.
class NameFilter {
public:
    void add(std::string_view name) { bits_.set(key(name)); }
    bool may_contain(std::string_view name) const { return bits_.test(key(name)); }

private:
    static constexpr size_t kBits = 1024;
    static size_t key(std::string_view name) {
        if (name.empty()) return 0;
        auto c = [](char ch) { return static_cast<size_t>(static_cast<unsigned char>(ch)); };
        return (name.size() * 131 + c(name.front()) * 7 + c(name.back())) % kBits;
    }
    std::bitset<kBits> bits_;
};

class Preprocessor;

// Expands one token sequence (a source line, an argument, a directive's operands).
class Expander {
public:
    enum class Fetch { None, Peek, Args }; // whether running out may read more source lines

    Expander(Preprocessor& pp, const std::vector<Token>& base, bool in_if, bool can_fetch);
    ~Expander();
    Expander(const Expander&) = delete;
    Expander& operator=(const Expander&) = delete;

    // The next fully expanded token; false at the end.
    bool next(Token& out);

private:
    struct Context {
        std::vector<Token> toks;
        size_t pos = 0;
        std::shared_ptr<Macro> macro;
    };
    bool read(Token& t, Fetch fetch);
    bool try_invoke(const std::shared_ptr<Macro>& m, Token& name, std::vector<Token>& result);
    bool collect_args(const Macro& m, const Token& name, std::vector<std::vector<Token>>& args);
    void substitute(const Macro& m, const Token& name, std::vector<std::vector<Token>>& args,
                    std::vector<Token>& out);
    Token eval_defined(const Token& keyword);
    Token stringize(const std::vector<Token>& arg, const Token& at);
    void paste(std::vector<Token>& out, const Token& rhs, const Token& at);
    void paint(Token& t);

    Preprocessor& pp_;
    const std::vector<Token>& base_;
    size_t base_pos_ = 0;
    std::vector<Token> pending_; // tokens read ahead and given back, last one first
    std::vector<Context> ctx_;
    bool in_if_;
    bool can_fetch_;
};

class Preprocessor {
public:
    Preprocessor(SourceManager& sources, Diagnostics& diags, const PreprocessOptions& options);
    PreprocessResult run(uint32_t file);

    // --- used by Expander ---
    std::shared_ptr<Macro> find(std::string_view name) const;
    // Stores a spelling made during expansion for the rest of the current line.
    std::string_view keep(std::string text);
    // Counts tokens made by expansion; false (after stopping everything) past the limit.
    bool count_tokens(size_t n, SourceLoc loc);
    std::vector<Token> expand_argument(const std::vector<Token>& arg, bool in_if, SourceLoc loc);
    // Appends the next active source line's tokens to the current line's; false at the end.
    bool fetch_line(Expander::Fetch mode);
    bool stopped() const;
    bool abandoned() const { return abandoned_; }
    void fail(SourceLoc loc, std::string message); // a fatal error: stop the whole run
    void expression_failed() { expr_failed_ = true; }
    Diagnostics& diags() { return diags_; }
    const SourceManager& sources() const { return sources_; }

private:
    struct Cond {
        SourceLoc loc;
        std::string_view name; // "if", "ifdef" or "ifndef"
        bool outer_active, taken, active, seen_else;
    };
    struct Hash {
        using is_transparent = void;
        size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
    };
    struct Eq {
        using is_transparent = void;
        bool operator()(std::string_view a, std::string_view b) const { return a == b; }
    };
    // Holds the current line's state (spellings, extra lines) until its expansion ends.
    struct RunScope {
        explicit RunScope(Preprocessor& pp);
        ~RunScope();
        Preprocessor& pp;
    };

    void predefine();
    void define_from_option(const std::string& name, const std::string& value);
    void push_file(uint32_t file, const std::string* text, const std::string& path);
    void leave_file();
    bool active() const { return cond_.empty() || cond_.back().active; }
    void emit_blank(const LogicalLine& line);
    void expand_text_line(const LogicalLine& line);
    bool mentions_macro(std::string_view text) const;
    void check_literal(const LogicalLine& line);
    // Directives (preprocess_directives.cpp).
    void handle_directive(const LogicalLine& line, bool in_args);
    void handle_conditional(std::string_view name, const std::vector<Token>& toks);
    bool eval_if(const std::vector<Token>& toks, size_t from, const Token& directive);
    // 1 when the macro is defined, 0 when not, -1 after a diagnostic.
    int eval_ifdef(const std::vector<Token>& toks, const Token& directive);
    // A macro leaving the table in the middle of a line (a directive inside a call's
    // arguments) stays alive until the line is done: its tokens may still be in flight.
    void retire(std::shared_ptr<Macro> m) {
        if (run_depth_ > 0) retired_.push_back(std::move(m));
    }
    void do_define(const std::vector<Token>& toks);
    void do_undef(const std::vector<Token>& toks);
    void do_include(const std::vector<Token>& toks, const LogicalLine& line);
    void do_line(const std::vector<Token>& toks, size_t from, bool expand);
    std::vector<Token> expand_operands(const std::vector<Token>& toks, size_t from);
    void extra_tokens(const std::vector<Token>& toks, size_t at, std::string_view directive);

    SourceManager& sources_;
    Diagnostics& diags_;
    const PreprocessOptions& options_;
    Emitter out_;
    std::unordered_map<std::string, std::shared_ptr<Macro>, Hash, Eq> macros_;
    NameFilter macro_names_; // every name macros_ ever held
    std::deque<std::string> texts_; // file contents being read
    std::vector<FileState> files_;
    std::vector<Cond> cond_;
    std::unordered_set<std::string> once_; // files that said #pragma once
    struct Loaded {
        uint32_t id;
        const std::string* text;
    };
    std::unordered_map<std::string, Loaded> loaded_; // included files, read once each
    // Names for #line: the files read so far, and names only. (SourceManager::intern_name
    // searches linearly, and a generated file can have a #line on every line.)
    std::unordered_map<std::string, uint32_t> names_;
    LogicalLine line_;                  // the line being handled by run()
    std::vector<Token> line_tokens_;    // its tokens, plus those of lines read for a macro call
    std::deque<LogicalLine> run_lines_; // lines read for a macro call
    std::deque<std::string> spellings_; // made during the current line's expansion
    std::vector<std::shared_ptr<Macro>> retired_;
    size_t spelling_bytes_ = 0;
    size_t includes_ = 0;
    size_t tokens_made_ = 0;
    int run_depth_ = 0;
    int arg_depth_ = 0;
    bool abandoned_ = false; // the current line's expansion was given up
    bool expr_failed_ = false;
    bool fatal_ = false;
};

} // namespace sljit::pp
