// What lowering a shader produces besides machine code, arch-neutral: the frame layout, the
// call sites the generated code hands to C++ (call_fallback.h), the string constants.
#pragma once

#include "frontend/ir/ir.h"
#include "jit/common/frame_layout.h"
#include "jit/interp/builtins.h"

#include <deque>
#include <string>
#include <vector>

namespace sljit::jit {

// One argument position of a call handed to C++.
struct CallArgument {
    bool is_slot = false;        // a by-reference slot ($a) or an out slot (out $x)
    bool out = false;
    ir::SlotId slot = ir::kNoSlot;
    ir::Type type;               // a value argument: its type
    int32_t offset = 0;          // a value argument: where it was spilled in the frame
};

// A call the generated code makes through call_fallback: the interpreter's own built-in
// (or one of synthetic_builtins.h) run on the block's W lanes.
struct CallSite {
    std::string callee;
    interp::BuiltinFn<float> fn;
    std::vector<CallArgument> args; // in call order
    ir::Type result;                // void: no result
    int32_t result_offset = 0;
    int32_t mask_offset = 0;        // the lanes to run (the call's mask, else the entry mask)
    int random_site = -1;           // random(): its call-site index in ir::walk order
    bool reads_globals = false;     // CallCtx::global is used (faceforward's Ng)
    bool reads_shader = false;      // message passing: CallCtx::group, every slot
    // printf with only uniform arguments prints once per batch in the interpreter, which
    // runs every point at once: see call_fallback.cpp.
    bool uniform_print = false;
};

struct ShaderProgram {
    ir::Function fn; // a copy: call contexts read the shader's name, kind and slot names
    FrameLayout layout;
    std::vector<CallSite> sites;
    std::deque<std::string> strings; // string constants (stable addresses)
    // Parameter initializers can run once per batch: every parameter is uniform, no
    // initializer has a side effect or a per-lane call, and the body stores no parameter.
    bool init_once = false;
};

} // namespace sljit::jit
