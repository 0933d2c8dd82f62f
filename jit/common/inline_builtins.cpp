// Cheap built-ins emitted inline as vector ops. Each formula is the reference's
// (runtime/ref/math.cpp, the interpreter's builtins_*.cpp): the same operations in the same
// order, and selects where the reference branches, so the result has the interpreter's bits.
// ref's max_nan_to_b(a, b) = a > b ? a : b is the IR fmax with swapped operands
// (fmax b, a = a > b ? a : b), and min_nan_to_b likewise.
#include "jit/common/lowering.h"

#include "runtime/ref/types.h"

#include <string_view>

namespace sljit::jit {

namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

// A triple as three registers.
using V3 = std::array<Vec, 3>;

class InlineMath {
public:
    explicit InlineMath(VectorOps& ops) : o_(ops) {}
    Vec k(float x) { return o_.broadcast(x); }
    Vec add(Vec a, Vec b) { return o_.binary(BinaryOp::Add, a, b); }
    Vec sub(Vec a, Vec b) { return o_.binary(BinaryOp::Sub, a, b); }
    Vec mul(Vec a, Vec b) { return o_.binary(BinaryOp::Mul, a, b); }
    Vec div(Vec a, Vec b) { return o_.binary(BinaryOp::Div, a, b); }
    Vec max_nan_to_b(Vec a, Vec b) { return o_.binary(BinaryOp::Max, b, a); }
    Vec min_nan_to_b(Vec a, Vec b) { return o_.binary(BinaryOp::Min, b, a); }
    Mask lt(Vec a, Vec b) { return o_.compare(CmpOp::Lt, a, b); }
    Mask gt(Vec a, Vec b) { return o_.compare(CmpOp::Gt, a, b); }
    Mask ge(Vec a, Vec b) { return o_.compare(CmpOp::Ge, a, b); }
    Vec sel(Mask m, Vec a, Vec b) { return o_.select(m, a, b); }
    Vec dot(const V3& a, const V3& b) { return add(add(mul(a[0], b[0]), mul(a[1], b[1])), mul(a[2], b[2])); }

    Vec sign(Vec x) { return sel(gt(x, k(0)), k(1), sel(lt(x, k(0)), k(-1), k(0))); }
    // std::round (halves away from zero): trunc, then one step away from zero when the
    // dropped fraction is at least a half (x - trunc(x) is exact; keeps -0 for -0.3).
    Vec round(Vec x) {
        Vec t = o_.unary(UnaryOp::Trunc, x);
        Vec frac = o_.unary(UnaryOp::Abs, sub(x, t));
        return sel(ge(frac, k(0.5f)), add(t, sel(lt(x, k(0)), k(-1), k(1))), t);
    }
    Vec step(Vec edge, Vec x) { return sel(lt(x, edge), k(0), k(1)); }
    // The division runs on every lane; lanes where e0 == e1 take one of the tests' results.
    Vec smoothstep(Vec e0, Vec e1, Vec x) {
        Vec t = div(sub(x, e0), sub(e1, e0));
        Vec poly = mul(mul(t, t), sub(k(3), mul(k(2), t)));
        return sel(lt(x, e0), k(0), sel(ge(x, e1), k(1), poly));
    }
    Vec clamp(Vec x, Vec lo, Vec hi) { return min_nan_to_b(max_nan_to_b(x, lo), hi); }
    Vec mix(Vec a, Vec b, Vec t) { return add(mul(sub(k(1), t), a), mul(t, b)); }
    Vec sqrt(Vec x) { return o_.unary(UnaryOp::Sqrt, max_nan_to_b(x, k(0))); }
    Vec inversesqrt(Vec x) { return sel(gt(x, k(0)), div(k(1), o_.unary(UnaryOp::Sqrt, x)), k(0)); }
    Vec length(const V3& v) { return o_.unary(UnaryOp::Sqrt, dot(v, v)); }
    // ref::normalize: rescale by 2^-80 when the squared length overflows; (0,0,0) below the
    // smallest normal float, for NaN, or when it still overflows; per-component division.
    V3 normalize(const V3& v) {
        Mask over = o_.compare(CmpOp::Eq, dot(v, v), k(std::numeric_limits<float>::infinity()));
        V3 w;
        for (int c = 0; c < 3; ++c) w[size_t(c)] = sel(over, mul(v[size_t(c)], k(0x1p-80f)), v[size_t(c)]);
        Vec d = dot(w, w);
        Mask ok = o_.mask_binary(MaskOp::And, ge(d, k(ref::kSmallestNormal)),
                                 lt(d, k(std::numeric_limits<float>::infinity())));
        Vec len = o_.unary(UnaryOp::Sqrt, d);
        V3 r;
        for (int c = 0; c < 3; ++c) r[size_t(c)] = sel(ok, div(w[size_t(c)], len), k(0));
        return r;
    }
    V3 faceforward(const V3& n, const V3& i, const V3& nref) {
        Mask keep = ge(o_.unary(UnaryOp::Neg, dot(i, nref)), k(0));
        V3 r;
        for (int c = 0; c < 3; ++c) r[size_t(c)] = sel(keep, n[size_t(c)], o_.unary(UnaryOp::Neg, n[size_t(c)]));
        return r;
    }
    V3 reflect(const V3& i, const V3& n) {
        Vec kk = mul(k(2), dot(i, n));
        V3 r;
        for (int c = 0; c < 3; ++c) r[size_t(c)] = sub(i[size_t(c)], mul(kk, n[size_t(c)]));
        return r;
    }

private:
    VectorOps& o_;
};

} // namespace

bool Lowering::lower_inline_builtin(const ir::Inst& inst) {
    if (inst.op != ir::Opcode::Call || !inst.slot_args.empty() || inst.mask != ir::kNoValue) return false;
    const std::string& name = inst.name;
    const auto& o = inst.ops;
    const int nc = ir::component_count(inst.type.kind);
    InlineMath m(ops_);
    auto f = [&](size_t k) { return comp(o[k], 0); };
    auto v = [&](size_t k) { return V3{comp(o[k], 0), comp(o[k], 1), comp(o[k], 2)}; };
    auto one = [&](Vec r) {
        set_vecs(inst, {r});
        return true;
    };
    auto three = [&](const V3& r) {
        set_vecs(inst, {r[0], r[1], r[2]});
        return true;
    };
    // A shader runs alone, a group of one without lights (call_fallback.cpp GroupOfOne): the
    // sum of the ambient lights is black. Light groups will replace this with their lights.
    if (name == "__ambientlights.c.") return three({m.k(0), m.k(0), m.k(0)});
    if (name == "abs.f.f") return one(ops_.unary(UnaryOp::Abs, f(0)));
    if (name == "floor.f.f") return one(ops_.unary(UnaryOp::Floor, f(0)));
    if (name == "ceil.f.f") return one(ops_.unary(UnaryOp::Ceil, f(0)));
    if (name == "round.f.f") return one(m.round(f(0)));
    if (name == "sign.f.f") return one(m.sign(f(0)));
    if (name == "step.f.ff") return one(m.step(f(0), f(1)));
    if (name == "smoothstep.f.fff") return one(m.smoothstep(f(0), f(1), f(2)));
    if (name == "sqrt.f.f") return one(m.sqrt(f(0)));
    if (name == "inversesqrt.f.f") return one(m.inversesqrt(f(0)));
    if (name == "length.f.v") return one(m.length(v(0)));
    if (name == "distance.f.pp") {
        V3 a = v(0), b = v(1);
        return one(m.length({m.sub(a[0], b[0]), m.sub(a[1], b[1]), m.sub(a[2], b[2])}));
    }
    if (name == "reflect.v.vv") return three(m.reflect(v(0), v(1)));
    if (name == "faceforward.v.vvv") return three(m.faceforward(v(0), v(1), v(2)));
    if (name == "faceforward.v.vv") {
        // Nref is the shader's Ng (its current value), or N itself when it has none.
        const ir::SlotId ng = fn_.find_slot("Ng");
        if (ng == ir::kNoSlot) return three(m.faceforward(v(0), v(1), v(0)));
        if (fn_.slots[ng].type.kind != ir::Kind::V3 || fn_.slots[ng].type.is_array()) return false;
        V3 nref;
        for (int c = 0; c < 3; ++c) nref[size_t(c)] = ops_.load(layout_.slots[ng].offset + c * layout_.lane_bytes());
        return three(m.faceforward(v(0), v(1), nref));
    }
    if (starts_with(name, "normalize.")) return three(m.normalize(v(0)));
    if (starts_with(name, "clamp.") || starts_with(name, "mix.")) {
        const bool clamp = name[0] == 'c';
        std::vector<Vec> out;
        for (int c = 0; c < nc; ++c) {
            Vec a = comp(o[0], c), b = comp(o[1], c);
            // mix's third argument is a float for every component or a triple of its own.
            Vec t = comp(o[2], regs(o[2]).kind == ir::Kind::F32 ? 0 : c);
            out.push_back(clamp ? m.clamp(a, b, t) : m.mix(a, b, t));
        }
        set_vecs(inst, std::move(out));
        return true;
    }
    // min/max of any count, componentwise in argument order, as the IR's fmin/fmax.
    if (starts_with(name, "min.") || starts_with(name, "max.")) {
        const BinaryOp op = name[1] == 'i' ? BinaryOp::Min : BinaryOp::Max;
        std::vector<Vec> out;
        for (int c = 0; c < nc; ++c) {
            Vec a = comp(o[0], c);
            for (size_t j = 1; j < o.size(); ++j) a = ops_.binary(op, a, comp(o[j], c));
            out.push_back(a);
        }
        set_vecs(inst, std::move(out));
        return true;
    }
    return false;
}

} // namespace sljit::jit
