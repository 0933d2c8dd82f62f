// `sljit run FILE.sl`: shades a grid of points (like OSL's testshade) on a backend — the
// reference interpreter or a JIT — one shader, or a surface with its lights, displacement
// and atmosphere, linked for the given parameter values — and writes the variables asked for.
#include "tools/backends.h"
#include "tools/bench/parallel_shade.h"
#include "tools/cli_options.h"
#include "tools/grid.h"
#include "tools/group_options.h"
#include "tools/image_output.h"
#include "tools/link_options.h"
#include "tools/run_output.h"
#include "tools/texture_setup.h"

#include "jit/interp/interpreter.h"

#include "frontend/passes/util.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

namespace sljit::cli {

namespace {

struct RunArgs {
    CommonOptions common;
    GridSize grid;
    std::string backend = "interp";
    std::string shader;
    std::string csv_path;
    std::string image_path; // -o
    std::vector<std::string> vars = {"Ci"};
    std::vector<std::pair<std::string, std::string>> sets;
    GroupSpecs group;
    uint32_t seed = 0;
    int threads = 1;
    bool specialize = true; // the link step; --no-specialize runs the generic code
    bool bad = false;
};

// With --threads the grid is shaded in slices of this many points, as a renderer would hand
// them out; results do not depend on the slicing (random() is keyed by the grid index).
constexpr size_t kThreadSlicePoints = 4096;

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    size_t start = 0;
    for (size_t i = 0; i <= s.size(); ++i) {
        if (i == s.size() || s[i] == sep) {
            out.push_back(s.substr(start, i - start));
            start = i + 1;
        }
    }
    return out;
}


bool run_option(void* ctx, int argc, char** argv, int& i, int) {
    auto& a = *static_cast<RunArgs*>(ctx);
    std::string arg = argv[i];
    auto value = [&] { return option_value("sljit run", argc, argv, i, a.bad); };
    if (arg == "--light" || arg == "--displacement" || arg == "--atmosphere") {
        std::string text = value();
        take_group_option(arg, text, "sljit run", a.group, a.bad);
    } else if (arg == "--grid") {
        std::string g = value();
        if (!a.bad && !parse_grid(g, a.grid)) {
            std::fprintf(stderr, "sljit run: --grid wants WxH (1..16384 each), not '%s'\n", g.c_str());
            a.bad = true;
        }
    } else if (arg == "--backend") {
        a.backend = value();
    } else if (arg == "--target") {
        a.backend = backend_for_target(value());
    } else if (arg == "--shader") {
        a.shader = value();
    } else if (arg == "--csv") {
        a.csv_path = value();
    } else if (arg == "-o") {
        a.image_path = value();
    } else if (arg == "--vars") {
        a.vars = split(value(), ',');
    } else if (arg == "--threads") {
        std::string n = value();
        char* end = nullptr;
        long t = std::strtol(n.c_str(), &end, 10);
        if (!a.bad && (n.empty() || *end || t < 1 || t > 1024)) {
            std::fprintf(stderr, "sljit run: --threads wants a number in [1, 1024], not '%s'\n", n.c_str());
            a.bad = true;
        }
        a.threads = int(t);
    } else if (arg == "--no-specialize") {
        a.specialize = false;
    } else if (arg == "--seed") {
        a.seed = static_cast<uint32_t>(std::strtoul(value().c_str(), nullptr, 10));
    } else if (arg == "--set") {
        std::string s = value();
        size_t eq = s.find('=');
        if (!a.bad && (eq == std::string::npos || eq == 0)) {
            std::fprintf(stderr, "sljit run: --set wants name=value, not '%s'\n", s.c_str());
            a.bad = true;
        } else if (!a.bad) {
            a.sets.emplace_back(s.substr(0, eq), s.substr(eq + 1));
        }
    } else {
        return false;
    }
    return true;
}

const char* kUsage =
    "usage: sljit run FILE.sl [-I dir] [-D name[=value]] [--shader NAME] [--grid WxH]\n"
    "                 [--backend interp|interp64|avx2|avx512 | --target auto|avx2|avx512]\n"
    "                 [--threads N] [--no-specialize]\n"
    "                 [--set name=value]... [--vars Ci,Oi,...]\n"
    "                 [--csv out.csv] [-o out.exr] [--seed N] [--light L.sl[:name=value,...]]...\n"
    "                 [--displacement D.sl[:...]] [--atmosphere A.sl[:...]]\n";

// A global of --vars that the shader writes only in branches its instance values never take
// is gone after the link step; unspecialized, it keeps its starting value, zero, on every
// backend. So it is written as zero rather than reported missing.
template <typename T>
void add_folded_outputs(const ir::Function& unlinked, const std::vector<std::string>& vars,
                        BasicBatch<T>& batch) {
    for (const std::string& name : vars) {
        if (batch.find(name)) continue;
        const ir::SlotId id = unlinked.find_slot(name);
        if (id == ir::kNoSlot) continue;
        const ir::Slot& slot = unlinked.slots[id];
        if (slot.kind != ir::SlotKind::Global || slot.type.is_array() || slot.type.kind == ir::Kind::Str ||
            !passes::writes_slot(unlinked, id))
            continue;
        auto& var = batch.add(name, ir::component_count(slot.type.kind));
        for (int c = 0; c < var.components; ++c)
            for (size_t i = 0; i < batch.count(); ++i) var.at(c, i) = T(0);
    }
}

// Runs the compiled shader (or group) on the grid, in slices on --threads threads.
template <typename T>
int shade(const CompiledShader& shader, const ir::Function& unlinked, const RunArgs& a,
          const interp::RunOptions& opts) {
    BasicBatch<T> batch = make_grid<T>(a.grid);
    std::vector<std::string> errors;
    if (a.threads > 1) {
        auto slices = slice_batch(batch, kThreadSlicePoints);
        std::string error;
        if (shade_slices(shader, slices, opts, a.threads, error) < 0) errors.push_back(error);
        else gather_slices(slices, batch);
    } else {
        errors = shader.run(batch, opts);
    }
    for (const std::string& e : errors) std::fprintf(stderr, "sljit run: %s\n", e.c_str());
    if (opts.warnings)
        for (const std::string& w : *opts.warnings)
            std::fprintf(stderr, "sljit run: warning: %s\n", w.c_str());
    if (!errors.empty()) return 1;
    add_folded_outputs(unlinked, a.vars, batch);
    std::string table, error;
    if (!a.image_path.empty()) {
        if (!write_image(batch, a.grid, a.vars, a.image_path, error)) {
            std::fprintf(stderr, "sljit run: %s\n", error.c_str());
            return 1;
        }
        if (a.csv_path.empty()) return 0; // the image instead of CSV on stdout
    }
    if (!format_csv(batch, a.grid, a.vars, table, error)) {
        std::fprintf(stderr, "sljit run: %s\n", error.c_str());
        return 1;
    }
    if (a.csv_path.empty()) {
        std::fwrite(table.data(), 1, table.size(), stdout);
        return 0;
    }
    if (!write_file_atomically(a.csv_path, table, error)) {
        std::fprintf(stderr, "sljit run: %s\n", error.c_str());
        return 1;
    }
    return 0;
}

} // namespace

int cmd_run(int argc, char** argv) {
    RunArgs a;
    if (!parse_common(argc, argv, 2, a.common, run_option, &a) || a.bad) return 2;
    if (a.common.files.size() != 1) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    std::string why;
    if (!backend_available(a.backend, why)) {
        std::fprintf(stderr, "sljit run: %s\n", why.c_str());
        return 2;
    }
    auto c = compile_file(a.common.files[0], a.common.compile);
    print_diagnostics(*c, a.common.quiet);
    if (!c->ok()) return 1;
    const ir::Function* fn = nullptr;
    for (const ir::Function& f : c->module.functions)
        if (a.shader.empty() ? !fn : f.name == a.shader) fn = &f;
    if (!fn) {
        std::fprintf(stderr, "sljit run: %s\n",
                     a.shader.empty() ? "the file defines no shader"
                                      : ("no shader named '" + a.shader + "' in the file").c_str());
        return 1;
    }
    interp::RunOptions opts;
    opts.spaces = grid_spaces();
    opts.seed = a.seed;
    std::unique_ptr<TextureService> textures = make_texture_service();
    opts.textures = textures.get();
    std::vector<std::string> warnings;
    opts.warnings = &warnings;
    std::string error;
    for (const auto& [name, text] : a.sets) {
        interp::ParamValue value;
        if (!parse_param_value(*fn, name, text, value, error)) {
            std::fprintf(stderr, "sljit run: --set %s: %s\n", name.c_str(), error.c_str());
            return 2;
        }
        opts.params[name] = value;
    }
    std::optional<Group> group;
    if (!a.group.empty()) {
        if (!load_group(a.group, GroupShader{*fn, std::move(opts.params)}, a.common, "sljit run",
                        group.emplace()))
            return 2;
        opts.params.clear();
    }
    // The link step: each shader specialized for its instance values. Alone, the surface keeps
    // only the outputs of --vars; in a group every output stays (message passing reads them).
    ir::Function linked = *fn;
    if (a.specialize && !(group ? link_group(*group, "sljit run")
                                : link_shader_for(linked, opts.params, &a.vars, "sljit run")))
        return 1;
    std::vector<std::string> errors;
    std::unique_ptr<CompiledShader> shader = group ? compile_group_for_backend(a.backend, *group, errors)
                                                   : compile_for_backend(a.backend, linked, errors);
    for (const std::string& e : errors) std::fprintf(stderr, "sljit run: %s\n", e.c_str());
    if (!shader) return 1;
    // printf's text goes to stdout, but to stderr when the CSV table does (kept parseable).
    std::string printed;
    if (a.csv_path.empty() && a.image_path.empty()) opts.print_output = &printed;
    int status = shader->is_double() ? shade<double>(*shader, *fn, a, opts)
                                     : shade<float>(*shader, *fn, a, opts);
    std::fwrite(printed.data(), 1, printed.size(), stderr);
    return status;
}

} // namespace sljit::cli
