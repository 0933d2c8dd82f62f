// make_texture_service on OpenImageIO (see texture_setup.h).
#include "tools/texture_setup.h"

#include "ri/texture/oiio_texture_service.h"

namespace sljit::cli {

std::unique_ptr<TextureService> make_texture_service() {
    return std::make_unique<tex::OiioTextureService>();
}

} // namespace sljit::cli
