// `sljit run` as a user runs it: texture lookups on the generated test textures, `-o` images
// that OpenImageIO reads back, and failed writes that leave an existing file alone.
#include <OpenImageIO/imagebuf.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

const fs::path kWork = SLJIT_TEST_WORK_DIR;
const std::string kTextures = SLJIT_TEST_TEXTURE_DIR;

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write_text(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

// Runs `sljit run <args>` in the work folder; the exit status, and stderr in `err`.
int sljit_run(const std::string& test, const std::string& args, std::string& err) {
    fs::create_directories(kWork);
    const fs::path err_file = kWork / (test + ".stderr");
    const std::string cmd = "cd '" + kWork.string() + "' && '" + SLJIT_TOOL + "' run " + args +
                            " > /dev/null 2> '" + err_file.string() + "'";
    const int status = std::system(cmd.c_str());
    err = read_text(err_file);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A shader that shows its map at the grid's (s, t): on an 8×8 grid those are checker.tx's
// texel centres, so pixel (x, y) is texel (x, y). One file per test, as ctest may run the
// tests at once.
fs::path texture_shader(const std::string& test) {
    const fs::path p = kWork / (test + ".sl");
    fs::create_directories(kWork);
    write_text(p, "surface show_texture(string map = \"\"; output varying float green = 0) {\n"
                  "    Ci = texture(map, s, t);\n"
                  "    green = texture(map[1], s, t);\n"
                  "    Oi = 1;\n"
                  "}\n");
    return p;
}

std::string map_arg(const std::string& name) {
    return "--set map=" + kTextures + "/" + name;
}

TEST(CliImage, WritesTheGridAsAnImage) {
    const fs::path shader = texture_shader("WritesTheGridAsAnImage");
    fs::remove(kWork / "grid.exr");
    std::string err;
    ASSERT_EQ(sljit_run("grid",
                        shader.string() + " --grid 8x8 " + map_arg("checker.tx") +
                            " --vars Ci,green,Oi -o grid.exr",
                        err),
              0)
        << err;
    OIIO::ImageBuf image((kWork / "grid.exr").string());
    ASSERT_TRUE(image.read(0, 0, true, OIIO::TypeFloat)) << image.geterror();
    const OIIO::ImageSpec& spec = image.spec();
    ASSERT_EQ(spec.width, 8);
    ASSERT_EQ(spec.height, 8);
    ASSERT_EQ(spec.nchannels, 7);
    // EXR keeps its channels sorted by layer, so look each one up by name.
    int index[7];
    const char* names[7] = {"Ci.R", "Ci.G", "Ci.B", "green", "Oi.R", "Oi.G", "Oi.B"};
    for (int c = 0; c < 7; ++c) {
        index[c] = spec.channelindex(names[c]);
        ASSERT_GE(index[c], 0) << names[c];
    }
    OIIO::ImageBuf texels(kTextures + "/checker.exr");
    ASSERT_TRUE(texels.read(0, 0, true, OIIO::TypeFloat));
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(image.getchannel(x, y, 0, index[c]), texels.getchannel(x, y, 0, c),
                            1e-6f);
            EXPECT_NEAR(image.getchannel(x, y, 0, index[3]), texels.getchannel(x, y, 0, 1), 1e-6f);
            EXPECT_EQ(image.getchannel(x, y, 0, index[4]), 1.f);
        }
}

// On a 4×4 grid each point's footprint (from the derivatives pass's corners) covers 2×2
// texels of the one-texel checker, so every pixel is the checker's mean: the filtered
// lookup, not the texel under the point.
TEST(CliImage, CoarseGridFiltersOverItsFootprint) {
    const fs::path shader = texture_shader("CoarseGridFiltersOverItsFootprint");
    std::string err;
    ASSERT_EQ(sljit_run("coarse",
                        shader.string() + " --grid 4x4 " + map_arg("checker.tx") + " -o coarse.exr",
                        err),
              0)
        << err;
    OIIO::ImageBuf image((kWork / "coarse.exr").string());
    ASSERT_TRUE(image.read(0, 0, true, OIIO::TypeFloat)) << image.geterror();
    const float mean[3] = {0.5f, 0.375f, 0.5f};
    const char* names[3] = {"Ci.R", "Ci.G", "Ci.B"};
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(image.getchannel(x, y, 0, image.spec().channelindex(names[c])), mean[c],
                            1e-3f)
                    << x << "," << y;
}

TEST(CliImage, NoExtensionMeansExr) {
    const fs::path shader = texture_shader("NoExtensionMeansExr");
    fs::remove(kWork / "plain");
    std::string err;
    ASSERT_EQ(sljit_run("plain",
                        shader.string() + " --grid 3x2 " + map_arg("checker.tx") + " -o plain",
                        err),
              0)
        << err;
    auto in = OIIO::ImageInput::open((kWork / "plain").string());
    ASSERT_TRUE(in) << OIIO::geterror();
    EXPECT_STREQ(in->format_name(), "openexr");
    EXPECT_EQ(in->spec().width, 3);
    EXPECT_EQ(in->spec().height, 2);
}

TEST(CliImage, MissingTextureWarnsOnceAndRunsOn) {
    const fs::path shader = texture_shader("MissingTextureWarnsOnceAndRunsOn");
    std::string err;
    ASSERT_EQ(sljit_run("missing",
                        shader.string() + " --grid 5x3 --set map=no/such/map.tx -o missing.exr",
                        err),
              0)
        << err;
    // One warning for the 15 points and two calls, naming the map.
    size_t count = 0;
    for (size_t at = err.find("warning:"); at != std::string::npos;
         at = err.find("warning:", at + 1))
        ++count;
    EXPECT_EQ(count, 1u) << err;
    EXPECT_NE(err.find("no/such/map.tx"), std::string::npos) << err;
    OIIO::ImageBuf image((kWork / "missing.exr").string());
    ASSERT_TRUE(image.read(0, 0, true, OIIO::TypeFloat)) << image.geterror();
    EXPECT_EQ(image.getchannel(2, 1, 0, image.spec().channelindex("Ci.R")), 0.f); // the fill
}

TEST(CliImage, BadExtensionLeavesTheOldFile) {
    const fs::path shader = texture_shader("BadExtensionLeavesTheOldFile");
    write_text(kWork / "keep.nosuchformat", "precious");
    std::string err;
    EXPECT_NE(sljit_run("badext",
                        shader.string() + " " + map_arg("checker.tx") + " -o keep.nosuchformat",
                        err),
              0);
    EXPECT_NE(err.find("keep.nosuchformat"), std::string::npos) << err;
    EXPECT_EQ(read_text(kWork / "keep.nosuchformat"), "precious");
}

TEST(CliImage, FailedRunLeavesTheOldImage) {
    const fs::path shader = texture_shader("FailedRunLeavesTheOldImage");
    std::string err;
    ASSERT_EQ(sljit_run("old",
                        shader.string() + " --grid 8x8 " + map_arg("checker.tx") + " -o old.exr",
                        err),
              0)
        << err;
    const std::string before = read_text(kWork / "old.exr");
    // A variable the shader lacks: the write fails before any file is made.
    EXPECT_NE(sljit_run("old2",
                        shader.string() + " " + map_arg("checker.tx") + " --vars Nope -o old.exr",
                        err),
              0);
    EXPECT_NE(err.find("Nope"), std::string::npos) << err;
    EXPECT_EQ(read_text(kWork / "old.exr"), before);
    // Nothing temporary is left beside it (other tests' files may be in flight).
    for (const auto& entry : fs::directory_iterator(kWork))
        EXPECT_NE(entry.path().filename().string().rfind(".old.exr.tmp", 0), 0u) << entry.path();
}

TEST(CliImage, UnwritableFolderIsAnError) {
    const fs::path shader = texture_shader("UnwritableFolderIsAnError");
    std::string err;
    EXPECT_NE(
        sljit_run("nodir",
                  shader.string() + " " + map_arg("checker.tx") + " -o /nonexistent/dir/x.exr",
                  err),
        0);
    EXPECT_NE(err.find("/nonexistent/dir/x.exr"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists("/nonexistent/dir"));
}

} // namespace
