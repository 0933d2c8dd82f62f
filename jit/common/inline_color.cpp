// ctransform to rgb inline, from rgb or hsv named by constants: `color "hsv" (h, s, v)`, the
// colour cast real shaders use, and the identity. The reference's operations in its order
// (runtime/ref/color.cpp hsv_to_rgb), its sector switch as selects; other spaces (and names
// known only at run time, which warn when unknown) stay with the interpreter's built-in.
#include "jit/common/inline_math.h"
#include "jit/common/lowering.h"

#include "runtime/ref/color.h"

#include <optional>

namespace sljit::jit {

namespace {

// ref::wrap_hue: h - floor(h) in [0, 1), and 0 for a non-finite hue (h - h is then NaN).
Vec wrap_hue(InlineMath& m, Vec h) {
    Vec w = m.sub(h, m.floor(h));
    w = m.sel(m.ge(w, m.k(1)), m.k(0), w);
    return m.sel(m.ne(m.sub(h, h), m.k(0)), m.k(0), w);
}

// ref::hsv_to_rgb: sector i = min(floor(6h), 5), f = 6h - i, the levels p, q, t.
V3 hsv_to_rgb(InlineMath& m, const V3& c) {
    const Vec h6 = m.mul(wrap_hue(m, c[0]), m.k(6)), s = c[1], v = c[2];
    const Vec fi = m.floor(h6);
    const Vec i = m.sel(m.ge(fi, m.k(5)), m.k(5), fi);
    const Vec f = m.sub(h6, i);
    const Vec one = m.k(1);
    const Vec p = m.mul(v, m.sub(one, s));
    const Vec q = m.mul(v, m.sub(one, m.mul(s, f)));
    const Vec t = m.mul(v, m.sub(one, m.mul(s, m.sub(one, f))));
    const V3 sectors[6] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
    V3 r = sectors[5];
    for (int k = 4; k >= 0; --k) {
        const Mask below = m.lt(i, m.k(float(k + 1)));
        for (size_t c3 = 0; c3 < 3; ++c3) r[c3] = m.sel(below, sectors[k][c3], r[c3]);
    }
    return r;
}

} // namespace

bool Lowering::lower_inline_color(const ir::Inst& inst) {
    if (inst.op != ir::Opcode::Call || !inst.slot_args.empty() || inst.mask != ir::kNoValue) return false;
    const bool two = inst.name == "ctransform.c.ssc";
    if (!two && inst.name != "ctransform.c.sc") return false;
    if (inst.ops.size() != (two ? 3u : 2u)) return false;
    auto space = [&](size_t k) -> std::optional<ref::ColorSpace> {
        const ValueRegs& r = regs(inst.ops[k]);
        if (!r.is_const || !r.const_string) return std::nullopt;
        return ref::find_color_space(*r.const_string);
    };
    const std::optional<ref::ColorSpace> from = two ? space(0) : ref::ColorSpace::kRgb, to = space(two ? 1 : 0);
    if (!from || to != ref::ColorSpace::kRgb) return false;
    if (*from != ref::ColorSpace::kRgb && *from != ref::ColorSpace::kHsv) return false;
    const ir::ValueId x = inst.ops.back();
    V3 c = {comp(x, 0), comp(x, 1), comp(x, 2)};
    InlineMath m(ops_);
    if (*from == ref::ColorSpace::kHsv) c = hsv_to_rgb(m, c);
    set_vecs(inst, {c[0], c[1], c[2]});
    return true;
}

} // namespace sljit::jit
