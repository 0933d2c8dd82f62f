// A minimal PNG writer (8-bit RGB, no compression: zlib stored blocks), so the report's plot
// needs no image library and builds on every target.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sljit::bench {

// Writes `rgb` (width·height·3 bytes, rows top to bottom) to `path`; false on an I/O error.
bool write_png(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);

// The encoded file, for tests.
std::vector<uint8_t> encode_png(int width, int height, const std::vector<uint8_t>& rgb);

} // namespace sljit::bench
