// The table of every SL built-in overload (RI Spec 3.1, the PRMan 3.6 additions of the seed,
// RI 3.2's matrix/array/string functions, and the later PRMan calls we support).
#include "shadeops/builtins.h"

#include <array>

namespace sljit {

// The names of the BuiltinFlag bits, bit i at index i. ORDER: BuiltinFlag in builtins.h.
// Not declared in builtins.h yet; tools that print the table declare it themselves.
std::span<const char* const> flag_names() {
    static constexpr std::array<const char*, 9> kNames = {
        "derivs",  "sideeffect", "needslights", "inilluminance", "varyingresult",
        "texture", "message",    "prelude",     "readsglobals",
    };
    return kNames;
}

namespace {

// Shorthands for the combinations that recur below.
constexpr uint32_t kLighting = kNeedsLights | kPrelude | kReadsGlobals;
constexpr uint32_t kFilteredLookup = kTexture | kDerivs; // filter width from the coordinates
constexpr uint32_t kCornerLookup = kTexture;             // filter region given explicitly

// Point, vector and normal interconvert, but an exact overload for each keeps overload
// resolution free of ties where the result type follows the argument type (normalize, min…).
constexpr BuiltinSpec kBuiltins[] = {
    // ---- RI 3.1 math: trigonometry, powers, rounding -------------------------------------
    {"float radians(float)", kPure},
    {"float degrees(float)", kPure},
    {"float sin(float)", kPure},
    {"float asin(float)", kPure},
    {"float cos(float)", kPure},
    {"float acos(float)", kPure},
    {"float tan(float)", kPure},
    {"float atan(float)", kPure},
    {"float atan(float, float)", kPure},
    {"float pow(float, float)", kPure},
    {"float exp(float)", kPure},
    {"float sqrt(float)", kPure},
    {"float inversesqrt(float)", kPure},
    {"float log(float)", kPure},
    {"float log(float, float)", kPure},
    {"float mod(float, float)", kPure},
    {"float abs(float)", kPure},
    {"float sign(float)", kPure},
    {"float floor(float)", kPure},
    {"float ceil(float)", kPure},
    {"float round(float)", kPure},

    // ---- min, max (variadic since PRMan 3.6), clamp, mix ---------------------------------
    {"float min(float, float, ...)", kPure},
    {"point min(point, point, ...)", kPure},
    {"vector min(vector, vector, ...)", kPure},
    {"normal min(normal, normal, ...)", kPure},
    {"color min(color, color, ...)", kPure},
    {"float max(float, float, ...)", kPure},
    {"point max(point, point, ...)", kPure},
    {"vector max(vector, vector, ...)", kPure},
    {"normal max(normal, normal, ...)", kPure},
    {"color max(color, color, ...)", kPure},
    {"float clamp(float, float, float)", kPure},
    {"point clamp(point, point, point)", kPure},
    {"vector clamp(vector, vector, vector)", kPure},
    {"normal clamp(normal, normal, normal)", kPure},
    {"color clamp(color, color, color)", kPure},
    {"float mix(float, float, float)", kPure},
    {"point mix(point, point, float)", kPure},
    {"vector mix(vector, vector, float)", kPure},
    {"normal mix(normal, normal, float)", kPure},
    {"color mix(color, color, float)", kPure},
    {"color mix(color, color, color)", kPure}, // per-channel blend

    // ---- steps ----------------------------------------------------------------------------
    {"float step(float, float)", kPure},
    {"float smoothstep(float, float, float)", kPure},
    // filterstep(edge, s1): width from Du/Dv of s1 times du/dv.
    {"float filterstep(float, float, params)", kDerivs | kReadsGlobals},
    {"float filterstep(float, float, float, params)", kPure},

    // ---- spline: value then at least four knots; optional leading basis name ------------
    {"float spline(float, float, float, float, float, ...)", kPure},
    {"color spline(float, color, color, color, color, ...)", kPure},
    {"point spline(float, point, point, point, point, ...)", kPure},
    {"vector spline(float, vector, vector, vector, vector, ...)", kPure},
    {"normal spline(float, normal, normal, normal, normal, ...)", kPure},
    {"float spline(string, float, float, float, float, float, ...)", kPure},
    {"color spline(string, float, color, color, color, color, ...)", kPure},
    {"point spline(string, float, point, point, point, point, ...)", kPure},
    {"vector spline(string, float, vector, vector, vector, vector, ...)", kPure},
    {"normal spline(string, float, normal, normal, normal, normal, ...)", kPure},
    // RI 3.2 array forms (the knot count is checked once the array length is known).
    {"float spline(float, float[])", kPure},
    {"color spline(float, color[])", kPure},
    {"point spline(float, point[])", kPure},
    {"vector spline(float, vector[])", kPure},
    {"normal spline(float, normal[])", kPure},
    {"float spline(string, float, float[])", kPure},
    {"color spline(string, float, color[])", kPure},
    {"point spline(string, float, point[])", kPure},
    {"vector spline(string, float, vector[])", kPure},
    {"normal spline(string, float, normal[])", kPure},

    // ---- derivatives ----------------------------------------------------------------------
    {"float Du(float)", kDerivs},
    {"color Du(color)", kDerivs},
    {"point Du(point)", kDerivs},
    {"vector Du(vector)", kDerivs},
    {"normal Du(normal)", kDerivs},
    {"float Dv(float)", kDerivs},
    {"color Dv(color)", kDerivs},
    {"point Dv(point)", kDerivs},
    {"vector Dv(vector)", kDerivs},
    {"normal Dv(normal)", kDerivs},
    {"float Deriv(float, float)", kDerivs},
    {"color Deriv(color, float)", kDerivs},
    {"point Deriv(point, float)", kDerivs},
    {"vector Deriv(vector, float)", kDerivs},
    {"normal Deriv(normal, float)", kDerivs},

    // ---- random (a fresh value per point and per call) -------------------------------------
    // PRMan's `uniform float random()` is the same call with a uniform variable taking its
    // value: frontend/check/checker_random.cpp picks it, frontend/lower/lower_random.cpp
    // computes it (one value for all points).
    {"float random()", kVaryingResult},
    {"point random()", kVaryingResult},
    {"color random()", kVaryingResult},

    // ---- noise: 1-D, 2-D, 3-D, 4-D; the result type picks the overload --------------------
    {"float noise(float)", kPure},
    {"float noise(float, float)", kPure},
    {"float noise(point)", kPure},
    {"float noise(point, float)", kPure},
    {"point noise(float)", kPure},
    {"point noise(float, float)", kPure},
    {"point noise(point)", kPure},
    {"point noise(point, float)", kPure},
    {"vector noise(float)", kPure},
    {"vector noise(float, float)", kPure},
    {"vector noise(point)", kPure},
    {"vector noise(point, float)", kPure},
    {"color noise(float)", kPure},
    {"color noise(float, float)", kPure},
    {"color noise(point)", kPure},
    {"color noise(point, float)", kPure},

    // ---- pnoise: periodic noise, coordinates then periods ----------------------------------
    {"float pnoise(float, float)", kPure},
    {"float pnoise(float, float, float, float)", kPure},
    {"float pnoise(point, point)", kPure},
    {"float pnoise(point, float, point, float)", kPure},
    {"point pnoise(float, float)", kPure},
    {"point pnoise(float, float, float, float)", kPure},
    {"point pnoise(point, point)", kPure},
    {"point pnoise(point, float, point, float)", kPure},
    {"vector pnoise(float, float)", kPure},
    {"vector pnoise(float, float, float, float)", kPure},
    {"vector pnoise(point, point)", kPure},
    {"vector pnoise(point, float, point, float)", kPure},
    {"color pnoise(float, float)", kPure},
    {"color pnoise(float, float, float, float)", kPure},
    {"color pnoise(point, point)", kPure},
    {"color pnoise(point, float, point, float)", kPure},

    // ---- cellnoise: constant on each integer cell ------------------------------------------
    {"float cellnoise(float)", kPure},
    {"float cellnoise(float, float)", kPure},
    {"float cellnoise(point)", kPure},
    {"float cellnoise(point, float)", kPure},
    {"point cellnoise(float)", kPure},
    {"point cellnoise(float, float)", kPure},
    {"point cellnoise(point)", kPure},
    {"point cellnoise(point, float)", kPure},
    {"vector cellnoise(float)", kPure},
    {"vector cellnoise(float, float)", kPure},
    {"vector cellnoise(point)", kPure},
    {"vector cellnoise(point, float)", kPure},
    {"color cellnoise(float)", kPure},
    {"color cellnoise(float, float)", kPure},
    {"color cellnoise(point)", kPure},
    {"color cellnoise(point, float)", kPure},

    // ---- geometry: components -------------------------------------------------------------
    {"float xcomp(point)", kPure},
    {"float xcomp(vector)", kPure},
    {"float xcomp(normal)", kPure},
    {"float ycomp(point)", kPure},
    {"float ycomp(vector)", kPure},
    {"float ycomp(normal)", kPure},
    {"float zcomp(point)", kPure},
    {"float zcomp(vector)", kPure},
    {"float zcomp(normal)", kPure},
    // Output arguments cannot convert, so each triple type has its own setter.
    {"void setxcomp(output point, float)", kPure},
    {"void setxcomp(output vector, float)", kPure},
    {"void setxcomp(output normal, float)", kPure},
    {"void setycomp(output point, float)", kPure},
    {"void setycomp(output vector, float)", kPure},
    {"void setycomp(output normal, float)", kPure},
    {"void setzcomp(output point, float)", kPure},
    {"void setzcomp(output vector, float)", kPure},
    {"void setzcomp(output normal, float)", kPure},

    // ---- geometry: lengths, directions, shading geometry -----------------------------------
    {"float length(vector)", kPure},
    {"point normalize(point)", kPure},
    {"vector normalize(vector)", kPure},
    {"normal normalize(normal)", kPure},
    {"float distance(point, point)", kPure},
    {"float ptlined(point, point, point)", kPure},
    {"point rotate(point, float, point, point)", kPure},
    {"float area(point)", kDerivs | kReadsGlobals},        // |Du(P) du x Dv(P) dv|
    {"vector faceforward(vector, vector)", kReadsGlobals}, // Nref defaults to Ng
    {"vector faceforward(vector, vector, vector)", kPure},
    {"vector reflect(vector, vector)", kPure},
    {"vector refract(vector, vector, float)", kPure},
    {"void fresnel(vector, normal, float, output float, output float)", kPure},
    {"void fresnel(vector, normal, float, output float, output float, output vector, "
     "output vector)",
     kPure},
    {"float depth(point)", kPure},
    {"normal calculatenormal(point)", kDerivs},

    // ---- geometry: coordinate systems ------------------------------------------------------
    {"point transform(string, point)", kPure},
    {"point transform(string, string, point)", kPure},
    {"point transform(matrix, point)", kPure},
    {"point transform(string, matrix, point)", kPure},
    {"vector vtransform(string, vector)", kPure},
    {"vector vtransform(string, string, vector)", kPure},
    {"vector vtransform(matrix, vector)", kPure},
    {"vector vtransform(string, matrix, vector)", kPure},
    {"normal ntransform(string, normal)", kPure},
    {"normal ntransform(string, string, normal)", kPure},
    {"normal ntransform(matrix, normal)", kPure},
    {"normal ntransform(string, matrix, normal)", kPure},

    // ---- color ----------------------------------------------------------------------------
    {"float comp(color, float)", kPure},
    {"void setcomp(output color, float, float)", kPure},
    // PRMan and 3Delight index points, vectors and normals too; a constant index lowers
    // to a component access, any other goes through the prelude's x/y/zcomp selection.
    {"float comp(point, float)", kPrelude},
    {"float comp(vector, float)", kPrelude},
    {"float comp(normal, float)", kPrelude},
    {"void setcomp(output point, float, float)", kPrelude},
    {"void setcomp(output vector, float, float)", kPrelude},
    {"void setcomp(output normal, float, float)", kPrelude},
    {"color ctransform(string, color)", kPure},
    {"color ctransform(string, string, color)", kPure},

    // ---- matrix (RI 3.2) ------------------------------------------------------------------
    {"float comp(matrix, float, float)", kPure},
    {"void setcomp(output matrix, float, float, float)", kPure},
    {"float determinant(matrix)", kPure},
    {"matrix translate(matrix, vector)", kPure},
    {"matrix rotate(matrix, float, vector)", kPure},
    {"matrix scale(matrix, point)", kPure},

    // ---- strings (RI 3.2) -----------------------------------------------------------------
    {"void printf(string, ...any)", kSideEffect},
    {"string format(string, ...any)", kPure},
    {"string concat(string, string, ...)", kPure},
    {"float match(string, string)", kPure},

    // ---- shading and lighting: the lighting shadeops live in prelude.sl --------------------
    {"color ambient()", kLighting},
    {"color diffuse(normal)", kLighting},
    {"color specular(normal, vector, float)", kLighting},
    {"color phong(normal, vector, float)", kLighting},
    {"color specularbrdf(vector, normal, vector, float)", kPrelude}, // one light's term
    {"color trace(point, vector)", kPure},
    {"color trace(point, vector, params)", kPure}, // PRMan 11's "bias", "samples", …
    // Internal, for prelude.sl's ambient(): illuminance never visits ambient lights, so the
    // light loop hands their summed Cl to SL through this one intrinsic.
    {"color __ambientlights()", kNeedsLights},

    // ---- message passing: read another shader's parameters (resolved at group link) --------
    {"float atmosphere(string, output any)", kMessage},
    {"float displacement(string, output any)", kMessage},
    {"float lightsource(string, output any)", kMessage | kInIlluminance},
    {"float surface(string, output any)", kMessage},
    {"float incident(string, output any)", kMessage},
    {"float opposite(string, output any)", kMessage},

    // ---- renderer and shader information (RI 3.2) ------------------------------------------
    {"float attribute(string, output any)", kPure},
    {"float option(string, output any)", kPure},
    {"float rendererinfo(string, output any)", kPure},
    {"float textureinfo(string, string, output any)", kPure},
    {"string shadername()", kPure},
    {"string shadername(string)", kPure},

    // ---- textures: implicit (s, t), explicit (s, t), or four corners (s1, t1 … s4, t4) -----
    {"float texture(string, params)", kFilteredLookup | kReadsGlobals},
    {"float texture(string, float, float, params)", kFilteredLookup},
    {"float texture(string, float, float, float, float, float, float, float, float, params)",
     kCornerLookup},
    {"color texture(string, params)", kFilteredLookup | kReadsGlobals},
    {"color texture(string, float, float, params)", kFilteredLookup},
    {"color texture(string, float, float, float, float, float, float, float, float, params)",
     kCornerLookup},
    {"float environment(string, vector, params)", kFilteredLookup},
    {"float environment(string, vector, vector, vector, vector, params)", kCornerLookup},
    {"color environment(string, vector, params)", kFilteredLookup},
    {"color environment(string, vector, vector, vector, vector, params)", kCornerLookup},
    {"float shadow(string, point, params)", kFilteredLookup},
    {"float shadow(string, point, point, point, point, params)", kCornerLookup},

    // ---- ray-traced lookups (PRMan 11 and later) -------------------------------------------
    {"float occlusion(point, normal, float, params)", kPure},
    // Aqsis's occlusion over the shadow maps of a map file (its name first).
    {"float occlusion(string, point, normal, float, params)", kPure},
    {"color indirectdiffuse(point, normal, float, params)", kPure},
    {"color transmission(point, point, params)", kPure},
    {"float rayinfo(string, output any)", kPure},
    // PRMan 13's point clouds and PRMan 12's bake files: nothing is written, and a cloud is
    // never found (no point-cloud files here): bake3d gives 0, texture3d 0 with its "name",
    // output pairs unchanged (jit/interp/builtins_renderer.cpp).
    {"float bake3d(string, string, point, normal, params)", kPure},
    {"float texture3d(string, point, normal, params)", kPure},
    {"void bake(string, float, float, ...any)", kPure},
    // PRMan's image-based indirectdiffuse(envmap, N): no prefiltered map, so black.
    {"color indirectdiffuse(string, normal, params)", kPure},
    // PRMan 11's photon-map lookup and PRMan 13's point-based subsurface scattering read
    // files that are never found here: black, as for a missing map.
    {"color photonmap(string, point, normal, params)", kPure},
    {"color subsurface(point, normal, params)", kPure},
    // BMRT's ray queries, in the empty world the lookups above also see (prelude.sl).
    {"float raylevel()", kPrelude},
    {"float isshadowray()", kPrelude},
    {"float isindirectray()", kPrelude}, // 3Delight's
    {"color visibility(point, point)", kPrelude},
    {"float rayhittest(point, vector, output point, output vector)", kPrelude},
    {"color caustic(point, normal)", kPrelude},
    {"normal shadingnormal(normal)", kPrelude | kReadsGlobals}, // PRMan 13
    {"float fulltrace(point, vector, output color, output float, output point, output vector, "
     "output point, output vector)",
     kPrelude},
};

} // namespace

std::span<const BuiltinSpec> builtin_specs() {
    return kBuiltins;
}

} // namespace sljit
