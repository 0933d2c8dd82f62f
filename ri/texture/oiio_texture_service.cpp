// OiioTextureService: texture and environment lookups through OIIO's TextureSystem, shadow
// through shadow_map.cpp, textureinfo from the image spec (see oiio_texture_service.h).
#include "ri/texture/oiio_texture_service.h"

#include "ri/texture/footprint.h"

#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>

namespace sljit::tex {

namespace {

using OIIO::TextureOpt;

// The SL parameters as OIIO options. Interpolation is bilinear for the filtering modes:
// OIIO's bicubic is a B-spline, which blurs even a zero-width lookup, and a lookup at a
// texel centre should return the texel.
TextureOpt make_options(const TextureOptions& o) {
    TextureOpt opt;
    opt.firstchannel = o.first_channel;
    opt.sblur = o.sblur;
    opt.tblur = o.tblur;
    opt.swidth = o.swidth;
    opt.twidth = o.twidth;
    opt.fill = o.fill;
    if (o.samples > 0) opt.anisotropic = o.samples;
    switch (o.filter) {
    case TextureFilter::Gaussian:
        opt.mipmode = TextureOpt::MipModeAniso;
        opt.interpmode = TextureOpt::InterpBilinear;
        break;
    case TextureFilter::Box:
        opt.mipmode = TextureOpt::MipModeTrilinear;
        opt.interpmode = TextureOpt::InterpBilinear;
        break;
    case TextureFilter::Closest:
        opt.mipmode = TextureOpt::MipModeNoMIP;
        opt.interpmode = TextureOpt::InterpClosest;
        break;
    }
    return opt;
}

void fill_lanes(const LaneSet& lanes, int channels, float fill, float* const* out) {
    for (size_t i = 0; i < lanes.count; ++i)
        if (lanes.on(i))
            for (int c = 0; c < channels; ++c)
                out[c][i] = fill;
}

// OIIO's "textureformat" names as SL's textureinfo "type" values.
std::string texture_type(const OIIO::ImageSpec& spec) {
    const std::string format = spec.get_string_attribute("textureformat");
    if (format.find("Shadow") != std::string::npos) return "shadow";
    if (format.find("Environment") != std::string::npos) return "environment";
    return "texture";
}

bool metadata_value(const OIIO::ImageSpec& spec, const std::string& name, TextureInfoValue& out) {
    const OIIO::ParamValue* p = spec.find_attribute(name);
    if (!p) return false;
    const OIIO::TypeDesc type = p->type();
    if (type == OIIO::TypeString) {
        out.text = p->get_string();
        out.is_text = true;
        return true;
    }
    const int n = int(type.basevalues()) * p->nvalues();
    if ((type.basetype != OIIO::TypeDesc::FLOAT && type.basetype != OIIO::TypeDesc::INT) || n < 1 ||
        n > 16)
        return false;
    for (int k = 0; k < n; ++k)
        out.numbers.push_back(type.basetype == OIIO::TypeDesc::FLOAT
                                  ? static_cast<const float*>(p->data())[k]
                                  : float(static_cast<const int*>(p->data())[k]));
    return true;
}

} // namespace

OiioTextureService::OiioTextureService(const OiioTextureSettings& settings)
    : system_(OIIO::TextureSystem::create(/*shared=*/false)) {
    // Plain images (not made by maketx) still filter: OIIO builds their MIP levels in memory.
    system_->attribute("automip", 1);
    // A one-channel map read as a color gives gray, as a float texture would.
    system_->attribute("gray_to_rgb", 1);
    if (!settings.search_path.empty()) system_->attribute("searchpath", settings.search_path);
}

OiioTextureService::~OiioTextureService() {
    OIIO::TextureSystem::destroy(system_);
}

LookupStatus OiioTextureService::failure(const std::string& name, const std::string& reason) const {
    LookupStatus status;
    status.ok = false;
    std::lock_guard<std::mutex> lock(mutex_);
    if (failed_names_.insert(name).second) status.warning = reason;
    return status;
}

std::string OiioTextureService::take_error(const std::string& fallback) const {
    std::string error = system_->geterror();
    return error.empty() ? fallback : error;
}

LookupStatus OiioTextureService::texture(const std::string& name, const TextureOptions& options,
                                         const LaneSet& lanes, const TextureQuad& quad,
                                         int channels, float* const* out) const {
    auto* thread = system_->get_perthread_info();
    auto* handle = system_->get_texture_handle(OIIO::ustring(name), thread);
    if (!handle || !system_->good(handle)) {
        fill_lanes(lanes, channels, options.fill, out);
        return failure(name, "texture \"" + name + "\": " + take_error("cannot open it"));
    }
    TextureOpt opt = make_options(options);
    float result[4];
    for (size_t i = 0; i < lanes.count; ++i) {
        if (!lanes.on(i)) continue;
        const Footprint2 f = footprint(quad, i);
        if (!std::isfinite(((f.s + f.t) + (f.dsdx + f.dtdx)) + (f.dsdy + f.dtdy))) {
            for (int c = 0; c < channels; ++c)
                out[c][i] = options.fill; // garbage in: fill
            continue;
        }
        if (!system_->texture(handle, thread, opt, f.s, f.t, f.dsdx, f.dtdx, f.dsdy, f.dtdy,
                              channels, result)) {
            fill_lanes(lanes, channels, options.fill, out);
            return failure(name, "texture \"" + name + "\": " + take_error("lookup failed"));
        }
        for (int c = 0; c < channels; ++c)
            out[c][i] = result[c];
    }
    return {};
}

LookupStatus OiioTextureService::environment(const std::string& name, const TextureOptions& options,
                                             const LaneSet& lanes, const VectorQuad& directions,
                                             int channels, float* const* out) const {
    auto* thread = system_->get_perthread_info();
    auto* handle = system_->get_texture_handle(OIIO::ustring(name), thread);
    if (!handle || !system_->good(handle)) {
        fill_lanes(lanes, channels, options.fill, out);
        return failure(name, "environment \"" + name + "\": " + take_error("cannot open it"));
    }
    TextureOpt opt = make_options(options);
    float result[4];
    for (size_t i = 0; i < lanes.count; ++i) {
        if (!lanes.on(i)) continue;
        Footprint3 f = footprint(directions, i);
        // A unit direction, with the axes scaled alike: OIIO measures the footprint's angle
        // against |R| = 1.
        const float len = std::sqrt((f.x[0] * f.x[0] + f.x[1] * f.x[1]) + f.x[2] * f.x[2]);
        const float axes = ((f.dx[0] + f.dx[1]) + f.dx[2]) + ((f.dy[0] + f.dy[1]) + f.dy[2]);
        if (!(len > 0.f) || !std::isfinite(len + axes)) {
            for (int c = 0; c < channels; ++c)
                out[c][i] = options.fill;
            continue;
        }
        for (int a = 0; a < 3; ++a)
            f.x[a] /= len, f.dx[a] /= len, f.dy[a] /= len;
        if (!system_->environment(handle, thread, opt, {f.x[0], f.x[1], f.x[2]},
                                  {f.dx[0], f.dx[1], f.dx[2]}, {f.dy[0], f.dy[1], f.dy[2]},
                                  channels, result)) {
            fill_lanes(lanes, channels, options.fill, out);
            return failure(name, "environment \"" + name + "\": " + take_error("lookup failed"));
        }
        for (int c = 0; c < channels; ++c)
            out[c][i] = result[c];
    }
    return {};
}

std::shared_ptr<const ShadowMap> OiioTextureService::shadow_map(const std::string& name,
                                                                std::string& error) const {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = shadow_maps_.find(name);
        if (it != shadow_maps_.end()) return it->second;
    }
    // Loaded outside the lock: two threads may both load a new map, and the first stored wins.
    std::shared_ptr<const ShadowMap> map = load_shadow_map(*system_, name, error);
    if (!map) return nullptr; // retried next time, but failure() warns only once
    std::lock_guard<std::mutex> lock(mutex_);
    return shadow_maps_.emplace(name, map).first->second;
}

LookupStatus OiioTextureService::shadow(const std::string& name, const TextureOptions& options,
                                        const LaneSet& lanes, const VectorQuad& points,
                                        float* out) const {
    std::string error;
    std::shared_ptr<const ShadowMap> map = shadow_map(name, error);
    if (!map) {
        fill_lanes(lanes, 1, options.fill, &out);
        return failure(name, error);
    }
    for (size_t i = 0; i < lanes.count; ++i)
        if (lanes.on(i)) out[i] = percentage_closer(*map, options, points, i);
    return {};
}

bool OiioTextureService::texture_info(const std::string& name, const std::string& query,
                                      TextureInfoValue& out) const {
    auto* thread = system_->get_perthread_info();
    auto* handle = system_->get_texture_handle(OIIO::ustring(name), thread);
    const OIIO::ImageSpec* spec = handle ? system_->imagespec(handle, thread, 0) : nullptr;
    if (!spec) {
        (void)system_->geterror(); // a missing file is an answer (0), not an error
        return false;
    }
    out = TextureInfoValue();
    if (query == "resolution") {
        out.numbers = {float(spec->width), float(spec->height)};
        return true;
    }
    if (query == "channels") {
        out.numbers = {float(spec->nchannels)};
        return true;
    }
    if (query == "type") {
        out.text = texture_type(*spec);
        out.is_text = true;
        return true;
    }
    if (query == "viewingmatrix") return metadata_value(*spec, "worldtocamera", out);
    if (query == "projectionmatrix") return metadata_value(*spec, "worldtoscreen", out);
    return metadata_value(*spec, query, out);
}

} // namespace sljit::tex
