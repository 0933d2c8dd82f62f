// The TextureService of include/sljit/texture.h on OpenImageIO: texture and environment
// through OIIO's TextureSystem, shadow through our percentage-closer filter (shadow_map.h)
// over depth maps read through the same system, textureinfo from the files' metadata.
#pragma once

#include "ri/texture/shadow_map.h"
#include "sljit/texture.h"

#include <OpenImageIO/oiioversion.h>

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

OIIO_NAMESPACE_BEGIN
class TextureSystem;
OIIO_NAMESPACE_END

namespace sljit::tex {

struct OiioTextureSettings {
    // Folders searched for relative texture names, colon-separated (OIIO's "searchpath");
    // the current directory is always searched first.
    std::string search_path;
};

class OiioTextureService final : public TextureService {
public:
    explicit OiioTextureService(const OiioTextureSettings& settings = {});
    ~OiioTextureService() override;
    OiioTextureService(const OiioTextureService&) = delete;
    OiioTextureService& operator=(const OiioTextureService&) = delete;

    LookupStatus texture(const std::string& name, const TextureOptions& options,
                         const LaneSet& lanes, const TextureQuad& quad, int channels,
                         float* const* out) const override;
    LookupStatus environment(const std::string& name, const TextureOptions& options,
                             const LaneSet& lanes, const VectorQuad& directions, int channels,
                             float* const* out) const override;
    LookupStatus shadow(const std::string& name, const TextureOptions& options,
                        const LaneSet& lanes, const VectorQuad& points, float* out) const override;
    bool texture_info(const std::string& name, const std::string& query,
                      TextureInfoValue& out) const override;

private:
    // A failed lookup of `name`: the warning text the first time that name fails, else none.
    LookupStatus failure(const std::string& name, const std::string& reason) const;
    // OIIO's pending error message for this thread (cleared), or `fallback` when none.
    std::string take_error(const std::string& fallback) const;
    // The depth map of `name`, loaded on first use; null with `error` set when it cannot be.
    std::shared_ptr<const ShadowMap> shadow_map(const std::string& name, std::string& error) const;

    OIIO_NAMESPACE::TextureSystem* system_;
    mutable std::mutex mutex_; // guards the two caches below
    mutable std::set<std::string> failed_names_;
    mutable std::map<std::string, std::shared_ptr<const ShadowMap>> shadow_maps_;
};

} // namespace sljit::tex
