// A shader group: the displacement, surface, lights and atmosphere that shade one piece of
// geometry, each an IR function with its own instance parameter values (DESIGN.md).
#pragma once

#include "frontend/ir/ir.h"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sljit {

// An instance parameter value: numbers (1, 3 or 16 per element, elements in order for
// arrays) or a string (for string parameters). A varying parameter also takes one value per
// point, laid out as the batch lays out variables: numbers[(element * components + c) * count
// + i].
struct ParamValue {
    std::vector<float> numbers;
    std::string text;
    bool is_string = false;

    ParamValue() = default;
    ParamValue(std::vector<float> v) : numbers(std::move(v)) {}
    ParamValue(const char* s) : text(s), is_string(true) {}
    ParamValue(std::string s) : text(std::move(s)), is_string(true) {}
};

// Parameter name → override, applied right after that parameter's own initializer (so later
// defaults that read the parameter see the override).
using ParamMap = std::map<std::string, ParamValue>;

// One shader of a group: its IR after the pass pipeline, and this instance's overrides.
struct GroupShader {
    ir::Function function;
    ParamMap params;
};

// Shaders run in this order on a batch: displacement, surface (whose illuminance loops run
// the lights), atmosphere. Every member is optional; a group without a surface runs its
// displacement and atmosphere only.
struct Group {
    std::optional<GroupShader> displacement; // a displacement shader
    std::optional<GroupShader> surface;      // a surface shader
    std::vector<GroupShader> lights;         // light shaders, in the order illuminance visits them
    std::optional<GroupShader> atmosphere;   // a volume shader
};

// The problems with the group's make-up, one message each (a surface given as a light, …).
std::vector<std::string> check_group(const Group& group);

// An ambient light has no illuminate or solar statement: its L is 0, illuminance never visits
// it, and ambient() sums its Cl (the seed: "lights where L = (0,0,0)").
bool is_ambient_light(const ir::Function& light);

// The light's `__category` when it is known without running the light: the instance's
// override, or a default that is a constant string. nullopt when the default is computed;
// "" when the light has no such parameter.
std::optional<std::string> static_light_category(const ir::Function& light, const ParamMap& params);

// Whether a light of categories `light_categories` (its __category: names separated by
// commas) takes part in `illuminance(selector, …)`. PRMan's rules: an empty selector takes
// every light; otherwise the selector is a comma-separated list where a plain name takes the
// lights that have that category and "-name" the lights that do not. A light matches when it
// has one of the plain names (or there is none) and none of the excluded ones. Names are
// trimmed of spaces.
bool category_matches(std::string_view selector, std::string_view light_categories);

} // namespace sljit
