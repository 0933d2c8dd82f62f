// The parser's internal interface, shared by parser.cpp (statements) and parser_expr.cpp.
#pragma once

#include "frontend/syntax/parser.h"

namespace sljit {

class Parser {
public:
    Parser(const std::vector<Token>& tokens, Diagnostics& diags);
    TranslationUnit parse_unit();

private:
    struct TypeSpec {
        SourceLoc loc;
        BaseType base = BaseType::Error;
        bool has_detail = false;
        Detail detail = Detail::Varying;
        bool is_output = false;
        bool is_extern = false;
    };

    // Token access. The token list always ends with End, which is never consumed.
    const Token& peek(size_t ahead = 0) const {
        size_t i = pos_ + ahead;
        return i < tokens_.size() ? tokens_[i] : tokens_.back();
    }
    bool at(TokenKind kind) const { return peek().kind == kind; }
    void next() {
        if (pos_ + 1 < tokens_.size()) ++pos_;
    }
    bool accept(TokenKind kind);
    bool expect(TokenKind kind, const char* what);
    std::string describe(const Token& t) const;
    void error_at(SourceLoc loc, std::string message);
    void error_here(std::string message) { error_at(peek().loc, std::move(message)); }

    bool enter_nesting();
    void leave_nesting() { --depth_; }
    bool stopped() const;

    bool at_type_keyword(size_t ahead = 0) const;
    bool at_decl_start() const;
    bool starts_new_group(size_t ahead) const;
    static BaseType base_type_of(TokenKind kind);

    // Definitions (parser.cpp)
    TypeSpec parse_type_spec();
    int32_t parse_array_suffix(bool allow_unsized);
    void parse_declarators(const TypeSpec& spec, bool is_param, std::vector<VarDecl>& out);
    ExprPtr parse_initializer();
    std::vector<VarDecl> parse_formals();
    std::unique_ptr<FunctionDecl> parse_function(ShaderKind shader, const TypeSpec* ret);
    void skip_definition();
    void skip_foreign_definition();
    void default_missing_shader_params(FunctionDecl& fn);
    void drop_illuminance_params(Stmt& s);

    // Statements (parser.cpp)
    StmtPtr parse_block();
    StmtPtr parse_statement();
    StmtPtr parse_statement_inner();
    StmtPtr parse_body_statement();
    StmtPtr parse_for();
    StmtPtr parse_gather();
    StmtPtr parse_declaration();
    StmtPtr parse_unknown_type_declaration();
    void sync_statement();
    void skip_to_block_end();

    // Expressions (parser_expr.cpp)
    ExprPtr parse_expr();
    ExprPtr parse_paren_expr();
    ExprPtr parse_ternary();
    ExprPtr parse_binary(int min_precedence);
    ExprPtr parse_unary();
    ExprPtr parse_postfix();
    ExprPtr parse_primary();
    ExprPtr parse_cast();
    ExprPtr parse_paren_or_tuple();
    ExprPtr parse_call(std::string name, SourceLoc loc);
    ExprPtr make_increment(ExprPtr target, TokenKind op, SourceLoc loc, bool postfix);
    static ExprPtr discard_postfix_value(ExprPtr e);
    ExprPtr error_expr(SourceLoc loc);

    const std::vector<Token>& tokens_;
    Diagnostics& diags_;
    size_t pos_ = 0;
    int depth_ = 0;
    bool too_deep_ = false;
    SourceLoc last_error_;
};

} // namespace sljit
