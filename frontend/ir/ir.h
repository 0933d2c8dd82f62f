// The SSA IR: types, opcodes, instructions, structured regions, slots, functions.
// The text form and the meaning of every opcode are in frontend/ir/IR.md.
#pragma once

#include "frontend/ir/small_vector.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sljit::ir {

// ---------------------------------------------------------------------------------------------
// Types

// What a value (or a slot element) holds. Value types are never arrays; slots may be.
enum class Kind : uint8_t {
    Void, // no result (store, control flow, a call that returns nothing)
    F32,  // float
    V3,   // point, vector, normal, color: three f32
    M44,  // matrix: 16 f32, row-major as RenderMan
    Str,  // string: always uniform
    B,    // boolean, and lane masks once varying
};

// A type is uniformity + kind, plus an array length for slots (0: not an array).
// Text: u.f32, v.v3, u.str, v.b, and for slots v.[4 x f32].
struct Type {
    Kind kind = Kind::Void;
    bool varying = false;
    uint32_t count = 0; // array length; only slot types have count > 0

    bool is_void() const { return kind == Kind::Void; }
    bool is_array() const { return count > 0; }
    // The type of one element (a slot's load type): drops the array length.
    Type element() const { return Type{kind, varying, 0}; }
    Type with_varying(bool v) const { return Type{kind, v, count}; }
    friend bool operator==(const Type&, const Type&) = default;
};

constexpr Type uniform(Kind k) { return Type{k, false, 0}; }
constexpr Type varying(Kind k) { return Type{k, true, 0}; }
constexpr Type array_of(Type elem, uint32_t n) { return Type{elem.kind, elem.varying, n}; }
constexpr Type kVoid = Type{};

// Number of f32 components of a kind (f32 1, v3 3, m44 16; b and str 1, void 0).
int component_count(Kind k);
const char* kind_name(Kind k); // "f32", "v3", "m44", "str", "b", "void"
std::string type_name(Type t); // "u.f32", "v.[4 x v3]", "void"

// ---------------------------------------------------------------------------------------------
// Values and slots are plain integer ids.

using ValueId = uint32_t; // %N: function-wide, each defined exactly once
using SlotId = uint32_t;  // index into Function::slots
constexpr ValueId kNoValue = 0xffffffffu;
constexpr SlotId kNoSlot = 0xffffffffu;

// Inst::imm of a call: the result varies per lane even with uniform arguments (random,
// ambient, anything reading lights or globals it is not passed). Text: `... ) varying`.
constexpr int32_t kCallVarying = 1;

// ---------------------------------------------------------------------------------------------
// Opcodes. ORDER: keep in step with kOpInfo in ir.cpp (name and properties per opcode).

enum class Opcode : uint8_t {
    // constants and storage
    Const,     // %r = const T <literal>
    Load,      // %r = load T $s
    Store,     // store $s, %v [, mask %m]
    LoadElem,  // %r = load.elem T $a, %i
    StoreElem, // store.elem $a, %i, %v [, mask %m]
    // float arithmetic: f32, v3 (componentwise) or m44 (componentwise); operands the same kind
    FAdd,
    FSub,
    FMul,
    FDiv, // x / 0 = 0 (SL)
    FNeg,
    Fma, // a * b + c, one rounding; only where the IR says so (nothing fuses implicitly)
    FMin,
    FMax,
    // triples
    Dot,     // v3, v3 -> f32
    Cross,   // v3, v3 -> v3
    Extract, // v3 -> f32, component imm (0..2)
    Insert,  // v3, f32 -> v3, component imm
    Make3,   // f32, f32, f32 -> v3
    Splat,   // f32 -> v3
    // matrices
    MMul,    // m44, m44 -> m44 (matrix product)
    MComp,   // m44 -> f32, element imm = row * 4 + column
    MInsert, // m44, f32 -> m44, element imm
    // comparisons -> b (lt/le/gt/ge on f32; eq/ne also on v3, m44, str: all components equal)
    FcmpLt,
    FcmpLe,
    FcmpGt,
    FcmpGe,
    FcmpEq,
    FcmpNe,
    // booleans
    And,
    Or,
    Not,
    Select, // b, T, T -> T
    B2F,    // b -> f32: 1 or 0
    // built-in functions; callee in Inst::name, slot arguments in Inst::slot_args
    Call,   // pure: may be removed, merged, hoisted, run on inactive lanes
    CallSe, // side effect: never removed or merged; masked after the mask pass
    // lane masks (created by the mask pass; Blend and Any/All may appear earlier too)
    MaskEntry,   // %m = mask.entry v.b: the lanes this invocation runs
    MaskLight,   // %m = mask.light v.b: first in a lighting body, the lanes it runs for
    MaskAnd,     // a & b
    MaskAndNot,  // a & ~b
    MaskOr,      // a | b
    MaskNot,     // ~a
    Any,         // v.b -> u.b: some lane set
    All,         // v.b -> u.b: every lane set
    Blend,       // %m, %new, %old -> per lane m ? new : old
    // structured control flow (regions in Inst::regions)
    If,          // if %c { then } [else { else }]
    Loop,        // loop { cond } body { body } [step { step }]
    Cond,        // cond %c: last instruction of a loop's cond region
    Break,       // break N: leave the N-th enclosing loop (imm = N >= 1)
    Continue,    // continue N: go to the step of the N-th enclosing loop
    FnBlock,     // fnblock { body }: an inlined user function's body
    FnRet,       // fnret: leave the innermost fnblock
    Return,      // return: leave the shader
    Illuminance, // illuminance [%cat,] %P [, %axis, %angle] [mask %m] { body }
    Illuminate,  // illuminate %from [, %axis, %angle] [mask %m] { body }
    Solar,       // solar [%axis, %angle] [mask %m] { body }
    Count_,
};

constexpr int kOpcodeCount = static_cast<int>(Opcode::Count_);

// Static properties of an opcode.
struct OpInfo {
    const char* name;  // text form ("load.elem", "fcmp.lt")
    bool has_result;   // defines a value (Call/CallSe: only when the type is not void)
    bool pure;         // no effect but its result: removable when unused, mergeable
    bool terminator;   // must be the last instruction of its region
    int regions;       // number of nested regions: If 2, Loop 3, fnblock/lighting 1
};

extern const OpInfo kOpInfo[]; // one row per Opcode (ir.cpp); inline: every pass asks
inline const OpInfo& op_info(Opcode op) { return kOpInfo[static_cast<int>(op)]; }
inline const char* op_name(Opcode op) { return op_info(op).name; }
// Opcode by its text name; false when unknown.
bool op_by_name(std::string_view name, Opcode& out);

inline bool is_lighting(Opcode op) {
    return op == Opcode::Illuminance || op == Opcode::Illuminate || op == Opcode::Solar;
}
inline bool is_call(Opcode op) { return op == Opcode::Call || op == Opcode::CallSe; }
inline bool is_fcmp(Opcode op) { return op >= Opcode::FcmpLt && op <= Opcode::FcmpNe; }

// ---------------------------------------------------------------------------------------------
// Instructions and regions

struct Inst;

// A nested, straight-line list of instructions; control flow nests regions inside
// instructions. A value defined in a region is visible in the rest of that region and in
// the regions nested in it.
struct Region {
    std::vector<Inst> insts;
    bool empty() const { return insts.empty(); }
};

// A slot passed to a call by reference: `$a` (read, e.g. an array for spline) or
// `out $x` (written by the callee, e.g. fresnel's Kr). `pos` is the index of this argument
// among all of the call's arguments; value arguments fill the other positions in order.
struct SlotArg {
    uint32_t pos = 0;
    SlotId slot = kNoSlot;
    bool out = false;
};

// Operands and constant components, inline up to the common sizes (no allocation).
using OperandList = SmallVector<ValueId, 4>;
using ConstComponents = SmallVector<float, 3>; // f32 and v3 inline; m44 on the heap

struct Inst {
    Opcode op = Opcode::Const;
    Type type;                      // result type; void when the instruction defines no value
    ValueId result = kNoValue;      // %N defined here, or kNoValue
    SlotId slot = kNoSlot;          // load, store, load.elem, store.elem
    int32_t imm = 0;                // component (extract/insert/mcomp/minsert), depth
                                    // (break/continue), truth of a `const u.b`,
                                    // kCallVarying of a call
    ValueId mask = kNoValue;        // `mask %m` of a store, call or lighting region
    OperandList ops;                // value operands, in text order
    ConstComponents fimm;           // const f32/v3/m44 components (1, 3 or 16)
    std::string name;               // const str text, or call callee (without '@')
    std::vector<SlotArg> slot_args; // calls only
    std::vector<Region> regions;    // If: then, else (empty: no else); Loop: cond, body,
                                    // step (may be empty); fnblock and lighting: body

    bool has_result() const { return result != kNoValue; }
    const OpInfo& info() const { return op_info(op); }
};

// ---------------------------------------------------------------------------------------------
// Slots, functions, modules

enum class SlotKind : uint8_t {
    Param,  // shader parameter; `init` stores its default value
    Global, // shading global (P, N, Cs, Ci, L, Cl, ...)
    Local,  // user variable (unique names such as x.1)
    Mask,   // lane-mask storage created by the mask pass (type v.b)
};

struct Slot {
    std::string name; // without the '$'
    SlotKind kind = SlotKind::Local;
    Type type;             // may be an array; carries uniformity
    bool readonly = false; // globals: may not be stored
    bool output = false;   // params: an output parameter
    Region init;           // params: code that stores the default value into this slot
};

enum class ShaderKind : uint8_t { Surface, Displacement, Light, Volume, Imager, Transformation };
const char* shader_kind_name(ShaderKind k);
bool shader_kind_by_name(std::string_view name, ShaderKind& out);

// One shader. Values are numbered function-wide: ids in [0, next_value).
struct Function {
    ShaderKind kind = ShaderKind::Surface;
    std::string name;
    std::vector<Slot> slots;
    Region body;
    bool masked = false; // set by the mask pass: no varying condition remains
    ValueId next_value = 0;

    ValueId new_value() { return next_value++; }
    // The slot with this name (without '$'), or kNoSlot.
    SlotId find_slot(std::string_view name) const;
    SlotId add_slot(Slot s);
    // A slot name based on `base` not yet used: base, base.1, base.2, ...
    std::string unique_slot_name(std::string_view base) const;
};

struct Module {
    std::vector<Function> functions;
};

// ---------------------------------------------------------------------------------------------
// Walking

// Calls f(inst) for every instruction in the region, depth first, a construct before its
// regions. F may not add or remove instructions of the region being walked.
template <class F> void walk(Region& r, F&& f) {
    for (Inst& i : r.insts) {
        f(i);
        for (Region& sub : i.regions) walk(sub, f);
    }
}
template <class F> void walk(const Region& r, F&& f) {
    for (const Inst& i : r.insts) {
        f(i);
        for (const Region& sub : i.regions) walk(sub, f);
    }
}
// Every instruction of the function: parameter initializers first, then the body.
template <class F> void walk(Function& fn, F&& f) {
    for (Slot& s : fn.slots) walk(s.init, f);
    walk(fn.body, f);
}
template <class F> void walk(const Function& fn, F&& f) {
    for (const Slot& s : fn.slots) walk(s.init, f);
    walk(fn.body, f);
}

// The type of every value, indexed by id (void for ids that are not defined).
std::vector<Type> value_types(const Function& fn);

// Renumbers values 0, 1, 2, ... in definition order (initializers first), closing the gaps
// that removed instructions leave. Operands follow.
void renumber(Function& fn);

} // namespace sljit::ir
