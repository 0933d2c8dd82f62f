// The gradient sets of runtime/ref/noise.cpp as lane tables, for targets whose permutes index
// a set in few instructions: AVX-512 (vpermps: 16 entries, vpermt2ps: 32) for 2-D, 3-D and
// 4-D, AVX2 (vpermps: 8 entries) for 2-D and, as two halves and a blend, 3-D. g·d is then the reference's own sum, in its order: the
// first product, then one fused multiply-add per further coordinate. Each product is exact
// (g is 0, ±1 or ±2), so a fused multiply-add rounds exactly as the reference's add of that
// product does: the bits are the reference's, signs of zero included, in fewer instructions
// than selecting and negating coordinates by hash bits. Per-target sources only.
#pragma once

#include "runtime/simd/vec.h"

namespace sljit::rt::HWY_NAMESPACE {

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
template <int D> inline constexpr bool kTableGradients = D >= 2;
#elif HWY_ARCH_X86 && HWY_TARGET == HWY_AVX2
template <int D> inline constexpr bool kTableGradients = D == 2 || D == 3;
#else
template <int D> inline constexpr bool kTableGradients = false;
#endif

// Component d of every entry, entry-major per component, from the rules ref/noise.cpp
// documents; a set smaller than a table repeats (2-D's eight entries fill sixteen lanes).
struct GradientTables {
    alignas(64) float g2[2][16];
    alignas(64) float g3[3][16];
    alignas(64) float g4[4][32];
};

constexpr GradientTables make_gradient_tables() {
    GradientTables t{};
    for (int i = 0; i < 16; ++i) {
        // 2-D: (±1, ±2), or (±2, ±1) with bit 2; bits 0 and 1 negate the components.
        const int h = i & 7;
        const float a = (h & 4) ? 2.0f : 1.0f, b = (h & 4) ? 1.0f : 2.0f;
        t.g2[0][i] = (h & 1) ? -a : a;
        t.g2[1][i] = (h & 2) ? -b : b;
        // 3-D (Perlin 2002): u = h < 8 ? x : y, v = h < 4 ? y : (h == 12 || h == 14 ? x : z),
        // bit 0 negates u, bit 1 negates v; the third coordinate is 0.
        const int u = i < 8 ? 0 : 1, v = i < 4 ? 1 : (i == 12 || i == 14 ? 0 : 2);
        t.g3[u][i] = (i & 1) ? -1.0f : 1.0f;
        t.g3[v][i] = (i & 2) ? -1.0f : 1.0f;
    }
    for (int i = 0; i < 32; ++i) {
        // 4-D: coordinate i >> 3 is 0, the other three get the signs of bits 0, 1, 2 in order.
        for (int d = 0, bit = 0; d < 4; ++d)
            t.g4[d][i] = d == (i >> 3) ? 0.0f : (((i >> bit++) & 1) ? -1.0f : 1.0f);
    }
    return t;
}

inline constexpr GradientTables kGradientTables = make_gradient_tables();

// Entry h mod kEntries of a table of 16 (or 32) floats whose first kEntries are distinct and
// repeat after.
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
// vpermps reads the low four bits of each index, vpermt2ps the low five.
template <int kEntries> HWY_INLINE VF table_lookup(const float* table, VU h) {
    if constexpr (kEntries <= 16) return VF{_mm512_permutexvar_ps(h.raw, hn::Load(DF(), table).raw)};
    return VF{_mm512_permutex2var_ps(hn::Load(DF(), table).raw, h.raw, hn::Load(DF(), table + 16).raw)};
}
#elif HWY_ARCH_X86 && HWY_TARGET == HWY_AVX2
// vpermps reads the low three bits of each index; 16 entries take one permute per half and
// a blend on bit 3 (vblendvps reads only the sign bit).
template <int kEntries> HWY_INLINE VF table_lookup(const float* table, VU h) {
    const __m256 low = _mm256_permutevar8x32_ps(hn::Load(DF(), table).raw, h.raw);
    if constexpr (kEntries <= 8) return VF{low};
    const __m256 high = _mm256_permutevar8x32_ps(hn::Load(DF(), table + 8).raw, h.raw);
    return VF{_mm256_blendv_ps(low, high, _mm256_castsi256_ps(_mm256_slli_epi32(h.raw, 28)))};
}
#endif

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
// g·d for the corner hash h: ((g0·d0 + g1·d1) + g2·d2) + g3·d3 as ref::gradient_dot sums it.
template <int kEntries, int D, size_t N>
HWY_INLINE VF table_gradient_dot(const float (&table)[D][N], VU h, const VF (&d)[D]) {
    VF sum = table_lookup<kEntries>(table[0], h) * d[0];
#pragma GCC unroll 4
    for (int k = 1; k < D; ++k)
        sum = hn::MulAdd(table_lookup<kEntries>(table[k], h), d[k], sum);
    return sum;
}

template <int D> HWY_INLINE VF table_gradient_dot(VU h, const VF (&d)[D]) {
    if constexpr (D == 2) return table_gradient_dot<8>(kGradientTables.g2, h, d);
    else if constexpr (D == 3) return table_gradient_dot<16>(kGradientTables.g3, h, d);
    else return table_gradient_dot<32>(kGradientTables.g4, h, d);
}
#endif

} // namespace sljit::rt::HWY_NAMESPACE
