// Macro definitions and expansion: argument collection, substitution with # and ##, and
// rescanning under the C rule that a macro never expands inside its own expansion.
#include "frontend/preprocess/preprocess_impl.h"

namespace sljit::pp {
namespace {

std::string quoted(std::string_view s) {
    return "\"" + std::string(s) + "\"";
}

std::string arguments(size_t n) {
    return std::to_string(n) + (n == 1 ? " argument" : " arguments");
}

} // namespace

bool Macro::same_definition(const Macro& o) const {
    if (function_like != o.function_like || variadic != o.variadic || params != o.params ||
        body.size() != o.body.size() || builtin != o.builtin)
        return false;
    for (size_t i = 0; i < body.size(); ++i) {
        const Token& a = body[i].tok;
        const Token& b = o.body[i].tok;
        if (a.text != b.text) return false;
        if (i > 0 && (a.flags & kSpaceBefore) != (b.flags & kSpaceBefore)) return false;
    }
    return true;
}

std::shared_ptr<Macro> parse_define(const std::vector<Token>& toks, Diagnostics& diags) {
    if (toks.empty()) return nullptr;
    const Token& name = toks[0];
    if (name.kind != TokKind::Ident) {
        diags.error(name.loc, "macro names must be identifiers");
        return nullptr;
    }
    if (name.text == "defined") {
        diags.error(name.loc, "\"defined\" cannot be used as a macro name");
        return nullptr;
    }
    auto m = std::make_shared<Macro>();
    m->name = std::string(name.text);
    m->loc = name.loc;
    std::vector<std::string_view> params;
    size_t i = 1;
    // A '(' touching the name starts a parameter list; with a space it starts the body.
    if (i < toks.size() && toks[i].is_punct('(') && !(toks[i].flags & kSpaceBefore)) {
        m->function_like = true;
        ++i;
        bool ok = false;
        if (i < toks.size() && toks[i].is_punct(')')) {
            ok = true;
            ++i;
        }
        while (!ok && i < toks.size()) {
            const Token& p = toks[i++];
            if (p.is_punct("...")) {
                m->variadic = true;
                params.push_back("__VA_ARGS__");
            } else if (p.kind == TokKind::Ident && p.text != "__VA_ARGS__") {
                for (std::string_view q : params)
                    if (q == p.text) {
                        diags.error(p.loc, "duplicate macro parameter " + quoted(p.text));
                        return nullptr;
                    }
                params.push_back(p.text);
            } else {
                break;
            }
            if (i >= toks.size()) break;
            const Token& sep = toks[i++];
            if (sep.is_punct(')'))
                ok = true;
            else if (!sep.is_punct(',') || m->variadic)
                break;
        }
        if (!ok) {
            diags.error(name.loc,
                        "invalid parameter list in definition of macro " + quoted(name.text));
            return nullptr;
        }
    }

    // Copy every spelling the macro keeps into its own storage; views are made after the
    // last append so that growth cannot leave them dangling.
    // Each container sized once: a compile defines its macros afresh.
    size_t bytes = 0;
    for (std::string_view p : params) bytes += p.size();
    for (size_t j = i; j < toks.size(); ++j) bytes += toks[j].text.size();
    m->storage.reserve(bytes);
    m->params.reserve(params.size());
    m->body.reserve(toks.size() - i);
    std::vector<std::pair<size_t, size_t>> where;
    where.reserve(params.size() + toks.size() - i);
    for (std::string_view p : params) {
        where.push_back({m->storage.size(), p.size()});
        m->storage += p;
    }
    for (size_t j = i; j < toks.size(); ++j) {
        where.push_back({m->storage.size(), toks[j].text.size()});
        m->storage += toks[j].text;
    }
    std::string_view store = m->storage;
    size_t w = 0;
    for (; w < params.size(); ++w)
        m->params.push_back(store.substr(where[w].first, where[w].second));
    for (size_t j = i; j < toks.size(); ++j, ++w) {
        MacroTok bt;
        bt.tok.text = store.substr(where[w].first, where[w].second);
        bt.tok.kind = toks[j].kind;
        bt.tok.loc = toks[j].loc;
        bt.tok.flags = j > i && (toks[j].flags & kSpaceBefore) ? kSpaceBefore : 0;
        if (bt.tok.kind == TokKind::Ident)
            for (size_t p = 0; p < m->params.size(); ++p)
                if (m->params[p] == bt.tok.text) bt.param = static_cast<int32_t>(p);
        if (bt.tok.is_punct("##")) bt.op = MacroOp::Paste;
        if (bt.tok.is_punct('#') && m->function_like) bt.op = MacroOp::Stringize;
        m->body.push_back(bt);
    }

    for (size_t j = 0; j < m->body.size(); ++j) {
        const MacroTok& bt = m->body[j];
        if (bt.op == MacroOp::Stringize && (j + 1 >= m->body.size() || m->body[j + 1].param < 0)) {
            diags.error(bt.tok.loc, "'#' is not followed by a macro parameter");
            return nullptr;
        }
        if (bt.op == MacroOp::Paste && (j == 0 || j + 1 == m->body.size())) {
            diags.error(bt.tok.loc, "'##' cannot appear at either end of a macro expansion");
            return nullptr;
        }
    }
    return m;
}

Expander::Expander(Preprocessor& pp, const std::vector<Token>& base, bool in_if, bool can_fetch)
    : pp_(pp), base_(base), in_if_(in_if), can_fetch_(can_fetch) {}

Expander::~Expander() {
    for (Context& c : ctx_)
        c.macro->disabled = false;
}

bool Expander::read(Token& t, Fetch fetch) {
    if (!pending_.empty()) {
        t = pending_.back();
        pending_.pop_back();
        return true;
    }
    while (!ctx_.empty()) {
        Context& c = ctx_.back();
        if (c.pos < c.toks.size()) {
            t = c.toks[c.pos++];
            return true;
        }
        // Leaving a macro's expansion ends its rescan: it may expand again after this.
        c.macro->disabled = false;
        ctx_.pop_back();
    }
    while (base_pos_ >= base_.size()) {
        if (fetch == Fetch::None || !can_fetch_ || !pp_.fetch_line(fetch)) return false;
    }
    t = base_[base_pos_++];
    return true;
}

void Expander::paint(Token& t) {
    if (t.kind != TokKind::Ident || (t.flags & kNoExpand)) return;
    std::shared_ptr<Macro> m = pp_.find(t.text);
    if (m && m->disabled) t.flags |= kNoExpand;
}

bool Expander::next(Token& out) {
    for (;;) {
        if (pp_.stopped() || pp_.abandoned()) return false;
        Token t;
        if (!read(t, Fetch::None)) return false;
        if (t.kind != TokKind::Ident || (t.flags & kNoExpand)) {
            out = t;
            return true;
        }
        if (in_if_ && t.text == "defined") {
            out = eval_defined(t);
            return true;
        }
        std::shared_ptr<Macro> m = pp_.find(t.text);
        if (!m) {
            out = t;
            return true;
        }
        if (m->disabled) {
            t.flags |= kNoExpand;
            out = t;
            return true;
        }
        if (m->builtin != Macro::Builtin::None) {
            out = t;
            out.flags &= static_cast<uint8_t>(~(kDirect | kExact));
            if (m->builtin == Macro::Builtin::Line) {
                out.kind = TokKind::Number;
                out.text = pp_.keep(std::to_string(t.loc.line));
            } else {
                std::string name;
                for (char c : pp_.sources().name(t.loc.file)) {
                    if (c == '"' || c == '\\') name += '\\';
                    name += c;
                }
                out.kind = TokKind::String;
                out.text = pp_.keep("\"" + name + "\"");
            }
            return true;
        }
        std::vector<Token> result;
        if (!try_invoke(m, t, result)) {
            out = t;
            return true;
        }
        if (pp_.stopped()) return false;
        for (Token& r : result) {
            r.flags &= static_cast<uint8_t>(~kDirect);
            if (!(r.flags & kExact)) r.loc = t.loc;
        }
        // The expansion takes the place of the name, and so its leading space.
        if (!result.empty())
            result[0].flags =
                static_cast<uint8_t>((result[0].flags & ~kSpaceBefore) | (t.flags & kSpaceBefore));
        if (ctx_.size() >= kMaxContexts) {
            pp_.diags().error(t.loc, "macro expansion nested too deeply");
            t.flags |= kNoExpand;
            out = t;
            return true;
        }
        m->disabled = true;
        ctx_.push_back({std::move(result), 0, m});
    }
}

// Reads the invocation of m named by `name` and substitutes it into result; false when
// there is none (a function-like name without '(') or it is malformed.
bool Expander::try_invoke(const std::shared_ptr<Macro>& m, Token& name,
                          std::vector<Token>& result) {
    if (!m->function_like) {
        std::vector<std::vector<Token>> none;
        substitute(*m, name, none, result);
        return true;
    }
    // Look past line ends for the '('; give back everything read if there is none.
    std::vector<Token> seen;
    Token p;
    bool found = false;
    while (read(p, Fetch::Peek)) {
        seen.push_back(p);
        if (p.kind == TokKind::Break) continue;
        found = p.is_punct('(');
        break;
    }
    if (!found) {
        pending_.insert(pending_.end(), seen.rbegin(), seen.rend());
        return false;
    }
    std::vector<std::vector<Token>> args;
    if (!collect_args(*m, name, args)) {
        name.flags |= kNoExpand;
        return false;
    }
    size_t n = m->params.size();
    size_t got = args.size();
    if (n == 0 && got == 1 && args[0].empty()) got = 0;
    bool ok = m->variadic ? got + 1 >= n : got == n;
    if (!ok) {
        pp_.diags().error(name.loc,
                          "macro " + quoted(m->name) + " expects " +
                              (m->variadic ? "at least " + arguments(n - 1) : arguments(n)) +
                              ", got " + std::to_string(got));
        name.flags |= kNoExpand;
        return false;
    }
    args.resize(n);
    substitute(*m, name, args, result);
    return true;
}

bool Expander::collect_args(const Macro& m, const Token& name,
                            std::vector<std::vector<Token>>& args) {
    args.assign(1, {});
    size_t depth = 0, count = 0;
    bool space = false;
    for (;;) {
        Token t;
        if (!read(t, Fetch::Args)) {
            pp_.diags().error(name.loc, "unterminated call to macro " + quoted(m.name));
            return false;
        }
        if (t.kind == TokKind::Break) {
            space = true;
            continue;
        }
        if (space) t.flags |= kSpaceBefore;
        space = false;
        if (t.is_punct('(')) {
            ++depth;
        } else if (t.is_punct(')')) {
            if (depth == 0) return true;
            --depth;
        } else if (t.is_punct(',') && depth == 0 &&
                   !(m.variadic && args.size() == m.params.size())) {
            args.emplace_back();
            continue;
        }
        // Painted now: once this macro's rescan ends the name would look expandable.
        paint(t);
        args.back().push_back(t);
        if (++count % 4096 == 0 && !pp_.count_tokens(4096, name.loc)) return false;
    }
}

Token Expander::eval_defined(const Token& keyword) {
    Token result = keyword;
    result.kind = TokKind::Number;
    result.text = "0";
    result.flags &= static_cast<uint8_t>(~(kDirect | kExact));
    Token t;
    bool paren = false;
    bool have = read(t, Fetch::None);
    if (have && t.is_punct('(')) {
        paren = true;
        have = read(t, Fetch::None);
    }
    if (!have || t.kind != TokKind::Ident) {
        pp_.diags().error(keyword.loc, "operator \"defined\" requires an identifier");
        pp_.expression_failed();
        return result;
    }
    if (pp_.find(t.text)) result.text = "1";
    if (paren) {
        Token close;
        if (!read(close, Fetch::None) || !close.is_punct(')')) {
            pp_.diags().error(keyword.loc, "missing ')' after \"defined\"");
            pp_.expression_failed();
        }
    }
    return result;
}

Token Expander::stringize(const std::vector<Token>& arg, const Token& at) {
    std::string s = "\"";
    for (size_t i = 0; i < arg.size(); ++i) {
        const Token& t = arg[i];
        if (i > 0 && (t.flags & kSpaceBefore)) s += ' ';
        bool literal = t.kind == TokKind::String || t.kind == TokKind::Char;
        for (char c : t.text) {
            if (literal && (c == '"' || c == '\\')) s += '\\';
            s += c;
        }
    }
    s += '"';
    Token r = at;
    r.kind = TokKind::String;
    r.text = pp_.keep(std::move(s));
    r.flags &= kSpaceBefore;
    return r;
}

// Pastes rhs onto out.back(); placemarkers stand for empty arguments.
void Expander::paste(std::vector<Token>& out, const Token& rhs, const Token& at) {
    Token& lhs = out.back();
    if (rhs.kind == TokKind::Placemarker) return;
    if (lhs.kind == TokKind::Placemarker) {
        uint8_t space = lhs.flags & kSpaceBefore;
        lhs = rhs;
        lhs.flags = static_cast<uint8_t>((lhs.flags & ~kSpaceBefore) | space);
        return;
    }
    std::string joined = std::string(lhs.text) + std::string(rhs.text);
    std::vector<Token> lexed;
    tokenize_text(joined, at.loc, lexed);
    if (lexed.size() != 1) {
        pp_.diags().error(at.loc, "pasting " + quoted(lhs.text) + " and " + quoted(rhs.text) +
                                      " does not give a valid preprocessing token");
        out.push_back(rhs);
        return;
    }
    lhs.kind = lexed[0].kind;
    lhs.text = pp_.keep(std::move(joined));
    lhs.flags &= kSpaceBefore;
    lhs.loc = at.loc;
}

void Expander::substitute(const Macro& m, const Token& name, std::vector<std::vector<Token>>& args,
                          std::vector<Token>& out) {
    std::vector<std::vector<Token>> expanded(args.size());
    std::vector<bool> done(args.size());
    const std::vector<MacroTok>& body = m.body;
    out.reserve(out.size() + body.size()); // at least one token per body token, mostly
    size_t made = 0; // body tokens copied, counted in batches
    // The tokens one body element stands for: `raw` when it is an operand of ##.
    auto operand = [&](size_t& i, bool raw, std::vector<Token>& to) {
        const MacroTok& bt = body[i];
        if (bt.op == MacroOp::Stringize) {
            Token s = stringize(args[body[i + 1].param], name);
            s.flags = bt.tok.flags & kSpaceBefore;
            to.push_back(s);
            ++i;
            return;
        }
        if (bt.param < 0) {
            to.push_back(bt.tok);
            if (++made % 4096 == 0) pp_.count_tokens(4096, name.loc);
            return;
        }
        size_t p = static_cast<size_t>(bt.param);
        if (!raw && !done[p]) {
            expanded[p] = pp_.expand_argument(args[p], in_if_, name.loc);
            done[p] = true;
        }
        const std::vector<Token>& arg = raw ? args[p] : expanded[p];
        if (arg.empty()) {
            if (!raw) return;
            Token pm;
            pm.kind = TokKind::Placemarker;
            pm.flags = bt.tok.flags & kSpaceBefore;
            to.push_back(pm);
            return;
        }
        // Counted before copying: one call can multiply a large argument many times.
        if (!pp_.count_tokens(arg.size(), name.loc)) return;
        size_t first = to.size();
        to.insert(to.end(), arg.begin(), arg.end());
        to[first].flags =
            static_cast<uint8_t>((to[first].flags & ~kSpaceBefore) | (bt.tok.flags & kSpaceBefore));
    };
    std::vector<Token> rhs;
    for (size_t i = 0; i < body.size(); ++i) {
        if (pp_.stopped() || pp_.abandoned()) return;
        if (body[i].op != MacroOp::Paste) {
            bool before_paste = i + 1 < body.size() && body[i + 1].op == MacroOp::Paste;
            operand(i, before_paste, out);
            continue;
        }
        ++i; // the right operand of ##
        bool after_comma = i >= 2 && body[i - 2].param < 0 && body[i - 2].tok.is_punct(',');
        if (m.variadic && after_comma && body[i].param + 1 == static_cast<int>(args.size())) {
            // The GNU form ", ## __VA_ARGS__" drops the comma when there are no extra
            // arguments, and otherwise leaves both unpasted.
            if (args.back().empty()) {
                if (!out.empty() && out.back().is_punct(',')) out.pop_back();
            } else {
                operand(i, true, out);
            }
            continue;
        }
        rhs.clear();
        operand(i, true, rhs);
        if (out.empty() || rhs.empty()) {
            out.insert(out.end(), rhs.begin(), rhs.end());
            continue;
        }
        paste(out, rhs[0], name);
        out.insert(out.end(), rhs.begin() + 1, rhs.end());
    }
    pp_.count_tokens(made % 4096, name.loc);
    std::erase_if(out, [](const Token& t) { return t.kind == TokKind::Placemarker; });
}

std::vector<Token> Preprocessor::expand_argument(const std::vector<Token>& arg, bool in_if,
                                                 SourceLoc loc) {
    if (arg_depth_ >= kMaxArgNesting) {
        // Give up on the whole line: unwinding level by level and rescanning would redo
        // the deep work at every level.
        if (!abandoned_) diags_.error(loc, "macro arguments nested too deeply");
        abandoned_ = true;
        return {};
    }
    ++arg_depth_;
    std::vector<Token> out;
    {
        Expander sub(*this, arg, in_if, false);
        Token t;
        while (sub.next(t))
            out.push_back(t);
    }
    --arg_depth_;
    return out;
}

} // namespace sljit::pp
