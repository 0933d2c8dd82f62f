// The texture service `sljit run` hands the interpreter: OpenImageIO's when the build has it
// (loaded on the first lookup, oiio_loader.cpp), none otherwise (oiio_absent.cpp), when
// lookups warn and give the fill.
#pragma once

#include "sljit/texture.h"

#include <memory>

namespace sljit::cli {

// Relative texture names are looked up in the current directory.
std::unique_ptr<TextureService> make_texture_service();

} // namespace sljit::cli
