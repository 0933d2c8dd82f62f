// `sljit run -o FILE`: the grid's variables as one image (any format OpenImageIO writes, by
// extension; OpenEXR when FILE has none), written through a temporary file so a failure
// never leaves a partial image or destroys an existing one. A build without OIIO reports
// that it cannot.
#pragma once

#include "tools/grid.h"

#include <string>
#include <vector>

namespace sljit::cli {

// One pixel per grid point (pixel (x, y) is point (x, y), row 0 at the top), 32-bit float
// where the format allows. Channels, in the order of `vars`, named as EXR layers: a triple
// `name` gives `name.R`, `name.G`, `name.B`; a float gives `name`; a matrix `name.0` …
// `name.15`. False with a message when a variable is missing, the extension names no
// format OIIO writes, the format cannot hold that many channels, or the write fails.
template <typename T>
bool write_image(const BasicBatch<T>& batch, GridSize grid, const std::vector<std::string>& vars,
                 const std::string& path, std::string& error);

} // namespace sljit::cli
