// The backend-neutral rules of a shader group: which shader may fill which role, which lights
// are ambient, and how illuminance's category selector picks lights.
#include "jit/group.h"

namespace sljit {

namespace {

void check_role(const std::optional<GroupShader>& member, ir::ShaderKind want, const char* role,
                std::vector<std::string>& errors) {
    if (member && member->function.kind != want)
        errors.push_back(std::string("the ") + role + " shader @" + member->function.name + " is a " +
                         ir::shader_kind_name(member->function.kind) + " shader, not a " +
                         ir::shader_kind_name(want) + " shader");
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    return s;
}

// Calls f(name) for each non-empty comma-separated name of `list`, trimmed.
template <class F> void for_each_name(std::string_view list, F&& f) {
    while (!list.empty()) {
        size_t comma = list.find(',');
        std::string_view name = trim(list.substr(0, comma));
        if (!name.empty()) f(name);
        if (comma == std::string_view::npos) break;
        list.remove_prefix(comma + 1);
    }
}

bool has_category(std::string_view light_categories, std::string_view name) {
    bool found = false;
    for_each_name(light_categories, [&](std::string_view c) { found = found || c == name; });
    return found;
}

} // namespace

std::vector<std::string> check_group(const Group& group) {
    std::vector<std::string> errors;
    check_role(group.displacement, ir::ShaderKind::Displacement, "displacement", errors);
    check_role(group.surface, ir::ShaderKind::Surface, "surface", errors);
    check_role(group.atmosphere, ir::ShaderKind::Volume, "atmosphere", errors);
    for (const GroupShader& light : group.lights)
        if (light.function.kind != ir::ShaderKind::Light)
            errors.push_back("the light @" + light.function.name + " is a " +
                             ir::shader_kind_name(light.function.kind) + " shader, not a light shader");
    return errors;
}

bool is_ambient_light(const ir::Function& light) {
    bool lights_a_direction = false;
    ir::walk(light, [&](const ir::Inst& i) {
        if (i.op == ir::Opcode::Illuminate || i.op == ir::Opcode::Solar) lights_a_direction = true;
    });
    return !lights_a_direction;
}

std::optional<std::string> static_light_category(const ir::Function& light, const ParamMap& params) {
    ir::SlotId slot = light.find_slot("__category");
    if (slot == ir::kNoSlot || light.slots[slot].kind != ir::SlotKind::Param ||
        light.slots[slot].type.kind != ir::Kind::Str)
        return std::string();
    if (auto it = params.find("__category"); it != params.end() && it->second.is_string)
        return it->second.text;
    // After folding, a constant default is `%v = const u.str "…"; store $__category, %v`.
    const ir::Region& init = light.slots[slot].init;
    for (auto store = init.insts.rbegin(); store != init.insts.rend(); ++store) {
        if (store->op != ir::Opcode::Store || store->slot != slot) continue;
        for (const ir::Inst& def : init.insts)
            if (def.op == ir::Opcode::Const && def.result == store->ops[0]) return def.name;
        return std::nullopt;
    }
    return std::string(); // no initializer: the empty string
}

bool category_matches(std::string_view selector, std::string_view light_categories) {
    bool any_wanted = false, wanted = false, excluded = false;
    for_each_name(selector, [&](std::string_view name) {
        if (name.front() == '-') {
            excluded = excluded || has_category(light_categories, trim(name.substr(1)));
        } else {
            any_wanted = true;
            wanted = wanted || has_category(light_categories, name);
        }
    });
    return (!any_wanted || wanted) && !excluded;
}

} // namespace sljit
