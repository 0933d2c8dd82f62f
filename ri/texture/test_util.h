// Helpers for ri/texture's tests: where tests/textures/make_textures.sh put the textures at
// build time, and SL compiled through the real pipeline.
#pragma once

#include "frontend/pipeline.h"

#include <gtest/gtest.h>

#include <string>

namespace sljit::tex {

inline std::string texture_path(const std::string& name) {
    return std::string(SLJIT_TEST_TEXTURE_DIR) + "/" + name;
}

// The first shader of `source` after the full pass pipeline; fails the test on a diagnostic.
inline ir::Function compile_shader(const std::string& source) {
    CompileOptions opts;
    auto c = compile_source("test.sl", source, opts);
    if (!c->ok() || c->module.functions.empty()) {
        ADD_FAILURE() << "compile failed:\n" << c->diags.render(false);
        return ir::Function();
    }
    return c->module.functions[0];
}

} // namespace sljit::tex
