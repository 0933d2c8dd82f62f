// What names refer to: variables (Symbol), function overloads (Overload) and scopes.
#pragma once

#include "frontend/syntax/ast.h"
#include "frontend/syntax/pool_allocator.h"

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace sljit {

enum class SymbolKind : uint8_t {
    Global,        // a shading global (P, N, Ci, …) or a predefined constant (PI)
    ShaderParam,
    FunctionParam,
    Local,
};

struct Symbol {
    std::string name;
    SymbolKind kind = SymbolKind::Local;
    Type type;
    Detail detail = Detail::Varying;
    // Function parameters without uniform/varying take the argument's detail (functions
    // are inlined), so the checker treats them as neither uniform nor varying.
    bool polymorphic = false;
    bool is_output = false;
    bool readonly = false;
    // How deep in varying control flow the declaration is (relative to its function): a
    // uniform may be written at that depth, where every lane that reaches it agrees.
    int varying_depth = 0;
    bool assigned = false;    // some statement writes it (assignment or output argument)
    // Polymorphic parameters (checker_params.cpp): whether a write makes the parameter vary
    // whatever its argument is, and the other polymorphic parameters the written values or
    // the conditions around the writes read. The lowering copies the parameter into a
    // uniform local when its argument and all of those are uniform.
    bool written_varying = false;
    std::vector<const Symbol*> write_sources;
    bool is_constant = false; // PI
    double constant_value = 0;
    SourceLoc loc;
    FunctionDecl* owner = nullptr; // the function or shader that declares it
    uint32_t id = 0;               // unique within a compilation
    SLJIT_POOLED_NODE
};

// One parameter of a built-in or user function signature.
struct SignatureParam {
    Type type;               // BaseType::Error for `any`
    bool any = false;        // any non-void type
    bool is_output = false;
    bool has_detail = false; // user functions: uniform/varying written explicitly
    Detail detail = Detail::Varying;
};

enum class Variadic : uint8_t {
    None,
    RepeatLast, // `...`: more arguments of the last parameter's type
    AnyTail,    // `...any`: any number of arguments of any type (printf)
};

struct Signature {
    Type return_type;
    std::vector<SignatureParam> params;
    Variadic variadic = Variadic::None;
    bool param_list = false; // trailing "name", value pairs
};

// A built-in or a user function the checker can call.
struct Overload {
    std::string name;
    Signature sig;
    uint32_t flags = 0;           // BuiltinFlag bits (built-ins only)
    int builtin_index = -1;       // index into builtin_specs(); -1 for user functions
    FunctionDecl* user = nullptr; // the definition of a user function
    std::string mangled;          // e.g. "noise.c.pf"

    bool is_builtin() const { return builtin_index >= 0; }
    std::string describe() const; // "color noise(point, float)"
};

// Nested lexical scopes of variables and user functions.
class Scope {
public:
    explicit Scope(Scope* parent, FunctionDecl* function = nullptr)
        : parent_(parent), function_(function) {}

    Symbol* find_variable(const std::string& name);
    Symbol* find_local_variable(const std::string& name); // this scope only
    void add_variable(Symbol* symbol) { variables_[std::string_view(symbol->name)] = symbol; }

    // User functions visible here, innermost scope first.
    void collect_functions(const std::string& name, std::vector<Overload*>& out) const;
    void add_function(Overload* overload) { functions_[overload->name].push_back(overload); }

    Scope* parent() const { return parent_; }
    // The function whose body this scope belongs to (nearest enclosing).
    FunctionDecl* function() const;

private:
    Scope* parent_;
    FunctionDecl* function_;
    // Keys view the symbols' own names: a symbol outlives every scope and keeps its name
    // once added. Nodes come from the node pool: a compile fills some 125 and drops them.
    std::unordered_map<std::string_view, Symbol*, std::hash<std::string_view>, std::equal_to<>,
                       PoolAllocator<std::pair<const std::string_view, Symbol*>>>
        variables_;
    std::unordered_map<std::string, std::vector<Overload*>> functions_;
};

// Parses the prototype strings of shadeops/builtins.cpp once, grouped by name.
const std::unordered_map<std::string, std::vector<Overload>>& builtin_overloads();

// Mangled name of a signature: name.RET.ARGS, e.g. "noise.c.pf".
std::string mangle(const std::string& name, const Signature& sig);

} // namespace sljit
