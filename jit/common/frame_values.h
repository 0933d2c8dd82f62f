// Copies between the block frame (frame_layout.h) and the interpreter's Value<float>, for
// the C++ helpers the generated code calls.
#pragma once

#include "jit/common/frame_layout.h"
#include "jit/interp/value.h"

#include <cstdint>

namespace sljit::jit {

// A value spilled at frame + offset (W lanes per component; a string as one pointer).
void read_value(const uint8_t* at, ir::Type type, int width, interp::Value<float>& out);
void write_value(const interp::Value<float>& v, int width, uint8_t* at);
// A whole slot; a uniform Value is read from lane 0 and written to every lane.
void read_slot(const uint8_t* frame, const SlotStorage& st, ir::Type type, int width, interp::Value<float>& out);
void write_slot(const interp::Value<float>& v, const SlotStorage& st, int width, uint8_t* frame);

} // namespace sljit::jit
