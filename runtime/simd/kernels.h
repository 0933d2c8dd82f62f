// The vectorised runtime's lookup: which kernel computes a built-in for a SIMD target and a
// precision tier. The calling convention of every kernel is runtime/ABI.md.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "runtime/ref/color.h"
#include "runtime/ref/filterstep.h"
#include "runtime/ref/spline.h"

namespace sljit::rt {

enum class Target { Avx2, Avx512, Neon };

// Exact: the float reference (runtime/ref) within the bound ABI.md states per family, bit for
// bit where the reference's operations can be repeated in order. Fast: fewer roundings or
// cheaper approximations, with their own stated bound.
enum class Precision { Exact, Fast };

// in: the arguments, structure of arrays, component-major, W floats per component, in call
// order; out: the result's components, W floats each. Both 64-byte aligned. Pure; any input
// on any lane is allowed (inactive lanes carry garbage).
using Kernel = void (*)(const float* in, float* out);

// spline: in = the value (W floats), then the knots in order, each knot's components W floats
// each (a float knot is W floats, a triple 3·W); knot_count is the same for every lane.
using SplineKernel = void (*)(const float* in, float* out, uint32_t knot_count);

// Lanes per call: 8 (AVX2), 16 (AVX-512), 4 (NEON).
int width(Target t);
const char* target_name(Target t); // "avx2", "avx512", "neon"

// Compiled into this build (x86-64 builds AVX2 and AVX-512, AArch64 builds NEON).
bool target_compiled(Target t);
// Compiled in and executable on this CPU.
bool target_supported(Target t);

// The kernel of a built-in by its mangled name as the IR spells it (`noise.f.p`,
// `cellnoise.c.pf`, `pnoise.f.pp`, `sin.f.f`, `transform.p.mp`, `random.c.` …), or null when
// this target has none or is not compiled in. `filterstep.f.fff_p` is the default
// (catmull-rom) filter with in = edge, s1, s2, width; spline and ctransform need their basis,
// filter or spaces and have their own lookups below.
Kernel find_kernel(Target t, std::string_view callee, Precision p = Precision::Exact);

// spline with a basis known at compile time, float (triple = false) or triple knots; the
// variadic and the array forms share it (ABI.md "spline").
SplineKernel find_spline_kernel(Target t, ref::SplineBasis basis, bool triple,
                                Precision p = Precision::Exact);

// filterstep with a given filter: in = edge, s1, s2, width (the "width" multiplier, 1 when
// absent), the 3-argument form of SPEC.md.
Kernel find_filterstep_kernel(Target t, ref::StepFilter filter, Precision p = Precision::Exact);
// The 2-argument form, whose width needs derivatives: in = edge, c, w with the caller's
// w = (|Du(s1)·du| + |Dv(s1)·dv|)·width (ref::filterstep_centered).
Kernel find_filterstep_centered_kernel(Target t, ref::StepFilter filter,
                                       Precision p = Precision::Exact);

// ctransform(from, to, C): in = C (3·W), out the converted color; from == to copies.
Kernel find_ctransform_kernel(Target t, ref::ColorSpace from, ref::ColorSpace to,
                              Precision p = Precision::Exact);

// Every callee find_kernel knows for a target, in table order (for tests and the report).
std::vector<std::string_view> kernel_names(Target t);

} // namespace sljit::rt
