// Where the tests find the textures tests/textures/make_textures.sh made at build time.
#pragma once

#include <string>

namespace sljit::tex {

inline std::string texture_path(const std::string& name) {
    return std::string(SLJIT_TEST_TEXTURE_DIR) + "/" + name;
}

} // namespace sljit::tex
