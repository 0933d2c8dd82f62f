// OiioTextureService's texture, environment and textureinfo on the textures that
// tests/textures/make_textures.sh makes at build time.
#include "ri/texture/oiio_texture_service.h"
#include "ri/texture/test_util.h"

#include <OpenImageIO/imagebuf.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

namespace sljit::tex {
namespace {

// One zero-width (or explicit-corner) texture lookup of `channels` channels.
std::vector<float> lookup(const TextureService& ts, const std::string& name, float s, float t,
                          const TextureOptions& o = {}, int channels = 3, float ds = 0.f,
                          LookupStatus* status = nullptr) {
    // Corners in the order of texture.h: (s, t), (s + ds, t), (s + ds, t + ds), (s, t + ds),
    // centred on (s, t).
    const float h = ds * 0.5f;
    float cs[4] = {s - h, s + h, s + h, s - h}, ct[4] = {t - h, t - h, t + h, t + h};
    TextureQuad q{{&cs[0], &cs[1], &cs[2], &cs[3]}, {&ct[0], &ct[1], &ct[2], &ct[3]}};
    std::vector<float> out(size_t(channels), -1.f);
    std::vector<float*> ptrs;
    for (float& x : out)
        ptrs.push_back(&x);
    LookupStatus st = ts.texture(name, o, LaneSet{1, nullptr}, q, channels, ptrs.data());
    if (status) *status = st;
    return out;
}

std::vector<float> env_lookup(const TextureService& ts, float x, float y, float z) {
    float dx[1] = {x}, dy[1] = {y}, dz[1] = {z};
    VectorQuad q{{dx, dx, dx, dx}, {dy, dy, dy, dy}, {dz, dz, dz, dz}};
    std::vector<float> out(3, -1.f);
    float* ptrs[3] = {&out[0], &out[1], &out[2]};
    EXPECT_TRUE(ts.environment(texture_path("latlong.tx"), {}, LaneSet{1, nullptr}, q, 3, ptrs).ok);
    return out;
}

TEST(OiioTexture, TexelCentresGiveTheTexels) {
    OiioTextureService ts;
    OIIO::ImageBuf texels(texture_path("checker.exr"));
    ASSERT_TRUE(texels.read(0, 0, true, OIIO::TypeFloat)) << texels.geterror();
    // Bilinear weights at a texel centre are exactly (1, 0): only float rounding remains.
    constexpr float kTol = 1e-6f;
    for (TextureFilter filter :
         {TextureFilter::Gaussian, TextureFilter::Box, TextureFilter::Closest}) {
        TextureOptions o;
        o.filter = filter;
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                auto v = lookup(ts, texture_path("checker.tx"), (x + 0.5f) / 8, (y + 0.5f) / 8, o);
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(v[size_t(c)], texels.getchannel(x, y, 0, c), kTol)
                        << "texel " << x << "," << y << " channel " << c;
            }
    }
}

TEST(OiioTexture, FirstChannelAndFill) {
    OiioTextureService ts;
    TextureOptions o;
    o.first_channel = 1;
    o.fill = 0.5f;
    // Texel (0, 0) is (1, 0.5, 0.25): from channel 1 that is 0.5, 0.25, then the fill.
    auto v = lookup(ts, texture_path("checker.tx"), 0.5f / 8, 0.5f / 8, o);
    EXPECT_NEAR(v[0], 0.5f, 1e-6f);
    EXPECT_NEAR(v[1], 0.25f, 1e-6f);
    EXPECT_EQ(v[2], 0.5f);
    o.first_channel = 3; // past the last channel: every channel is the fill
    v = lookup(ts, texture_path("checker.tx"), 0.5f / 8, 0.5f / 8, o);
    EXPECT_EQ(v, std::vector<float>(3, 0.5f));
}

TEST(OiioTexture, OneChannelMapAsColorIsGray) {
    OiioTextureService ts;
    auto v = lookup(ts, texture_path("blocks.tx"), 4.f / 64, 4.f / 64);
    EXPECT_EQ(v, std::vector<float>(3, 1.f));
}

TEST(OiioTexture, BlurMovesMonotonicallyTowardTheMean) {
    OiioTextureService ts;
    float previous = 1.f;
    for (float blur : {0.f, 0.02f, 0.05f, 0.1f, 0.2f, 0.4f, 1.f}) {
        TextureOptions o;
        o.sblur = o.tblur = blur;
        // The centre of a white square of blocks.tx (squares of 8 texels on 64).
        const float v = lookup(ts, texture_path("blocks.tx"), 4.f / 64, 4.f / 64, o, 1)[0];
        EXPECT_LE(v, previous + 1e-6f) << "blur " << blur;
        EXPECT_GE(v, 0.5f - 0.02f) << "blur " << blur; // never past the mean 0.5
        previous = v;
    }
    EXPECT_LT(previous, 0.6f); // blur 1 is the whole map
}

TEST(OiioTexture, CornerRegionAverages) {
    OiioTextureService ts;
    // A footprint of one 8-texel square centred on it stays white; one of the whole map is
    // the mean of the checker.
    const float square =
        lookup(ts, texture_path("blocks.tx"), 4.f / 64, 4.f / 64, {}, 1, 1.f / 64)[0];
    EXPECT_NEAR(square, 1.f, 0.05f);
    const float all = lookup(ts, texture_path("blocks.tx"), 0.5f, 0.5f, {}, 1, 1.f)[0];
    EXPECT_NEAR(all, 0.5f, 0.05f);
}

TEST(OiioTexture, MissingFileWarnsOnceAndFills) {
    OiioTextureService ts;
    TextureOptions o;
    o.fill = 0.25f;
    LookupStatus first, second;
    auto v = lookup(ts, "no/such/texture.tx", 0.5f, 0.5f, o, 3, 0.f, &first);
    auto w = lookup(ts, "no/such/texture.tx", 0.5f, 0.5f, o, 3, 0.f, &second);
    EXPECT_FALSE(first.ok);
    EXPECT_FALSE(second.ok);
    EXPECT_NE(first.warning.find("no/such/texture.tx"), std::string::npos) << first.warning;
    EXPECT_TRUE(second.warning.empty()) << second.warning;
    EXPECT_EQ(v, std::vector<float>(3, 0.25f));
    EXPECT_EQ(w, std::vector<float>(3, 0.25f));
}

TEST(OiioTexture, ConcurrentLookupsAgree) {
    OiioTextureService ts; // one service, as a renderer's shading threads share it
    std::vector<std::thread> threads;
    std::atomic<int> wrong{0};
    for (int k = 0; k < 4; ++k)
        threads.emplace_back([&, k] {
            for (int n = 0; n < 200; ++n) {
                const int x = (n + k) % 8, y = (n / 8 + k) % 8;
                const float expect = (x + y) % 2 == 0 ? 1.f : 0.f;
                auto v = lookup(ts, texture_path("checker.tx"), (x + 0.5f) / 8, (y + 0.5f) / 8);
                if (std::abs(v[0] - expect) > 1e-6f) ++wrong;
            }
        });
    for (auto& t : threads)
        t.join();
    EXPECT_EQ(wrong.load(), 0);
}

TEST(OiioTexture, InactiveLanesAreNotWritten) {
    OiioTextureService ts;
    float s[2] = {0.5f / 8, NAN}, t[2] = {0.5f / 8, NAN};
    TextureQuad q{{s, s, s, s}, {t, t, t, t}};
    float out[2] = {-1.f, -1.f};
    float* ptrs[1] = {out};
    const uint8_t active[2] = {1, 0};
    EXPECT_TRUE(ts.texture(texture_path("checker.tx"), {}, LaneSet{2, active}, q, 1, ptrs).ok);
    EXPECT_EQ(out[0], 1.f);
    EXPECT_EQ(out[1], -1.f);
}

// The lat-long convention of texture.h: s = atan2(−x, z)/2π + ½, t = ½ − atan2(y, |xz|)/π.
// latlong.tx's red is (s·64 − ½)/63 and green (t·32 − ½)/31 between the outer texel
// centres, and the edge rows' values beyond them (clamped in t).
TEST(OiioEnvironment, AxesLandWhereDocumented) {
    OiioTextureService ts;
    auto red = [](float s) { return (s * 64 - 0.5f) / 63; };
    auto green = [](float t) { return (t * 32 - 0.5f) / 31; };
    constexpr float kTol = 2e-3f;
    auto pz = env_lookup(ts, 0, 0, 1);
    EXPECT_NEAR(pz[0], red(0.5f), kTol);
    EXPECT_NEAR(pz[1], green(0.5f), kTol);
    auto px = env_lookup(ts, 1, 0, 0);
    EXPECT_NEAR(px[0], red(0.25f), kTol);
    EXPECT_NEAR(px[1], green(0.5f), kTol);
    auto nx = env_lookup(ts, -1, 0, 0);
    EXPECT_NEAR(nx[0], red(0.75f), kTol);
    auto py = env_lookup(ts, 0, 1, 0);
    EXPECT_NEAR(py[1], 0.f, kTol); // the top row
    auto ny = env_lookup(ts, 0, -1, 0);
    EXPECT_NEAR(ny[1], 1.f, kTol); // the bottom row
    // Halfway up from +x: t = ¼; the length of R does not matter.
    auto up = env_lookup(ts, 3, 3, 0);
    EXPECT_NEAR(up[0], red(0.25f), kTol);
    EXPECT_NEAR(up[1], green(0.25f), kTol);
}

TEST(OiioTextureInfo, Values) {
    OiioTextureService ts;
    TextureInfoValue v;
    ASSERT_TRUE(ts.texture_info(texture_path("checker.tx"), "resolution", v));
    EXPECT_EQ(v.numbers, (std::vector<float>{8, 8}));
    ASSERT_TRUE(ts.texture_info(texture_path("latlong.tx"), "resolution", v));
    EXPECT_EQ(v.numbers, (std::vector<float>{64, 32}));
    ASSERT_TRUE(ts.texture_info(texture_path("checker.tx"), "channels", v));
    EXPECT_EQ(v.numbers, std::vector<float>{3});
    ASSERT_TRUE(ts.texture_info(texture_path("checker.tx"), "type", v));
    EXPECT_TRUE(v.is_text);
    EXPECT_EQ(v.text, "texture");
    ASSERT_TRUE(ts.texture_info(texture_path("latlong.tx"), "type", v));
    EXPECT_EQ(v.text, "environment");
    ASSERT_TRUE(ts.texture_info(texture_path("depth.tx"), "type", v));
    EXPECT_EQ(v.text, "shadow");
    ASSERT_TRUE(ts.texture_info(texture_path("depth.tx"), "viewingmatrix", v));
    EXPECT_EQ(v.numbers, (std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1}));
    ASSERT_TRUE(ts.texture_info(texture_path("depth.tx"), "projectionmatrix", v));
    EXPECT_EQ(v.numbers, (std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 1}));
    EXPECT_FALSE(ts.texture_info(texture_path("checker.tx"), "viewingmatrix", v));
    EXPECT_FALSE(ts.texture_info(texture_path("checker.tx"), "no such item", v));
    EXPECT_FALSE(ts.texture_info("no/such/texture.tx", "resolution", v));
}

} // namespace
} // namespace sljit::tex
