// Matrices and transforms: inverse round trips, the singular-matrix policy, perspective
// divide, normals under non-uniform and singular transforms, and the RI matrix builders.
#include "runtime/ref/transform.h"

#include "runtime/ref/math.h"
#include "runtime/ref/test_util.h"

namespace sljit::ref {
namespace {

using test::expect_near_vec;
using test::finite_vec;
using test::kLooseTol;
using test::kTightTol;
using test::make_rng;

template <typename T> class RefTransform : public ::testing::Test {};
TYPED_TEST_SUITE(RefTransform, test::FloatTypes);

constexpr double kPi = 3.14159265358979323846;

template <typename T> Mat4<T> from_rows(std::initializer_list<std::initializer_list<double>> rows) {
    Mat4<T> m = zero_matrix<T>();
    int r = 0;
    for (auto row : rows) {
        int c = 0;
        for (double v : row)
            m.m[r][c++] = T(v);
        ++r;
    }
    return m;
}

template <typename T> void expect_near_mat(const Mat4<T>& a, const Mat4<T>& b, T tol) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(a.m[r][c], b.m[r][c], tol) << r << ", " << c;
}

template <typename T> bool finite_mat(const Mat4<T>& m) {
    for (auto& row : m.m)
        for (T v : row)
            if (!std::isfinite(v)) return false;
    return true;
}

// A well-conditioned random affine-or-projective matrix: rotation · non-uniform scale ·
// translation, plus a small perspective column.
template <typename T> Mat4<T> random_matrix(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1);
    Vec3<T> axis{T(u(rng)), T(u(rng)), T(u(rng)) + T(1.5)};
    Mat4<T> m = rotation_matrix(T(u(rng) * 3), axis);
    m = multiply(m, scale_matrix(Vec3<T>{T(1.5 + u(rng)), T(1.5 + u(rng)), T(1.5 + u(rng))}));
    m = multiply(m, translation_matrix(Vec3<T>{T(u(rng) * 5), T(u(rng) * 5), T(u(rng) * 5)}));
    m.m[0][3] = T(u(rng) * 0.1);
    m.m[2][3] = T(u(rng) * 0.1);
    return m;
}

TYPED_TEST(RefTransform, MultiplyTransposeDeterminant) {
    using T = TypeParam;
    Mat4<T> a = from_rows<T>({{1, 2, 3, 4}, {5, 6, 7, 8}, {2, 0, 1, 3}, {1, 1, 0, 2}});
    EXPECT_EQ(multiply(a, identity_matrix<T>()), a);
    EXPECT_EQ(multiply(identity_matrix<T>(), a), a);
    EXPECT_EQ(transpose(transpose(a)), a);
    EXPECT_EQ(transpose(a).m[0][1], a.m[1][0]);
    Mat4<T> b = from_rows<T>({{0, 1, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, 1, 0}});
    EXPECT_EQ(multiply(a, b).m[0][0], T(2)); // column 0 of b picks a's column 1
    EXPECT_EQ(determinant(b), T(1));         // two swaps
    EXPECT_EQ(determinant(from_rows<T>({{2, 0, 0, 0}, {0, 3, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, 4}})),
              T(-24));
    EXPECT_EQ(determinant(from_rows<T>({{1, 5, 7, 9}, {0, 2, 6, 8}, {0, 0, 3, 4}, {0, 0, 0, 5}})),
              T(30));
    EXPECT_EQ(determinant(a), T(-40)); // checked with exact rational arithmetic
    EXPECT_EQ(determinant(transpose(a)), determinant(a));
}

// M·M⁻¹ ≈ I for well-conditioned matrices (condition numbers ≲ 30 here, so ~1000 ulps).
TYPED_TEST(RefTransform, InverseRoundTrip) {
    using T = TypeParam;
    auto rng = make_rng();
    for (int i = 0; i < 200; ++i) {
        Mat4<T> m = random_matrix<T>(rng);
        Mat4<T> inv = inverse(m);
        expect_near_mat(multiply(m, inv), identity_matrix<T>(), kLooseTol<T>);
        expect_near_mat(multiply(inv, m), identity_matrix<T>(), kLooseTol<T>);
        Vec3<T> p{T(0.3), T(-1.2), T(2.5)};
        expect_near_vec(transform_point(inv, transform_point(m, p)), p, T(4) * kLooseTol<T>);
    }
    EXPECT_EQ(inverse(identity_matrix<T>()), identity_matrix<T>());
    EXPECT_EQ(inverse(scale_matrix(Vec3<T>{T(2), T(4), T(0.5)})),
              scale_matrix(Vec3<T>{T(0.5), T(0.25), T(2)}));
}

// Singular policy: the zero matrix, finite, whatever made it singular.
TYPED_TEST(RefTransform, SingularMatricesGiveZeroNotNaN) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    const Mat4<T> singular[] = {
        zero_matrix<T>(), scale_matrix(Vec3<T>{T(1), T(0), T(1)}),
        from_rows<T>({{1, 2, 3, 4}, {2, 4, 6, 8}, {0, 1, 0, 1}, {1, 0, 1, 0}}), // dependent rows
    };
    for (const Mat4<T>& m : singular) {
        EXPECT_EQ(determinant(m), T(0));
        EXPECT_EQ(inverse(m), zero_matrix<T>());
    }
    // Diagonals of 1e-30 and 1e30: invertible in double; in float the determinant underflows
    // to 0 or overflows to inf, and the policy gives the zero matrix. Finite either way.
    const Mat4<T> extreme[] = {
        scale_matrix(Vec3<T>{T(1e-30), T(1e-30), T(1e-30)}),
        from_rows<T>({{1e30, 0, 0, 0}, {0, 1e30, 0, 0}, {0, 0, 1e30, 0}, {0, 0, 0, 1e30}}),
    };
    for (const Mat4<T>& m : extreme) {
        Mat4<T> inv = inverse(m);
        EXPECT_TRUE(finite_mat(inv));
        if (std::is_same_v<T, float>) {
            EXPECT_EQ(inv, zero_matrix<T>());
        } else {
            EXPECT_NEAR(inv.m[0][0] * m.m[0][0], T(1), kTightTol<T>);
        }
    }
    Mat4<T> bad = identity_matrix<T>();
    bad.m[1][2] = L::quiet_NaN();
    EXPECT_EQ(inverse(bad), zero_matrix<T>());
    bad.m[1][2] = L::infinity();
    EXPECT_EQ(inverse(bad), zero_matrix<T>());
    // Transforms by singular matrices stay finite too.
    Mat4<T> flat = scale_matrix(Vec3<T>{T(1), T(1), T(0)});
    Vec3<T> n = transform_normal(flat, Vec3<T>{T(0.3), T(0.4), T(0.5)});
    EXPECT_TRUE(finite_vec(n));
    EXPECT_TRUE(finite_vec(transform_point(zero_matrix<T>(), Vec3<T>{T(1), T(2), T(3)})));
}

TYPED_TEST(RefTransform, PointsVectorsAndPerspectiveDivide) {
    using T = TypeParam;
    Mat4<T> t = translation_matrix(Vec3<T>{T(1), T(2), T(3)});
    EXPECT_EQ(transform_point(t, Vec3<T>{T(1), T(1), T(1)}), (Vec3<T>{T(2), T(3), T(4)}));
    EXPECT_EQ(transform_vector(t, Vec3<T>{T(1), T(1), T(1)}), (Vec3<T>{T(1), T(1), T(1)}));
    // A perspective matrix: w = z, so (x, y, z) → (x/z, y/z, 1).
    Mat4<T> persp = from_rows<T>({{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 1}, {0, 0, 0, 0}});
    EXPECT_EQ(transform_point(persp, Vec3<T>{T(2), T(4), T(2)}), (Vec3<T>{T(1), T(2), T(1)}));
    // w == 0: the undivided coordinates, not a division by zero.
    EXPECT_EQ(transform_point(persp, Vec3<T>{T(2), T(4), T(0)}), (Vec3<T>{T(2), T(4), T(0)}));
}

// Normals stay perpendicular to transformed tangents under non-uniform scale (where vtransform
// of the normal would not), and under a singular flattening.
TYPED_TEST(RefTransform, NormalsStayPerpendicular) {
    using T = TypeParam;
    auto rng = make_rng();
    std::uniform_real_distribution<double> u(-1, 1);
    const Mat4<T> ms[] = {
        multiply(rotation_matrix(T(0.7), Vec3<T>{T(1), T(2), T(3)}),
                 scale_matrix(Vec3<T>{T(2), T(0.5), T(3)})),
        scale_matrix(Vec3<T>{T(1), T(1), T(0)}),
        scale_matrix(Vec3<T>{T(-1), T(2), T(1)}),
        random_matrix<T>(rng),
    };
    for (const Mat4<T>& m : ms)
        for (int i = 0; i < 100; ++i) {
            Vec3<T> a{T(u(rng)), T(u(rng)), T(u(rng))}, b{T(u(rng)), T(u(rng)), T(u(rng))};
            Vec3<T> n = cross(a, b); // perpendicular to both tangents
            Vec3<T> nt = transform_normal(m, n);
            Vec3<T> ta = transform_vector(m, a), tb = transform_vector(m, b);
            EXPECT_NEAR(dot(nt, ta), T(0), T(64) * kTightTol<T>);
            EXPECT_NEAR(dot(nt, tb), T(0), T(64) * kTightTol<T>);
            // And it is the cross product of the transformed tangents.
            expect_near_vec(nt, cross(ta, tb), T(64) * kTightTol<T>);
        }
    // Non-uniform scale by (2, 1, 1) of the normal (1, 1, 0) gives direction (1, 2, 0).
    Vec3<T> n =
        transform_normal(scale_matrix(Vec3<T>{T(2), T(1), T(1)}), Vec3<T>{T(1), T(1), T(0)});
    expect_near_vec(normalize(n), normalize(Vec3<T>{T(1), T(2), T(0)}), kTightTol<T>);
}

TYPED_TEST(RefTransform, BuildersFollowRenderManConventions) {
    using T = TypeParam;
    // The rotation matrix agrees with the point rotate of math.h, SPEC.md's example included.
    Vec3<T> z{T(0), T(0), T(1)}, o{T(0), T(0), T(0)};
    expect_near_vec(transform_point(rotation_matrix(T(kPi / 2), z), Vec3<T>{T(1), T(0), T(0)}),
                    Vec3<T>{T(0), T(1), T(0)}, kTightTol<T>);
    auto rng = make_rng();
    std::uniform_real_distribution<double> u(-2, 2);
    for (int i = 0; i < 100; ++i) {
        Vec3<T> axis{T(u(rng)), T(u(rng)), T(u(rng))}, q{T(u(rng)), T(u(rng)), T(u(rng))};
        T angle = T(u(rng) * 2);
        expect_near_vec(transform_point(rotation_matrix(angle, axis), q), rotate(q, angle, o, axis),
                        T(16) * kTightTol<T>);
    }
    EXPECT_EQ(rotation_matrix(T(1), o), identity_matrix<T>());
    // translate(m, t) = T·m: the translation applies first, in the space m maps from.
    Mat4<T> s2 = scale_matrix(Vec3<T>{T(2), T(2), T(2)});
    Vec3<T> p{T(1), T(0), T(0)};
    EXPECT_EQ(transform_point(translate(s2, Vec3<T>{T(1), T(2), T(3)}), p),
              (Vec3<T>{T(4), T(4), T(6)}));
    EXPECT_EQ(
        transform_point(
            scale(translation_matrix(Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(3), T(1), T(1)}), p),
        (Vec3<T>{T(4), T(0), T(0)}));
    expect_near_vec(
        transform_point(rotate(translation_matrix(Vec3<T>{T(0), T(0), T(5)}), T(kPi / 2), z), p),
        Vec3<T>{T(0), T(1), T(5)}, kTightTol<T>);
    EXPECT_EQ(translate(identity_matrix<T>(), Vec3<T>{T(1), T(2), T(3)}),
              translation_matrix(Vec3<T>{T(1), T(2), T(3)}));
}

} // namespace
} // namespace sljit::ref

namespace sljit::ref {
namespace {

// An object-to-world and a world-to-camera matrix, as a scene has them: rotations,
// non-uniform scales and translations, affine (no perspective column).
template <typename T> Mat4<T> random_affine(std::mt19937& rng) {
    Mat4<T> m = random_matrix<T>(rng);
    m.m[0][3] = m.m[1][3] = m.m[2][3] = T(0);
    m.m[3][3] = T(1);
    return m;
}

// object → world → camera and back: points, vectors and normals return to where they started
// (the conditioning of these matrices is below ~30, hence kLooseTol), and the two-step
// transform equals the one by the product matrix, the order mmul documents.
TYPED_TEST(RefTransform, ObjectWorldCameraRoundTrips) {
    using T = TypeParam;
    auto rng = make_rng();
    std::uniform_real_distribution<double> u(-2, 2);
    for (int i = 0; i < 100; ++i) {
        const Mat4<T> object_to_world = random_affine<T>(rng);
        const Mat4<T> world_to_camera = random_matrix<T>(rng); // with a perspective column
        const Mat4<T> object_to_camera = multiply(object_to_world, world_to_camera);
        const Mat4<T> camera_to_world = inverse(world_to_camera);
        const Mat4<T> world_to_object = inverse(object_to_world);
        const Vec3<T> p{T(u(rng)), T(u(rng)), T(u(rng))};
        const Vec3<T> world = transform_point(object_to_world, p);
        const Vec3<T> camera = transform_point(world_to_camera, world);
        expect_near_vec(transform_point(object_to_camera, p), camera, T(8) * kLooseTol<T>);
        expect_near_vec(transform_point(camera_to_world, camera), world, T(8) * kLooseTol<T>);
        expect_near_vec(transform_point(world_to_object, world), p, T(8) * kLooseTol<T>);
        expect_near_vec(transform_point(inverse(object_to_camera), camera), p,
                        T(16) * kLooseTol<T>);
        // Vectors and normals through the affine object ↔ world pair. The cofactor matrix of
        // the inverse is the inverse of the cofactor matrix, so normals come back exactly
        // (up to rounding), not just in direction.
        const Vec3<T> v{T(u(rng)), T(u(rng)), T(u(rng))};
        expect_near_vec(transform_vector(world_to_object, transform_vector(object_to_world, v)),
                        v, T(8) * kLooseTol<T>);
        expect_near_vec(transform_normal(world_to_object, transform_normal(object_to_world, v)),
                        v, T(8) * kLooseTol<T>);
    }
}

// Normals carried object → world → camera through two non-uniform scales stay perpendicular
// to the surface's tangents carried the same way (vtransform), as a shader's N and dPdu do.
TYPED_TEST(RefTransform, NormalsStayPerpendicularThroughTwoSpaces) {
    using T = TypeParam;
    auto rng = make_rng();
    std::uniform_real_distribution<double> u(-1, 1);
    const Mat4<T> object_to_world =
        multiply(scale_matrix(Vec3<T>{T(3), T(0.25), T(1)}),
                 rotation_matrix(T(0.9), Vec3<T>{T(1), T(-1), T(2)}));
    const Mat4<T> world_to_camera =
        multiply(rotation_matrix(T(-0.4), Vec3<T>{T(0), T(1), T(0.5)}),
                 scale_matrix(Vec3<T>{T(0.5), T(4), T(2)}));
    for (int i = 0; i < 200; ++i) {
        Vec3<T> a{T(u(rng)), T(u(rng)), T(u(rng))}, b{T(u(rng)), T(u(rng)), T(u(rng))};
        Vec3<T> n =
            transform_normal(world_to_camera, transform_normal(object_to_world, cross(a, b)));
        Vec3<T> ta = transform_vector(world_to_camera, transform_vector(object_to_world, a));
        Vec3<T> tb = transform_vector(world_to_camera, transform_vector(object_to_world, b));
        // Relative to the lengths involved: the scales reach 12, so products reach ~1e3.
        const T scale = length(n) * (length(ta) + length(tb)) + T(1);
        EXPECT_NEAR(dot(n, ta) / scale, T(0), T(64) * kTightTol<T>);
        EXPECT_NEAR(dot(n, tb) / scale, T(0), T(64) * kTightTol<T>);
        // vtransform of the normal, the classic mistake, is not perpendicular in general.
        if (i == 0) {
            Vec3<T> wrong = transform_vector(world_to_camera,
                                             transform_vector(object_to_world, cross(a, b)));
            EXPECT_GT(std::fabs(dot(normalize(wrong), normalize(ta))), T(1e-3));
        }
    }
}

} // namespace
} // namespace sljit::ref
