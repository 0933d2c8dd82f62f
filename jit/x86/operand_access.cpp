// operand_access: the read/write table of the emitter's instructions.
#include "jit/x86/operand_access.h"

namespace sljit::x86 {

using namespace asmjit;

namespace {

bool reads_only(InstId id) {
    switch (id) {
    case asmjit::x86::Inst::kIdCmp:
    case asmjit::x86::Inst::kIdTest:
    case asmjit::x86::Inst::kIdVptest:
    case asmjit::x86::Inst::kIdKortestw:
        return true;
    default:
        return false;
    }
}

bool is_cmov(InstId id) { return id >= asmjit::x86::Inst::kIdCmova && id <= asmjit::x86::Inst::kIdCmovz; }

// Operand 0 is merged into: fma's accumulator, inc, cmov, the gather's destination (lanes
// whose mask is clear keep their bits).
bool destination_merged(InstId id) {
    switch (id) {
    case asmjit::x86::Inst::kIdVfmadd213ps:
    case asmjit::x86::Inst::kIdVfmadd231ps:
    case asmjit::x86::Inst::kIdInc:
    case asmjit::x86::Inst::kIdVgatherdps:
        return true;
    default:
        return is_cmov(id);
    }
}

bool same_register(const Operand& a, const Operand& b) {
    return a.isReg() && b.isReg() && a.as<BaseReg>().id() == b.as<BaseReg>().id();
}

} // namespace

uint8_t operand_access(const InstNode& inst, uint32_t index) {
    const InstId id = inst.id();
    const Operand* ops = inst.operands();
    if (index != 0 || ops[0].isMem() || reads_only(id)) {
        // AVX2's gather clears its mask register as it goes.
        if (id == asmjit::x86::Inst::kIdVgatherdps && index == 2) return kRead | kWrite;
        return kRead;
    }
    if (destination_merged(id)) return kRead | kWrite;
    // A {k} merge-masked write keeps the lanes whose bit is clear ({z} would zero them).
    if (inst.hasExtraReg() && !inst.hasOption(InstOptions::kX86_ZMask)) return kRead | kWrite;
    return kWrite;
}

uint8_t extra_access(const InstNode& inst) {
    // Gathers and scatters clear their mask's bits as lanes complete.
    const InstId id = inst.id();
    if (id == asmjit::x86::Inst::kIdVgatherdps || id == asmjit::x86::Inst::kIdVscatterdps) return kRead | kWrite;
    return kRead;
}

bool is_zeroing_idiom(const InstNode& inst) {
    switch (inst.id()) {
    case asmjit::x86::Inst::kIdVxorps:
    case asmjit::x86::Inst::kIdVpxor:
    case asmjit::x86::Inst::kIdVpcmpeqd:
    case asmjit::x86::Inst::kIdKxnorw:
    case asmjit::x86::Inst::kIdKxorw:
        return inst.opCount() == 3 && same_register(inst.op(0), inst.op(1)) && same_register(inst.op(0), inst.op(2));
    case asmjit::x86::Inst::kIdXor:
        return inst.opCount() == 2 && same_register(inst.op(0), inst.op(1));
    default:
        return false;
    }
}

} // namespace sljit::x86
