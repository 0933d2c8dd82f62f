// Derivatives pass: what each kDerivs built-in becomes (RI Spec 3.1 §15; SPEC.md
// "Geometry", "Steps", "Textures"): Du, Dv, Deriv, area and calculatenormal from the
// partials; 2-argument filterstep as the 3-argument form; texture, environment and shadow
// as their four-corner forms, with a footprint centred on the lookup point.
#include "frontend/passes/derivatives.h"

#include <array>
#include <string>
#include <vector>

namespace sljit::passes::derivs {

using namespace ir;

ValueId Context::spread(ValueId partial, Dir d, float scale) {
    if (partial == kNoValue) return kNoValue;
    ValueId h = spacing(d);
    if (h == kNoValue) return kNoValue;
    ValueId step = b_.fmul(partial, h);
    return scale == 1 ? step : b_.fmul(step, f(scale));
}

void Context::expand(const Inst& call, DerivCall what) {
    ValueId x = call.ops.empty() ? kNoValue : call.ops[0];
    Kind k = call.type.kind;
    switch (what) {
    case DerivCall::Du: replace(call.result, value_or_zero(partial(x, Dir::U), k)); return;
    case DerivCall::Dv: replace(call.result, value_or_zero(partial(x, Dir::V), k)); return;
    case DerivCall::Deriv: {
        // Du(num)/Du(den) + Dv(num)/Dv(den); a zero denominator makes its term 0.
        ValueId sum = kNoValue;
        for (Dir d : kDirs) {
            ValueId num = partial(call.ops[0], d), den = partial(call.ops[1], d);
            if (num != kNoValue && den != kNoValue) sum = add(sum, b_.fdiv(num, den));
        }
        replace(call.result, value_or_zero(sum, k));
        return;
    }
    case DerivCall::Area: {
        ValueId a = spread(partial(x, Dir::U), Dir::U, 1);
        ValueId c = spread(partial(x, Dir::V), Dir::V, 1);
        ValueId area = a == kNoValue || c == kNoValue ? zero(Kind::F32)
                                                      : call_length(b_.cross(a, c));
        replace(call.result, area);
        return;
    }
    case DerivCall::CalculateNormal: {
        // Du(P) × Dv(P). PRMan flips it for inside-out geometry; no orientation flag
        // reaches the shader yet, so it is never flipped here (IR.md 11.1).
        ValueId pu = partial(x, Dir::U), pv = partial(x, Dir::V);
        ValueId n = pu == kNoValue || pv == kNoValue ? zero(Kind::V3) : b_.cross(pu, pv);
        replace(call.result, n);
        return;
    }
    case DerivCall::FilterStep: expand_filterstep(call); return;
    case DerivCall::TextureImplicit:
    case DerivCall::TextureExplicit:
    case DerivCall::Environment:
    case DerivCall::Shadow: expand_lookup(call, what); return;
    case DerivCall::None: return;
    }
}

namespace {

// The replacement call keeps the old call's result id, so its uses need no rewriting. Its
// result is varying when an argument is (or the lookup varies by itself, as textures do).
void place_call(Builder& b, Inst c) {
    bool varying_arg = false;
    for (ValueId v : c.ops) varying_arg = varying_arg || b.type_of(v).varying;
    c.type.varying = varying_arg || (c.imm & kCallVarying) != 0;
    b.append(std::move(c));
}

} // namespace

// filterstep(edge, x, params) = filterstep(edge, x − w/2, x + w/2, params) with
// w = |Du(x)·du| + |Dv(x)·dv|: the 3-argument form centres the filter on (x − w/2 + x + w/2)/2
// = x with width w, and multiplies w by the "width" parameter itself (runtime/ref/filterstep.h).
void Context::expand_filterstep(const Inst& call) {
    ValueId x = call.ops[1];
    ValueId w = kNoValue;
    for (Dir d : kDirs) {
        ValueId step = spread(partial(x, d), d, 1);
        if (step != kNoValue) w = add(w, call_abs(step));
    }
    ValueId lo = x, hi = x; // no derivative: width 0, the plain step
    if (w != kNoValue) {
        ValueId half = b_.fmul(w, f(0.5f));
        lo = b_.fsub(x, half);
        hi = b_.fadd(x, half);
    }
    Inst c = call;
    c.name = "filterstep.f.fff_p";
    c.imm = 0; // pure, unlike the 2-argument form, which read du and dv
    c.ops = {call.ops[0], lo, hi};
    c.ops.insert(c.ops.end(), call.ops.begin() + 2, call.ops.end());
    place_call(b_, c);
    if (!needs_.value[call.result]) return;
    // The filtered step's own derivative (a bump from a filterstep): both ends move with x.
    std::vector<ValueId> ends(c.ops.size(), kNoValue);
    ValueId p[2];
    for (Dir d : kDirs) {
        ends[0] = partial(call.ops[0], d);
        ends[1] = ends[2] = partial(x, d);
        p[d == Dir::V] = forward_difference(c, ends, d);
    }
    set_partials(call.result, p[0], p[1]);
}

// The four corners of the footprint, in order around the quadrilateral (as the RI Spec's
// four-coordinate texture call takes them): with a = ∂c/∂u·du/2 and b = ∂c/∂v·dv/2,
// c − a − b, c + a − b, c + a + b, c − a + b. Centred on c, so the lookup is where the
// point is; a point with no derivatives gives four equal corners (an unfiltered lookup).
void Context::corners(ValueId c, ValueId cu, ValueId cv, ValueId out[4]) {
    ValueId a = spread(cu, Dir::U, 0.5f), b = spread(cv, Dir::V, 0.5f);
    ValueId lo_b = sub(c, b), hi_b = add(c, b);
    out[0] = a == kNoValue ? lo_b : b_.fsub(lo_b, a);
    out[1] = a == kNoValue ? lo_b : b_.fadd(lo_b, a);
    out[2] = a == kNoValue ? hi_b : b_.fadd(hi_b, a);
    out[3] = a == kNoValue ? hi_b : b_.fsub(hi_b, a);
}

void Context::expand_lookup(const Inst& call, DerivCall what) {
    // Coordinates (one triple, or s and t) and their partials; params follow them.
    std::vector<ValueId> coords, cu, cv;
    size_t params_at = 2;
    if (what == DerivCall::TextureImplicit) {
        params_at = 1;
        for (const char* g : {"s", "t"}) {
            SlotId slot = hidden_global(g, Kind::F32);
            coords.push_back(slot == kNoSlot ? zero(Kind::F32) : b_.load(slot));
            cu.push_back(slot == kNoSlot ? kNoValue : source(slot, Dir::U));
            cv.push_back(slot == kNoSlot ? kNoValue : source(slot, Dir::V));
        }
    } else {
        if (what == DerivCall::TextureExplicit) params_at = 3;
        for (size_t k = 1; k < params_at; ++k) {
            coords.push_back(call.ops[k]);
            cu.push_back(partial(call.ops[k], Dir::U));
            cv.push_back(partial(call.ops[k], Dir::V));
        }
    }
    // corner[c][k]: corner k of coordinate c.
    std::vector<std::array<ValueId, 4>> corner(coords.size());
    for (size_t c = 0; c < coords.size(); ++c) corners(coords[c], cu[c], cv[c], corner[c].data());

    Inst lookup = call;
    std::string_view callee = call.name;
    std::string ret(callee.substr(0, callee.find('.') + 2)); // "texture.c"
    const char* four = what == DerivCall::Environment ? ".svvvv_p"
                       : what == DerivCall::Shadow    ? ".spppp_p"
                                                      : ".sffffffff_p";
    lookup.name = ret + four;
    lookup.ops = {call.ops[0]};
    std::vector<ValueId> moves_u = {kNoValue}, moves_v = {kNoValue};
    for (int k = 0; k < 4; ++k)
        for (size_t c = 0; c < coords.size(); ++c) {
            lookup.ops.push_back(corner[c][k]);
            moves_u.push_back(cu[c]);
            moves_v.push_back(cv[c]);
        }
    lookup.ops.insert(lookup.ops.end(), call.ops.begin() + params_at, call.ops.end());
    moves_u.resize(lookup.ops.size(), kNoValue);
    moves_v.resize(lookup.ops.size(), kNoValue);
    place_call(b_, lookup);
    if (!needs_.value[call.result]) return;
    // A looked-up value that something differentiates (a bump map): the footprint moves
    // with the point; the corners' own second-order motion is left out.
    ValueId pu = forward_difference(lookup, moves_u, Dir::U);
    ValueId pv = forward_difference(lookup, moves_v, Dir::V);
    set_partials(call.result, pu, pv);
}

} // namespace sljit::passes::derivs
