// Derivatives pass: the chain rule for the math built-ins (exact, following the edge-case
// meanings of SPEC.md), and a forward difference over the grid spacing for every other
// pure built-in (noise, spline, …) — what a grid renderer such as PRMan computes.
#include "frontend/passes/derivatives.h"

#include <algorithm>
#include <numbers>
#include <string>

namespace sljit::passes::derivs {

using namespace ir;

ValueId choose_side(Context& cx, Opcode test, ValueId a, ValueId b, ValueId da, ValueId db) {
    if (da == kNoValue && db == kNoValue) return kNoValue;
    Builder& bd = cx.b();
    Kind k = cx.kind_of(a);
    if (k == Kind::F32)
        return bd.select(bd.fcmp(test, b, a), cx.value_or_zero(db, k), cx.value_or_zero(da, k));
    if (k != Kind::V3) return kNoValue; // min/max/clamp of matrices are not SL
    ValueId c[3];
    for (int n = 0; n < 3; ++n) {
        ValueId dan = da == kNoValue ? cx.zero(Kind::F32) : bd.extract(da, n);
        ValueId dbn = db == kNoValue ? cx.zero(Kind::F32) : bd.extract(db, n);
        c[n] = bd.select(bd.fcmp(test, bd.extract(b, n), bd.extract(a, n)), dbn, dan);
    }
    return bd.make3(c[0], c[1], c[2]);
}

ValueId Context::forward_difference(const Inst& call, std::span<const ValueId> arg_partials,
                                    Dir d) {
    Kind rk = call.type.kind;
    if (rk != Kind::F32 && rk != Kind::V3) return kNoValue;
    ValueId h = spacing(d);
    if (h == kNoValue) return kNoValue;
    Inst moved = call;
    bool any = false;
    ValueId h_matrix = kNoValue; // h in every element, for moving a matrix argument
    for (size_t k = 0; k < moved.ops.size() && k < arg_partials.size(); ++k) {
        ValueId p = arg_partials[k];
        Kind ak = kind_of(moved.ops[k]);
        if (p == kNoValue || (ak != Kind::F32 && ak != Kind::V3 && ak != Kind::M44)) continue;
        if (ak == Kind::M44) {
            // No splat to m44: insert h sixteen times (a rare case: a varying matrix).
            if (h_matrix == kNoValue) {
                h_matrix = zero(Kind::M44);
                for (int e = 0; e < 16; ++e) h_matrix = b_.op(Opcode::MInsert, {h_matrix, h}, e);
            }
            moved.ops[k] = b_.fadd(moved.ops[k], b_.fmul(p, h_matrix));
        } else {
            moved.ops[k] = b_.fadd(moved.ops[k], b_.fmul(p, h));
        }
        any = true;
    }
    if (!any) return kNoValue;
    moved.result = fn_.new_value();
    moved.type.varying = true; // moved by a partial, which comes from a varying value
    b_.append(std::move(moved));
    ValueId ahead = b_.function().next_value - 1;
    return b_.fdiv(b_.fsub(ahead, call.result), h); // du = 0 gives 0 (x / 0 = 0)
}

ValueId Context::derive_call(const Inst& i, Dir d) {
    std::string_view callee = i.name;
    size_t dot1 = callee.find('.');
    std::string_view base = callee.substr(0, dot1);
    std::string_view args = callee.substr(std::min(callee.size(), callee.find('.', dot1 + 1) + 1));
    size_t n = i.ops.size();
    auto x = [&](size_t k) { return i.ops[k]; };
    auto p = [&](size_t k) { return k < n ? partial(i.ops[k], d) : kNoValue; };
    ValueId r = i.result;
    bool plain = i.slot_args.empty();
    if (plain && n == 1 && p(0) == kNoValue) return kNoValue;

    if (plain && n == 1) {
        if (base == "radians") return mul(p(0), f(std::numbers::pi_v<float> / 180));
        if (base == "degrees") return mul(p(0), f(180 / std::numbers::pi_v<float>));
        if (base == "sin") return mul(p(0), call("cos.f.f", {x(0)}));
        if (base == "cos") return neg(mul(p(0), call("sin.f.f", {x(0)})));
        if (base == "tan") {
            ValueId c = call("cos.f.f", {x(0)});
            return div(p(0), b_.fmul(c, c));
        }
        if (base == "asin" || base == "acos") {
            // Outside [−1, 1] the input is clamped: sqrt(negative) = 0 and x / 0 = 0 give 0.
            ValueId root = call("sqrt.f.f", {b_.fsub(f(1), b_.fmul(x(0), x(0)))});
            ValueId dr = div(p(0), root);
            return base == "asin" ? dr : neg(dr);
        }
        if (base == "atan") return div(p(0), b_.fadd(f(1), b_.fmul(x(0), x(0))));
        if (base == "exp") return mul(p(0), r);
        if (base == "log") // log clamps x ≤ 0 to a constant
            return b_.select(b_.fcmp(Opcode::FcmpGt, x(0), f(0)), b_.fdiv(p(0), x(0)), f(0));
        if (base == "sqrt") return div(p(0), b_.fmul(f(2), r)); // sqrt(x ≤ 0) is flat
        if (base == "inversesqrt")
            return mul(p(0), b_.fmul(f(-0.5f), b_.fmul(r, b_.fmul(r, r))));
        if (base == "abs")
            return b_.select(b_.fcmp(Opcode::FcmpLt, x(0), f(0)), b_.fneg(p(0)), p(0));
        if (base == "length") return div(b_.dot(x(0), p(0)), r); // |x| = 0 gives 0
        if (base == "normalize") {
            // d(x/|x|) = (dx − n (n·dx)) / |x|
            ValueId len = call("length.f.v", {x(0)});
            return div(sub(p(0), b_.fmul(r, b_.dot(r, p(0)))), len);
        }
    }
    auto dlog = [&](size_t k) -> ValueId {
        if (p(k) == kNoValue) return kNoValue;
        return b_.select(b_.fcmp(Opcode::FcmpGt, x(k), f(0)), b_.fdiv(p(k), x(k)), f(0));
    };
    if (plain && n == 2) {
        if (base == "atan") { // atan(y, x): (x dy − y dx) / (x² + y²)
            ValueId num = sub(mul(x(1), p(0)), mul(x(0), p(1)));
            return div(num, b_.fadd(b_.fmul(x(0), x(0)), b_.fmul(x(1), x(1))));
        }
        if (base == "log") { // log(x) / log(b)
            if (p(0) == kNoValue && p(1) == kNoValue) return kNoValue;
            return div(sub(dlog(0), mul(r, dlog(1))), call("log.f.f", {x(1)}));
        }
        if (base == "pow") {
            ValueId dx = kNoValue, dy = kNoValue;
            if (p(0) != kNoValue)
                dx = b_.fmul(p(0), b_.fmul(x(1), call("pow.f.ff", {x(0), b_.fsub(x(1), f(1))})));
            if (p(1) != kNoValue)
                dy = b_.fmul(p(1), b_.select(b_.fcmp(Opcode::FcmpGt, x(0), f(0)),
                                             b_.fmul(r, call("log.f.f", {x(0)})), f(0)));
            return add(dx, dy);
        }
        if (base == "mod") { // a − b·floor(a/b)
            ValueId db = p(1) == kNoValue
                             ? kNoValue
                             : b_.fmul(p(1), call("floor.f.f", {b_.fdiv(x(0), x(1))}));
            return sub(p(0), db);
        }
        if (base == "distance") {
            ValueId dd = sub(p(0), p(1));
            return dd == kNoValue ? kNoValue : div(b_.dot(b_.fsub(x(0), x(1)), dd), r);
        }
        if (base == "reflect") { // I − 2(I·N)N
            ValueId dI = p(0), dN = p(1);
            if (dI == kNoValue && dN == kNoValue) return kNoValue;
            ValueId in = b_.dot(x(0), x(1));
            ValueId din = add(dI == kNoValue ? kNoValue : b_.dot(dI, x(1)),
                              dN == kNoValue ? kNoValue : b_.dot(x(0), dN));
            ValueId inner = add(mul(x(1), din), mul(dN, in));
            return sub(dI, mul(f(2), inner));
        }
    }
    if (plain && base == "faceforward" && n >= 2) { // ±N: the sign it chose
        if (p(0) == kNoValue) return kNoValue;
        return b_.select(b_.fcmp(Opcode::FcmpEq, r, x(0)), p(0), b_.fneg(p(0)));
    }
    if (plain && n == 3 && base == "mix") { // (1 − t)a + t b
        ValueId t = x(2);
        ValueId da = mul(p(0), b_.fsub(f(1), t)), db = mul(p(1), t);
        ValueId dt = p(2) == kNoValue ? kNoValue : b_.fmul(b_.fsub(x(1), x(0)), p(2));
        return add(add(da, db), dt);
    }
    if (plain && n == 3 && base == "clamp") { // x > lo ? min(x, hi) : lo (ref::clamp)
        ValueId below_hi = choose_side(*this, Opcode::FcmpGt, x(0), x(2), p(2), p(0)); // x < hi ? dx : dhi
        return choose_side(*this, Opcode::FcmpGt, x(1), x(0), p(1), below_hi);         // x > lo ? that : dlo
    }
    if (plain && n == 3 && base == "smoothstep") {
        // t = clamp((x − e0)/(e1 − e0), 0, 1), result t²(3 − 2t): d = 6t(1 − t)·dt with
        // dt = ((dx − de0) − t(de1 − de0)) / (e1 − e0); 6t(1 − t) is 0 where t is clamped.
        if (p(0) == kNoValue && p(1) == kNoValue && p(2) == kNoValue) return kNoValue;
        ValueId w = b_.fsub(x(1), x(0));
        ValueId t = b_.fmin(b_.fmax(b_.fdiv(b_.fsub(x(2), x(0)), w), f(0)), f(1));
        ValueId dt = div(sub(sub(p(2), p(0)), mul(t, sub(p(1), p(0)))), w);
        ValueId slope = b_.fmul(f(6), b_.fmul(t, b_.fsub(f(1), t)));
        return mul(slope, dt);
    }
    if (plain && (base == "transform" || base == "vtransform" || base == "ntransform") &&
        n >= 2 && !args.empty()) {
        bool projective = false;
        const std::vector<ValueId>& spaces = needs_.projective_spaces;
        for (size_t k = 0; k + 1 < n; ++k)
            projective = projective || std::find(spaces.begin(), spaces.end(), x(k)) != spaces.end();
        // A space name known only at run time, or a matrix: treated as affine.
        if (!projective || base != "transform") {
            ValueId dp = p(n - 1);
            if (dp == kNoValue) return kNoValue;
            // The same transform of the derivative; points lose the translation.
            std::string linear(callee);
            if (base == "transform") linear = "vtransform.v." + std::string(args);
            if (!linear.empty()) linear.back() = base == "ntransform" ? 'n' : 'v';
            std::vector<CallArg> a(i.ops.begin(), i.ops.end());
            a.back() = CallArg(dp);
            return b_.call(uniform(Kind::V3), linear, a);
        }
    }
    if (plain && base == "comp" && n >= 2) { // a component (dynamic index) of a triple or matrix
        if (p(0) == kNoValue) return kNoValue;
        std::vector<CallArg> a(i.ops.begin(), i.ops.end());
        a[0] = CallArg(p(0));
        return b_.call(uniform(Kind::F32), callee, a);
    }
    std::vector<ValueId> partials(n);
    for (size_t k = 0; k < n; ++k) partials[k] = p(k);
    return forward_difference(i, partials, d);
}

} // namespace sljit::passes::derivs
