// Parsing and loading the shaders of --light, --displacement and --atmosphere.
#include "tools/group_options.h"

#include "tools/run_output.h"

#include <cstdio>

namespace sljit::cli {

bool parse_shader_spec(const std::string& text, ShaderSpec& out, std::string& error) {
    out = ShaderSpec();
    size_t colon = text.find(".sl:");
    if (colon == std::string::npos) {
        out.path = text;
        return true;
    }
    out.path = text.substr(0, colon + 3);
    std::string rest = text.substr(colon + 4);
    size_t start = 0;
    while (start < rest.size()) {
        size_t comma = rest.find(',', start);
        std::string item = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        start = comma == std::string::npos ? rest.size() : comma + 1;
        size_t eq = item.find('=');
        if (eq == std::string::npos && !out.settings.empty()) {
            out.settings.back().second += "," + item; // the next component of a triple
            continue;
        }
        if (eq == std::string::npos || eq == 0) {
            error = "'" + item + "' in '" + text + "' is not name=value";
            return false;
        }
        out.settings.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
    return true;
}

bool load_group_shader(const ShaderSpec& spec, ir::ShaderKind kind, const char* option,
                       const CommonOptions& common, GroupShader& out) {
    auto c = compile_file(spec.path, common.compile);
    print_diagnostics(*c, common.quiet);
    if (!c->ok()) return false;
    const ir::Function* fn = nullptr;
    std::string found;
    for (const ir::Function& f : c->module.functions) {
        if (f.kind == kind && !fn) fn = &f;
        found += std::string(found.empty() ? "" : ", ") + ir::shader_kind_name(f.kind) + " " + f.name;
    }
    if (!fn) {
        std::fprintf(stderr, "sljit run: %s %s: the file defines no %s shader (%s)\n", option,
                     spec.path.c_str(), ir::shader_kind_name(kind),
                     found.empty() ? "it defines none" : ("it defines " + found).c_str());
        return false;
    }
    out.function = *fn;
    out.params.clear();
    for (const auto& [name, text] : spec.settings) {
        std::string error;
        ParamValue value;
        if (!parse_param_value(*fn, name, text, value, error)) {
            std::fprintf(stderr, "sljit run: %s %s: %s\n", option, spec.path.c_str(), error.c_str());
            return false;
        }
        out.params[name] = std::move(value);
    }
    return true;
}

bool take_group_option(const std::string& arg, const std::string& value, const char* command,
                       GroupSpecs& specs, bool& bad) {
    if (arg != "--light" && arg != "--displacement" && arg != "--atmosphere") return false;
    if (bad) return true;
    ShaderSpec spec;
    std::string error;
    if (!parse_shader_spec(value, spec, error)) {
        std::fprintf(stderr, "%s: %s %s\n", command, arg.c_str(), error.c_str());
        bad = true;
    } else if (arg == "--light") {
        specs.lights.push_back(std::move(spec));
    } else {
        (arg == "--displacement" ? specs.displacement : specs.atmosphere) = std::move(spec);
    }
    return true;
}

bool load_group(const GroupSpecs& specs, GroupShader surface, const CommonOptions& common,
                const char* command, Group& out) {
    if (surface.function.kind != ir::ShaderKind::Surface) {
        std::fprintf(stderr, "%s: --light, --displacement and --atmosphere go with a surface "
                             "shader; @%s is a %s shader\n",
                     command, surface.function.name.c_str(), ir::shader_kind_name(surface.function.kind));
        return false;
    }
    out = Group();
    out.surface = std::move(surface);
    for (const ShaderSpec& spec : specs.lights)
        if (!load_group_shader(spec, ir::ShaderKind::Light, "--light", common, out.lights.emplace_back()))
            return false;
    if (specs.displacement && !load_group_shader(*specs.displacement, ir::ShaderKind::Displacement,
                                                 "--displacement", common, out.displacement.emplace()))
        return false;
    if (specs.atmosphere && !load_group_shader(*specs.atmosphere, ir::ShaderKind::Volume,
                                               "--atmosphere", common, out.atmosphere.emplace()))
        return false;
    return true;
}

} // namespace sljit::cli
