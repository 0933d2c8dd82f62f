// The derivatives pass's shared state (derivatives*.cpp): which values need ∂/∂u and ∂/∂v,
// their companion values and slots, and the IR emitter the chain rules write through.
// The pass itself is run_derivatives in passes.h; its meaning is IR.md section 11.1.
#pragma once

#include "frontend/ir/builder.h"
#include "frontend/ir/ir.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sljit::passes::derivs {

// The two directions of the surface parameterization.
enum class Dir { U, V };
constexpr Dir kDirs[] = {Dir::U, Dir::V};

// The calls the pass replaces (built-ins flagged kDerivs in shadeops/builtins.cpp).
enum class DerivCall {
    None,
    Du,
    Dv,
    Deriv,
    Area,
    CalculateNormal,
    FilterStep,      // filterstep(edge, x, params): width from the derivatives of x
    TextureImplicit, // texture(name, params): (s, t) are the globals
    TextureExplicit, // texture(name, s, t, params)
    Environment,     // environment(name, R, params)
    Shadow,          // shadow(name, P, params)
};
// Which kDerivs built-in a mangled callee is (None for every other callee).
DerivCall classify_callee(std::string_view callee);
// The same for an instruction: None unless it is a call of one with a result and at least
// the value operands its signature has (hand-written IR may lack them; such a call is left
// alone, and the backend reports it as a missing built-in).
DerivCall classify_call(const ir::Inst& i);

// Which values and slots need derivatives (derivatives_needs.cpp): the arguments of the
// kDerivs calls and, backwards, everything they are computed from, through slots.
struct Needs {
    std::vector<bool> value; // by value id
    std::vector<bool> slot;  // by slot id: some load of it needs derivatives
    bool any_call = false;   // the function has a kDerivs call at all
    // String constants naming a projective space (screen, raster, NDC): a transform to or
    // from one is not affine.
    std::vector<ir::ValueId> projective_spaces;
    std::vector<ir::Type> types; // value_types(fn), for the rewrite's builder
};
Needs find_needs(const ir::Function& fn);

// True when the derivative of this call's result is 0 whatever its arguments (step, floor,
// cellnoise, the derivative built-ins themselves: no second derivatives), so its arguments
// need none for its sake.
bool has_zero_derivative(const ir::Inst& call);

class Context;
// The derivative of `test(b, a) ? b : a` (fmin with FcmpLt, fmax with FcmpGt), given da and
// db: the chosen side's, component by component.
ir::ValueId choose_side(Context& cx, ir::Opcode test, ir::ValueId a, ir::ValueId b,
                        ir::ValueId da, ir::ValueId db);

// The rewrite: one Context per function. Derivative values are "partials": a ValueId, or
// kNoValue for an exact 0 (kept symbolic so that no code is emitted for it).
class Context {
public:
    Context(ir::Function& fn, Needs needs);
    // Rewrites every region; returns true (it is only run when there is a kDerivs call).
    bool run();

    // ---- partials of existing values (kNoValue: 0)
    ir::ValueId partial(ir::ValueId v, Dir d) const;

    // ---- emission (into the current position), zero-aware: kNoValue operands are 0
    ir::Builder& b() { return b_; }
    ir::Kind kind_of(ir::ValueId v) const { return b_.type_of(v).kind; }
    ir::ValueId zero(ir::Kind k);           // a constant 0 of kind k (in the prologue)
    ir::ValueId value_or_zero(ir::ValueId v, ir::Kind k) { return v == ir::kNoValue ? zero(k) : v; }
    ir::ValueId add(ir::ValueId a, ir::ValueId b);
    ir::ValueId sub(ir::ValueId a, ir::ValueId b);
    ir::ValueId neg(ir::ValueId a);
    ir::ValueId mul(ir::ValueId a, ir::ValueId b); // 0 when either is 0
    ir::ValueId div(ir::ValueId a, ir::ValueId b); // a / b (x / 0 = 0 in SL); 0 when a is 0
    ir::ValueId f(float x) { return b_.constant_f(x); }
    // A pure built-in by mangled name ("cos.f.f"); the result is f32 for an `f` return
    // letter, else a triple, and varying when an argument is.
    ir::ValueId call(std::string_view callee, std::initializer_list<ir::ValueId> args);
    // The grid spacing du or dv (the global, added when the function lacks it).
    ir::ValueId spacing(Dir d);
    // A readonly varying global of this name and kind, added when missing; kNoSlot when
    // the name is taken by a parameter or by a global of another kind.
    ir::SlotId hidden_global(std::string_view name, ir::Kind kind);

    // ---- rules (derivatives_rules.cpp, derivatives_builtins.cpp)
    // ∂(result of i)/∂d for a pure operator or a call, from the partials of its operands.
    ir::ValueId derive(const ir::Inst& i, Dir d);
    ir::ValueId derive_call(const ir::Inst& i, Dir d);
    // (f(x + ∂x·h) − f(x)) / h with h = du or dv, every value argument moved along its
    // partial (arg_partials[k] for ops[k], kNoValue: not moved); 0 when nothing moves.
    ir::ValueId forward_difference(const ir::Inst& call, std::span<const ir::ValueId> arg_partials,
                                   Dir d);

    // ---- sources (derivatives_sources.cpp): ∂g/∂d of shading global g at entry
    ir::ValueId source(ir::SlotId global, Dir d);

    // ---- the kDerivs calls (derivatives_lookups.cpp): emits the replacement of `call`
    void expand(const ir::Inst& call, DerivCall what);

private:
    struct Companions {
        ir::SlotId du = ir::kNoSlot, dv = ir::kNoSlot;
        ir::SlotId of(Dir d) const { return d == Dir::U ? du : dv; }
    };

    void rewrite_root(ir::Region& root, bool is_body);
    void rewrite_region(ir::Region& r);
    // Emits what follows the instruction into scratch_; false when the instruction is
    // replaced by that code (a kDerivs call).
    bool rewrite_inst(ir::Inst& inst);
    void emit_partials(const ir::Inst& i);
    void emit_load_partials(const ir::Inst& load);
    void emit_companion_stores(const ir::Inst& store);
    void make_companions();
    void init_interface_companions();
    ir::ValueId st_partial(bool is_s, Dir d);
    void set_partials(ir::ValueId v, ir::ValueId du, ir::ValueId dv);
    void replace(ir::ValueId old_value, ir::ValueId with);
    void resolve_operands(ir::Inst& i) const; // replaced values become their replacements
    void flush_into(std::vector<ir::Inst>& out); // moves scratch_'s code to the end of out
    // Runs `emit` with its instructions going to the prologue of the current root region.
    template <class F> ir::ValueId in_prologue(F&& emit);

    // expansions
    ir::ValueId spread(ir::ValueId partial, Dir d, float scale); // partial · spacing · scale
    void expand_filterstep(const ir::Inst& call);
    void expand_lookup(const ir::Inst& call, DerivCall what);
    void corners(ir::ValueId c, ir::ValueId cu, ir::ValueId cv, ir::ValueId out[4]);
    ir::ValueId call_length(ir::ValueId v) { return call("length.f.v", {v}); }
    ir::ValueId call_abs(ir::ValueId v) { return call("abs.f.f", {v}); }

    ir::Function& fn_;
    Needs needs_;
    ir::Region scratch_;
    ir::Builder b_;
    std::vector<ir::ValueId> du_, dv_;      // partials by value id (original ids only)
    std::vector<ir::ValueId> replacement_;  // value → what it became (kNoValue: itself)
    bool any_replaced_ = false;
    std::vector<Companions> companions_;    // by slot id
    std::vector<bool> stored_in_body_;      // interface slots the body writes
    std::vector<ir::Inst> prologue_;        // code for the start of the current root
    bool in_body_ = false;                  // rebuilding the body (not an initializer)
    // Per root: cached prologue values (zeros by kind, spacings, sources by slot).
    std::vector<ir::ValueId> zero_cache_, spacing_cache_, source_cache_, st_cache_;
};

// Emitted code goes to scratch_ and is flushed into the region being rebuilt; this sets the
// pending code aside so that what `emit` appends lands in the prologue instead.
template <class F> ir::ValueId Context::in_prologue(F&& emit) {
    std::vector<ir::Inst> pending = std::move(scratch_.insts);
    scratch_.insts.clear();
    ir::ValueId v = emit();
    for (ir::Inst& i : scratch_.insts) prologue_.push_back(std::move(i));
    scratch_.insts = std::move(pending);
    return v;
}

} // namespace sljit::passes::derivs
