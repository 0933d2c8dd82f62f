// Frame ↔ Value copies. A Value of width W has the frame's own layout, so numbers copy
// lane by lane; a uniform Value (width 1) takes lane 0 and is broadcast back.
#include "jit/common/frame_values.h"

#include <cstring>
#include <string>

namespace sljit::jit {

namespace {

const std::string* load_str(const uint8_t* p) {
    const std::string* s;
    std::memcpy(&s, p, sizeof s);
    return s;
}

// Elements of `elems` starting at `at`: numbers elem_bytes apart, per element comps × W lanes.
void read_elems(const uint8_t* at, ir::Kind kind, uint32_t elems, int width, interp::Value<float>& v) {
    const int nc = v.comps();
    for (uint32_t e = 0; e < elems; ++e) {
        if (kind == ir::Kind::Str) {
            const std::string* s = load_str(at + size_t(e) * 8);
            v.s[e] = s ? *s : std::string();
        } else if (kind == ir::Kind::B) {
            for (uint32_t i = 0; i < v.width; ++i)
                v.b[size_t(e) * v.width + i] = frame_load_u(at + (size_t(e) * width + i) * 4) != 0;
        } else {
            for (int c = 0; c < nc; ++c)
                for (uint32_t i = 0; i < v.width; ++i)
                    v.f[(size_t(e) * nc + c) * v.width + i] = frame_load_f(at + ((size_t(e) * nc + c) * width + i) * 4);
        }
    }
}

} // namespace

void read_value(const uint8_t* at, ir::Type type, int width, interp::Value<float>& out) {
    out.init(type.kind, type.varying, uint32_t(width));
    read_elems(at, type.kind, 1, width, out);
}

void write_value(const interp::Value<float>& v, int width, uint8_t* at) {
    const int nc = v.comps();
    if (v.kind == ir::Kind::Str) {
        // The Value dies after the call: the caller interns the string (call_fallback.cpp).
        return;
    }
    for (int i = 0; i < width; ++i) {
        if (v.kind == ir::Kind::B) {
            frame_store_u(at + size_t(i) * 4, v.bit(uint32_t(i)) ? ~0u : 0u);
            continue;
        }
        for (int c = 0; c < nc; ++c) frame_store_f(at + (size_t(c) * width + i) * 4, v.get(c, uint32_t(i)));
    }
}

void read_slot(const uint8_t* frame, const SlotStorage& st, ir::Type type, int width, interp::Value<float>& out) {
    if (out.kind != type.kind || out.elems != st.elems || out.varying != type.varying)
        out.init(type.kind, type.varying, uint32_t(width), st.elems);
    read_elems(frame + st.offset, type.kind, st.elems, width, out);
}

void write_slot(const interp::Value<float>& v, const SlotStorage& st, int width, uint8_t* frame) {
    uint8_t* at = frame + st.offset;
    const int nc = v.comps();
    for (uint32_t e = 0; e < v.elems; ++e) {
        if (v.kind == ir::Kind::Str) continue; // strings are interned by the caller
        for (int i = 0; i < width; ++i) {
            if (v.kind == ir::Kind::B) {
                frame_store_u(at + (size_t(e) * width + i) * 4, v.b[size_t(e) * v.width + v.lane(uint32_t(i))] ? ~0u : 0u);
                continue;
            }
            for (int c = 0; c < nc; ++c)
                frame_store_f(at + ((size_t(e) * nc + c) * width + i) * 4,
                        v.f[(size_t(e) * nc + c) * v.width + v.lane(uint32_t(i))]);
        }
    }
}

} // namespace sljit::jit
