// The shading grid of `sljit run`: W×H points on a plane in front of the camera, with every
// shading global a shader can read (the convention is documented in README.md).
#pragma once

#include "sljit/batch.h"

#include <array>
#include <cstddef>
#include <map>
#include <string>

namespace sljit::cli {

struct GridSize {
    size_t width = 8;
    size_t height = 8;
};

// Point (x, y) of the grid is batch index y * width + x. The plane spans [-1, 1]² at z = 1
// in camera space (+z forward, +y up), seen from the eye at the origin:
//   u = (x + ½) / W, v = (y + ½) / H, s = u, t = v, du = 1/W, dv = 1/H,
//   P = (2u − 1, 1 − 2v, 1), dPdu = (2, 0, 0), dPdv = (0, −2, 0), N = Ng = (0, 0, −1),
//   the derivative inputs dIdu = dPdu, dIdv = dPdv, dsdu = dtdv = 1, dsdv = dtdu = 0,
//   E = (0, 0, 0), I = P − E, Cs = Os = (1, 1, 1), time = dtime = 0, ncomps = 3, alpha = 1.
template <typename T> BasicBatch<T> make_grid(GridSize size);

// Reads "WxH" (each 1..16384) as `--grid` takes it; false when the text is not that.
bool parse_grid(const std::string& text, GridSize& out);

// The grid's named spaces: "object", "shader" and "world" are all camera space (identity
// matrices), so shaders such as the standard lights (point "shader" (0, 0, 0)) run without a
// warning; "current" and "camera" are the identity anyway.
std::map<std::string, std::array<float, 16>> grid_spaces();

} // namespace sljit::cli
