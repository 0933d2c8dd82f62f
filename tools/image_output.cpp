// write_image on OpenImageIO (image_output.h says what it writes); built into the tool's OIIO
// module, which the tool loads when -o asks for an image (oiio_plugin.h).
#include "tools/image_output.h"
#include "tools/oiio_plugin.h"

#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <unistd.h>

namespace sljit::cli {

namespace {

std::vector<std::string> image_channel_names(const std::string& name, int components) {
    if (components == 1) return {name};
    if (components == 3) return {name + ".R", name + ".G", name + ".B"};
    std::vector<std::string> names;
    for (int c = 0; c < components; ++c)
        names.push_back(name + "." + std::to_string(c));
    return names;
}

// The temporary file beside `path`: hidden, with the process id, and the same extension,
// so the plugin OIIO picks for `path` is the one that writes it.
std::string temporary_beside(const std::string& path) {
    const size_t slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    const std::string base = path.substr(dir.size());
    const size_t dot = base.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : base.substr(dot);
    return dir + "." + base + ".tmp" + std::to_string(getpid()) + ext;
}

} // namespace

template <typename T>
bool oiio_write_image(const BasicBatch<T>& batch, GridSize grid,
                      const std::vector<std::string>& vars, const std::string& path,
                      std::string& error) {
    std::vector<const typename BasicBatch<T>::Variable*> sources;
    std::vector<std::string> channel_names;
    for (const std::string& name : vars) {
        const auto* v = batch.find(name);
        if (!v) {
            error = "no variable \"" + name + "\" to write (the shader neither has nor sets it)";
            return false;
        }
        sources.push_back(v);
        for (std::string& c : image_channel_names(name, v->components))
            channel_names.push_back(c);
    }
    if (channel_names.empty()) {
        error = "no variables to write to " + path;
        return false;
    }
    // A name without an extension is written as OpenEXR.
    const size_t slash = path.rfind('/');
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    const bool has_extension = base.find('.', 1) != std::string::npos;
    std::unique_ptr<OIIO::ImageOutput> out =
        OIIO::ImageOutput::create(has_extension ? path : std::string("openexr"));
    if (!out) {
        (void)OIIO::geterror();
        error = "cannot write " + path + ": no image format for that file name (try .exr)";
        return false;
    }
    const int nchannels = int(channel_names.size());
    OIIO::ImageSpec spec(int(grid.width), int(grid.height), nchannels, OIIO::TypeFloat);
    spec.channelnames = channel_names;
    spec.alpha_channel = -1; // no channel is alpha: each is a shader variable as it is
    // Interleaved pixels, in grid order.
    std::vector<float> pixels;
    pixels.reserve(grid.width * grid.height * size_t(nchannels));
    for (size_t i = 0; i < grid.width * grid.height; ++i)
        for (const auto* v : sources)
            for (int c = 0; c < v->components; ++c)
                pixels.push_back(float(v->at(c, i)));
    const std::string tmp = temporary_beside(path);
    bool ok = out->open(tmp, spec) && out->write_image(OIIO::TypeFloat, pixels.data());
    ok = out->close() && ok;
    if (!ok) {
        std::string why = out->geterror();
        error = "cannot write " + path + (why.empty() ? "" : ": " + why);
        std::remove(tmp.c_str());
        return false;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        error = "cannot write " + path + ": " + std::strerror(errno);
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

template bool oiio_write_image<float>(const BasicBatch<float>&, GridSize,
                                      const std::vector<std::string>&, const std::string&,
                                      std::string&);
template bool oiio_write_image<double>(const BasicBatch<double>&, GridSize,
                                       const std::vector<std::string>&, const std::string&,
                                       std::string&);

} // namespace sljit::cli
