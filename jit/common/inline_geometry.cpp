// Geometry built-ins that real shaders call and that the lowering composes of inline
// arithmetic, the reference's operations in its order (runtime/ref/math.cpp), its branches
// as selects: every lane has the interpreter's bits, without the per-block fallback.
#include "jit/common/inline_math.h"
#include "jit/common/lowering.h"

namespace sljit::jit {

namespace {

V3 minus(InlineMath& m, const V3& a, const V3& b) {
    return {m.sub(a[0], b[0]), m.sub(a[1], b[1]), m.sub(a[2], b[2])};
}

// ref::ptlined: the distance from q to the segment p0–p1. All three candidate distances are
// computed (the division too, harmless where it is not taken) and the reference's tests
// pick one: p0 where the segment is degenerate or t <= 0 (NaN included), p1 where t >= 1.
Vec ptlined(InlineMath& m, const V3& p0, const V3& p1, const V3& q) {
    const V3 d = minus(m, p1, p0);
    const Vec dd = m.dot(d, d);
    const V3 from_p0 = minus(m, q, p0);
    const Vec t = m.div(m.dot(from_p0, d), dd);
    const V3 closest = {m.add(p0[0], m.mul(t, d[0])), m.add(p0[1], m.mul(t, d[1])), m.add(p0[2], m.mul(t, d[2]))};
    const Vec to_p0 = m.length(from_p0);
    const Vec to_p1 = m.length(minus(m, q, p1));
    const Vec inside = m.length(minus(m, q, closest));
    const Vec past_start = m.sel(m.ge(t, m.k(1)), to_p1, inside);
    // !(t > 0) and !(dd > 0): NaN goes to p0 as in the reference.
    return m.sel(m.gt(dd, m.k(0)), m.sel(m.gt(t, m.k(0)), past_start, to_p0), to_p0);
}

} // namespace

bool Lowering::lower_inline_geometry(const ir::Inst& inst) {
    if (inst.op != ir::Opcode::Call || !inst.slot_args.empty() || inst.mask != ir::kNoValue) return false;
    if (inst.name != "ptlined.f.ppp" || inst.ops.size() != 3) return false;
    InlineMath m(ops_);
    auto v = [&](size_t k) { return V3{comp(inst.ops[k], 0), comp(inst.ops[k], 1), comp(inst.ops[k], 2)}; };
    set_vecs(inst, {ptlined(m, v(0), v(1), v(2))});
    return true;
}

} // namespace sljit::jit
