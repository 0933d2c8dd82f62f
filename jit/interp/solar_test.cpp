// solar() in a group: with no arguments L is exactly -R (R the surface's reflection
// direction), and the surface sees exactly R; a cone keeps -R inside it and clamps it to the
// cone's edge outside, along the great circle through the axis and -R.
#include "jit/interp/test_util.h"

#include "runtime/ref/math.h"

#include <cmath>

namespace sljit::interp {
namespace {

using testing::facing_grid;
using testing::num;
using testing::text_shader;
using testing::tree_shader;
using testing::var3;

// Copies the surface-side L into surfL and the light's own L (its lightL output) into lightL.
const char* kShowL = R"(
    surface showL(output varying vector surfL = 0; output varying vector lightL = 0) {
        illuminance(P) {
            surfL = L;
            lightsource("lightL", lightL);
        }
    })";

// Tilts each normal so that R differs from lane to lane.
template <typename T> void tilt_normals(BasicBatch<T>& b) {
    auto& N = b.add("N", 3);
    const auto& P = *b.find("P");
    for (size_t i = 0; i < b.count(); ++i) {
        ref::Vec3<T> n = ref::normalize(ref::Vec3<T>{T(0.3) * P.at(0, i), T(0.2) * P.at(1, i), T(-1)});
        N.at(0, i) = n.x;
        N.at(1, i) = n.y;
        N.at(2, i) = n.z;
    }
}

// R as DESIGN.md defines it, from the batch's I, N and Ng.
template <typename T> ref::Vec3<T> reflection(const BasicBatch<T>& b, size_t i) {
    ref::Vec3<T> I = var3(b, "I", i), N = var3(b, "N", i), Ng = var3(b, "Ng", i);
    ref::Vec3<T> nf = ref::faceforward(ref::normalize(N), I, Ng);
    return ref::normalize(ref::reflect(I, nf));
}

template <typename T> void zero_argument_solar_is_minus_r() {
    Group g;
    g.surface = text_shader(kShowL);
    g.lights.push_back(tree_shader("tests/shaders/lights/omnisolar.sl"));
    BasicBatch<T> b = facing_grid<T>(5, 4);
    tilt_normals(b);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    for (size_t i = 0; i < b.count(); ++i) {
        ref::Vec3<T> R = reflection(b, i);
        EXPECT_EQ(var3(b, "lightL", i), -R) << "point " << i; // bitwise: == on each component
        EXPECT_EQ(var3(b, "surfL", i), R) << "point " << i;
    }
}

TEST(Solar, ZeroArgumentsGivesMinusRExactly) { zero_argument_solar_is_minus_r<float>(); }
TEST(Solar, ZeroArgumentsGivesMinusRExactlyDouble) { zero_argument_solar_is_minus_r<double>(); }

template <typename T> void cone_clamps_to_its_edge() {
    // The parameters are floats: expect what the light was given, in both precisions.
    const double cone = double(float(20 * M_PI / 180));
    Group g;
    g.surface = text_shader(kShowL);
    g.lights.push_back(tree_shader("tests/shaders/lights/conesolar.sl",
                                   {{"axis", num(0.1f, 0.0f, 1.0f)}, {"angle", num(float(cone))}}));
    BasicBatch<T> b = facing_grid<T>(9, 9);
    tilt_normals(b);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    const ref::Vec3<double> axis = ref::normalize(ref::Vec3<double>{double(0.1f), 0.0, 1.0});
    auto to_double = [](const ref::Vec3<T>& v) { return ref::Vec3<double>{v.x, v.y, v.z}; };
    const double tol = sizeof(T) == 4 ? 2e-6 : 1e-12;
    int inside = 0, outside = 0;
    for (size_t i = 0; i < b.count(); ++i) {
        const ref::Vec3<T> minus_r = -reflection(b, i);
        const ref::Vec3<T> L = var3(b, "lightL", i);
        const ref::Vec3<double> d = to_double(minus_r), l = to_double(L);
        if (std::acos(ref::dot(d, axis)) <= cone - 1e-4) {
            ++inside;
            EXPECT_EQ(L, minus_r) << "point " << i << " inside the cone";
        } else if (std::acos(ref::dot(d, axis)) >= cone + 1e-4) {
            ++outside;
            EXPECT_NEAR(ref::length(l), 1.0, tol) << "point " << i;
            EXPECT_NEAR(ref::dot(l, axis), std::cos(cone), tol) << "point " << i << ": on the edge";
            // On the great circle through the axis and -R, on -R's side of the axis.
            EXPECT_NEAR(ref::dot(ref::cross(axis, d), l), 0.0, tol) << "point " << i;
            EXPECT_GT(ref::dot(l - ref::dot(l, axis) * axis, d), 0.0) << "point " << i;
        }
        EXPECT_EQ(var3(b, "surfL", i), -L) << "point " << i; // the surface sees the negation
    }
    EXPECT_GT(inside, 0);
    EXPECT_GT(outside, 0);
}

TEST(Solar, ConeKeepsMinusRInsideAndClampsOutside) { cone_clamps_to_its_edge<float>(); }
TEST(Solar, ConeKeepsMinusRInsideAndClampsOutsideDouble) { cone_clamps_to_its_edge<double>(); }

// distantlight's solar(A, 0): L is the axis as given, and the surface sees -A.
TEST(Solar, ZeroWidthConeIsTheAxis) {
    Group g;
    g.surface = text_shader(R"(
        surface s(output varying vector surfL = 0) { illuminance(P) { surfL = L; } })");
    g.lights.push_back(tree_shader("shadeops/shaders/distantlight.sl", {{"to", num(0.0f, 2.0f, 3.0f)}}));
    Batch b = facing_grid<float>(3, 3);
    tilt_normals(b);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    for (size_t i = 0; i < b.count(); ++i) EXPECT_EQ(var3(b, "surfL", i), (ref::Vec3<float>{-0.0f, -2, -3}));
}

// Run alone on a batch with I and N, a solar() light takes R from them.
TEST(Solar, LightRunAloneTakesRFromTheBatch) {
    ir::Function fn = testing::compile_tree_file("tests/shaders/lights/omnisolar.sl");
    Batch b = facing_grid<float>(4, 2);
    tilt_normals(b);
    auto errors = run(fn, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    for (size_t i = 0; i < b.count(); ++i) EXPECT_EQ(var3(b, "L", i), -reflection(b, i));
}

} // namespace
} // namespace sljit::interp
