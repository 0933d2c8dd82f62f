// Opcode table, type names and the small whole-function utilities declared in ir.h.
#include "frontend/ir/ir.h"

#include <cstdio>
#include <cstring>

namespace sljit::ir {

// ORDER: one row per Opcode, in enum order (checked by the static_assert below).
//                 name            result pure   term   regions
const OpInfo kOpInfo[] = {
    {"const",        true,  true,  false, 0},
    {"load",         true,  false, false, 0},
    {"store",        false, false, false, 0},
    {"load.elem",    true,  false, false, 0},
    {"store.elem",   false, false, false, 0},
    {"fadd",         true,  true,  false, 0},
    {"fsub",         true,  true,  false, 0},
    {"fmul",         true,  true,  false, 0},
    {"fdiv",         true,  true,  false, 0},
    {"fneg",         true,  true,  false, 0},
    {"fma",          true,  true,  false, 0},
    {"fmin",         true,  true,  false, 0},
    {"fmax",         true,  true,  false, 0},
    {"dot",          true,  true,  false, 0},
    {"cross",        true,  true,  false, 0},
    {"extract",      true,  true,  false, 0},
    {"insert",       true,  true,  false, 0},
    {"make3",        true,  true,  false, 0},
    {"splat",        true,  true,  false, 0},
    {"mmul",         true,  true,  false, 0},
    {"mcomp",        true,  true,  false, 0},
    {"minsert",      true,  true,  false, 0},
    {"fcmp.lt",      true,  true,  false, 0},
    {"fcmp.le",      true,  true,  false, 0},
    {"fcmp.gt",      true,  true,  false, 0},
    {"fcmp.ge",      true,  true,  false, 0},
    {"fcmp.eq",      true,  true,  false, 0},
    {"fcmp.ne",      true,  true,  false, 0},
    {"and",          true,  true,  false, 0},
    {"or",           true,  true,  false, 0},
    {"not",          true,  true,  false, 0},
    {"select",       true,  true,  false, 0},
    {"b2f",          true,  true,  false, 0},
    {"call",         true,  true,  false, 0},
    {"call.se",      true,  false, false, 0},
    {"mask.entry",   true,  true,  false, 0},
    {"mask.light",   true,  true,  false, 0},
    {"mask.and",     true,  true,  false, 0},
    {"mask.andnot",  true,  true,  false, 0},
    {"mask.or",      true,  true,  false, 0},
    {"mask.not",     true,  true,  false, 0},
    {"any",          true,  true,  false, 0},
    {"all",          true,  true,  false, 0},
    {"blend",        true,  true,  false, 0},
    {"if",           false, false, false, 2},
    {"loop",         false, false, false, 3},
    {"cond",         false, false, true,  0},
    {"break",        false, false, true,  0},
    {"continue",     false, false, true,  0},
    {"fnblock",      false, false, false, 1},
    {"fnret",        false, false, true,  0},
    {"return",       false, false, true,  0},
    {"illuminance",  false, false, false, 1},
    {"illuminate",   false, false, false, 1},
    {"solar",        false, false, false, 1},
};
static_assert(sizeof(kOpInfo) / sizeof(kOpInfo[0]) == kOpcodeCount,
              "kOpInfo must have one row per Opcode");

bool op_by_name(std::string_view name, Opcode& out) {
    for (int i = 0; i < kOpcodeCount; ++i) {
        if (name == kOpInfo[i].name) {
            out = static_cast<Opcode>(i);
            return true;
        }
    }
    return false;
}

int component_count(Kind k) {
    switch (k) {
    case Kind::Void: return 0;
    case Kind::V3: return 3;
    case Kind::M44: return 16;
    default: return 1;
    }
}

const char* kind_name(Kind k) {
    switch (k) {
    case Kind::Void: return "void";
    case Kind::F32: return "f32";
    case Kind::V3: return "v3";
    case Kind::M44: return "m44";
    case Kind::Str: return "str";
    case Kind::B: return "b";
    }
    return "?";
}

std::string type_name(Type t) {
    if (t.is_void()) return "void";
    std::string s = t.varying ? "v." : "u.";
    if (t.is_array()) {
        s += "[" + std::to_string(t.count) + " x " + kind_name(t.kind) + "]";
    } else {
        s += kind_name(t.kind);
    }
    return s;
}

namespace {
constexpr const char* kShaderKindNames[] = {"surface", "displacement", "light",
                                            "volume",  "imager",       "transformation"};
} // namespace

const char* shader_kind_name(ShaderKind k) { return kShaderKindNames[static_cast<int>(k)]; }

bool shader_kind_by_name(std::string_view name, ShaderKind& out) {
    for (int i = 0; i < 6; ++i) {
        if (name == kShaderKindNames[i]) {
            out = static_cast<ShaderKind>(i);
            return true;
        }
    }
    return false;
}

SlotId Function::find_slot(std::string_view n) const {
    // Names made unique differ mostly in their last character (x.1, x.2, ...): testing it
    // first rejects them without a call to compare the whole name.
    for (size_t i = 0; i < slots.size(); ++i) {
        const std::string& s = slots[i].name;
        if (s.size() == n.size() && (n.empty() || s.back() == n.back()) && s == n)
            return static_cast<SlotId>(i);
    }
    return kNoSlot;
}

SlotId Function::add_slot(Slot s) {
    slots.push_back(std::move(s));
    return static_cast<SlotId>(slots.size() - 1);
}

std::string Function::unique_slot_name(std::string_view base) const {
    std::string name(base);
    for (int n = 1; find_slot(name) != kNoSlot; ++n) name = std::string(base) + "." + std::to_string(n);
    return name;
}

std::vector<Type> value_types(const Function& fn) {
    std::vector<Type> types(fn.next_value);
    walk(fn, [&](const Inst& i) {
        if (i.has_result() && i.result < types.size()) types[i.result] = i.type;
    });
    return types;
}

void renumber(Function& fn) {
    std::vector<ValueId> map(fn.next_value, kNoValue);
    ValueId next = 0;
    walk(fn, [&](Inst& i) {
        if (i.has_result() && i.result < map.size() && map[i.result] == kNoValue) map[i.result] = next++;
    });
    auto remap = [&](ValueId& v) {
        if (v != kNoValue && v < map.size()) v = map[v];
    };
    walk(fn, [&](Inst& i) {
        remap(i.result);
        remap(i.mask);
        for (ValueId& v : i.ops) remap(v);
    });
    fn.next_value = next;
}

} // namespace sljit::ir
