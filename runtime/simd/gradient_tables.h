// The gradient sets of runtime/ref/noise.cpp as lane tables, for targets that look a set up
// in few instructions: AVX-512 by vpermps (16 entries) and vpermt2ps (32) for 2-D, 3-D and
// 4-D; AVX2 by vpermps (8 entries) for 2-D and by vpshufb (16 bytes) for 3-D. g·d is then the
// reference's own sum, in its order: the first product, then one fused multiply-add per
// further coordinate. Each product is exact (g is 0, ±1 or ±2), so a fused multiply-add
// rounds exactly as the reference's add of that product does: the bits are the reference's,
// signs of zero included, in fewer instructions than selecting and negating coordinates by
// hash bits. Per-target sources only.
#pragma once

#include "runtime/simd/vec.h"

namespace sljit::rt::HWY_NAMESPACE {

// What the caller multiplies the offsets handed to gradient_dot by: 2 where the gradients
// are read as halves (AVX2's 3-D byte tables, below), else 1.
#if HWY_ARCH_X86 && HWY_TARGET == HWY_AVX2
template <int D> inline constexpr float kOffsetScale = D == 3 ? 2.0f : 1.0f;
#else
template <int D> inline constexpr float kOffsetScale = 1.0f;
#endif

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
// vpermps reads the low three bits of each index (3-D's sixteen entries: by byte, below).
template <int kEntries> HWY_INLINE VF table_lookup(const float* table, VU h) {
    static_assert(kEntries <= 8);
    return VF{_mm256_permutevar8x32_ps(hn::Load(DF(), table).raw, h.raw)};
}

// 3-D's sixteen entries by vpshufb, which looks a byte up in a 16-byte table per 128-bit
// half in one instruction, where sixteen floats take two vpermps and a blend. Each component
// is read as a float whose low three bytes are zero, its top byte from the table: 0x3F for
// +0.5, 0xBF for -0.5, 0 for 0. The offsets come doubled (kOffsetScale), and 0.5·(2·d) is
// d exactly, so every product, and so every sum, is the reference's.
struct ByteGradientTables {
    alignas(32) uint8_t g3[3][32]; // entry i in bytes i and 16 + i (both halves)
};

constexpr ByteGradientTables make_byte_gradient_tables() {
    ByteGradientTables t{};
    for (int d = 0; d < 3; ++d)
        for (int i = 0; i < 32; ++i) {
            const float g = kGradientTables.g3[d][i & 15];
            t.g3[d][i] = g > 0 ? 0x3F : (g < 0 ? 0xBF : 0x00);
        }
    return t;
}

inline constexpr ByteGradientTables kByteGradientTables = make_byte_gradient_tables();

// g·d for the corner hash h, the offsets d doubled: h's low four bits index byte 3 of each
// lane, bytes 0 to 2 take index 0x80, which reads as 0.
HWY_INLINE VF byte_table_gradient_dot(VU h, const VF (&d)[3]) {
    const VU index =
        hn::Or(hn::ShiftLeft<24>(hn::And(h, constant_u32<15>())), constant_u32<0x00808080u>());
    VF g[3];
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) {
        const __m256i table =
            _mm256_load_si256(reinterpret_cast<const __m256i*>(kByteGradientTables.g3[k]));
        g[k] = VF{_mm256_castsi256_ps(_mm256_shuffle_epi8(table, index.raw))};
    }
    return hn::MulAdd(g[2], d[2], hn::MulAdd(g[1], d[1], g[0] * d[0]));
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
#if HWY_TARGET == HWY_AVX2
    else if constexpr (D == 3) return byte_table_gradient_dot(h, d);
#else
    else if constexpr (D == 3) return table_gradient_dot<16>(kGradientTables.g3, h, d);
#endif
    else return table_gradient_dot<32>(kGradientTables.g4, h, d);
}
#endif

} // namespace sljit::rt::HWY_NAMESPACE
