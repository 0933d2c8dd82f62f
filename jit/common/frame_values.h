// Copies between the block frame (frame_layout.h) and the interpreter's Value<float>, for
// the C++ helpers the generated code calls.
#pragma once

#include "jit/common/frame_layout.h"
#include "jit/interp/value.h"

#include <cstdint>
#include <cstring>

namespace sljit::jit {

// One float or 32-bit word of a frame at byte address p (frames are byte-addressed, so
// through memcpy: no alignment or aliasing assumption).
inline float frame_load_f(const uint8_t* p) {
    float x;
    std::memcpy(&x, p, 4);
    return x;
}
inline void frame_store_f(uint8_t* p, float x) { std::memcpy(p, &x, 4); }
inline uint32_t frame_load_u(const uint8_t* p) {
    uint32_t x;
    std::memcpy(&x, p, 4);
    return x;
}
inline void frame_store_u(uint8_t* p, uint32_t x) { std::memcpy(p, &x, 4); }

// A value spilled at frame + offset (W lanes per component; a string as one pointer).
void read_value(const uint8_t* at, ir::Type type, int width, interp::Value<float>& out);
void write_value(const interp::Value<float>& v, int width, uint8_t* at);
// A whole slot; a uniform Value is read from lane 0 and written to every lane.
void read_slot(const uint8_t* frame, const SlotStorage& st, ir::Type type, int width, interp::Value<float>& out);
void write_slot(const interp::Value<float>& v, const SlotStorage& st, int width, uint8_t* frame);

} // namespace sljit::jit
