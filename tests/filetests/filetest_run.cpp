// `//! test run`: the float interpreter is the oracle; each backend must agree with it on
// every lane of every compared variable (bit for bit unless the file states a tolerance).
#include "tests/filetests/filetest_run.h"

#include "tools/backends.h"
#include "tools/grid.h"
#include "tools/run_output.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace sljit::filetest {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string cur;
    std::istringstream in(s);
    while (std::getline(in, cur, sep)) {
        size_t b = cur.find_first_not_of(" \t"), e = cur.find_last_not_of(" \t");
        if (b != std::string::npos) out.push_back(cur.substr(b, e - b + 1));
    }
    return out;
}

bool parse_float(const std::string& s, float& out) {
    char* end = nullptr;
    out = std::strtof(s.c_str(), &end);
    return !s.empty() && *end == '\0';
}

bool parse_at(const std::string& text, AtExpectation& at) {
    // "X,Y VAR = a, b, c [tol T]"
    std::istringstream in(text);
    std::string xy, eq;
    if (!(in >> xy >> at.var >> eq) || eq != "=") return false;
    auto coords = split(xy, ',');
    if (coords.size() != 2) return false;
    at.x = std::strtoul(coords[0].c_str(), nullptr, 10);
    at.y = std::strtoul(coords[1].c_str(), nullptr, 10);
    std::string rest;
    std::getline(in, rest);
    size_t tol = rest.find("tol");
    if (tol != std::string::npos) {
        std::istringstream t(rest.substr(tol + 3));
        if (!(t >> at.tol)) return false;
        rest = rest.substr(0, tol);
    }
    for (const std::string& v : split(rest, ',')) {
        float f;
        if (!parse_float(v, f)) return false;
        at.values.push_back(f);
    }
    return !at.values.empty();
}

// Where a backend's printf text first departs from the interpreter's: that line of each.
std::string first_difference(const std::string& got, const std::string& want) {
    size_t at = 0;
    while (at < got.size() && at < want.size() && got[at] == want[at]) ++at;
    size_t start = want.rfind('\n', at == 0 ? 0 : at - 1);
    start = start == std::string::npos || at == 0 ? 0 : start + 1;
    auto line = [&](const std::string& s) {
        if (start >= s.size()) return std::string("(the end)");
        return "\"" + s.substr(start, s.find('\n', start) - start) + "\"";
    };
    return "printf text differs at byte " + std::to_string(at) + ": " + line(got) +
           ", the interpreter printed " + line(want) + "\n";
}

bool same(float a, float b, float tol) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    if (tol == 0) return a == b;
    return std::fabs(a - b) <= tol * std::max(1.0f, std::fabs(b));
}

std::string lane_name(const cli::GridSize& g, size_t i) {
    return "(" + std::to_string(i % g.width) + "," + std::to_string(i / g.width) + ")";
}

// Up to five differences between a backend's variable and the interpreter's.
std::string compare(const std::string& backend, const std::string& var, const Batch& got,
                    const Batch& want, const cli::GridSize& grid, float tol) {
    const auto* g = got.find(var);
    const auto* w = want.find(var);
    if (!w) return "";
    if (!g) return backend + ": " + var + " was not written\n";
    if (g->components != w->components) return backend + ": " + var + " has other components\n";
    std::string out;
    int shown = 0;
    for (int c = 0; c < w->components; ++c)
        for (size_t i = 0; i < want.count(); ++i) {
            if (same(g->at(c, i), w->at(c, i), tol)) continue;
            if (shown++ < 5) {
                char buf[160];
                std::snprintf(buf, sizeof buf, "%s: %s[%d] at %s is %.9g, the interpreter says %.9g\n",
                              backend.c_str(), var.c_str(), c, lane_name(grid, i).c_str(),
                              double(g->at(c, i)), double(w->at(c, i)));
                out += buf;
            }
        }
    if (shown > 5) out += backend + ": " + var + ": " + std::to_string(shown - 5) + " more differences\n";
    return out;
}

} // namespace

bool parse_run_line(const std::string& line, RunSpec& spec, bool& handled, std::string& error) {
    handled = true;
    auto value = [&](const char* key) { return line.substr(std::string(key).size()); };
    if (line.rfind("grid:", 0) == 0) {
        auto wh = split(value("grid:"), 'x');
        if (wh.size() != 2 || !(spec.width = std::strtoul(wh[0].c_str(), nullptr, 10)) ||
            !(spec.height = std::strtoul(wh[1].c_str(), nullptr, 10))) {
            error = "//! grid: wants WxH";
            return false;
        }
    } else if (line.rfind("set:", 0) == 0) {
        auto words = split(value("set:"), ' ');
        std::string s = words.size() == 1 ? words[0] : "";
        size_t eq = s.find('=');
        if (eq == std::string::npos || eq == 0) {
            error = "//! set: wants name=value";
            return false;
        }
        spec.sets.emplace_back(s.substr(0, eq), s.substr(eq + 1));
    } else if (line.rfind("vars:", 0) == 0) {
        spec.vars = split(value("vars:"), ',');
    } else if (line.rfind("tol:", 0) == 0) {
        auto words = split(value("tol:"), ' ');
        if (words.empty() || !parse_float(words[0], spec.tol)) {
            error = "//! tol: wants a number";
            return false;
        }
    } else if (line.rfind("light:", 0) == 0) {
        auto words = split(value("light:"), ' ');
        if (words.empty()) {
            error = "//! light: wants a light shader's name, then name=value settings";
            return false;
        }
        RunSpec::Light light{words[0], {}};
        for (size_t k = 1; k < words.size(); ++k) {
            size_t eq = words[k].find('=');
            if (eq == std::string::npos || eq == 0) {
                error = "//! light: settings are name=value, not '" + words[k] + "'";
                return false;
            }
            light.sets.emplace_back(words[k].substr(0, eq), words[k].substr(eq + 1));
        }
        spec.lights.push_back(std::move(light));
    } else if (line.rfind("targets:", 0) == 0) {
        spec.targets = split(value("targets:"), ' ');
    } else if (line.rfind("at:", 0) == 0) {
        AtExpectation at;
        if (!parse_at(value("at:"), at)) {
            error = "//! at: wants 'X,Y VAR = a[, b, c] [tol T]', not '" + value("at:") + "'";
            return false;
        }
        spec.at.push_back(std::move(at));
    } else {
        handled = false;
    }
    return true;
}

// `sets` parsed against `fn`'s parameters, as sljit run --set does.
std::string bind(const ir::Function& fn, const std::vector<std::pair<std::string, std::string>>& sets,
                 const char* what, ParamMap& out) {
    for (const auto& [name, text] : sets) {
        std::string error;
        interp::ParamValue v;
        if (!cli::parse_param_value(fn, name, text, v, error)) return std::string(what) + error + "\n";
        out[name] = v;
    }
    return "";
}

std::string run_shader_test(const ir::Module& module, const RunSpec& spec, std::string& notes) {
    // With lights, the surface is the file's first shader that is not a light.
    const ir::Function* first = &module.functions.front();
    if (!spec.lights.empty())
        for (const ir::Function& f : module.functions)
            if (f.kind != ir::ShaderKind::Light) {
                first = &f;
                break;
            }
    const ir::Function& fn = *first;
    cli::GridSize grid{spec.width, spec.height};
    interp::RunOptions opts;
    if (std::string e = bind(fn, spec.sets, "//! set: ", opts.params); !e.empty()) return e;
    Group group;
    for (const RunSpec::Light& l : spec.lights) {
        const ir::Function* light = nullptr;
        for (const ir::Function& f : module.functions)
            if (f.name == l.shader && f.kind == ir::ShaderKind::Light) light = &f;
        if (!light) return "//! light: the file has no light shader named " + l.shader + "\n";
        GroupShader s{*light, {}};
        if (std::string e = bind(*light, l.sets, "//! light: ", s.params); !e.empty()) return e;
        group.lights.push_back(std::move(s));
    }
    if (!spec.lights.empty()) {
        group.surface = GroupShader{fn, std::move(opts.params)};
        opts.params.clear();
    }
    // printf's text too: every backend must print the interpreter's, in its order.
    auto run_on = [&](const std::string& backend, Batch& batch, std::string& printed) -> std::string {
        std::vector<std::string> errors;
        auto shader = spec.lights.empty() ? cli::compile_for_backend(backend, fn, errors)
                                          : cli::compile_group_for_backend(backend, group, errors);
        interp::RunOptions with_output = opts;
        with_output.print_output = &printed;
        if (shader) errors = shader->run(batch, with_output);
        return errors.empty() ? "" : backend + ": " + errors.front() + "\n";
    };

    Batch oracle = cli::make_grid<float>(grid);
    std::string oracle_printed;
    if (std::string e = run_on("interp", oracle, oracle_printed); !e.empty()) return e;
    std::string failures;
    for (const AtExpectation& at : spec.at) {
        const auto* var = oracle.find(at.var);
        size_t i = at.y * grid.width + at.x;
        if (!var || i >= oracle.count() || size_t(var->components) != at.values.size()) {
            failures += "//! at: " + at.var + " at (" + std::to_string(at.x) + "," +
                        std::to_string(at.y) + ") does not exist or has another size\n";
            continue;
        }
        for (int c = 0; c < var->components; ++c)
            if (!same(var->at(c, i), at.values[c], at.tol)) {
                char buf[160];
                std::snprintf(buf, sizeof buf, "interp: %s[%d] at (%zu,%zu) is %.9g, expected %.9g\n",
                              at.var.c_str(), c, at.x, at.y, double(var->at(c, i)),
                              double(at.values[c]));
                failures += buf;
            }
    }

    std::vector<std::string> targets = spec.targets;
    if (targets.empty())
        for (const std::string& b : cli::backend_names())
            if (b != "interp" && b != "interp64") targets.push_back(b);
    for (const std::string& t : targets) {
        if (t == "interp") continue;
        std::string why;
        if (!cli::backend_available(t, why)) {
            notes += "skipped " + t + ": " + why + "\n";
            continue;
        }
        Batch b = cli::make_grid<float>(grid);
        std::string printed;
        if (std::string e = run_on(t, b, printed); !e.empty()) {
            failures += e;
            continue;
        }
        if (printed != oracle_printed) failures += t + ": " + first_difference(printed, oracle_printed);
        for (const std::string& var : spec.vars) failures += compare(t, var, b, oracle, grid, spec.tol);
    }
    return failures;
}

} // namespace sljit::filetest
