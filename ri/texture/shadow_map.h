// Depth maps for shadow(): loading one through OIIO, and the percentage-closer filter over a
// lane's region (Reeves, Salesin & Cook, "Rendering antialiased shadows with depth maps",
// SIGGRAPH 1987): the fraction of samples in the region whose depth lies behind the map's.
#pragma once

#include "runtime/ref/types.h"
#include "sljit/texture.h"

#include <OpenImageIO/oiioversion.h>

#include <memory>
#include <string>
#include <vector>

OIIO_NAMESPACE_BEGIN
class TextureSystem;
OIIO_NAMESPACE_END

namespace sljit::tex {

struct ShadowMap {
    int width = 0, height = 0;
    std::vector<float> depth;           // width × height, row-major, top row first
    ref::Mat4<float> world_to_camera{}; // "worldtocamera"
    ref::Mat4<float> world_to_screen{}; // "worldtoscreen"
};

// Reads channel 0 of the finest level of `name` and its two matrices. Null with `error`
// set when the file cannot be read or lacks a matrix.
std::shared_ptr<const ShadowMap> load_shadow_map(OIIO_NAMESPACE::TextureSystem& system,
                                                 const std::string& name, std::string& error);

// The shadow of lane i of `points` (world space), 0 lit … 1 occluded. The region sampled
// is the bounding box, in map texels, of the four corners' projections, scaled about its
// centre by swidth/twidth and widened by sblur·width/tblur·height texels; `samples`
// (default 16) are taken at the centres of a grid of ⌈√n⌉ × ⌈n/⌈√n⌉⌉ cells over it (a
// region under a thousandth of a texel takes one sample). A sample is occluded when the
// region's depth (the light-camera z of the corners' mean) minus `bias` exceeds the texel's
// depth; samples off the map are lit, and so is a region whose depth is ≤ 0 (behind the
// light).
float percentage_closer(const ShadowMap& map, const TextureOptions& options,
                        const VectorQuad& points, size_t i);

} // namespace sljit::tex
