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

} // namespace sljit::cli
