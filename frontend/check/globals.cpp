// Tables of shading globals per shader kind.
#include "frontend/check/globals.h"

#include <array>
#include <iterator>

namespace sljit {

namespace {

constexpr Detail U = Detail::Uniform;
constexpr Detail V = Detail::Varying;
constexpr BaseType F = BaseType::Float;
constexpr BaseType P = BaseType::Point;
constexpr BaseType Vec = BaseType::Vector;
constexpr BaseType N = BaseType::Normal;
constexpr BaseType C = BaseType::Color;

// Surface shaders may move P and N (bump mapping in the surface), as PRMan allows.
constexpr GlobalVar kSurface[] = {
    {"Cs", C, V, false},  {"Os", C, V, false},     {"P", P, V, true},       {"dPdu", Vec, V, false},
    {"dPdv", Vec, V, false}, {"N", N, V, true},    {"Ng", N, V, false},     {"u", F, V, false},
    {"v", F, V, false},   {"du", F, V, false},     {"dv", F, V, false},     {"s", F, V, false},
    {"t", F, V, false},   {"L", Vec, V, false},    {"Cl", C, V, false},     {"Ol", C, V, false},
    {"I", Vec, V, false}, {"E", P, U, false},      {"Ci", C, V, true},      {"Oi", C, V, true},
    {"alpha", F, V, false}, {"ncomps", F, U, false}, {"time", F, U, false}, {"dtime", F, U, false},
    {"dPdtime", Vec, V, false},
};

// Lights of later renderers also see the lit surface's I and, as Ns, its shading normal
// (Aqsis's lights, PRMan's from 11 on): their values where the light runs for a surface.
// A light may normalize its N (BMRT's arealight.sl: N = normalize(N)), its own copy.
constexpr GlobalVar kLight[] = {
    {"P", P, V, false},   {"dPdu", Vec, V, false}, {"dPdv", Vec, V, false}, {"N", N, V, true},
    {"Ng", N, V, false},  {"u", F, V, false},      {"v", F, V, false},      {"du", F, V, false},
    {"dv", F, V, false},  {"s", F, V, false},      {"t", F, V, false},      {"Ps", P, V, false},
    {"E", P, U, false},   {"L", Vec, V, true},     {"Cl", C, V, true},      {"Ol", C, V, true},
    {"ncomps", F, U, false}, {"time", F, U, false}, {"dtime", F, U, false}, {"I", Vec, V, false},
    {"Ns", N, V, false},
};

constexpr GlobalVar kDisplacement[] = {
    {"P", P, V, true},    {"dPdu", Vec, V, false}, {"dPdv", Vec, V, false}, {"N", N, V, true},
    {"Ng", N, V, false},  {"I", Vec, V, false},    {"E", P, U, false},      {"u", F, V, false},
    {"v", F, V, false},   {"du", F, V, false},     {"dv", F, V, false},     {"s", F, V, false},
    {"t", F, V, false},   {"ncomps", F, U, false}, {"time", F, U, false},   {"dtime", F, U, false},
    {"dPdtime", Vec, V, false},
};

constexpr GlobalVar kVolume[] = {
    {"P", P, V, false},   {"I", Vec, V, false},    {"E", P, U, false},      {"Ci", C, V, true},
    {"Oi", C, V, true},   {"L", Vec, V, false},    {"Cl", C, V, false},     {"Ol", C, V, false},
    {"ncomps", F, U, false}, {"time", F, U, false}, {"dtime", F, U, false},
};

// RI Spec imagers see only P, Ci, Oi and alpha; BMRT and Aqsis also gave them the pixel's
// position as u, v and s, t over the image (with du, dv), which film-grain and vignette
// imagers of their collections read. Here they are the grid's (README.md, the grid).
constexpr GlobalVar kImager[] = {
    {"P", P, V, false},   {"Ci", C, V, true},      {"Oi", C, V, true},      {"alpha", F, V, true},
    {"u", F, V, false},   {"v", F, V, false},      {"du", F, V, false},     {"dv", F, V, false},
    {"s", F, V, false},   {"t", F, V, false},      {"ncomps", F, U, false}, {"time", F, U, false},
    {"dtime", F, U, false},
};

constexpr GlobalVar kTransformation[] = {
    {"P", P, V, true}, {"time", F, U, false}, {"dtime", F, U, false},
};

// Union of the above, for functions defined at file scope.
constexpr GlobalVar kAny[] = {
    {"Cs", C, V, false},  {"Os", C, V, false},     {"P", P, V, true},       {"dPdu", Vec, V, false},
    {"dPdv", Vec, V, false}, {"N", N, V, true},    {"Ng", N, V, false},     {"u", F, V, false},
    {"v", F, V, false},   {"du", F, V, false},     {"dv", F, V, false},     {"s", F, V, false},
    {"t", F, V, false},   {"L", Vec, V, true},     {"Cl", C, V, true},      {"Ol", C, V, true},
    {"I", Vec, V, false}, {"E", P, U, false},      {"Ci", C, V, true},      {"Oi", C, V, true},
    {"Ps", P, V, false},  {"alpha", F, V, true},   {"ncomps", F, U, false}, {"time", F, U, false},
    {"dtime", F, U, false}, {"dPdtime", Vec, V, false}, {"Ns", N, V, false},
};

} // namespace

std::span<const GlobalVar> globals_for(ShaderKind kind) {
    switch (kind) {
    case ShaderKind::Surface: return kSurface;
    case ShaderKind::Light: return kLight;
    case ShaderKind::Displacement: return kDisplacement;
    case ShaderKind::Volume: return kVolume;
    case ShaderKind::Imager: return kImager;
    case ShaderKind::Transformation: return kTransformation;
    case ShaderKind::None: return kAny;
    }
    return kAny;
}

bool is_global_name(std::string_view name) {
    // The names as views, their lengths taken once: a length test rejects most candidates
    // without touching their characters (locals are declared often, and inlining redeclares).
    static const auto kNames = [] {
        std::array<std::string_view, std::size(kAny)> names;
        for (size_t k = 0; k < names.size(); ++k) names[k] = kAny[k].name;
        return names;
    }();
    for (std::string_view g : kNames)
        if (g == name) return true;
    return false;
}

} // namespace sljit
