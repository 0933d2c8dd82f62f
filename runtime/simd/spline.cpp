// spline() for the five bases of SPEC.md, float and triple knots, W lanes per call: each lane
// gathers the four knots of its segment; the exact tier repeats runtime/ref/spline.cpp's
// operations in order (bit-exact), the fast tier pre-divides the basis and fuses Horner's
// steps. Compiled once per SIMD target.
#include "runtime/simd/families.h"

namespace sljit::rt::HWY_NAMESPACE {
namespace {

// ORDER: ref::SplineBasis. SPEC.md's integer rows, divisor and step (runtime/ref/spline.cpp
// holds the same table; the bit-exact tests compare against it).
struct Basis {
    int m[4][4];
    int divisor;
    int step;
};
constexpr Basis kBases[kSplineBases] = {
    {{{-1, 3, -3, 1}, {2, -5, 4, -1}, {-1, 0, 1, 0}, {0, 2, 0, 0}}, 2, 1}, // catmull-rom
    {{{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}}, 1, 3},  // bezier
    {{{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}}, 6, 1},  // bspline
    {{{2, 1, -2, 1}, {-3, -2, 3, -1}, {0, 1, 0, 0}, {1, 0, 0, 0}}, 1, 2},  // hermite
    {{{0, 0, 0, 0}, {0, 0, 0, 0}, {0, -1, 1, 0}, {0, 1, 0, 0}}, 1, 1},     // linear
};

// Up to this many segments the kernel selects knots instead of gathering them.
constexpr int kMaxSelectSegments = 8;

// Row `row` of M times the four knots: nonzero entries only, in order (so an infinite knot
// never meets a zero coefficient), divided unless the divisor is 1; an all-zero row is 0.
template <int B, Precision P> VF coefficient(int row, const VF (&k)[4]) {
    constexpr Basis b = kBases[B];
    VF sum = hn::Zero(DF());
    bool any = false;
    for (int j = 0; j < 4; ++j) {
        const int m = b.m[row][j];
        if (m == 0) continue;
        if constexpr (P == Precision::Fast) {
            sum = hn::MulAdd(splat(float(m) / float(b.divisor)), k[j], sum);
        } else {
            VF term = splat(float(m)) * k[j];
            sum = any ? sum + term : term;
        }
        any = true;
    }
    if constexpr (P == Precision::Exact)
        if (b.divisor != 1) return sum / splat(float(b.divisor));
    return sum;
}

// in: the value, then `count` knots of `Comps` components each (ABI.md "spline").
template <int B, int Comps, Precision P>
void spline_kernel(const float* in, float* out, uint32_t count) {
    constexpr Basis b = kBases[B];
    if (count < 4) {
        for (int c = 0; c < Comps; ++c)
            store_result(out, size_t(c), hn::Zero(DF()));
        return;
    }
    const DI di;
    const int nsegs = int((count - 4) / uint32_t(b.step) + 1);
    VF x = clamp(load_arg(in, 0), hn::Zero(DF()), splat(1.0f)) * splat(float(nsegs));
    VI seg = hn::Min(hn::ConvertTo(di, hn::Floor(x)), hn::Set(di, nsegs - 1));
    VF t = x - hn::ConvertTo(DF(), seg);
    // Knot j of component c of lane i sits at ((seg·step + j)·Comps + c)·W + i past the value.
    // With few segments, loading every segment's knots and selecting by seg beats gathers
    // (AVX2's gather costs about a load per lane); both read the same values.
    const float* knots = in + lanes();
    auto knot_row = [&](int knot, int c) { return load_arg(knots, size_t(knot * Comps + c)); };
    const bool select = nsegs <= kMaxSelectSegments;
    const VI w = hn::Set(di, int(lanes()));
    const VI lane = hn::Iota(di, 0);
    const VI first = seg * hn::Set(di, b.step);
#pragma GCC unroll 3
    for (int c = 0; c < Comps; ++c) {
        VF k[4];
#pragma GCC unroll 4
        for (int j = 0; j < 4; ++j) {
            if (select) {
                k[j] = knot_row(j, c);
                for (int s = 1; s < nsegs; ++s)
                    k[j] = hn::IfThenElse(hn::RebindMask(DF(), seg == hn::Set(di, s)),
                                          knot_row(s * b.step + j, c), k[j]);
            } else {
                VI index =
                    ((first + hn::Set(di, j)) * hn::Set(di, Comps) + hn::Set(di, c)) * w + lane;
                k[j] = hn::GatherIndex(DF(), knots, index);
            }
        }
        VF c0 = coefficient<B, P>(0, k), c1 = coefficient<B, P>(1, k);
        VF c2 = coefficient<B, P>(2, k), c3 = coefficient<B, P>(3, k);
        VF r = P == Precision::Fast ? hn::MulAdd(hn::MulAdd(hn::MulAdd(c0, t, c1), t, c2), t, c3)
                                    : ((c0 * t + c1) * t + c2) * t + c3;
        store_result(out, size_t(c), r);
    }
}

template <int B> void add_basis(TargetTable& t) {
    t.spline[B][0][0] = &spline_kernel<B, 1, Precision::Exact>;
    t.spline[B][0][1] = &spline_kernel<B, 1, Precision::Fast>;
    t.spline[B][1][0] = &spline_kernel<B, 3, Precision::Exact>;
    t.spline[B][1][1] = &spline_kernel<B, 3, Precision::Fast>;
}

} // namespace

void add_spline_kernels(TargetTable& t) {
    add_basis<0>(t);
    add_basis<1>(t);
    add_basis<2>(t);
    add_basis<3>(t);
    add_basis<4>(t);
}

} // namespace sljit::rt::HWY_NAMESPACE
