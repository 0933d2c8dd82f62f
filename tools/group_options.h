// The shader-group options of `sljit run`: --light FILE.sl[:name=value,…], --displacement,
// --atmosphere — parsing the argument, compiling the file, picking and typing its shader.
#pragma once

#include "tools/cli_options.h"

#include "jit/group.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sljit::cli {

// One such argument: the file, then after a colon the instance's settings, comma-separated
// (`pointlight.sl:intensity=2,lightcolor=1,0.5,0`: an item without '=' continues the value
// before it, so triples need no quoting). Settings are recognised only after a name ending
// in ".sl".
struct ShaderSpec {
    std::string path;
    std::vector<std::pair<std::string, std::string>> settings;
};

// False with a message when a setting is not name=value.
bool parse_shader_spec(const std::string& text, ShaderSpec& out, std::string& error);

// Compiles spec.path (with the command's -I/-D), prints its diagnostics, and takes its
// first shader of `kind` with the settings checked against its parameters as --set checks
// them. `option` names the flag in messages. False after printing why.
bool load_group_shader(const ShaderSpec& spec, ir::ShaderKind kind, const char* option,
                       const CommonOptions& common, GroupShader& out);

// All three options of one command line.
struct GroupSpecs {
    std::vector<ShaderSpec> lights;
    std::optional<ShaderSpec> displacement, atmosphere;
    bool empty() const { return lights.empty() && !displacement && !atmosphere; }
};

// Takes `arg` and its `value` when `arg` is --light, --displacement or --atmosphere (returns
// false when it is none of them). A malformed value is reported, prefixed by `command`, and
// sets `bad`.
bool take_group_option(const std::string& arg, const std::string& value, const char* command,
                       GroupSpecs& specs, bool& bad);

// The group around `surface` (a surface shader with its instance values): the shaders of
// `specs`, each loaded as load_group_shader does. False after printing why.
bool load_group(const GroupSpecs& specs, GroupShader surface, const CommonOptions& common,
                const char* command, Group& out);

} // namespace sljit::cli
