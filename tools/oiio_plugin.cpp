// The entry point of the sljit tool's OpenImageIO module (see oiio_plugin.h).
#include "tools/oiio_plugin.h"

#include "ri/texture/oiio_texture_service.h"

namespace {

std::unique_ptr<sljit::TextureService> make_oiio_texture_service() {
    return std::make_unique<sljit::tex::OiioTextureService>();
}

} // namespace

extern "C" __attribute__((visibility("default"))) const sljit::cli::OiioPlugin*
sljit_oiio_plugin() {
    static const sljit::cli::OiioPlugin plugin = {make_oiio_texture_service,
                                                  sljit::cli::oiio_write_image<float>,
                                                  sljit::cli::oiio_write_image<double>};
    return &plugin;
}
