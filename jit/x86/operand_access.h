// Which operands of an instruction the emitter records (x86_ops*.cpp) it reads and which it
// writes, for the register allocator (reg_alloc.h). The emitter uses a few dozen
// instructions; the default (operand 0 written, the rest read) covers most, the exceptions
// are listed in operand_access.cpp. Cheaper than asmjit's generic InstAPI::queryRWInfo.
#pragma once

#include <asmjit/x86.h>

#include <cstdint>

namespace sljit::x86 {

inline constexpr uint8_t kRead = 1;
inline constexpr uint8_t kWrite = 2;

// The access of register operand `index` of `inst` (a memory operand's base and index are
// always read).
uint8_t operand_access(const asmjit::InstNode& inst, uint32_t index);
// The access of the {k} write mask, when the instruction has one.
uint8_t extra_access(const asmjit::InstNode& inst);
// An idiom that sets its destination whatever it held (vxorps v, v, v; vpcmpeqd; kxnorw;
// xor r, r): a write only, not a read of an undefined value.
bool is_zeroing_idiom(const asmjit::InstNode& inst);

} // namespace sljit::x86
