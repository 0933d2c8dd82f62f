// transform (4×4 with the perspective divide), vtransform (upper 3×3) and ntransform (the
// cofactors of the upper 3×3) of a triple by a per-lane matrix, in runtime/ref/transform.cpp's
// operation order (bit-exact); the fast tier fuses the dot products and divides once.
// Compiled once per SIMD target.
#include "runtime/simd/families.h"

namespace sljit::rt::HWY_NAMESPACE {
namespace {

// The sixteen elements, m[row][column] from component row·4 + column of the block.
struct Matrix {
    VF m[4][4];
};

Matrix load_matrix(const float* in) {
    Matrix a;
#pragma GCC unroll 4
    for (int r = 0; r < 4; ++r)
#pragma GCC unroll 4
        for (int c = 0; c < 4; ++c)
            a.m[r][c] = load_arg(in, size_t(r * 4 + c));
    return a;
}

// ((x·a + y·b) + z·c), plus `d` when given: a column of the row-vector product.
template <Precision P> VF dot3(VF x, VF y, VF z, VF a, VF b, VF c) {
    if constexpr (P == Precision::Fast) return hn::MulAdd(z, c, hn::MulAdd(y, b, x * a));
    return (x * a + y * b) + z * c;
}

// in: matrix, point. (x, y, z, 1)·M, divided by w unless w is 0.
template <Precision P> void transform_point_kernel(const float* in, float* out) {
    const Matrix a = load_matrix(in);
    const VF x = load_arg(in, 16), y = load_arg(in, 17), z = load_arg(in, 18);
    VF col[4];
    for (int k = 0; k < 4; ++k)
        col[k] = dot3<P>(x, y, z, a.m[0][k], a.m[1][k], a.m[2][k]) + a.m[3][k];
    const MF at_infinity = col[3] == hn::Zero(DF());
    const VF w = hn::IfThenElse(at_infinity, splat(1.0f), col[3]);
    if constexpr (P == Precision::Fast) {
        const VF inv = splat(1.0f) / w;
        for (int k = 0; k < 3; ++k)
            store_result(out, size_t(k), hn::IfThenElse(at_infinity, col[k], col[k] * inv));
    } else {
        for (int k = 0; k < 3; ++k)
            store_result(out, size_t(k), hn::IfThenElse(at_infinity, col[k], col[k] / w));
    }
}

// in: matrix, vector. v·(upper 3×3).
template <Precision P> void transform_vector_kernel(const float* in, float* out) {
    const Matrix a = load_matrix(in);
    const VF x = load_arg(in, 16), y = load_arg(in, 17), z = load_arg(in, 18);
    for (int k = 0; k < 3; ++k)
        store_result(out, size_t(k), dot3<P>(x, y, z, a.m[0][k], a.m[1][k], a.m[2][k]));
}

// Cofactor (i, j) of the upper 3×3: the signed 2×2 minor of the other rows and columns.
VF cofactor3(const Matrix& a, int i, int j) {
    const int r0 = i == 0 ? 1 : 0, r1 = i == 2 ? 1 : 2;
    const int c0 = j == 0 ? 1 : 0, c1 = j == 2 ? 1 : 2;
    VF minor = a.m[r0][c0] * a.m[r1][c1] - a.m[r0][c1] * a.m[r1][c0];
    return ((i + j) & 1) ? hn::Neg(minor) : minor;
}

// in: matrix, normal. n·C, C the cofactor matrix of the upper 3×3.
template <Precision P> void transform_normal_kernel(const float* in, float* out) {
    const Matrix a = load_matrix(in);
    const VF x = load_arg(in, 16), y = load_arg(in, 17), z = load_arg(in, 18);
    for (int k = 0; k < 3; ++k)
        store_result(out, size_t(k),
                     dot3<P>(x, y, z, cofactor3(a, 0, k), cofactor3(a, 1, k), cofactor3(a, 2, k)));
}

} // namespace

void add_transform_kernels(TargetTable& t) {
    add_named(t, "transform", "mp", 'p', &transform_point_kernel<Precision::Exact>,
              &transform_point_kernel<Precision::Fast>);
    add_named(t, "vtransform", "mv", 'v', &transform_vector_kernel<Precision::Exact>,
              &transform_vector_kernel<Precision::Fast>);
    add_named(t, "ntransform", "mn", 'n', &transform_normal_kernel<Precision::Exact>,
              &transform_normal_kernel<Precision::Fast>);
}

} // namespace sljit::rt::HWY_NAMESPACE
