// Cheap built-ins emitted inline as vector ops. Each formula is the reference's
// (runtime/ref/math.h, jit/interp/builtins_*.cpp): same operations, same order, so the
// result is bit-identical to the interpreter's.
#include "jit/common/lowering.h"

#include <string_view>

namespace sljit::jit {

namespace {
bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
} // namespace

bool Lowering::lower_inline_builtin(const ir::Inst& inst) {
    if (inst.op != ir::Opcode::Call || !inst.slot_args.empty() || inst.mask != ir::kNoValue) return false;
    const std::string& name = inst.name;
    const auto& o = inst.ops;
    const int nc = ir::component_count(inst.type.kind);
    std::vector<Vec> out;
    auto unary = [&](UnaryOp op) {
        set_vecs(inst, {ops_.unary(op, comp(o[0], 0))});
        return true;
    };
    if (name == "abs.f.f") return unary(UnaryOp::Abs);
    if (name == "floor.f.f") return unary(UnaryOp::Floor);
    if (name == "ceil.f.f") return unary(UnaryOp::Ceil);
    // min/max of any count, componentwise in argument order, as the IR's fmin/fmax.
    if (starts_with(name, "min.") || starts_with(name, "max.")) {
        const BinaryOp op = name[1] == 'i' ? BinaryOp::Min : BinaryOp::Max;
        for (int c = 0; c < nc; ++c) {
            Vec a = comp(o[0], c);
            for (size_t j = 1; j < o.size(); ++j) a = ops_.binary(op, a, comp(o[j], c));
            out.push_back(a);
        }
        set_vecs(inst, std::move(out));
        return true;
    }
    return false;
}

} // namespace sljit::jit
