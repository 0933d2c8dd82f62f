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

// Σ M[Row][j]·k[j] over the nonzero entries from column J on, in order (so an infinite knot
// never meets a zero coefficient); Started: `sum` already holds a term (the first term starts
// the sum, as in ref, rather than being added to 0, which would turn a -0 into +0). Expanded
// at compile time: GCC does not unroll the equivalent loop over a constexpr row.
template <int B, int Row, Precision P, int J = 0, bool Started = false>
HWY_INLINE VF row_sum(const VF (&k)[4], VF sum) {
    if constexpr (J == 4) {
        return sum;
    } else {
        constexpr Basis b = kBases[B];
        constexpr int m = b.m[Row][J];
        if constexpr (m == 0) {
            return row_sum<B, Row, P, J + 1, Started>(k, sum);
        } else if constexpr (P == Precision::Fast) {
            VF next = hn::MulAdd(splat(float(m) / float(b.divisor)), k[J], sum);
            return row_sum<B, Row, P, J + 1, true>(k, next);
        } else {
            VF term = splat(float(m)) * k[J];
            if constexpr (Started) return row_sum<B, Row, P, J + 1, true>(k, sum + term);
            return row_sum<B, Row, P, J + 1, true>(k, term);
        }
    }
}

// Row `Row` of M times the four knots, divided unless the divisor is 1 (the fast tier folds
// the divisor into the entries); an all-zero row is 0. A power-of-two divisor is applied as a
// multiply by its reciprocal: both round the same exact quotient, so the result is
// bit-identical, and a multiply is several times cheaper than a divide.
template <int B, int Row, Precision P> HWY_INLINE VF coefficient(const VF (&k)[4]) {
    constexpr Basis b = kBases[B];
    VF sum = row_sum<B, Row, P>(k, hn::Zero(DF()));
    if constexpr (P == Precision::Exact && b.divisor != 1) {
        if constexpr ((b.divisor & (b.divisor - 1)) == 0)
            return sum * splat(1.0f / float(b.divisor));
        return sum / splat(float(b.divisor));
    }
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
    VI seg = hn::Min(convert_in_range(hn::Floor(x)), hn::Set(di, nsegs - 1)); // x in [0, nsegs]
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
    // The lanes of each segment past the first, compared once for every knot and component;
    // the selection is unrolled over the segments a kernel can select (each a uniform,
    // predicted branch), so no loop over the segments runs per knot.
    MF in_segment[kMaxSelectSegments];
#pragma GCC unroll 8
    for (int s = 1; s < kMaxSelectSegments; ++s)
        in_segment[s] = hn::RebindMask(DF(), seg == hn::Set(di, s));
#pragma GCC unroll 3
    for (int c = 0; c < Comps; ++c) {
        VF k[4];
#pragma GCC unroll 4
        for (int j = 0; j < 4; ++j) {
            if (select) {
                k[j] = knot_row(j, c);
#pragma GCC unroll 8
                for (int s = 1; s < kMaxSelectSegments; ++s)
                    if (s < nsegs) k[j] = hn::IfThenElse(in_segment[s], knot_row(s * b.step + j, c), k[j]);
            } else {
                VI index =
                    ((first + hn::Set(di, j)) * hn::Set(di, Comps) + hn::Set(di, c)) * w + lane;
                k[j] = hn::GatherIndex(DF(), knots, index);
            }
        }
        VF c0 = coefficient<B, 0, P>(k), c1 = coefficient<B, 1, P>(k);
        VF c2 = coefficient<B, 2, P>(k), c3 = coefficient<B, 3, P>(k);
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
