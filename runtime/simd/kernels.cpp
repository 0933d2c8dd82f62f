// The kernel lookup (kernels.h): one table per compiled target, filled once on first use, and
// the CPU check. Compiled for the baseline, never with a target's flags.
#include "runtime/simd/kernels.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include <hwy/targets.h>

#include "runtime/simd/registry.h"

namespace sljit::rt {

void add_named(TargetTable& t, const char* name, const char* args, char result, Kernel exact,
               Kernel fast) {
    if (t.named_count >= kMaxNamedKernels) {
        std::fprintf(stderr, "sljit: runtime kernel table full (raise kMaxNamedKernels)\n");
        std::abort();
    }
    t.named[t.named_count++] = {name, args, result, exact, fast};
}

namespace {

// The table of a target, or null when it is not compiled in.
const TargetTable* table_of(Target t) {
    auto build = [](void (*fill)(TargetTable&)) {
        auto* table = new TargetTable{}; // lives for the process, like the kernels it names
        fill(*table);
        return static_cast<const TargetTable*>(table);
    };
    switch (t) {
    case Target::Avx2: {
#if SLJIT_SIMD_TARGET_AVX2
        static const TargetTable* table = build(&N_AVX2::fill_target_table);
        return table;
#else
        return nullptr;
#endif
    }
    case Target::Avx512: {
#if SLJIT_SIMD_TARGET_AVX512
        static const TargetTable* table = build(&N_AVX3::fill_target_table);
        return table;
#else
        return nullptr;
#endif
    }
    case Target::Neon: {
#if SLJIT_SIMD_TARGET_NEON
        static const TargetTable* table = build(&N_NEON::fill_target_table);
        return table;
#else
        return nullptr;
#endif
    }
    }
    return nullptr;
}

int tier(Precision p) {
    return p == Precision::Fast ? 1 : 0;
}

bool is_triple_letter(char c) {
    return c == 'p' || c == 'v' || c == 'n' || c == 'c';
}

// A mangled callee is `name.R.args` with a one-letter result R: splits it, or reports false.
bool split_callee(std::string_view callee, std::string_view& name, char& result,
                  std::string_view& args) {
    size_t dot = callee.find('.');
    if (dot == std::string_view::npos || dot + 2 >= callee.size() || callee[dot + 2] != '.')
        return false;
    name = callee.substr(0, dot);
    result = callee[dot + 1];
    args = callee.substr(dot + 3);
    return true;
}

} // namespace

int width(Target t) {
    switch (t) {
    case Target::Avx2:
        return 8;
    case Target::Avx512:
        return 16;
    case Target::Neon:
        return 4;
    }
    return 0;
}

const char* target_name(Target t) {
    switch (t) {
    case Target::Avx2:
        return "avx2";
    case Target::Avx512:
        return "avx512";
    case Target::Neon:
        return "neon";
    }
    return "?";
}

bool target_compiled(Target t) {
    return table_of(t) != nullptr;
}

bool target_supported(Target t) {
    if (!target_compiled(t)) return false;
    const int64_t cpu = hwy::SupportedTargets();
    switch (t) {
    case Target::Avx2:
        return (cpu & HWY_AVX2) != 0;
    case Target::Avx512:
        return (cpu & HWY_AVX3) != 0;
    case Target::Neon:
        return (cpu & HWY_NEON) != 0;
    }
    return false;
}

Kernel find_kernel(Target t, std::string_view callee, Precision p) {
    const TargetTable* table = table_of(t);
    std::string_view name, args;
    char result = 0;
    if (!table || !split_callee(callee, name, result, args)) return nullptr;
    if (result != 'f' && !is_triple_letter(result)) return nullptr;
    for (int i = 0; i < table->named_count; ++i) {
        const NamedKernel& k = table->named[i];
        if ((k.result == 'f') == (result == 'f') && name == k.name && args == k.args)
            return tier(p) ? k.fast : k.exact;
    }
    return nullptr;
}

SplineKernel find_spline_kernel(Target t, ref::SplineBasis basis, bool triple, Precision p) {
    const TargetTable* table = table_of(t);
    const int b = static_cast<int>(basis);
    if (!table || b < 0 || b >= kSplineBases) return nullptr;
    return table->spline[b][triple ? 1 : 0][tier(p)];
}

Kernel find_filterstep_kernel(Target t, ref::StepFilter filter, Precision p) {
    const TargetTable* table = table_of(t);
    const int f = static_cast<int>(filter);
    if (!table || f < 0 || f >= kStepFilters) return nullptr;
    return table->filterstep[f][tier(p)];
}

Kernel find_filterstep_centered_kernel(Target t, ref::StepFilter filter, Precision p) {
    const TargetTable* table = table_of(t);
    const int f = static_cast<int>(filter);
    if (!table || f < 0 || f >= kStepFilters) return nullptr;
    return table->filterstep_centered[f][tier(p)];
}

Kernel find_ctransform_kernel(Target t, ref::ColorSpace from, ref::ColorSpace to, Precision p) {
    const TargetTable* table = table_of(t);
    const int a = static_cast<int>(from), b = static_cast<int>(to);
    if (!table || a < 0 || a >= kColorSpaces || b < 0 || b >= kColorSpaces) return nullptr;
    return table->ctransform[a][b][tier(p)];
}

namespace {

// The callees of a table, spelled out once and kept so the views handed out stay valid.
std::vector<std::string> spell_names(const TargetTable* table) {
    std::vector<std::string> names;
    for (int i = 0; table && i < table->named_count; ++i) {
        const NamedKernel& k = table->named[i];
        names.push_back(std::string(k.name) + "." + k.result + "." + k.args);
    }
    return names;
}

} // namespace

std::vector<std::string_view> kernel_names(Target t) {
    static const std::vector<std::string> spelled[3] = {spell_names(table_of(Target::Avx2)),
                                                        spell_names(table_of(Target::Avx512)),
                                                        spell_names(table_of(Target::Neon))};
    const std::vector<std::string>& names = spelled[static_cast<int>(t)];
    return {names.begin(), names.end()};
}

} // namespace sljit::rt
