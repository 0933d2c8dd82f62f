// Runs one program on every backend and compares: float interpreter against double (with
// ill-conditioned lanes found by perturbing the inputs), each JIT target against the float
// interpreter, and optionally the unoptimized IR against the optimized.
#include "tests/randgen/differential.h"

#include "frontend/ir/verifier.h"
#include "frontend/link/link.h"
#include "frontend/passes/passes.h"
#include "frontend/passes/util.h"
#include "frontend/pipeline.h"
#include "jit/interp/interpreter.h"
#include "tools/backends.h"
#include "tools/grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <set>

namespace sljit::randgen {

const char* const kHarnessLights = R"(
light rg_point(float intensity = 1; color lightcolor = color(1, 0.9, 0.8);
               point from = point(0.5, 0.5, -0.5); string __category = "key";
               output float __nondiffuse = 0)
{
    illuminate (from) Cl = intensity * lightcolor / (1 + L . L);
}
light rg_spot(float intensity = 0.9; color lightcolor = color(0.8, 0.9, 1);
              point from = point(-0.6, 0.4, -1), to = point(0, 0, 1);
              float coneangle = 0.6, conecos = 0.825; string __category = "spot,key";
              float __nonspecular = 1)
{
    vector A = normalize(to - from);
    illuminate (from, A, coneangle)
        Cl = intensity * lightcolor * smoothstep(conecos, 1, normalize(L) . A) / (1 + L . L);
}
light rg_distant(float intensity = 0.8; point to = point(0.3, -0.4, 1); string __category = "fill")
{
    solar (to, 0) Cl = intensity * color(1, 1, 0.9);
}
light rg_sky(float intensity = 0.5; float __nondiffuse = 1)
{
    solar () Cl = intensity * color(0.6, 0.7, 1);
}
light rg_ambient(float intensity = 0.2)
{
    Cl = intensity;
}
)";

namespace {

// The harness's lights after the pass pipeline, compiled once.
const std::vector<GroupShader>& harness_lights() {
    static const std::vector<GroupShader> lights = [] {
        CompileOptions co;
        co.verify = true;
        auto c = compile_source("randgen_lights.sl", kHarnessLights, co);
        if (!c->ok()) {
            std::fprintf(stderr, "randgen: the harness's lights do not compile:\n%s", c->diags.render(true).c_str());
            std::abort();
        }
        std::vector<GroupShader> out;
        for (ir::Function& fn : c->module.functions) out.push_back(GroupShader{std::move(fn), {}});
        return out;
    }();
    return lights;
}

// What one run shades: the surface alone, or in a group with the harness's lights. The
// surface's per-point parameter values (run_options) move into the group's instance.
struct Subject {
    const ir::Function* surface;
    bool lit;

    Group group(const interp::RunOptions& options) const {
        Group g;
        g.surface = GroupShader{*surface, options.params};
        g.lights = harness_lights();
        return g;
    }
    template <typename B> std::vector<std::string> run(B& batch, const interp::RunOptions& options) const {
        if (!lit) return interp::run(*surface, batch, options);
        interp::RunOptions o = options;
        o.params.clear();
        return interp::run_group(group(options), batch, o);
    }
    Subject with(const ir::Function& fn) const { return {&fn, lit}; }
};

constexpr size_t kMaxMessages = 4; // per comparison: enough to see the pattern
// Perturbed runs (DiffOptions::perturbed_runs, 6): a quantity that is pure rounding noise
// (the dot product of two vectors orthogonal by construction) flips its sign at random under
// each, so six runs miss such a lane with probability 1/64. Amplitudes alternate 1e-6 and
// 1e-5 relative (8 and 80 float ulps), the second for comparisons near a threshold after
// long chains of roundings.
const std::set<std::string> kPerturbed = {"s", "t", "u", "v", "P", "N", "Ng", "I", "Cs", "Os",
                                          "dPdu", "dPdv"};

// A row-major RenderMan matrix (row vectors, translation in row 3): `scale` times the
// rotation by `angle` about the unit axis, then moved by `move`. The generator's bounds
// assume scale ≤ 1.25 and moves ≤ 1 (gen_expr.cpp, gen_calls.cpp).
std::array<float, 16> space(std::array<double, 3> axis, double angle, double scale,
                            std::array<double, 3> move) {
    double len = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    double x = axis[0] / len, y = axis[1] / len, z = axis[2] / len;
    double c = std::cos(angle), s = std::sin(angle), k = 1 - c;
    // Rodrigues' rotation matrix, transposed for row vectors.
    double r[3][3] = {{c + x * x * k, x * y * k + z * s, x * z * k - y * s},
                      {y * x * k - z * s, c + y * y * k, y * z * k + x * s},
                      {z * x * k + y * s, z * y * k - x * s, c + z * z * k}};
    std::array<float, 16> m{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[size_t(i * 4 + j)] = float(scale * r[i][j]);
    for (int j = 0; j < 3; ++j) m[size_t(12 + j)] = float(move[size_t(j)]);
    m[15] = 1;
    return m;
}

// Options for points first .. first + count − 1 of the grid.
interp::RunOptions run_options(const ir::Function& fn, size_t first, size_t count, uint32_t seed) {
    interp::RunOptions o;
    o.seed = seed;
    o.first_point_index = uint32_t(first);
    // Axes off the coordinate axes: no matrix entry is 0, which float and double might
    // round to either side of in an inverse (comp(matrix "world" 1, 0, 1) >= 0).
    o.spaces["object"] = space({0.2, 0.3, 1}, 0.5, 1.2, {0.3, -0.2, 0.5});
    o.spaces["world"] = space({1, 0.4, 0.1}, 1.1, 0.9, {-0.5, 0.25, 1});
    o.spaces["shader"] = space({1, 1, 0.3}, 0.3, 1.1, {0.1, 0.4, -0.3});
    // Varying input parameters get a value per point, so they really vary.
    for (size_t k = 0; k < fn.slots.size(); ++k) {
        const ir::Slot& s = fn.slots[k];
        if (s.kind != ir::SlotKind::Param || s.output || !s.type.varying || s.type.is_array()) continue;
        int comps = ir::component_count(s.type.kind);
        if (s.type.kind != ir::Kind::F32 && s.type.kind != ir::Kind::V3) continue;
        std::vector<float> values(size_t(comps) * count);
        for (int c = 0; c < comps; ++c)
            for (size_t i = 0; i < count; ++i)
                values[size_t(c) * count + i] =
                    float(0.8 * std::sin(0.37 * double(first + i) + double(c + k)));
        o.params[s.name] = interp::ParamValue(std::move(values));
    }
    return o;
}

// The standard grid, with N, Ng, Cs and Os varied per point too.
Batch make_inputs(const DiffOptions& options) {
    Batch b = cli::make_grid<float>({options.grid_width, options.grid_height});
    auto& N = *b.find("N");
    auto& Ng = *b.find("Ng");
    auto& Cs = *b.find("Cs");
    auto& Os = *b.find("Os");
    for (size_t i = 0; i < b.count(); ++i) {
        double d = double(i);
        double n[3] = {0.4 * std::sin(1.3 * d), 0.3 * std::cos(0.7 * d), -1};
        double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int c = 0; c < 3; ++c) N.at(c, i) = Ng.at(c, i) = float(n[c] / len);
        Cs.at(0, i) = float(0.5 + 0.5 * std::sin(d));
        Cs.at(1, i) = float(0.5 + 0.4 * std::cos(2 * d));
        Cs.at(2, i) = 0.8f;
        for (int c = 0; c < 3; ++c) Os.at(c, i) = float(1 - 0.3 * std::fmod(0.13 * d * (c + 1), 1.0));
    }
    return b;
}

BatchD to_double(const Batch& b) {
    BatchD d(b.count());
    for (const auto& [name, var] : b) {
        auto& v = d.add(name, var.components);
        for (size_t k = 0; k < var.data.size(); ++k) v.data[k] = double(var.data[k]);
    }
    return d;
}

// Moves the geometric inputs by up to `amplitude` relative: float rounding of what is
// computed from them is what may flip a comparison. du and dv move too: exact in both
// precisions, but what is computed from them is not (filterstep(dv, dv, du) is 0 in double,
// 3e-8 in float, and normalize() of that is a unit vector or 0: randgen seed 7100246). The
// other uniform inputs (ncomps, time, E) and alpha are left alone.
BatchD perturbed(const BatchD& b, uint64_t salt, double amplitude) {
    BatchD p = b;
    for (auto& [name, var] : p) {
        const bool grid_step = name == "du" || name == "dv";
        if (!kPerturbed.count(name) && !grid_step) continue;
        for (int c = 0; c < var.components; ++c)
            for (size_t i = 0; i < p.count(); ++i) {
                // One factor per (point, component) whatever the variable, so inputs that
                // are equal (s and u, t and v, I and P) stay equal, as they are in float.
                // du and dv get one factor each for the grid (they are uniform), apart from
                // the points', which would scale u and du alike and keep u < du as it was.
                uint64_t key = grid_step ? ~uint64_t(name == "du")
                                         : (uint64_t(i) << 8) ^ uint64_t(c);
                uint64_t h = (salt * 0x9E3779B97F4A7C15ull) ^ key;
                h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
                h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
                h ^= h >> 31;
                double r = double(h >> 11) * 0x1.0p-53 * 2 - 1;
                var.at(c, i) *= 1 + amplitude * r;
            }
    }
    return p;
}

// The same perturbation for the program's own constants, so that uniform computations
// (parameter defaults, literals) are tested for conditioning too. Integers stay: they are
// loop bounds, indices and component numbers, exact in both precisions.
ir::Function with_perturbed_constants(const ir::Function& fn, uint64_t salt, double amplitude) {
    ir::Function out = fn;
    ir::walk(out, [&](ir::Inst& inst) {
        if (inst.op != ir::Opcode::Const) return;
        for (float& x : inst.fimm) {
            if (x == std::floor(x)) continue;
            // The factor depends on the value, so equal literals stay equal (x = 0.3 …
            // x == 0.3 holds in float and in double alike).
            uint32_t bits;
            std::memcpy(&bits, &x, sizeof bits);
            uint64_t h = (salt * 0xD1B54A32D192ED03ull) ^ bits;
            h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
            h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
            h ^= h >> 31;
            double r = double(h >> 11) * 0x1.0p-53 * 2 - 1;
            x = float(double(x) * (1 + amplitude * r));
        }
    });
    return out;
}

// Calls whose results are whole numbers or flags by nature (indices, loop bounds, string
// tests): moving them would move every lane, not show the ill-conditioned ones.
bool whole_valued(const std::string& callee) {
    static const std::set<std::string> kWhole = {"floor", "ceil", "round", "sign", "step",
                                                 "match", "textureinfo", "random"};
    return kWhole.count(callee.substr(0, callee.find('.'))) != 0;
}

// Every float or triple call result moved by up to `amplitude` relative (one factor per call
// site): values equal in exact arithmetic but rounded apart in float (a colour space round
// trip compared with its input, a spline at a knot, a YIQ colour of (1, 0, 0) against white)
// then show their lanes ill-conditioned, which moving the inputs cannot, since both sides
// move alike.
ir::Function with_perturbed_calls(const ir::Function& fn, uint64_t salt, double amplitude) {
    struct Move {
        ir::ValueId product; // the moved copy the call's uses read instead
        float factor;
    };
    ir::Function out = fn;
    std::map<ir::ValueId, Move> moves; // by the call's result
    uint64_t site = 0;
    ir::walk(out, [&](ir::Inst& inst) {
        if (!ir::is_call(inst.op) || !inst.has_result() || whole_valued(inst.name)) return;
        if (inst.type.kind != ir::Kind::F32 && inst.type.kind != ir::Kind::V3) return;
        uint64_t h = (salt * 0xC2B2AE3D27D4EB4Full) ^ ++site;
        h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
        h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
        h ^= h >> 31;
        double r = double(h >> 11) * 0x1.0p-53 * 2 - 1;
        moves[inst.result] = {ir::kNoValue, float(1 + amplitude * r)};
    });
    if (moves.empty()) return out;
    for (auto& [result, move] : moves) move.product = out.new_value();
    std::vector<ir::ValueId> uses(out.next_value, ir::kNoValue);
    for (const auto& [result, move] : moves) uses[result] = move.product;
    passes::replace_values(out, uses); // before the products exist: they read the calls
    std::function<void(ir::Region&)> insert = [&](ir::Region& r) {
        std::vector<ir::Inst> insts;
        insts.reserve(r.insts.size());
        for (ir::Inst& inst : r.insts) {
            for (ir::Region& sub : inst.regions) insert(sub);
            auto m = ir::is_call(inst.op) && inst.has_result() ? moves.find(inst.result) : moves.end();
            const ir::Type type = inst.type;
            const ir::ValueId result = inst.result;
            insts.push_back(std::move(inst));
            if (m == moves.end()) continue;
            const ir::ValueId k = out.new_value();
            const size_t comps = size_t(ir::component_count(type.kind));
            std::vector<float> factor(comps, m->second.factor);
            insts.push_back(passes::make_const(k, ir::uniform(type.kind), std::move(factor)));
            ir::Inst mul;
            mul.op = ir::Opcode::FMul;
            mul.type = type;
            mul.ops = {result, k};
            mul.result = m->second.product;
            insts.push_back(std::move(mul));
        }
        r.insts = std::move(insts);
    };
    for (ir::Slot& slot : out.slots) insert(slot.init);
    insert(out.body);
    return out;
}

double scaled_error(double a, double ref) {
    return std::abs(a - ref) / (1 + std::abs(ref));
}

std::string where(const std::string& var, int c, size_t i, int comps) {
    return var + (comps > 1 ? "[" + std::to_string(c) + "]" : "") + " at point " + std::to_string(i);
}

std::string number(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return buf;
}

// Callees whose JIT versions may use approximations (SLEEF's ≤ 1-ulp transcendental
// functions) and so may differ from the interpreter in the last bits; every other
// operation must agree exactly. Prefixes of mangled names (shadeops builtin table).
bool uses_approximations(const ir::Function& fn) {
    static const std::set<std::string> kApprox = {
        "sin", "cos", "tan", "asin", "acos", "atan", "exp", "log", "pow", "rotate",
        "filterstep", "specular", "phong", "ctransform", "inversesqrt", "random",
    };
    bool found = false;
    ir::walk(fn, [&](const ir::Inst& inst) {
        if (ir::is_call(inst.op) && kApprox.count(inst.name.substr(0, inst.name.find('.'))))
            found = true;
    });
    return found;
}

// random()'s value depends on its call's index among the function's random() calls
// (interpreter.h): functions whose passes or link folded a branch holding one away number
// the rest differently, so only the same IR on two backends agrees on random().
bool calls_random(const ir::Function& fn) {
    bool found = false;
    ir::walk(fn, [&](const ir::Inst& inst) {
        if (ir::is_call(inst.op) && inst.name.rfind("random", 0) == 0) found = true;
    });
    return found;
}

// Ill-conditioned lanes: those whose double outputs move by more than `tol` under a
// perturbation of the inputs.
std::vector<bool> ill_conditioned(const BatchD& base, const std::vector<BatchD>& moved, double tol,
                                  std::vector<std::string>& examples) {
    std::vector<bool> ill(base.count(), false);
    for (const BatchD& m : moved)
        for (const auto& [name, var] : base) {
            const auto* mv = m.find(name);
            if (!mv || mv->components != var.components) continue;
            for (int c = 0; c < var.components; ++c)
                for (size_t i = 0; i < base.count(); ++i) {
                    double a = mv->at(c, i), b = var.at(c, i);
                    if (scaled_error(a, b) <= tol) continue;
                    if (!ill[i] && examples.size() < kMaxMessages)
                        examples.push_back(where(name, c, i, var.components) + ": " + number(b) +
                                           ", moved " + number(a));
                    ill[i] = true;
                }
        }
    return ill;
}

void compare_float_double(const Batch& f, const BatchD& d, const std::vector<bool>& ill, double tol,
                          DiffResult& r) {
    size_t messages = 0;
    for (const auto& [name, var] : f) {
        const auto* dv = d.find(name);
        if (!dv || dv->components != var.components) {
            r.problems.push_back("the double run has no " + name);
            continue;
        }
        for (int c = 0; c < var.components; ++c)
            for (size_t i = 0; i < f.count(); ++i) {
                double a = var.at(c, i), b = dv->at(c, i);
                bool finite = std::isfinite(a) && std::isfinite(b);
                if (finite && ill[i]) continue;
                double e = finite ? scaled_error(a, b) : INFINITY;
                if (e <= tol) {
                    r.max_float_error = std::max(r.max_float_error, e);
                    continue;
                }
                if (messages++ < kMaxMessages)
                    r.problems.push_back("float vs double: " + where(name, c, i, var.components) +
                                         ": float " + number(a) + ", double " + number(b));
            }
    }
}

// `got` against `want` (the float interpreter): bit for bit (−0 = +0, NaN = NaN) when
// `exact`, else within `tol` on well-conditioned lanes.
void compare_float_float(const std::string& what, const Batch& got, const Batch& want, bool exact,
                         const std::vector<bool>& ill, double tol, DiffResult& r, double* max_error) {
    size_t messages = 0;
    for (const auto& [name, var] : want) {
        const auto* gv = got.find(name);
        if (!gv || gv->components != var.components) {
            r.problems.push_back(what + ": no output " + name);
            continue;
        }
        for (int c = 0; c < var.components; ++c)
            for (size_t i = 0; i < want.count(); ++i) {
                float a = gv->at(c, i), b = var.at(c, i);
                if (a == b || (std::isnan(a) && std::isnan(b))) continue;
                double e = scaled_error(a, b);
                if (!exact && (ill[i] || e <= tol)) {
                    if (max_error && !ill[i]) *max_error = std::max(*max_error, e);
                    continue;
                }
                if (messages++ < kMaxMessages)
                    r.problems.push_back(what + ": " + where(name, c, i, var.components) + ": got " +
                                         number(a) + ", interpreter " + number(b));
            }
    }
}

void add_errors(const std::string& what, const std::vector<std::string>& errors, DiffResult& r) {
    for (const std::string& e : errors) r.problems.push_back(what + ": " + e);
}

// The float interpreter run on consecutive blocks of `width` points, each a batch of its
// own, as a W-lane backend walks the batch. Needed because uniform state is per block there:
// a uniform store after a varying return, or a uniform loop counter of a loop whose
// condition varies, runs "when any lane is live", and which lanes share a block decides
// that (IR.md section 9), so one whole-batch run is not the oracle for uniform outputs.
Batch interp_in_blocks(const Subject& subject, const Batch& inputs, size_t width,
                       const DiffOptions& options, DiffResult& r) {
    const ir::Function& fn = *subject.surface;
    Batch out = inputs;
    for (size_t start = 0; start < inputs.count(); start += width) {
        size_t n = std::min(width, inputs.count() - start);
        Batch block(n);
        for (const auto& [name, var] : inputs) {
            auto& v = block.add(name, var.components);
            for (int c = 0; c < var.components; ++c)
                for (size_t i = 0; i < n; ++i) v.at(c, i) = var.at(c, start + i);
        }
        add_errors("float interpreter in blocks", subject.run(block, run_options(fn, start, n, options.random_seed)), r);
        for (const auto& [name, var] : block) {
            auto& v = out.add(name, var.components);
            for (int c = 0; c < var.components; ++c)
                for (size_t i = 0; i < n; ++i) v.at(c, start + i) = var.at(c, i);
        }
    }
    return out;
}

void compare_jits(const Subject& subject, const Batch& inputs, const interp::RunOptions& ro,
                  const std::vector<bool>& ill, const DiffOptions& options, DiffResult& r) {
    const ir::Function& fn = *subject.surface;
    bool exact = !uses_approximations(fn);
    if (subject.lit)
        for (const GroupShader& light : harness_lights()) exact = exact && !uses_approximations(light.function);
    for (const std::string& name : cli::backend_names()) {
        if (name.rfind("interp", 0) == 0) continue;
        std::string why;
        if (!cli::backend_available(name, why)) {
            r.jit_skipped.push_back(name + ": " + why);
            continue;
        }
        std::vector<std::string> errors;
        interp::RunOptions run_ro = ro;
        std::unique_ptr<cli::CompiledShader> shader;
        if (subject.lit) {
            run_ro.params.clear();
            shader = cli::compile_group_for_backend(name, subject.group(ro), errors);
        } else {
            shader = cli::compile_for_backend(name, fn, errors);
        }
        if (!shader) {
            std::string joined;
            for (const std::string& e : errors) joined += (joined.empty() ? "" : "; ") + e;
            r.jit_skipped.push_back(name + ": " + joined);
            continue;
        }
        Batch b = inputs;
        std::vector<std::string> run_errors = shader->run(b, run_ro);
        add_errors(name + " run", run_errors, r);
        if (!run_errors.empty()) continue;
        r.jit_run.push_back(name);
        Batch reference = interp_in_blocks(subject, inputs, name == "avx512" ? 16 : 8, options, r);
        compare_float_float(name, b, reference, exact, ill, options.jit_tolerance, r, &r.max_jit_error);
    }
}

} // namespace

DiffResult run_differential(const std::string& source, const DiffOptions& options) {
    DiffResult r;
    CompileOptions co;
    co.verify = true; // an IR verifier failure after any pass is an internal compiler error
    auto c = compile_source("randgen.sl", source, co);
    if (!c->ok() || c->module.functions.empty()) {
        r.problems.push_back("does not compile:\n" + c->diags.render(true));
        return r;
    }
    r.compiled = true;
    const ir::Function& fn = c->module.functions[0];
    const Subject subject{&fn, options.lights};
    Batch inputs = make_inputs(options);
    r.lanes = inputs.count();
    interp::RunOptions ro = run_options(fn, 0, inputs.count(), options.random_seed);
    std::vector<std::string> warnings;
    ro.warnings = &warnings;

    Batch f = inputs;
    add_errors("float interpreter", subject.run(f, ro), r);
    BatchD d = to_double(inputs);
    add_errors("double interpreter", subject.run(d, ro), r);
    std::vector<BatchD> moved;
    for (uint64_t salt = 1; salt <= uint64_t(options.perturbed_runs) && r.problems.empty(); ++salt) {
        double amplitude = salt % 2 ? 1e-6 : 1e-5;
        moved.push_back(perturbed(to_double(inputs), salt, amplitude));
        ir::Function moved_fn =
            with_perturbed_calls(with_perturbed_constants(fn, salt, amplitude), salt, 1e-6);
        interp::RunOptions moved_ro = ro;
        for (auto& [name, m] : moved_ro.spaces) // the named spaces move too
            for (size_t k = 0; k < m.size(); ++k)
                if (m[k] != 0 && m[k] != 1) m[k] *= float(1 + amplitude * (k % 2 ? 0.7 : -0.6));
        add_errors("perturbed double interpreter", subject.with(moved_fn).run(moved.back(), moved_ro), r);
    }
    if (!r.problems.empty()) return r;

    std::vector<bool> ill = ill_conditioned(d, moved, options.float_tolerance, r.ill_examples);
    for (bool b : ill) r.ill_conditioned += b;
    // Most lanes chaotic: the program computes rounding noise (say the sign of a dot product
    // of vectors orthogonal by construction) and the few lanes the perturbations happened not
    // to flip prove nothing either, so the whole program is left out of float vs double.
    if (2 * r.ill_conditioned > r.lanes) {
        ill.assign(ill.size(), true);
        r.ill_conditioned = r.lanes;
    }
    compare_float_double(f, d, ill, options.float_tolerance, r);

    if (options.compare_unoptimized) {
        CompileOptions plain = co;
        plain.optimize = false;
        auto u = compile_source("randgen.sl", source, plain);
        if (!u->ok() || u->module.functions.empty()) {
            r.problems.push_back("does not compile without optimization:\n" + u->diags.render(true));
        } else {
            // Only what the interpreter needs: uniformity, then the mask pass.
            ir::Function& plain_fn = u->module.functions[0];
            passes::run_uniformity(plain_fn);
            passes::run_mask(plain_fn);
            for (const std::string& e : ir::verify(plain_fn))
                r.problems.push_back("unoptimized IR after mask: " + e);
            Batch ub = inputs;
            std::vector<std::string> errs = subject.with(plain_fn).run(ub, ro);
            add_errors("unoptimized float interpreter", errs, r);
            // random() numbers its calls, and the passes fold branches holding some away.
            if (errs.empty() && !calls_random(fn))
                compare_float_float("unoptimized", ub, f, true, ill, 0, r, nullptr);
        }
    }
    if (!options.link) {
        if (options.run_jit) compare_jits(subject, inputs, ro, ill, options, r);
        return r;
    }
    // No pow-by-multiplies: that rewrite may change the last bits (link.h), and the linked
    // function must otherwise compute exactly what the generic one does.
    ir::Function linked = fn;
    link::LinkOptions lo;
    lo.pow_to_multiplies = false;
    add_errors("link", link::link_shader(linked, lo, /*verify=*/true).errors, r);
    if (!r.problems.empty()) return r;
    const Subject linked_subject = subject.with(linked);
    Batch lb = inputs;
    std::vector<std::string> errs = linked_subject.run(lb, ro);
    add_errors("linked float interpreter", errs, r);
    if (!errs.empty()) return r;
    // An output whose every store the link folded away (after a return the folded
    // condition makes uniform) keeps its value from before the run, 0 when the grid has
    // none, as sljit run shows it; the generic run must have left it so too.
    for (const auto& [name, var] : f)
        if (!lb.find(name)) lb.add(name, var.components);
    if (!calls_random(fn)) // as for the unoptimized IR
        compare_float_float("linked", lb, f, !uses_approximations(fn), ill, options.jit_tolerance, r, nullptr);
    if (options.run_jit) compare_jits(linked_subject, inputs, ro, ill, options, r);
    return r;
}

} // namespace sljit::randgen
