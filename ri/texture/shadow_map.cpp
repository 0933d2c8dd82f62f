// Depth-map loading and percentage-closer filtering for shadow() (see shadow_map.h).
#include "ri/texture/shadow_map.h"

#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>

namespace sljit::tex {

namespace {

bool read_matrix(const OIIO::ImageSpec& spec, const char* name, ref::Mat4<float>& out) {
    float m[16];
    if (!spec.getattribute(name, OIIO::TypeMatrix44, m)) return false;
    for (int k = 0; k < 16; ++k)
        out.m[k / 4][k % 4] = m[k];
    return true;
}

// p·M in RenderMan's row-vector convention with the perspective divide, as runtime/ref's
// transform_point (kept here so the OIIO module needs only header-only code of the core):
// w = 0 leaves x, y, z undivided.
ref::Vec3<float> transform_point(const ref::Mat4<float>& m, const ref::Vec3<float>& p) {
    float r[4];
    for (int c = 0; c < 4; ++c)
        r[c] = ((p.x * m.m[0][c] + p.y * m.m[1][c]) + p.z * m.m[2][c]) + m.m[3][c];
    if (r[3] == 0.f) return {r[0], r[1], r[2]};
    return {r[0] / r[3], r[1] / r[3], r[2] / r[3]};
}

constexpr int kDefaultSamples = 16;
constexpr float kPointRegion = 1e-3f; // texels: a region smaller than this is one sample

} // namespace

std::shared_ptr<const ShadowMap> load_shadow_map(OIIO::TextureSystem& system,
                                                 const std::string& name, std::string& error) {
    OIIO::TextureSystem::Perthread* thread = system.get_perthread_info();
    OIIO::TextureSystem::TextureHandle* handle =
        system.get_texture_handle(OIIO::ustring(name), thread);
    const OIIO::ImageSpec* spec = handle ? system.imagespec(handle, thread, 0) : nullptr;
    if (!spec) {
        std::string why = system.geterror();
        error = "cannot open shadow map \"" + name + "\"" + (why.empty() ? "" : ": " + why);
        return nullptr;
    }
    auto map = std::make_shared<ShadowMap>();
    if (!read_matrix(*spec, "worldtocamera", map->world_to_camera) ||
        !read_matrix(*spec, "worldtoscreen", map->world_to_screen)) {
        error = "shadow map \"" + name + "\" lacks its worldtocamera or worldtoscreen matrix";
        return nullptr;
    }
    if (spec->width <= 0 || spec->height <= 0 || spec->nchannels < 1) {
        error = "shadow map \"" + name + "\" has no pixels";
        return nullptr;
    }
    map->width = spec->width;
    map->height = spec->height;
    map->depth.assign(size_t(spec->width) * size_t(spec->height), 0.f);
    OIIO::TextureOpt opt;
    if (!system.get_texels(handle, thread, opt, 0, spec->x, spec->x + spec->width, spec->y,
                           spec->y + spec->height, spec->z, spec->z + 1, 0, 1, OIIO::TypeFloat,
                           map->depth.data())) {
        std::string why = system.geterror();
        error = "cannot read shadow map \"" + name + "\"" + (why.empty() ? "" : ": " + why);
        return nullptr;
    }
    return map;
}

float percentage_closer(const ShadowMap& map, const TextureOptions& options,
                        const VectorQuad& points, size_t i) {
    float depth = 0.f;
    float lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
    for (int k = 0; k < 4; ++k) {
        const ref::Vec3<float> p{points.x[k][i], points.y[k][i], points.z[k][i]};
        depth += transform_point(map.world_to_camera, p).z * 0.25f;
        const ref::Vec3<float> screen = transform_point(map.world_to_screen, p);
        // Screen x and y run −1 … 1 with +y up; texel rows run top to bottom.
        const float x = (screen.x + 1.f) * 0.5f * float(map.width);
        const float y = (1.f - screen.y) * 0.5f * float(map.height);
        lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
        lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    }
    if (!(depth > 0.f) || !std::isfinite(lo_x + hi_x + lo_y + hi_y)) return 0.f;
    const float cx = (lo_x + hi_x) * 0.5f, cy = (lo_y + hi_y) * 0.5f;
    const float w = (hi_x - lo_x) * options.swidth + options.sblur * float(map.width);
    const float h = (hi_y - lo_y) * options.twidth + options.tblur * float(map.height);
    int nx = 1, ny = 1;
    if (std::abs(w) >= kPointRegion || std::abs(h) >= kPointRegion) {
        const int n = options.samples > 0 ? options.samples : kDefaultSamples;
        nx = std::max(1, int(std::ceil(std::sqrt(float(n)))));
        ny = (n + nx - 1) / nx;
    }
    const float test_depth = depth - options.bias;
    int occluded = 0;
    for (int b = 0; b < ny; ++b)
        for (int a = 0; a < nx; ++a) {
            const float x = cx + w * ((float(a) + 0.5f) / float(nx) - 0.5f);
            const float y = cy + h * ((float(b) + 0.5f) / float(ny) - 0.5f);
            const float fx = std::floor(x), fy = std::floor(y);
            if (!(fx >= 0.f && fy >= 0.f && fx < float(map.width) && fy < float(map.height)))
                continue; // off the map: lit
            const float texel = map.depth[size_t(fy) * size_t(map.width) + size_t(fx)];
            if (test_depth > texel) ++occluded;
        }
    return float(occluded) / float(nx * ny);
}

} // namespace sljit::tex
