// The standard surfaces lit by the standard lights in a group, against closed forms
// computed here in double (Lambert with a point light is intensity·cos/r², …), in float and
// in double precision.
#include "jit/interp/test_util.h"

#include <cmath>

namespace sljit::interp {
namespace {

using testing::facing_grid;
using testing::num;
using testing::tree_shader;
using testing::var3;
using D3 = ref::Vec3<double>;

// Parameters are given as floats, so the expectations use the same float-rounded values.
double f(double x) { return double(float(x)); }
D3 d3(double x, double y, double z) { return {x, y, z}; }
double dot(const D3& a, const D3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double len(const D3& a) { return std::sqrt(dot(a, a)); }
D3 unit(const D3& a) { return a / len(a); }
double smooth(double e0, double e1, double x) {
    double t = std::min(1.0, std::max(0.0, (x - e0) / (e1 - e0)));
    return t * t * (3 - 2 * t);
}
// Blinn's half-angle lobe of the prelude's specular(): pow(max(0, N·H), 1/roughness).
double blinn(const D3& Ln, const D3& Nf, const D3& V, double roughness) {
    return std::pow(std::max(0.0, dot(Nf, unit(Ln + V))), 1 / roughness);
}

template <typename T> D3 point_of(const BasicBatch<T>& b, size_t i) {
    auto p = var3(b, "P", i);
    return {double(p.x), double(p.y), double(p.z)};
}

// float: a few ulps of the longest chain (normalize, pow); double: rounding only.
template <typename T> double tolerance() { return sizeof(T) == 4 ? 3e-6 : 1e-12; }

template <typename T> void expect_ci(const BasicBatch<T>& b, size_t i, const D3& want) {
    auto ci = var3(b, "Ci", i);
    const double tol = tolerance<T>();
    EXPECT_NEAR(ci.x, want.x, tol * (1 + std::fabs(want.x))) << "point " << i;
    EXPECT_NEAR(ci.y, want.y, tol * (1 + std::fabs(want.y))) << "point " << i;
    EXPECT_NEAR(ci.z, want.z, tol * (1 + std::fabs(want.z))) << "point " << i;
}

template <typename T> void run_ok(const Group& g, BasicBatch<T>& b) {
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
}

// matte + pointlight + ambientlight: Ka·ambient + Kd·intensity·colour·cos/r², the cosine
// between the unit vector to the light and the normal (N faces the eye, so faceforward
// keeps it).
template <typename T> void matte_point_light() {
    Group g;
    g.surface = tree_shader("shadeops/shaders/matte.sl", {{"Kd", num(0.8f)}});
    g.lights.push_back(tree_shader("shadeops/shaders/pointlight.sl",
                                   {{"intensity", num(2.0f)},
                                    {"lightcolor", num(1.0f, 0.5f, 0.25f)},
                                    {"from", num(0.3f, -0.2f, 0.1f)}}));
    g.lights.push_back(tree_shader("shadeops/shaders/ambientlight.sl", {{"intensity", num(0.125f)}}));
    BasicBatch<T> b = facing_grid<T>(5, 3);
    run_ok(g, b);
    for (size_t i = 0; i < b.count(); ++i) {
        D3 L = d3(f(0.3), f(-0.2), f(0.1)) - point_of(b, i);
        double lambert = f(0.8) * 2 * dot(unit(L), d3(0, 0, -1)) / dot(L, L);
        expect_ci(b, i, d3(0.125 + lambert, 0.125 + lambert * 0.5, 0.125 + lambert * 0.25));
    }
}

TEST(GroupLighting, MattePointLightIsCosOverRSquared) { matte_point_light<float>(); }
TEST(GroupLighting, MattePointLightIsCosOverRSquaredDouble) { matte_point_light<double>(); }

// plastic + distantlight: the light travels along to − from, so the surface's L is its
// negation; diffuse L̂·N plus the Blinn highlight toward V = −Î.
template <typename T> void plastic_distant_light() {
    Group g;
    g.surface = tree_shader("shadeops/shaders/plastic.sl");
    g.lights.push_back(tree_shader("shadeops/shaders/distantlight.sl",
                                   {{"from", num(0.0f, 0.0f, 0.0f)}, {"to", num(0.2f, -0.3f, 1.0f)}}));
    BasicBatch<T> b = facing_grid<T>(4, 4);
    run_ok(g, b);
    const D3 Ln = unit(-d3(f(0.2), f(-0.3), 1.0)), Nf = d3(0, 0, -1);
    for (size_t i = 0; i < b.count(); ++i) {
        D3 V = -unit(point_of(b, i));
        double c = 0.5 * dot(Ln, Nf) + 0.5 * blinn(Ln, Nf, V, f(0.1));
        expect_ci(b, i, d3(c, c, c));
    }
}

TEST(GroupLighting, PlasticDistantLightIsLambertPlusBlinn) { plastic_distant_light<float>(); }
TEST(GroupLighting, PlasticDistantLightIsLambertPlusBlinnDouble) { plastic_distant_light<double>(); }

// metal + spotlight along +z from the eye: inside the 30° cone the light is
// cos^2/r² · smoothstep(cos 30°, cos 25°, cos); outside it is dark.
template <typename T> void metal_spot_light() {
    Group g;
    g.surface = tree_shader("shadeops/shaders/metal.sl", {{"roughness", num(0.25f)}});
    g.lights.push_back(tree_shader("shadeops/shaders/spotlight.sl", {{"intensity", num(3.0f)}}));
    BasicBatch<T> b = facing_grid<T>(7, 5);
    run_ok(g, b);
    const double cone = 30 * M_PI / 180, delta = 5 * M_PI / 180;
    const D3 A = d3(0, 0, 1), Nf = d3(0, 0, -1);
    int inside = 0, outside = 0;
    for (size_t i = 0; i < b.count(); ++i) {
        D3 P = point_of(b, i);
        double cosangle = dot(P, A) / len(P);
        double spec = 0;
        if (cosangle >= std::cos(cone)) {
            ++inside;
            double atten = cosangle * cosangle / dot(P, P) *
                           smooth(std::cos(cone), std::cos(cone - delta), cosangle);
            spec = 3 * atten * blinn(unit(-P), Nf, -unit(P), 0.25);
        } else {
            ++outside;
        }
        expect_ci(b, i, d3(spec, spec, spec));
    }
    EXPECT_GT(inside, 0);
    EXPECT_GT(outside, 0);
}

TEST(GroupLighting, MetalSpotLightIsDarkOutsideTheCone) { metal_spot_light<float>(); }
TEST(GroupLighting, MetalSpotLightIsDarkOutsideTheConeDouble) { metal_spot_light<double>(); }

// Light adds up: plastic under the three lights is the sum of plastic under each.
TEST(GroupLighting, ThreeLightsAreTheSumOfEach) {
    std::vector<GroupShader> lights = {
        tree_shader("shadeops/shaders/pointlight.sl", {{"from", num(0.5f, 0.5f, -0.5f)}}),
        tree_shader("shadeops/shaders/distantlight.sl", {{"to", num(-0.1f, 0.2f, 1.0f)}}),
        tree_shader("shadeops/shaders/spotlight.sl", {{"coneangle", num(0.6f)}}),
    };
    Group all;
    all.surface = tree_shader("shadeops/shaders/plastic.sl");
    all.lights = lights;
    BatchD sum_of_all = facing_grid<double>(6, 6);
    run_ok(all, sum_of_all);
    std::vector<D3> sum(sum_of_all.count(), d3(0, 0, 0));
    for (const GroupShader& light : lights) {
        Group one;
        one.surface = all.surface;
        one.lights = {light};
        BatchD b = facing_grid<double>(6, 6);
        run_ok(one, b);
        for (size_t i = 0; i < b.count(); ++i) sum[i] = sum[i] + var3(b, "Ci", i);
    }
    for (size_t i = 0; i < sum.size(); ++i) expect_ci(sum_of_all, i, sum[i]);
}

} // namespace
} // namespace sljit::interp
