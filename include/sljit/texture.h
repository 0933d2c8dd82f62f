// The texture-lookup interface the interpreter and the JIT call: texture, environment, shadow
// and textureinfo over batches of points. The core stays free of OpenImageIO; ri/texture has
// the OIIO implementation (OiioTextureService).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sljit {

// How a lookup filters (the SL "filter" parameter). OIIO offers no choice of kernel, so the
// names map onto its MIP modes (ri/texture/oiio_texture_service.cpp):
//   Gaussian ("gaussian", the default; also "disk", "radial-bspline"): anisotropic MIP
//     filtering, an elliptical footprint;
//   Box ("box", "triangle"): isotropic trilinear MIP filtering of the footprint's longer axis;
//   Closest ("closest", "point"): the nearest texel of the finest level, no filtering.
// Shadow lookups ignore it: percentage-closer filtering is a box over the footprint.
enum class TextureFilter : uint8_t { Gaussian, Box, Closest };

// The named parameters of one call, uniform over the batch. Units as in RI Spec 3.1 §15:
// blur is added to the filter width in texture coordinates (1 blurs the whole map); width
// multiplies the footprint.
struct TextureOptions {
    int first_channel = 0; // "name[k]": the first channel looked up
    float sblur = 0.f, tblur = 0.f;
    float swidth = 1.f, twidth = 1.f;
    int samples = 0;  // 0: the default (shadow: 16; texture/environment: OIIO's 32
                      // as the maximum anisotropy, which `samples` otherwise sets)
    float fill = 0.f; // channels the file lacks, and every channel of a failed lookup
    float bias = 0.f; // shadow: a point is occluded when its depth − bias > map depth
    TextureFilter filter = TextureFilter::Gaussian;
};

// A batch of lanes: `count` points, and which of them to compute (null: all). Inputs and
// outputs are structure-of-arrays, one `count`-long array per component; inactive lanes are
// neither read nor written.
struct LaneSet {
    size_t count = 0;
    const uint8_t* active = nullptr;
    bool on(size_t i) const { return !active || active[i]; }
};

// Each lane's filter region as four corners, in the RI Spec's order around the quadrilateral:
// corner 0 at (u, v), 1 at (u + du, v), 2 at (u + du, v + dv), 3 at (u, v + dv). The (s, t)
// forms without corners pass the same point four times (a zero-width lookup: only blur
// widens it). Corner k of lane i: s[k][i], t[k][i].
struct TextureQuad {
    const float* s[4];
    const float* t[4];
};
// Directions (environment) or points (shadow), same corner order: corner k of lane i is
// (x[k][i], y[k][i], z[k][i]). Shadow points are in world space.
struct VectorQuad {
    const float* x[4];
    const float* y[4];
    const float* z[4];
};

// What a lookup reports. On failure (missing or unreadable file, a shadow map without its
// matrices) every active lane gets `fill`. `warning` is set only the first time a name
// fails during the service's lifetime, so a renderer warns once per name, not per lane or
// per batch.
struct LookupStatus {
    bool ok = true;
    std::string warning;
};

// A textureinfo answer: numbers (1 for "channels", 2 for "resolution", 16 for the matrices,
// row-major in RenderMan's row-vector convention) or text ("type").
struct TextureInfoValue {
    std::vector<float> numbers;
    std::string text;
    bool is_text = false;
};

// The services a shader's texture calls need. Implementations are thread-safe: a renderer
// calls one service from every shading thread.
class TextureService {
public:
    virtual ~TextureService() = default;

    // texture(name[first_channel], …): `channels` (1 or 3) results per lane into out[c][i].
    // Texture coordinates: (0, 0) is the top-left corner of the image, (1, 1) the
    // bottom-right; outside [0, 1] the file's wrap modes apply (maketx --wrap; black by
    // default).
    virtual LookupStatus texture(const std::string& name, const TextureOptions& options,
                                 const LaneSet& lanes, const TextureQuad& quad, int channels,
                                 float* const* out) const = 0;

    // environment(name, R…): lat-long maps as OIIO reads what maketx --envlatl writes, +y
    // up: s = atan2(−R.x, R.z) / 2π + ½, t = ½ − atan2(R.y, |R.xz|) / π. So +z is the centre
    // of the image, +x a quarter across, −x three quarters, +y the top row, −y the bottom.
    // The direction is used as given (no space conversion; RI Spec's shinymetal transforms
    // its direction to world space itself).
    virtual LookupStatus environment(const std::string& name, const TextureOptions& options,
                                     const LaneSet& lanes, const VectorQuad& directions,
                                     int channels, float* const* out) const = 0;

    // shadow(name, P…): the fraction of the region's samples that the depth map occludes,
    // 0 (lit) … 1 (in shadow), into out[i]. The map is a float image (channel 0 is depth:
    // the light camera's z) with the OIIO matrix attributes "worldtocamera" (world → the
    // light's camera space) and "worldtoscreen" (world → screen, x and y in [−1, 1] after
    // the perspective divide, +y up), both row-vector 4×4 matrices. Points behind the light
    // (camera z ≤ 0) or outside the map are lit.
    virtual LookupStatus shadow(const std::string& name, const TextureOptions& options,
                                const LaneSet& lanes, const VectorQuad& points,
                                float* out) const = 0;

    // textureinfo(name, query): "resolution" (width, height), "channels", "type"
    // ("texture", "environment" or "shadow"), "viewingmatrix" (worldtocamera),
    // "projectionmatrix" (worldtoscreen), or any other float, int or string metadata of the
    // file by its OIIO name. False when the file or the item does not exist.
    virtual bool texture_info(const std::string& name, const std::string& query,
                              TextureInfoValue& out) const = 0;
};

} // namespace sljit
