// Derivatives pass: the chain rule for every IR operator (IR.md section 6), written once
// for one direction d and used for ∂/∂u and ∂/∂v alike. kNoValue stands for an exact 0.
#include "frontend/passes/derivatives.h"

namespace sljit::passes::derivs {

using namespace ir;

namespace {

// d(a ⊗ b) = da ⊗ b + a ⊗ db for a bilinear ⊗ (fmul, dot, cross, mmul).
ValueId bilinear(Context& cx, Opcode op, ValueId a, ValueId b, Dir d) {
    ValueId da = cx.partial(a, d), db = cx.partial(b, d);
    Builder& bd = cx.b();
    auto apply = [&](ValueId x, ValueId y) -> ValueId {
        if (x == kNoValue || y == kNoValue) return kNoValue;
        return bd.op(op, {x, y});
    };
    // Two statements, not two arguments: C++ leaves the order of arguments unspecified, and
    // the emitted IR must not depend on the compiler (the AArch64 build saw the other order).
    ValueId left = apply(da, b);
    ValueId right = apply(a, db);
    return cx.add(left, right);
}

} // namespace

ValueId Context::derive(const Inst& i, Dir d) {
    auto p = [&](size_t k) { return partial(i.ops[k], d); };
    switch (i.op) {
    case Opcode::FAdd: return add(p(0), p(1));
    case Opcode::FSub: return sub(p(0), p(1));
    case Opcode::FNeg: return neg(p(0));
    case Opcode::FMul: return bilinear(*this, Opcode::FMul, i.ops[0], i.ops[1], d);
    case Opcode::FDiv:
        // r = a / b: dr = (da − r·db) / b; with SL's x / 0 = 0 a zero b gives 0.
        return div(sub(p(0), mul(i.result, p(1))), i.ops[1]);
    case Opcode::Fma:
        return add(bilinear(*this, Opcode::FMul, i.ops[0], i.ops[1], d), p(2));
    case Opcode::FMin: // fmin a, b = b < a ? b : a; fmax likewise with > (constant.cpp)
        return choose_side(*this, Opcode::FcmpLt, i.ops[0], i.ops[1], p(0), p(1));
    case Opcode::FMax: return choose_side(*this, Opcode::FcmpGt, i.ops[0], i.ops[1], p(0), p(1));
    case Opcode::Dot: return bilinear(*this, Opcode::Dot, i.ops[0], i.ops[1], d);
    case Opcode::Cross: return bilinear(*this, Opcode::Cross, i.ops[0], i.ops[1], d);
    case Opcode::MMul: return bilinear(*this, Opcode::MMul, i.ops[0], i.ops[1], d);
    case Opcode::Extract:
    case Opcode::MComp:
    case Opcode::Splat:
        return p(0) == kNoValue ? kNoValue : b_.op(i.op, {p(0)}, i.imm);
    case Opcode::Insert:
    case Opcode::MInsert: {
        if (p(0) == kNoValue && p(1) == kNoValue) return kNoValue;
        ValueId whole = value_or_zero(p(0), kind_of(i.ops[0]));
        return b_.op(i.op, {whole, value_or_zero(p(1), Kind::F32)}, i.imm);
    }
    case Opcode::Make3: {
        if (p(0) == kNoValue && p(1) == kNoValue && p(2) == kNoValue) return kNoValue;
        return b_.make3(value_or_zero(p(0), Kind::F32), value_or_zero(p(1), Kind::F32),
                        value_or_zero(p(2), Kind::F32));
    }
    case Opcode::Select: {
        // The condition picks the side, and with it the side's derivative.
        if (p(1) == kNoValue && p(2) == kNoValue) return kNoValue;
        Kind k = i.type.kind;
        return b_.select(i.ops[0], value_or_zero(p(1), k), value_or_zero(p(2), k));
    }
    case Opcode::Blend: {
        if (p(1) == kNoValue && p(2) == kNoValue) return kNoValue;
        Kind k = i.type.kind;
        return b_.blend(i.ops[0], value_or_zero(p(1), k), value_or_zero(p(2), k));
    }
    case Opcode::Call:
    case Opcode::CallSe: return has_zero_derivative(i) ? kNoValue : derive_call(i, d);
    default: return kNoValue; // constants, comparisons, b2f, masks: 0 or not numbers
    }
}

} // namespace sljit::passes::derivs
