// Builder: the API the AST lowering (and the passes) use to append IR to a Function.
// Result types are inferred: a result is varying iff some operand is varying.
#pragma once

#include "frontend/ir/ir.h"

#include <array>
#include <bitset>
#include <functional>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace sljit::ir {

// One argument of a call: a value, or a slot by reference (`out` when the callee writes
// it). Converts implicitly from a ValueId, so `b.call(t, "abs.f.f", {x})` works.
struct CallArg {
    ValueId value = kNoValue;
    SlotId slot = kNoSlot;
    bool out = false;

    CallArg(ValueId v) : value(v) {} // NOLINT: implicit on purpose
    static CallArg slot_in(SlotId s) { return CallArg(s, false); }
    static CallArg slot_out(SlotId s) { return CallArg(s, true); }

private:
    CallArg(SlotId s, bool o) : slot(s), out(o) {}
};

// Appends instructions at the end of the current region, which starts as the function body
// (or a region the caller names) and moves into and out of control-flow constructs:
//
//   Builder b(fn);
//   SlotId x = b.local("x", varying(Kind::F32));
//   ValueId p = b.load(b.global("P", varying(Kind::V3), true));
//   b.store(x, b.extract(p, 0));
//   b.begin_if(b.fcmp(Opcode::FcmpGt, b.load(x), b.constant_f(0)));
//     b.store(x, b.constant_f(1));
//   b.begin_else();
//     b.break_loop(1);
//   b.end_if();
//
// Code after a terminator (break, continue, fnret, return) in the same region can never
// run; the builder accepts it and throws it away when the region closes, so the lowering
// needs no reachability logic. Values created there are fine to use in that dead code.
//
// Misuse (end_if without begin_if, an operand id that does not exist) is a compiler bug:
// the builder prints a message and aborts.
class Builder {
public:
    // Appends to fn.body.
    explicit Builder(Function& fn);
    // Appends to `into`, a region owned by fn (for passes that rebuild regions).
    Builder(Function& fn, Region& into);
    // The same, with value_types(fn) already at hand (a pass that walked fn for it).
    Builder(Function& fn, Region& into, std::vector<Type> types);
    ~Builder();
    Builder(const Builder&) = delete;
    Builder& operator=(const Builder&) = delete;

    Function& function() { return fn_; }
    // The type of a value (defined in the function before or by this builder).
    Type type_of(ValueId v) const;

    // ----- slots (declared in the function header; names without '$')
    SlotId param(std::string_view name, Type t, bool output = false);
    SlotId global(std::string_view name, Type t, bool readonly);
    // A user variable; the name is made unique (x, x.1, x.2, ...) if already taken.
    SlotId local(std::string_view name, Type t);
    // A lane-mask slot (type v.b), unique name like local().
    SlotId mask_slot(std::string_view name);
    // Renames a slot while this builder works (a slot renamed behind its back could be
    // handed out again by local()).
    void rename_slot(SlotId s, std::string name);
    // Code between these goes into the parameter's default-value initializer; it should
    // end by storing the default into the parameter. Not nestable; not inside a construct.
    void begin_param_init(SlotId param);
    void end_param_init();

    // ----- constants (always uniform)
    ValueId constant_f(float x);
    ValueId constant_v3(float x, float y, float z);
    ValueId constant_m44(const std::array<float, 16>& m); // row-major
    ValueId constant_str(std::string_view s);
    ValueId constant_b(bool b);

    // ----- storage. load's type is the slot's element type; arrays need the .elem forms.
    // The index of load_elem/store_elem is an f32 holding an integer (see IR.md).
    ValueId load(SlotId s);
    void store(SlotId s, ValueId v, ValueId mask = kNoValue);
    ValueId load_elem(SlotId s, ValueId index);
    void store_elem(SlotId s, ValueId index, ValueId v, ValueId mask = kNoValue);

    // ----- arithmetic. Binary ops on (v3, f32) or (f32, v3) splat the f32 operand first.
    ValueId fadd(ValueId a, ValueId b);
    ValueId fsub(ValueId a, ValueId b);
    ValueId fmul(ValueId a, ValueId b);
    ValueId fdiv(ValueId a, ValueId b);
    ValueId fneg(ValueId a);
    ValueId fma(ValueId a, ValueId b, ValueId c); // a * b + c, fused (the only fused op)
    ValueId fmin(ValueId a, ValueId b);
    ValueId fmax(ValueId a, ValueId b);
    ValueId dot(ValueId a, ValueId b);
    ValueId cross(ValueId a, ValueId b);
    ValueId extract(ValueId v3, int component);
    ValueId insert(ValueId v3, ValueId x, int component);
    ValueId make3(ValueId x, ValueId y, ValueId z);
    ValueId splat(ValueId x);
    ValueId mmul(ValueId a, ValueId b);
    ValueId mcomp(ValueId m, int row, int column);
    ValueId minsert(ValueId m, ValueId x, int row, int column);
    // op is one of Opcode::FcmpLt .. Opcode::FcmpNe.
    ValueId fcmp(Opcode op, ValueId a, ValueId b);
    ValueId logic_and(ValueId a, ValueId b);
    ValueId logic_or(ValueId a, ValueId b);
    ValueId logic_not(ValueId a);
    ValueId select(ValueId c, ValueId a, ValueId b);
    ValueId b2f(ValueId c);
    // Any pure instruction by opcode, with the result type inferred as above.
    ValueId op(Opcode op, std::initializer_list<ValueId> operands, int32_t imm = 0);

    // ----- calls. `type` is the result type (void: no result, returns kNoValue).
    // Pass it UNIFORM unless the built-in's result varies by itself (random, ambient,
    // anything reading lights or globals it is not given as arguments): the builder makes
    // the result varying when an argument is varying, and a varying `type` marks the call
    // kCallVarying, which the uniformity pass never undoes. Passing the checker's varying
    // type for noise(P) is correct but stops the pass from ever making it uniform.
    // `callee` is the mangled name without '@': letters, digits and _ . $ only.
    ValueId call(Type type, std::string_view callee, std::span<const CallArg> args);
    ValueId call(Type type, std::string_view callee, std::initializer_list<CallArg> args) {
        return call(type, callee, std::span<const CallArg>(args.begin(), args.size()));
    }
    // A call with a side effect (printf, random, ...): never removed, masked later.
    ValueId call_se(Type type, std::string_view callee, std::span<const CallArg> args,
                    ValueId mask = kNoValue);
    ValueId call_se(Type type, std::string_view callee, std::initializer_list<CallArg> args) {
        return call_se(type, callee, std::span<const CallArg>(args.begin(), args.size()));
    }

    // ----- masks (normally only the mask pass uses these)
    ValueId mask_entry();
    ValueId mask_light();
    ValueId mask_and(ValueId a, ValueId b);
    ValueId mask_andnot(ValueId a, ValueId b);
    ValueId mask_or(ValueId a, ValueId b);
    ValueId mask_not(ValueId a);
    ValueId any(ValueId m);
    ValueId all(ValueId m);
    ValueId blend(ValueId m, ValueId new_value, ValueId old_value);

    // ----- structured control flow
    void begin_if(ValueId cond);
    void begin_else();
    void end_if();
    // for (init; cond; step) body  ==>  init; begin_loop(); <cond code>;
    //   begin_loop_body(c); <body>; begin_loop_step(); <step>; end_loop();
    // while (cond) body: the same without begin_loop_step().
    void begin_loop();
    void begin_loop_body(ValueId cond);
    void begin_loop_step();
    void end_loop();
    void break_loop(int depth = 1);    // SL `break n`
    void continue_loop(int depth = 1); // SL `continue n`
    void begin_fnblock();
    void end_fnblock();
    void fnret();
    void return_shader();
    // Lighting regions; pass kNoValue for absent operands. Each is closed by end_lighting().
    void begin_illuminance(ValueId position, ValueId axis = kNoValue, ValueId angle = kNoValue,
                           ValueId category = kNoValue);
    void begin_illuminate(ValueId from, ValueId axis = kNoValue, ValueId angle = kNoValue);
    void begin_solar(ValueId axis = kNoValue, ValueId angle = kNoValue);
    void end_lighting();

    // ----- where we are
    // Loops around the insertion point that break/continue may reach (not across an
    // enclosing fnblock or lighting region).
    int loop_depth() const;
    bool in_fnblock() const;
    // True after a terminator in the current region: what follows is discarded.
    bool unreachable() const;

    // Appends an instruction as is (the caller has set its fields; result ids must come
    // from function().new_value()). Returns its result. For passes.
    ValueId append(Inst&& inst);

private:
    struct Frame;

    // A new, empty instruction at the end of the current region, to be filled in place
    // (no move into the region) and then passed to placed(), which checks its operands
    // and notes its result. Nothing may be appended in between.
    Inst& place();
    ValueId placed(const Inst& inst);
    ValueId emit(Opcode op, Type type, OperandList ops, int32_t imm = 0);
    ValueId emit_arith(Opcode op, ValueId a, ValueId b);
    bool any_varying(std::span<const ValueId> ops) const;
    Region& region();
    Inst& open_construct(Inst&& inst, int region_index, int kind);
    void close(int kind);
    void note_type(ValueId v, Type t);
    std::string unique_slot_name(std::string_view base);
    bool may_be_taken(std::string_view slot_name);
    [[noreturn]] void fail(const char* what) const;

    Function& fn_;
    Region* root_;
    SlotId init_slot_ = kNoSlot;
    std::vector<Type> types_; // by value id; ids from known_ on are not values yet
    size_t known_ = 0;        // one past the highest id with a type
    std::vector<std::unique_ptr<Frame>> frames_;
    // Per base name, the suffix this builder last gave a slot (0: the bare name). Slots are
    // never removed while a builder works, so every earlier candidate is still taken and
    // the search for a free name resumes there (inlining names x, x.1, x.2, ... over and over).
    struct NameHash {
        using is_transparent = void; // looks names up by string_view, without a copy
        size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
    };
    std::unordered_map<std::string, int, NameHash, std::equal_to<>> last_suffix_;
    // One bit per (length, first and last character) of every slot name: a name whose bit
    // is clear is free without a scan of the slots (most are: a shader's own variables).
    // Slots appended behind the builder's back (fn.add_slot) are taken in when the next
    // name is asked for; ids below filtered_slots_ are in.
    std::bitset<1024> taken_names_;
    size_t filtered_slots_ = 0;
};

} // namespace sljit::ir
