// Loads the tool's OpenImageIO module on first use and forwards to it: the lazily loaded
// texture service of texture_setup.h and the write_image of image_output.h (oiio_plugin.h
// says why it is a module).
#include "tools/image_output.h"
#include "tools/oiio_plugin.h"
#include "tools/texture_setup.h"

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <type_traits>

namespace sljit::cli {

namespace {

// Beside the executable first (an installed tool), then where the build put it.
std::vector<std::string> module_candidates() {
    std::vector<std::string> paths;
    char exe[4096];
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        std::string dir(exe, size_t(n));
        dir.resize(dir.rfind('/') + 1);
        paths.push_back(dir + "sljit_oiio.so");
    }
    paths.push_back(SLJIT_OIIO_MODULE);
    return paths;
}

struct Loaded {
    const OiioPlugin* plugin = nullptr;
    std::string error;
};

// Never unloaded: objects the module made (a texture service) may live until exit.
const Loaded& load_once() {
    static const Loaded loaded = [] {
        Loaded l;
        for (const std::string& path : module_candidates()) {
            void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!handle) {
                if (l.error.empty()) l.error = dlerror();
                continue;
            }
            using Entry = const OiioPlugin* (*)();
            auto entry = reinterpret_cast<Entry>(dlsym(handle, "sljit_oiio_plugin"));
            if (entry && (l.plugin = entry())) return l;
            l.error = path + " has no sljit_oiio_plugin entry";
        }
        l.error = "cannot load the OpenImageIO module sljit_oiio.so: " + l.error;
        return l;
    }();
    return loaded;
}

void fill(const LaneSet& lanes, int channels, float value, float* const* out) {
    for (size_t i = 0; i < lanes.count; ++i)
        if (lanes.on(i))
            for (int c = 0; c < channels; ++c)
                out[c][i] = value;
}

// Loads the module at the first lookup. When it cannot, every lookup gives its fill value
// and the first one says why.
class LazyTextureService final : public TextureService {
public:
    LookupStatus texture(const std::string& name, const TextureOptions& o, const LaneSet& lanes,
                         const TextureQuad& quad, int channels, float* const* out) const override {
        if (const TextureService* s = get()) return s->texture(name, o, lanes, quad, channels, out);
        fill(lanes, channels, o.fill, out);
        return unavailable();
    }
    LookupStatus environment(const std::string& name, const TextureOptions& o, const LaneSet& lanes,
                             const VectorQuad& dirs, int channels,
                             float* const* out) const override {
        if (const TextureService* s = get())
            return s->environment(name, o, lanes, dirs, channels, out);
        fill(lanes, channels, o.fill, out);
        return unavailable();
    }
    LookupStatus shadow(const std::string& name, const TextureOptions& o, const LaneSet& lanes,
                        const VectorQuad& points, float* out) const override {
        if (const TextureService* s = get()) return s->shadow(name, o, lanes, points, out);
        fill(lanes, 1, o.fill, &out);
        return unavailable();
    }
    bool texture_info(const std::string& name, const std::string& query,
                      TextureInfoValue& out) const override {
        const TextureService* s = get();
        return s && s->texture_info(name, query, out);
    }

private:
    const TextureService* get() const {
        std::call_once(once_, [this] {
            const Loaded& l = load_once();
            if (l.plugin) real_ = l.plugin->make_texture_service();
        });
        return real_.get();
    }
    LookupStatus unavailable() const {
        LookupStatus s;
        s.ok = false;
        if (!warned_.exchange(true)) s.warning = load_once().error;
        return s;
    }

    mutable std::once_flag once_;
    mutable std::unique_ptr<TextureService> real_;
    mutable std::atomic<bool> warned_{false};
};

} // namespace

const OiioPlugin* oiio_plugin(std::string& error) {
    const Loaded& l = load_once();
    if (!l.plugin) error = l.error;
    return l.plugin;
}

std::unique_ptr<TextureService> make_texture_service() {
    return std::make_unique<LazyTextureService>();
}

template <typename T>
bool write_image(const BasicBatch<T>& batch, GridSize grid, const std::vector<std::string>& vars,
                 const std::string& path, std::string& error) {
    std::string why;
    const OiioPlugin* plugin = oiio_plugin(why);
    if (!plugin) {
        error = "cannot write " + path + ": " + why;
        return false;
    }
    if constexpr (std::is_same_v<T, float>)
        return plugin->write_image(batch, grid, vars, path, error);
    else
        return plugin->write_image_double(batch, grid, vars, path, error);
}

template bool write_image<float>(const BasicBatch<float>&, GridSize,
                                 const std::vector<std::string>&, const std::string&, std::string&);
template bool write_image<double>(const BasicBatch<double>&, GridSize,
                                  const std::vector<std::string>&, const std::string&,
                                  std::string&);

} // namespace sljit::cli
