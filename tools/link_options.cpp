// Command-line settings to link options, and the link report as one line.
#include "tools/link_options.h"

#include <cstdio>

namespace sljit::cli {

link::LinkOptions link_options(const ir::Function& fn,
                               const std::map<std::string, interp::ParamValue>& params,
                               const std::vector<std::string>* outputs) {
    link::LinkOptions o;
    for (const auto& [name, value] : params) {
        ir::SlotId s = fn.find_slot(name);
        if (s == ir::kNoSlot) continue;
        const ir::Slot& slot = fn.slots[s];
        if (slot.kind != ir::SlotKind::Param || slot.output || slot.type.varying) continue;
        o.params[name] = link::Binding{value.numbers, value.text, value.is_string};
    }
    if (outputs) o.outputs = *outputs;
    return o;
}

bool link_shader_for(ir::Function& fn, const std::map<std::string, interp::ParamValue>& params,
                     const std::vector<std::string>* outputs, const char* command,
                     link::LinkReport* report) {
    link::LinkReport r = link::link_shader(fn, link_options(fn, params, outputs));
    for (const std::string& e : r.errors) std::fprintf(stderr, "%s: %s\n", command, e.c_str());
    bool ok = r.errors.empty();
    if (report) *report = std::move(r);
    return ok;
}

bool link_group(Group& group, const char* command) {
    bool ok = true;
    for (std::optional<GroupShader>* s : {&group.displacement, &group.surface, &group.atmosphere})
        if (*s) ok = link_shader_for((*s)->function, (*s)->params, nullptr, command) && ok;
    for (GroupShader& l : group.lights) ok = link_shader_for(l.function, l.params, nullptr, command) && ok;
    return ok;
}

std::vector<std::string> default_outputs(ir::ShaderKind kind) {
    switch (kind) {
    case ir::ShaderKind::Displacement: return {"P", "N"};
    case ir::ShaderKind::Light: return {"L", "Cl", "Ol"};
    case ir::ShaderKind::Imager: return {"Ci", "Oi", "alpha"};
    case ir::ShaderKind::Transformation: return {"P"};
    case ir::ShaderKind::Surface:
    case ir::ShaderKind::Volume: break;
    }
    return {"Ci", "Oi"};
}

namespace {

std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

} // namespace

std::string describe(const link::LinkReport& r) {
    std::string out;
    auto part = [&](const std::string& p) { out += (out.empty() ? "" : "; ") + p; };
    if (!r.folded_params.empty()) part("folded " + join(r.folded_params));
    if (!r.dropped_outputs.empty()) part("dropped " + join(r.dropped_outputs));
    if (r.pow_rewrites) part(std::to_string(r.pow_rewrites) + " pow as multiplies");
    part(std::to_string(r.insts_before) + " -> " + std::to_string(r.insts_after) + " instructions");
    return out;
}

} // namespace sljit::cli
