// What `sljit run` does in a build without OpenImageIO (the AArch64 cross build): no texture
// service (lookups warn once per name and give the fill) and no image output.
#include "tools/image_output.h"
#include "tools/texture_setup.h"

namespace sljit::cli {

std::unique_ptr<TextureService> make_texture_service() {
    return nullptr;
}

template <typename T>
bool write_image(const BasicBatch<T>&, GridSize, const std::vector<std::string>&,
                 const std::string& path, std::string& error) {
    error = "cannot write " + path + ": this sljit was built without OpenImageIO (use --csv)";
    return false;
}

template bool write_image<float>(const BasicBatch<float>&, GridSize,
                                 const std::vector<std::string>&, const std::string&, std::string&);
template bool write_image<double>(const BasicBatch<double>&, GridSize,
                                  const std::vector<std::string>&, const std::string&,
                                  std::string&);

} // namespace sljit::cli
