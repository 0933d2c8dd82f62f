// noise and pnoise in 1-D to 4-D, float and triple results, W lanes per call: the gradient
// noise of runtime/ref/noise.cpp with its operations in the same order, so the exact tier is
// bit-exact. Compiled once per SIMD target.
#include "runtime/ref/hash.h"
#include "runtime/simd/families.h"
#include "runtime/simd/gradient_tables.h"
#include "runtime/simd/lattice.h"
#include "runtime/simd/periodic_lattice.h"

#include <utility>

namespace sljit::rt::HWY_NAMESPACE {
namespace {

// 0.5 / max|raw noise| per dimension. ORDER: must equal kHalfRange of runtime/ref/noise.cpp
// (the bit-exact tests compare against it).
constexpr float kHalfRange[5] = {0.0f, 1.0f, 0.3308f, 0.4824f, 0.3253f};

// The corners of each lane's cell: the hash keys (lattice.h: xorshift16 of the wrapped
// lattice coordinate) below and above, and the fraction inside the cell, per dimension.
template <int D> struct Corners {
    VU lo[D], hi[D];
    VF frac[D];
};

template <int D> HWY_INLINE void load_coords(const float* in, VF (&x)[D], Lattice (&l)[D]) {
#pragma GCC unroll 4
    for (int d = 0; d < D; ++d)
        x[d] = load_arg(in, d);
    lattice_coords<D>(x, l);
}

template <int D> HWY_INLINE Corners<D> plain_corners(const float* in) {
    VF x[D];
    Lattice l[D];
    load_coords<D>(in, x, l);
    Corners<D> c;
#pragma GCC unroll 4
    for (int d = 0; d < D; ++d) {
        c.lo[d] = xorshift16(l[d].cell);
        c.hi[d] = xorshift16(l[d].cell + constant_u32<1>()); // wraps at 2^32, as the reference's does
        c.frac[d] = l[d].frac;
    }
    return c;
}

// The lanes of periodic_cell's vector path that it cannot take, through the int64 scalar code;
// out of line, so the usual path stays small enough to inline.
HWY_NOINLINE void periodic_cell_wide_lanes(VF x, VF p, MF wide, VU& lo, VU& hi) {
    constexpr size_t kMax = HWY_MAX_BYTES / sizeof(float);
    alignas(64) float xs[kMax], ps[kMax];
    alignas(64) uint32_t los[kMax], his[kMax], wides[kMax];
    hn::Store(x, DF(), xs);
    hn::Store(p, DF(), ps);
    hn::Store(lo, DU(), los);
    hn::Store(hi, DU(), his);
    hn::Store(hn::VecFromMask(DU(), to_u32_mask(wide)), DU(), wides);
    for (size_t i = 0; i < lanes(); ++i)
        if (wides[i]) periodic_cell_scalar(xs[i], ps[i], &los[i], &his[i]);
    lo = hn::Load(DU(), los);
    hi = hn::Load(DU(), his);
}

// ref's modulo floor(x) mod floor(p) in int32 lanes, valid while both are below 2^24: the
// float quotient is then within one of the true one, and one correction each way fixes it.
// Lanes beyond that (rare: huge periods or coordinates) go through the int64 scalar code.
HWY_INLINE void periodic_cell(VF x, const Lattice& l, VF p, VU& lo, VU& hi) {
    const DI di;
    VF period = hn::Floor(zero_if_not_finite(p));
    MF periodic = period >= splat(1.0f);
    MF wide =
        hn::And(periodic, hn::Or(period >= splat(0x1p24f), hn::Abs(l.floor) >= splat(0x1p24f)));
    MF fast = hn::AndNot(wide, periodic);
    VF pf = hn::IfThenElse(fast, period, splat(1.0f));
    VF cf = hn::IfThenElseZero(fast, l.floor);
    VI pi = convert_in_range(pf), ci = convert_in_range(cf); // below 2^24 on every lane
    VI q = convert_in_range(hn::Floor(cf / pf));
    VI r = ci - q * pi;
    r = hn::IfThenElse(r < hn::Zero(di), r + pi, r);
    r = hn::IfThenElse(pi > r, r, r - pi);
    VI next = r + hn::Set(di, 1);
    next = hn::IfThenZeroElse(next == pi, next);
    const MU periodic_u = to_u32_mask(periodic);
    lo = hn::IfThenElse(periodic_u, hn::BitCast(DU(), r), l.cell);
    hi = hn::IfThenElse(periodic_u, hn::BitCast(DU(), next), l.cell + splat_u32(1));
    if (!hn::AllFalse(DF(), wide)) periodic_cell_wide_lanes(x, p, wide, lo, hi);
}

template <int D> HWY_INLINE Corners<D> periodic_corners(const float* in) {
    VF x[D];
    Lattice l[D];
    load_coords<D>(in, x, l);
    Corners<D> c;
#pragma GCC unroll 4
    for (int d = 0; d < D; ++d) {
        periodic_cell(x[d], l[d], load_arg(in, D + d), c.lo[d], c.hi[d]);
        c.lo[d] = xorshift16(c.lo[d]);
        c.hi[d] = xorshift16(c.hi[d]);
        c.frac[d] = l[d].frac;
    }
    return c;
}

// x negated (exactly, as -x is) where bit kBit of h is set.
template <int kBit> HWY_INLINE VF flip_sign_by_bit(VF x, VU h) {
    VU at_sign = hn::ShiftLeft<31 - kBit>(h);
    if constexpr (kBit == 0) return flip_sign(x, at_sign); // the shift cleared the rest
    return flip_sign(x, hn::And(at_sign, constant_u32<0x80000000u>()));
}

// Where every bit of kBits is clear in h.
template <uint32_t kBits> HWY_INLINE MF bits_clear(VU h) {
    return to_float_mask(hn::And(h, splat_u32(kBits)) == hn::Zero(DU()));
}

// Bit kBit of h ? yes : no (NEON's cmtst, AVX-512's vptestmd: one instruction).
template <int kBit> HWY_INLINE VF select_on_bit(VU h, VF yes, VF no) {
    return hn::IfThenElse(to_float_mask(hn::TestBit(h, splat_u32(1u << kBit))), yes, no);
}

// g·d for the corner hash h: by table where the target looks a set up in a few permutes
// (gradient_tables.h), else the gradient sets of ref/noise.cpp in branch-free form. Products
// with ±1 and ±2 are exact and zero terms only change the sign of a zero sum, which the final
// 0.5 + … removes, so the sums round exactly as the reference's table form does.
template <int D> HWY_INLINE VF gradient_dot(VU h, const VF (&d)[D]) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
    if constexpr (kTableGradients<D>) return table_gradient_dot<D>(h, d);
#endif
    if constexpr (D == 1) {
        // g = (h >> 8)·2^-23 - 1, uniform on [-1, 1) (both steps exact).
        VF top = hn::ConvertTo(DF(), hn::BitCast(DI(), hn::ShiftRight<8>(h)));
        VF g = top * splat(0x1p-23f) - splat(1.0f);
        return g * d[0];
    } else if constexpr (D == 2) {
        // (±1, ±2) or (±2, ±1): bit 2 doubles the first coordinate instead of the second,
        // bits 0 and 1 negate the first and second term.
        VF a = select_on_bit<2>(h, d[0] + d[0], d[0]);
        VF b = select_on_bit<2>(h, d[1], d[1] + d[1]);
        return flip_sign_by_bit<0>(a, h) + flip_sign_by_bit<1>(b, h);
    } else if constexpr (D == 3) {
        // Perlin 2002: u = h < 8 ? x : y, v = h < 4 ? y : (h == 12 || h == 14 ? x : z), with h
        // its low four bits; bits 0 and 1 negate u and v.
        VF u = select_on_bit<3>(h, d[1], d[0]);
        MF v_is_y = bits_clear<12>(h);
        MF v_is_x = to_float_mask(hn::And(h, splat_u32(13)) == splat_u32(12));
        VF v = hn::IfThenElse(v_is_y, d[1], hn::IfThenElse(v_is_x, d[0], d[2]));
        return flip_sign_by_bit<0>(u, h) + flip_sign_by_bit<1>(v, h);
    } else {
        // The 4-cube's edge midpoints: coordinate (h >> 3) & 3 is zero; the other three, in
        // order, get the signs of bits 0, 1, 2.
        VU zero_at = hn::And(hn::ShiftRight<3>(h), splat_u32(3));
        MF skip0 = to_float_mask(zero_at == hn::Zero(DU()));
        MF skip_to1 = to_float_mask(hn::And(zero_at, splat_u32(2)) == hn::Zero(DU())); // ≤ 1
        MF skip_to2 = to_float_mask(zero_at != splat_u32(3));                          // ≤ 2
        VF a = hn::IfThenElse(skip0, d[1], d[0]);
        VF b = hn::IfThenElse(skip_to1, d[2], d[1]);
        VF c = hn::IfThenElse(skip_to2, d[3], d[2]);
        return (flip_sign_by_bit<0>(a, h) + flip_sign_by_bit<1>(b, h)) + flip_sign_by_bit<2>(c, h);
    }
}

// Perlin's quintic, ((t·t)·t)·(t·(t·6 - 15) + 10); the fast tier fuses the inner Horner.
template <Precision P> HWY_INLINE VF fade(VF t) {
    if constexpr (P == Precision::Fast)
        return ((t * t) * t) *
               hn::MulAdd(t, hn::MulAdd(t, splat(6.0f), splat(-15.0f)), splat(10.0f));
    return ((t * t) * t) * (t * (t * constant<6.0f>() - constant<15.0f>()) + constant<10.0f>());
}

template <Precision P> HWY_INLINE VF lerp(VF t, VF a, VF b) {
    if constexpr (P == Precision::Fast) return hn::MulAdd(t, b - a, a);
    return a + t * (b - a);
}

// value[k] = lerp(w, value[2k], value[2k + 1]) for k = 0, 1, … in order (each write lands
// below the pairs still to be read).
template <Precision P, size_t N, size_t... K>
HWY_INLINE void lerp_pairs(VF w, VF (&value)[N], std::index_sequence<K...>) {
    ((value[K] = lerp<P>(w, value[2 * K], value[2 * K + 1])), ...);
}

// The corner values of each of N chains lerped pairwise along dimension Dim, then Dim + 1,
// … (value[n][0] is chain n's result), a level of every chain before the next level.
// Expanded at compile time, not as a loop: GCC unrolls a loop with this bound only after it
// has decided to keep `value` in memory.
template <int D, int Dim, Precision P, int N>
HWY_INLINE void lerp_levels(const Corners<D>* const (&c)[N], VF (&value)[N][1 << D]) {
    if constexpr (Dim < D) {
        constexpr size_t kPairs = size_t(1) << (D - Dim - 1);
#pragma GCC unroll 4
        for (int n = 0; n < N; ++n)
            lerp_pairs<P>(fade<P>(c[n]->frac[Dim]), value[n], std::make_index_sequence<kPairs>());
        lerp_levels<D, Dim + 1, P, N>(c, value);
    }
}

// The offset of corner k from the point along each dimension: frac, or frac - 1 where bit d
// of k is set, times kOffsetScale<D> (gradient_tables.h).
template <int D> struct Offsets {
    VF below[D], above[D];
};

template <int D> HWY_INLINE VF corner_gradient(const Offsets<D>& o, int k, VU open_hash) {
    VF offset[D];
#pragma GCC unroll 4
    for (int d = 0; d < D; ++d)
        offset[d] = ((k >> d) & 1) ? o.above[d] : o.below[d];
    return gradient_dot<D>(close_hash(open_hash), offset);
}

// N evaluations side by side, chain n on corners *c[n] with seed kSeeds[n] (the components
// of a triple noise, or two points' float noise): every step below is written once per chain in turn, so the
// out-of-order core always has N independent chains to work on where one chain's multiplies
// would leave it waiting. Each chain's operations and their order are those of one
// evaluation, so its bits are too.
// Per chain, the corner hashes share their prefixes (x-level hashes are computed once per
// pair of corners), level by level so that each level's hashes are independent work as
// well. The last level's hashes go straight into their corner's gradient, so at most half
// the hashes are live at a time; then the corner values are lerped along x, y, z, w.
// The loops below are over compile-time counts; they are unrolled so the corner arrays
// live in registers (GCC keeps them in memory otherwise).
template <int D, Precision P, uint32_t... kSeeds, size_t... I>
HWY_INLINE void gradient_noise_chains(const Corners<D>* const (&c)[sizeof...(kSeeds)],
                                      VF (&result)[sizeof...(kSeeds)], std::index_sequence<I...>) {
    constexpr int N = int(sizeof...(kSeeds));
    constexpr int kCorners = 1 << D, kHalf = kCorners / 2;
    Offsets<D> o[N];
#pragma GCC unroll 4
    for (int n = 0; n < N; ++n)
#pragma GCC unroll 4
        for (int d = 0; d < D; ++d) {
            // Exact: the sum of a float with itself, the difference of two floats scaled by 2.
            const VF frac = c[n]->frac[d];
            o[n].below[d] = kOffsetScale<D> == 1.0f ? frac : frac + frac;
            o[n].above[d] = o[n].below[d] - constant<kOffsetScale<D>>();
        }
    VF value[N][kCorners];
    if constexpr (D == 1) {
        ((value[I][0] = corner_gradient<D>(o[I], 0, first_step_open<kSeeds>(c[I]->lo[0]))), ...);
        ((value[I][1] = corner_gradient<D>(o[I], 1, first_step_open<kSeeds>(c[I]->hi[0]))), ...);
    } else {
        VU h[N][kHalf]; // open (lattice.h) hashes of the first D - 1 coordinates
        ((h[I][1] = first_step_open<kSeeds>(c[I]->hi[0])), ...);
        ((h[I][0] = first_step_open<kSeeds>(c[I]->lo[0])), ...);
#pragma GCC unroll 4
        for (int d = 1; d < D - 1; ++d)
#pragma GCC unroll 8
            for (int k = (1 << d) - 1; k >= 0; --k)
#pragma GCC unroll 4
                for (int n = 0; n < N; ++n) {
                    h[n][k | (1 << d)] = next_step_open(h[n][k], c[n]->hi[d]);
                    h[n][k] = next_step_open(h[n][k], c[n]->lo[d]);
                }
#pragma GCC unroll 8
        for (int k = 0; k < kHalf; ++k)
#pragma GCC unroll 4
            for (int n = 0; n < N; ++n) {
                value[n][k] = corner_gradient<D>(o[n], k, next_step_open(h[n][k], c[n]->lo[D - 1]));
                value[n][k + kHalf] =
                    corner_gradient<D>(o[n], k + kHalf, next_step_open(h[n][k], c[n]->hi[D - 1]));
            }
    }
    lerp_levels<D, 0, P, N>(c, value);
#pragma GCC unroll 4
    for (int n = 0; n < N; ++n) {
        VF r = P == Precision::Fast ? hn::MulAdd(splat(kHalfRange[D]), value[n][0], splat(0.5f))
                                    : constant<0.5f>() + constant<kHalfRange[D]>() * value[n][0];
        result[n] = clamp(r, hn::Zero(DF()), constant<1.0f>());
    }
}

// in: D coordinates (then D periods for pnoise); out: 1 or 3 components (seeds 0, 1, 2),
// evaluated as side-by-side chains.
template <int D, Precision P, size_t... S>
HWY_INLINE void store_components(const Corners<D>& c, float* out, std::index_sequence<S...>) {
    const Corners<D>* const corners[] = {(void(S), &c)...};
    VF result[sizeof...(S)];
    gradient_noise_chains<D, P, ref::kNoiseSeeds[S]...>(corners, result, std::index_sequence<S...>());
    (store_result(out, S, result[S]), ...);
}

template <int D, bool Periodic, int Components, Precision P>
void noise_kernel(const float* in, float* out) {
    const Corners<D> c = Periodic ? periodic_corners<D>(in) : plain_corners<D>(in);
    store_components<D, P>(c, out, std::make_index_sequence<Components>());
}

// `noise2.f.pp`, `noise3.f.ppp` (and `pnoise2.f.pppp`, `pnoise3.f.pppppp`): float noise
// (pnoise) of N points, in = P_0 (then its period), P_1, …, out = noise(P_0), noise(P_1), …;
// N chains, so one point's multiplies fill the others' waits. The JIT calls them for
// independent calls (fBm octaves); each chain has one call's bits.
template <Precision P, bool Periodic, size_t... I> void noise_points_kernel(const float* in, float* out) {
    constexpr size_t kArgs = Periodic ? 6 : 3;
    const Corners<3> c[] = {(Periodic ? periodic_corners<3>(in + kArgs * I * lanes())
                                      : plain_corners<3>(in + kArgs * I * lanes()))...};
    const Corners<3>* const corners[] = {&c[I]...};
    VF result[sizeof...(I)];
    gradient_noise_chains<3, P, (void(I), ref::kNoiseSeeds[0])...>(corners, result,
                                                                    std::index_sequence<I...>());
    (store_result(out, I, result[I]), ...);
}

template <int D, bool Periodic> void add_forms(TargetTable& t, const char* name, const char* args) {
    add_named(t, name, args, 'f', &noise_kernel<D, Periodic, 1, Precision::Exact>,
              &noise_kernel<D, Periodic, 1, Precision::Fast>);
    add_named(t, name, args, 'c', &noise_kernel<D, Periodic, 3, Precision::Exact>,
              &noise_kernel<D, Periodic, 3, Precision::Fast>);
}

} // namespace

void add_noise_kernels(TargetTable& t) {
    add_forms<1, false>(t, "noise", "f");
    add_forms<2, false>(t, "noise", "ff");
    add_forms<3, false>(t, "noise", "p");
    add_forms<4, false>(t, "noise", "pf");
    add_forms<1, true>(t, "pnoise", "ff");
    add_forms<2, true>(t, "pnoise", "ffff");
    add_forms<3, true>(t, "pnoise", "pp");
    add_forms<4, true>(t, "pnoise", "pfpf");
    add_named(t, "noise2", "pp", 'f', &noise_points_kernel<Precision::Exact, false, 0, 1>,
              &noise_points_kernel<Precision::Fast, false, 0, 1>);
    add_named(t, "noise3", "ppp", 'f', &noise_points_kernel<Precision::Exact, false, 0, 1, 2>,
              &noise_points_kernel<Precision::Fast, false, 0, 1, 2>);
    add_named(t, "pnoise2", "pppp", 'f', &noise_points_kernel<Precision::Exact, true, 0, 1>,
              &noise_points_kernel<Precision::Fast, true, 0, 1>);
    add_named(t, "pnoise3", "pppppp", 'f', &noise_points_kernel<Precision::Exact, true, 0, 1, 2>,
              &noise_points_kernel<Precision::Fast, true, 0, 1, 2>);
}

} // namespace sljit::rt::HWY_NAMESPACE
