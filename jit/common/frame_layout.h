// Where everything of one W-lane block lives in the block frame: the slots (W floats per
// component per element), the values computed once per batch, the entry mask, the surface
// point for illuminate, call scratch.
#pragma once

#include "frontend/ir/ir.h"
#include "jit/common/once_values.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sljit::jit {

// One slot's storage. Numbers: component c of element e, lane l at
//   offset + ((e * comps + c) * W + l) * 4   (the interpreter's Value layout with width W);
// booleans: offset + (e * W + l) * 4, 0 or ~0; strings: offset + e * 8, a const std::string*
// (null is the empty string). Uniform slots hold the same value in every lane.
struct SlotStorage {
    int32_t offset = 0;
    uint32_t elems = 1;
    int comps = 1;           // f32 1, v3 3, m44 16, b 1, str 1
    uint32_t elem_bytes = 0; // distance between elements
    uint32_t bytes = 0;
};

// The largest frame a block may take (the slots of huge arrays): 256 MiB.
constexpr uint64_t kMaxFrameBytes = uint64_t(1) << 28;

struct FrameLayout {
    int width = 0;
    std::vector<SlotStorage> slots; // by slot id
    std::vector<OnceValue> once;    // by value id; empty when nothing runs once per batch
    uint32_t params_end = 0;  // params and the copies of `once` values come first: [0, params_end), kept block after block
    int32_t entry_mask = 0;   // mask.entry: the block's live lanes
    int32_t surface_point = 0; // Ps (or P) for illuminate, 3 × W floats
    int32_t reflection = 0;    // the surface's R for solar, 3 × W floats
    int32_t lit = 0;           // a light's lanes some illuminate/solar lit (a mask)
    int32_t light_dir = 0;     // a light's L where it lit them, 3 × W floats
    int32_t loop_limit = 0;    // uint64_t: RunOptions::max_loop_iterations
    int32_t scratch = 0;       // call arguments and results
    uint32_t scratch_bytes = 0;
    uint32_t total = 0;        // frame size, a multiple of 64

    int32_t lane_bytes() const { return width * 4; }
};

// Lays out the slots of `fn` for W lanes, the copies of the values it computes once per
// batch (when its initializers run once), with scratch for its largest call (at least
// kMinScratchVectors vectors, for the lowering's own helper calls). Returns false with a
// message when the frame would be too large.
constexpr uint32_t kMinScratchVectors = 32;
bool layout_frame(const ir::Function& fn, int width, FrameLayout& out, std::string& error);

} // namespace sljit::jit
