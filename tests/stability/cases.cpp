// The stability table itself (see cases.h): one row per extreme or stiff input, with the
// result SPEC.md ("Edge cases", "Noise family", "Steps", "Geometry") or README.md documents.
#include "tests/stability/cases.h"

#include <limits>

namespace sljit::stability {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kDenormal = 1e-40f; // below the smallest normal float (1.18e-38)
constexpr double kPi = 3.14159265358979323846;
// log of the smallest normal float, ln(2^-126) = -126·ln 2: where SPEC.md clamps log's input.
constexpr double kLogSmallestNormal = -87.336544750553108986;
// The largest cellnoise value, 1 - 2^-24: cellnoise lies in [0, 1).
constexpr double kBelowOne = 1.0 - 1.0 / 16777216.0;
// Float results of transcendental functions: within a few float ulps of the exact value.
constexpr double kTransTol = 1e-6;

using E = Expect;

// clang-format off
const StabilityCase kCases[] = {
    // ---- noise: huge, non-finite ------------------------------------------------------------
    {"noise1_1e7", "noise.f.f", {1e7f}, {}, {}, E::kValues, {0.5}, 0,
     "1e7 is an integer: a lattice point, where noise is exactly 0.5"},
    {"noise1_neg1e7", "noise.f.f", {-1e7f}, {}, {}, E::kValues, {0.5}, 0,
     "-1e7 is a lattice point (floor in a wide integer, no overflow)"},
    {"noise3_1e7_mixed", "noise.f.p", {1e7f, 0.25f, -0.75f}, {}, {}, E::kInRange, {0, 1}, 0,
     "a lattice x far out with fractional y, z: an ordinary noise value in [0, 1]"},
    {"noise3_1e20", "noise.f.p", {1e20f, -1e20f, 1e20f}, {}, {}, E::kValues, {0.5}, 0,
     "beyond 2^24 every float is an integer: lattice point, 0.5, finite at ±1e20"},
    {"noise4_neg1e20", "noise.f.pf", {-1e20f, 0.5f, 0.25f, 1e20f}, {}, {}, E::kInRange, {0, 1}, 0,
     "lattice coordinates clamp to ±2^62 before the 32-bit wrap: no overflow, in [0, 1]"},
    {"noise1_nan", "noise.f.f", {kNaN}, {}, {}, E::kValues, {0.5}, 0,
     "non-finite coordinates are treated as 0 (SPEC.md): noise(0) = 0.5"},
    {"noise2_nan", "noise.f.ff", {kNaN, 0.3f}, {}, {}, E::kSameAs, {0, 0.3}, 0,
     "NaN x is treated as 0"},
    {"noise3_inf", "noise.c.p", {0.2f, kInf, 0.7f}, {}, {}, E::kSameAs, {0.2, 0, 0.7}, 0,
     "+Inf is treated as 0, in every component of the triple form"},
    {"noise4_neginf", "noise.v.pf", {0.2f, 0.4f, 0.7f, -kInf}, {}, {}, E::kSameAs,
     {0.2, 0.4, 0.7, 0}, 0, "-Inf w is treated as 0"},
    {"pnoise1_period_nan", "pnoise.f.ff", {0.3f, kNaN}, {}, {}, E::kSameAs, {0.3, 0}, 0,
     "a period that is not finite leaves the dimension unwrapped, like period 0"},
    {"pnoise1_1e6", "pnoise.f.ff", {1000000.25f, 4}, {}, {}, E::kSameAs, {0.25, 4}, 0,
     "exactly periodic far out: 10^6 is a multiple of the period 4"},
    {"pnoise3_1e20", "pnoise.f.pp", {1e20f, 0.5f, kNaN, 3, 3, 3}, {}, {}, E::kInRange, {0, 1}, 0,
     "huge and NaN coordinates under a period stay finite, in [0, 1]"},
    {"cellnoise1_1e7", "cellnoise.f.f", {1e7f}, {}, {}, E::kInRange, {0, kBelowOne}, 0,
     "cellnoise is k·2^-24 in [0, 1) for any cell"},
    {"cellnoise1_neg1e20", "cellnoise.f.f", {-1e20f}, {}, {}, E::kInRange, {0, kBelowOne}, 0,
     "cell floor(-1e20) clamps to -2^62 and wraps: defined, in [0, 1)"},
    {"cellnoise3_extremes", "cellnoise.c.p", {1e20f, -1e20f, 1e7f}, {}, {}, E::kInRange,
     {0, kBelowOne}, 0, "each component in [0, 1)"},
    {"cellnoise1_nan", "cellnoise.f.f", {kNaN}, {}, {}, E::kSameAs, {0}, 0,
     "NaN is treated as 0: the cell of 0"},
    {"cellnoise2_inf", "cellnoise.f.ff", {kInf, -kInf}, {}, {}, E::kSameAs, {0, 0}, 0,
     "±Inf are treated as 0"},
    {"cellnoise1_negative_cell", "cellnoise.f.f", {-0.5f}, {}, {}, E::kSameAs, {-1}, 0,
     "cells come from floor: -0.5 lies in cell -1, not 0"},

    // ---- normalize, inversesqrt, sqrt, log -----------------------------------------------
    {"normalize_zero", "normalize.v.v", {0, 0, 0}, {}, {}, E::kValues, {0, 0, 0}, 0,
     "normalize(0) = (0,0,0) (SPEC.md)"},
    {"normalize_denormal_components", "normalize.v.v", {kDenormal, -kDenormal, 0}, {}, {},
     E::kValues, {0, 0, 0}, 0, "a denormal-length vector gives (0,0,0) (SPEC.md)"},
    {"normalize_tiny_length", "normalize.v.v", {1e-20f, 1e-20f, 0}, {}, {}, E::kValues,
     {0, 0, 0}, 0, "squared length 2e-40 is below the smallest normal float: (0,0,0)"},
    {"normalize_small_normal", "normalize.n.n", {0, 3e-19f, 4e-19f}, {}, {}, E::kValues,
     {0, 0.6, 0.8}, 1e-6, "squared length 2.5e-37 is normal: an ordinary unit vector"},
    {"normalize_huge", "normalize.v.v", {3e20f, 0, -4e20f}, {}, {}, E::kValues, {0.6, 0, -0.8},
     1e-6, "the squared length overflows float, the direction does not: still a unit vector"},
    {"normalize_nan", "normalize.p.p", {kNaN, 1, 0}, {}, {}, E::kValues, {0, 0, 0}, 0,
     "a NaN squared length is not a length: (0,0,0), never NaN"},
    {"inversesqrt_zero", "inversesqrt.f.f", {0}, {}, {}, E::kValues, {0}, 0,
     "inversesqrt(x <= 0) = 0 (SPEC.md)"},
    {"inversesqrt_negative", "inversesqrt.f.f", {-4}, {}, {}, E::kValues, {0}, 0,
     "inversesqrt(x <= 0) = 0 (SPEC.md)"},
    {"inversesqrt_negative_denormal", "inversesqrt.f.f", {-kDenormal}, {}, {}, E::kValues, {0}, 0,
     "negative: 0"},
    {"inversesqrt_denormal", "inversesqrt.f.f", {kDenormal}, {}, {}, E::kInRange, {9.99e19, 1.001e20},
     0, "a positive denormal is > 0: its true value 1/sqrt(1e-40) = 1e20, finite (README.md)"},
    {"inversesqrt_nan", "inversesqrt.f.f", {kNaN}, {}, {}, E::kValues, {0}, 0,
     "NaN is not > 0: 0"},
    {"sqrt_negative", "sqrt.f.f", {-1}, {}, {}, E::kValues, {0}, 0, "sqrt(x < 0) = 0 (SPEC.md)"},
    {"sqrt_negative_denormal", "sqrt.f.f", {-kDenormal}, {}, {}, E::kValues, {0}, 0,
     "sqrt(x < 0) = 0"},
    {"log_zero", "log.f.f", {0}, {}, {}, E::kValues, {kLogSmallestNormal}, 1e-5,
     "log(x <= 0): input clamped to the smallest normal float (SPEC.md)"},
    {"log_negative", "log.f.f", {-5}, {}, {}, E::kValues, {kLogSmallestNormal}, 1e-5,
     "log(x <= 0): input clamped to the smallest normal float"},
    {"log_denormal", "log.f.f", {kDenormal}, {}, {}, E::kValues, {kLogSmallestNormal}, 1e-5,
     "a denormal is below the clamp too, so float and double agree"},
    {"log_base_zero", "log.f.ff", {0, 10}, {}, {}, E::kValues, {kLogSmallestNormal / 2.302585092994046},
     1e-5, "log(x, base) = log(x) / log(base), x clamped"},
    {"log_base_one", "log.f.ff", {2, 1}, {}, {}, E::kValues, {0}, 0,
     "log(base 1) = 0, so the quotient is x / 0 = 0"},

    // ---- pow ------------------------------------------------------------------------------
    {"pow_zero_zero", "pow.f.ff", {0, 0}, {}, {}, E::kValues, {1}, 0, "pow(x, 0) = 1 (SPEC.md)"},
    {"pow_nan_zero", "pow.f.ff", {kNaN, 0}, {}, {}, E::kValues, {1}, 0,
     "pow(x, 0) = 1 for every x, as C's pow"},
    {"pow_zero_negative", "pow.f.ff", {0, -2}, {}, {}, E::kValues, {0}, 0,
     "the pole of pow(0, y < 0) gives 0, like x / 0 (math.cpp, README.md)"},
    {"pow_negative_noninteger", "pow.f.ff", {-8, 1.0f / 3.0f}, {}, {}, E::kValues, {0}, 0,
     "pow(x < 0, non-integer y) = 0 (SPEC.md)"},
    {"pow_negative_odd", "pow.f.ff", {-2, 3}, {}, {}, E::kValues, {-8}, 0,
     "an integer exponent keeps the sign rule: (-2)^3 = -8"},
    {"pow_negative_even", "pow.f.ff", {-2, 2}, {}, {}, E::kValues, {4}, 0, "(-2)^2 = 4"},
    {"pow_negative_large_integer", "pow.f.ff", {-0.5f, 1e10f}, {}, {}, E::kValues, {0}, 0,
     "1e10 is an (even) integer: (-0.5)^1e10 underflows to 0, no NaN"},

    // ---- acos, asin, atan, division, mod, clamp -------------------------------------------
    {"acos_above_one", "acos.f.f", {2}, {}, {}, E::kValues, {0}, 0,
     "acos outside [-1, 1]: input clamped (SPEC.md)"},
    {"acos_below_minus_one", "acos.f.f", {-2}, {}, {}, E::kValues, {kPi}, kTransTol,
     "acos(-2) = acos(-1) = pi"},
    {"acos_nan", "acos.f.f", {kNaN}, {}, {}, E::kValues, {kPi}, kTransTol,
     "clamps map NaN to the lower bound (math.h): acos(-1)"},
    {"asin_above_one", "asin.f.f", {1.5f}, {}, {}, E::kValues, {kPi / 2}, kTransTol,
     "asin(1.5) = asin(1) = pi/2"},
    {"asin_below_minus_one", "asin.f.f", {-1e30f}, {}, {}, E::kValues, {-kPi / 2}, kTransTol,
     "asin(-1e30) = asin(-1)"},
    {"atan2_zero_zero", "atan.f.ff", {0, 0}, {}, {}, E::kValues, {0}, 0,
     "atan2(0, 0) = 0 (SPEC.md)"},
    {"atan2_negzero_negzero", "atan.f.ff", {-0.0f, -0.0f}, {}, {}, E::kValues, {0}, 0,
     "both zeros of either sign: 0, not C's -pi"},
    {"div_by_zero", "ir.fdiv.f.ff", {1, 0}, {}, {}, E::kValues, {0}, 0, "x / 0 = 0 (SPEC.md)"},
    {"div_zero_by_zero", "ir.fdiv.f.ff", {0, 0}, {}, {}, E::kValues, {0}, 0, "0 / 0 = 0, not NaN"},
    {"div_by_negative_zero", "ir.fdiv.f.ff", {-3, -0.0f}, {}, {}, E::kValues, {0}, 0,
     "-0 is 0: -3 / -0 = 0, not +Inf"},
    {"div_vector_by_zero_component", "ir.fdiv.v.vv", {1, 2, 3, 0, 4, 0}, {}, {}, E::kValues,
     {0, 0.5, 0}, 0, "componentwise: each x / 0 = 0"},
    {"mod_by_zero", "mod.f.ff", {5, 0}, {}, {}, E::kValues, {0}, 0, "mod(a, 0) = 0 (SPEC.md)"},
    {"mod_negative_dividend", "mod.f.ff", {-1, 3}, {}, {}, E::kValues, {2}, 0,
     "a - b·floor(a/b): the result takes the divisor's sign"},
    {"mod_negative_divisor", "mod.f.ff", {5.5f, -2}, {}, {}, E::kValues, {-0.5}, 0,
     "5.5 - (-2)·floor(-2.75) = -0.5"},
    {"clamp_min_above_max", "clamp.f.fff", {0.5f, 1, 0}, {}, {}, E::kValues, {0}, 0,
     "min(max(x, lo), hi): with lo > hi the result is hi (README.md, as OSL defines it)"},
    {"clamp_min_above_max_high_x", "clamp.f.fff", {5, 1, 0}, {}, {}, E::kValues, {0}, 0,
     "lo > hi: hi, whatever x"},
    {"clamp_nan", "clamp.f.fff", {kNaN, -1, 1}, {}, {}, E::kValues, {-1}, 0,
     "clamp maps NaN to the lower bound (math.h), never NaN"},

    // ---- smoothstep, spline, filterstep ---------------------------------------------------
    {"smoothstep_equal_edges_below", "smoothstep.f.fff", {1, 1, 0.5f}, {}, {}, E::kValues, {0}, 0,
     "e0 == e1 behaves as step (SPEC.md): 0 below"},
    {"smoothstep_equal_edges_at", "smoothstep.f.fff", {1, 1, 1}, {}, {}, E::kValues, {1}, 0,
     "e0 == e1: step(e, e) = 1"},
    {"smoothstep_below", "smoothstep.f.fff", {0, 1, -3}, {}, {}, E::kValues, {0}, 0,
     "0 below e0"},
    {"smoothstep_above", "smoothstep.f.fff", {0, 1, 7}, {}, {}, E::kValues, {1}, 0,
     "1 at or above e1"},
    {"smoothstep_reversed_edges", "smoothstep.f.fff", {1, 0, 0.5f}, {}, {}, E::kValues, {0}, 0,
     "e0 > e1: the tests come first, so it is step(e0, x) (README.md)"},
    {"spline_below_zero", "spline.f.fffff_", {-0.5f, 1, 2, 4, 8}, {}, {}, E::kValues, {2}, 0,
     "value clamped to [0, 1] (SPEC.md); catmull-rom at 0 is the second knot"},
    {"spline_above_one", "spline.f.fffff_", {1.5f, 1, 2, 4, 8}, {}, {}, E::kValues, {4}, 1e-6,
     "value clamped: catmull-rom at 1 is the second-to-last knot"},
    {"spline_nan", "spline.f.fffff_", {kNaN, 1, 2, 4, 8}, {}, {}, E::kSameAs, {0, 1, 2, 4, 8}, 0,
     "a NaN value counts as 0 (spline.h)"},
    {"spline_bspline_below_zero", "spline.f.sfffff_", {-1, 1, 2, 4, 8}, {"bspline"}, {},
     E::kValues, {13.0 / 6.0}, 1e-6, "clamped to 0: bspline gives (k0 + 4k1 + k2)/6"},
    {"spline_linear_above_one", "spline.f.sfffff_", {9, 1, 2, 4, 8}, {"linear"}, {}, E::kValues,
     {4}, 0, "clamped to 1: linear ends at the second-to-last knot"},
    {"spline_equal_knots", "spline.c.fcccc_", {0.37f, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3}, {}, {},
     E::kValues, {3, 3, 3}, 1e-5, "equal knots: the basis weights sum to 1, the constant"},
    {"filterstep_zero_width_above", "filterstep.f.fff_p", {0.5f, 0.7f, 0.7f}, {}, {}, E::kValues,
     {1}, 0, "s1 == s2: width 0, the plain step at c (SPEC.md)"},
    {"filterstep_zero_width_below", "filterstep.f.fff_p", {0.5f, 0.3f, 0.3f}, {}, {}, E::kValues,
     {0}, 0, "width 0 below the edge: 0"},
    {"filterstep_zero_width_at_edge", "filterstep.f.fff_p", {0.5f, 0.5f, 0.5f}, {}, {}, E::kValues,
     {1}, 0, "width 0 at the edge: step(e, e) = 1"},
    {"filterstep_negative_width", "filterstep.f.fff_p", {0.5f, 0.2f, 0.6f}, {}, {{"width", nullptr, -1}},
     E::kValues, {0}, 0, "W = |s2 - s1|·width < 0: the plain step at c = 0.4 (README.md)"},
    {"filterstep_zero_width_scale", "filterstep.f.fff_p", {0.5f, 0.2f, 0.9f}, {},
     {{"width", nullptr, 0}}, E::kValues, {1}, 0, "width 0: the plain step at c = 0.55"},
    {"filterstep_box_zero_width", "filterstep.f.fff_p", {0, -1, -1}, {},
     {{"filter", "box", 0}}, E::kValues, {0}, 0, "every filter degenerates to the same step"},

    // ---- geometry, transforms, specular ---------------------------------------------------
    {"ptlined_degenerate_segment", "ptlined.f.ppp", {1, 1, 1, 1, 1, 1, 4, 5, 1}, {}, {},
     E::kValues, {5}, 1e-6, "P0 == P1: distance(Q, P0) (SPEC.md)"},
    {"rotate_zero_axis", "rotate.p.pfpp", {1, 2, 3, 1.0f, 5, 5, 5, 5, 5, 5}, {}, {}, E::kValues,
     {1, 2, 3}, 0, "zero-length axis: Q unchanged (SPEC.md)"},
    {"rotate_denormal_axis", "rotate.p.pfpp", {1, 2, 3, 0.5f, 0, 0, 0, 1e-25f, 0, 0}, {}, {},
     E::kValues, {1, 2, 3}, 0, "an axis too short to normalize: Q (math.h)"},
    {"inverse_zero_matrix", "inverse.m.m", {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, {}, {},
     E::kValues, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, 0,
     "a singular matrix inverts to the zero matrix, SL's x / 0 = 0 (transform.h)"},
    {"inverse_flattening_matrix", "inverse.m.m", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1},
     {}, {}, E::kValues, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, 0,
     "scale (1, 1, 0) is singular: the zero matrix"},
    {"inverse_nan_matrix", "inverse.m.m", {1, 0, 0, 0, 0, 1, kNaN, 0, 0, 0, 1, 0, 0, 0, 0, 1}, {},
     {}, E::kValues, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, 0,
     "a NaN determinant counts as singular"},
    {"transform_zero_matrix", "transform.p.mp", {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
     1, 2, 3}, {}, {}, E::kValues, {0, 0, 0}, 0,
     "w = 0 (a point at infinity) returns the undivided x, y, z, here 0 (transform.h)"},
    {"ntransform_flattening_matrix", "ntransform.n.mn", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0,
     0, 1, 0.3f, 0.4f, 0.5f}, {}, {}, E::kValues, {0, 0, 0.5}, 1e-7,
     "the cofactor matrix is defined for singular matrices (SPEC.md): (0, 0, n.z)"},
    {"specularbrdf_roughness_1e-4_off_peak", "specularbrdf.c.vnvf", {0, 0, 1, 0, 0, 1, 0.6f, 0,
     0.8f, 1e-4f}, {}, {}, E::kValues, {0, 0, 0}, 1e-200,
     "N·H = 0.949 raised to 10^4: 0 in float (underflow), 1.6e-229 in double; no NaN"},
    {"specularbrdf_roughness_1e-4_on_peak", "specularbrdf.c.vnvf", {0, 0, 1, 0, 0, 1, 0, 0, 1,
     1e-4f}, {}, {}, E::kValues, {1, 1, 1}, 0, "N == H: 1^(10^4) = 1"},
    {"specularbrdf_roughness_denormal", "specularbrdf.c.vnvf", {0, 0, 1, 0, 0, 1, 0.6f, 0, 0.8f,
     kDenormal}, {}, {}, E::kValues, {0, 0, 0}, 0,
     "1/roughness overflows float to Inf; 0.949^Inf = 0 (in double 0.949^1e40 = 0 too)"},
    {"specularbrdf_roughness_denormal_on_peak", "specularbrdf.c.vnvf", {0, 0, 1, 0, 0, 1, 0, 0, 1,
     kDenormal}, {}, {}, E::kValues, {1, 1, 1}, 0, "1^Inf = 1"},
    {"specularbrdf_roughness_zero", "specularbrdf.c.vnvf", {0, 0, 1, 0, 0, 1, 0.6f, 0, 0.8f, 0},
     {}, {}, E::kInRange, {0, 1}, 0,
     "finite and in [0, 1]; the exact value is an open question (README.md)"},
};
// clang-format on

} // namespace

std::span<const StabilityCase> stability_cases() {
    return kCases;
}

} // namespace sljit::stability
