// The seam between the sljit tool and its OpenImageIO module (sljit_oiio.so). OIIO brings
// some 260 shared libraries (measured: 0.4 s of CPU to load them), so the tool loads the
// module only when a shader looks up a texture or -o writes an image (oiio_loader.cpp).
#pragma once

#include "sljit/texture.h"
#include "tools/grid.h"

#include <memory>
#include <string>
#include <vector>

namespace sljit::cli {

// What the module provides (oiio_plugin.cpp). The tool and the module are built together,
// so C++ types cross the boundary as they are.
struct OiioPlugin {
    std::unique_ptr<TextureService> (*make_texture_service)();
    bool (*write_image)(const Batch&, GridSize, const std::vector<std::string>&,
                        const std::string& path, std::string& error);
    bool (*write_image_double)(const BatchD&, GridSize, const std::vector<std::string>&,
                               const std::string& path, std::string& error);
};

// The OIIO implementation of image_output.h's write_image (image_output.cpp, in the module).
template <typename T>
bool oiio_write_image(const BasicBatch<T>& batch, GridSize grid,
                      const std::vector<std::string>& vars, const std::string& path,
                      std::string& error);

// The module, loaded on first use (thread-safe); null with `error` set when it cannot be.
const OiioPlugin* oiio_plugin(std::string& error);

} // namespace sljit::cli

// The module's one exported symbol.
extern "C" const sljit::cli::OiioPlugin* sljit_oiio_plugin();
