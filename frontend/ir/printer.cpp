// Printer: Function and Module to the canonical text form that parser.cpp reads back.
#include "frontend/ir/printer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace sljit::ir {

std::string format_float(float x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
    if (x == 0) return std::signbit(x) ? "-0" : "0";
    // The shortest spelling that reads back to x (9 significant digits always do).
    std::string best;
    char buf[64];
    for (int prec = 1; prec <= 9; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, static_cast<double>(x));
        if (std::strtof(buf, nullptr) == x && (best.empty() || std::strlen(buf) < best.size()))
            best = buf;
    }
    return best;
}

std::string quote_string(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        default:
            if (c < 0x20 || c >= 0x7f) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\x%02x", c);
                out += buf;
            } else {
                out += static_cast<char>(c);
            }
        }
    }
    return out + "\"";
}

namespace {

std::string val(ValueId v) { return v == kNoValue ? "%?" : "%" + std::to_string(v); }

std::string slot_ref(const Function& fn, SlotId s) {
    if (s >= fn.slots.size()) return "$?";
    return "$" + fn.slots[s].name;
}

std::string value_list(const OperandList& ops) {
    std::string s;
    for (size_t i = 0; i < ops.size(); ++i) {
        if (i) s += ", ";
        s += val(ops[i]);
    }
    return s;
}

std::string const_literal(const Inst& i) {
    switch (i.type.kind) {
    case Kind::Str: return quote_string(i.name);
    case Kind::B: return i.imm ? "true" : "false";
    case Kind::F32: return i.fimm.empty() ? "?" : format_float(i.fimm[0]);
    default: {
        std::string s = "(";
        for (size_t k = 0; k < i.fimm.size(); ++k) {
            if (k) s += ", ";
            s += format_float(i.fimm[k]);
        }
        return s + ")";
    }
    }
}

std::string call_args(const Function& fn, const Inst& i) {
    std::string s = "(";
    size_t next_value = 0, next_slot = 0;
    size_t total = i.ops.size() + i.slot_args.size();
    for (size_t pos = 0; pos < total; ++pos) {
        if (pos) s += ", ";
        if (next_slot < i.slot_args.size() && i.slot_args[next_slot].pos == pos) {
            const SlotArg& a = i.slot_args[next_slot++];
            if (a.out) s += "out ";
            s += slot_ref(fn, a.slot);
        } else if (next_value < i.ops.size()) {
            s += val(i.ops[next_value++]);
        } else {
            s += "?";
        }
    }
    return s + ")";
}

std::string mask_suffix(const Inst& i) { return i.mask == kNoValue ? "" : " mask " + val(i.mask); }

} // namespace

std::string inst_head(const Function& fn, const Inst& i) {
    std::string s;
    if (i.has_result()) s = val(i.result) + " = ";
    s += op_name(i.op);
    switch (i.op) {
    case Opcode::Const: return s + " " + type_name(i.type) + " " + const_literal(i);
    case Opcode::Load: return s + " " + type_name(i.type) + " " + slot_ref(fn, i.slot);
    case Opcode::LoadElem:
        return s + " " + type_name(i.type) + " " + slot_ref(fn, i.slot) + ", " + value_list(i.ops);
    case Opcode::Store:
    case Opcode::StoreElem:
        s += " " + slot_ref(fn, i.slot) + ", " + value_list(i.ops);
        if (i.mask != kNoValue) s += ", mask " + val(i.mask);
        return s;
    case Opcode::Call:
    case Opcode::CallSe:
        if (i.has_result()) s += " " + type_name(i.type);
        return s + " @" + i.name + call_args(fn, i) + ((i.imm & kCallVarying) ? " varying" : "") +
               mask_suffix(i);
    case Opcode::Extract:
    case Opcode::Insert:
        return s + " " + type_name(i.type) + " " + value_list(i.ops) + ", " + std::to_string(i.imm);
    case Opcode::MComp:
    case Opcode::MInsert:
        return s + " " + type_name(i.type) + " " + value_list(i.ops) + ", " +
               std::to_string(i.imm / 4) + ", " + std::to_string(i.imm % 4);
    case Opcode::If: return s + " " + value_list(i.ops) + " {";
    case Opcode::Loop:
    case Opcode::FnBlock: return s + " {";
    case Opcode::Cond: return s + " " + value_list(i.ops);
    case Opcode::Break:
    case Opcode::Continue: return s + " " + std::to_string(i.imm);
    case Opcode::FnRet:
    case Opcode::Return: return s;
    case Opcode::Illuminance:
    case Opcode::Illuminate:
    case Opcode::Solar:
        if (!i.ops.empty()) s += " " + value_list(i.ops);
        return s + mask_suffix(i) + " {";
    default:
        s += " " + type_name(i.type);
        if (!i.ops.empty()) s += " " + value_list(i.ops);
        return s;
    }
}

namespace {

void print_region(const Function& fn, const Region& r, int indent, std::string& out);

void print_one(const Function& fn, const Inst& i, int indent, std::string& out) {
    std::string pad(4 * indent, ' ');
    out += pad + inst_head(fn, i) + "\n";
    auto sub = [&](int k) {
        if (k < static_cast<int>(i.regions.size())) print_region(fn, i.regions[k], indent + 1, out);
    };
    switch (i.op) {
    case Opcode::If:
        sub(0);
        if (i.regions.size() > 1 && !i.regions[1].empty()) {
            out += pad + "} else {\n";
            sub(1);
        }
        out += pad + "}\n";
        break;
    case Opcode::Loop:
        sub(0);
        out += pad + "} body {\n";
        sub(1);
        if (i.regions.size() > 2 && !i.regions[2].empty()) {
            out += pad + "} step {\n";
            sub(2);
        }
        out += pad + "}\n";
        break;
    case Opcode::FnBlock:
    case Opcode::Illuminance:
    case Opcode::Illuminate:
    case Opcode::Solar:
        sub(0);
        out += pad + "}\n";
        break;
    default: break;
    }
}

void print_region(const Function& fn, const Region& r, int indent, std::string& out) {
    for (const Inst& i : r.insts) print_one(fn, i, indent, out);
}

void print_slot(const Function& fn, const Slot& s, std::string& out) {
    out += "    ";
    switch (s.kind) {
    case SlotKind::Param:
        out += s.output ? "param output " : "param ";
        break;
    case SlotKind::Global:
        out += s.readonly ? "global readonly " : "global ";
        break;
    case SlotKind::Local: out += "local "; break;
    case SlotKind::Mask: out += "mask $" + s.name + "\n"; return;
    }
    out += "$" + s.name + " " + type_name(s.type);
    if (s.kind == SlotKind::Param && !s.init.empty()) {
        out += " {\n";
        print_region(fn, s.init, 2, out);
        out += "    }";
    }
    out += "\n";
}

} // namespace

std::string print_inst(const Function& fn, const Inst& inst, int indent) {
    std::string out;
    print_one(fn, inst, indent, out);
    return out;
}

std::string print(const Function& fn) {
    std::string out = std::string(shader_kind_name(fn.kind)) + " @" + fn.name;
    if (fn.masked) out += " masked";
    out += " {\n";
    for (const Slot& s : fn.slots) print_slot(fn, s, out);
    if (!fn.slots.empty() && !fn.body.empty()) out += "\n";
    print_region(fn, fn.body, 1, out);
    out += "}\n";
    return out;
}

std::string print(const Module& m) {
    std::string out;
    for (size_t i = 0; i < m.functions.size(); ++i) {
        if (i) out += "\n";
        out += print(m.functions[i]);
    }
    return out;
}

} // namespace sljit::ir
