// shadow(): percentage-closer filtering on a synthetic map, and through OiioTextureService on
// depth.tx (tests/textures/make_textures.sh: a light at world (0, 0, −1) looking down +z, an
// occluder at world z = 1 over the left half of its view, nothing over the right half).
#include "ri/texture/oiio_texture_service.h"
#include "ri/texture/shadow_map.h"
#include "ri/texture/test_util.h"

#include <gtest/gtest.h>

namespace sljit::tex {
namespace {

// A world-space region as four corners (texture.h order) centred on (x, y, z), spanning
// dx × dy.
struct Region {
    float xs[4], ys[4], zs[4];
    Region(float x, float y, float z, float dx = 0.f, float dy = 0.f) {
        const float hx = dx * 0.5f, hy = dy * 0.5f;
        const float cx[4] = {x - hx, x + hx, x + hx, x - hx},
                    cy[4] = {y - hy, y - hy, y + hy, y + hy};
        for (int k = 0; k < 4; ++k)
            xs[k] = cx[k], ys[k] = cy[k], zs[k] = z;
    }
    VectorQuad quad() const {
        return {{&xs[0], &xs[1], &xs[2], &xs[3]},
                {&ys[0], &ys[1], &ys[2], &ys[3]},
                {&zs[0], &zs[1], &zs[2], &zs[3]}};
    }
};

float shadow_at(const TextureService& ts, const std::string& map, const Region& r,
                const TextureOptions& o = {}, LookupStatus* status = nullptr) {
    float out = -1.f;
    LookupStatus st = ts.shadow(map, o, LaneSet{1, nullptr}, r.quad(), &out);
    if (status) *status = st;
    return out;
}

// An orthographic 16×16 map over world x, y in [−1, 1] (screen = world), depth 1 where
// x < 0 and 10 elsewhere.
ShadowMap half_occluded_map() {
    ShadowMap m;
    m.width = m.height = 16;
    m.world_to_camera = m.world_to_screen = ref::identity_matrix<float>();
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            m.depth.push_back(x < 8 ? 1.f : 10.f);
    return m;
}

TEST(PercentageCloser, EdgeFractionFallsMonotonically) {
    const ShadowMap map = half_occluded_map();
    TextureOptions o;
    o.samples = 64;
    float previous = 1.f;
    // A region a quarter of the map wide slides from the occluded half to the open one.
    for (float x = -0.5f; x <= 0.5f; x += 0.0625f) {
        Region r(x, 0.f, 5.f, 0.5f, 0.5f);
        const float f = percentage_closer(map, o, r.quad(), 0);
        EXPECT_LE(f, previous) << "x " << x;
        EXPECT_GE(f, 0.f);
        previous = f;
    }
    EXPECT_EQ(percentage_closer(map, o, Region(-0.5f, 0, 5, 0.5f, 0.5f).quad(), 0), 1.f);
    EXPECT_EQ(percentage_closer(map, o, Region(0.5f, 0, 5, 0.5f, 0.5f).quad(), 0), 0.f);
    EXPECT_EQ(percentage_closer(map, o, Region(0.f, 0, 5, 0.5f, 0.5f).quad(), 0), 0.5f);
}

TEST(PercentageCloser, BlurWidensAPointIntoAnEdge) {
    const ShadowMap map = half_occluded_map();
    TextureOptions o;
    EXPECT_EQ(percentage_closer(map, o, Region(-0.05f, 0, 5).quad(), 0), 1.f);
    o.sblur = 0.5f; // a quarter of the map on either side
    const float f = percentage_closer(map, o, Region(-0.05f, 0, 5).quad(), 0);
    EXPECT_GT(f, 0.f);
    EXPECT_LT(f, 1.f);
}

TEST(PercentageCloser, WidthScalesTheRegion) {
    const ShadowMap map = half_occluded_map();
    TextureOptions o;
    o.samples = 16;
    Region r(-0.3f, 0, 5, 0.4f, 0.4f); // entirely on the occluded side
    EXPECT_EQ(percentage_closer(map, o, r.quad(), 0), 1.f);
    o.swidth = 4.f; // now it reaches across the edge
    EXPECT_LT(percentage_closer(map, o, r.quad(), 0), 1.f);
}

TEST(OiioShadow, BehindTheOccluderIsShadowedInFrontIsLit) {
    OiioTextureService ts;
    const std::string map = texture_path("depth.tx");
    EXPECT_EQ(shadow_at(ts, map, Region(-0.5f, 0.f, 2.f)), 1.f);  // behind, left half
    EXPECT_EQ(shadow_at(ts, map, Region(-0.5f, 0.f, 0.5f)), 0.f); // in front of it
    EXPECT_EQ(shadow_at(ts, map, Region(0.5f, 0.f, 2.f)), 0.f);   // right half: open
    EXPECT_EQ(shadow_at(ts, map, Region(-0.5f, 0.f, -3.f)), 0.f); // behind the light
    EXPECT_EQ(shadow_at(ts, map, Region(-30.f, 0.f, 2.f)), 0.f);  // outside the map
    // The plain EXR the map was made from works as well.
    EXPECT_EQ(shadow_at(ts, texture_path("depth.exr"), Region(-0.5f, 0.f, 2.f)), 1.f);
}

TEST(OiioShadow, PcfEdgeAndBias) {
    OiioTextureService ts;
    const std::string map = texture_path("depth.tx");
    // A region straddling the edge x = 0 symmetrically: half the samples are occluded.
    EXPECT_EQ(shadow_at(ts, map, Region(0.f, 0.f, 2.f, 0.4f, 0.2f)), 0.5f);
    // A point just behind the occluder (camera depth 2.05 against 2): the bias decides.
    TextureOptions o;
    EXPECT_EQ(shadow_at(ts, map, Region(-0.5f, 0.f, 1.05f), o), 1.f);
    o.bias = 0.1f;
    EXPECT_EQ(shadow_at(ts, map, Region(-0.5f, 0.f, 1.05f), o), 0.f);
}

TEST(OiioShadow, BadMapsWarnOnceAndFill) {
    OiioTextureService ts;
    TextureOptions o;
    o.fill = 0.75f;
    LookupStatus first, second;
    EXPECT_EQ(shadow_at(ts, texture_path("nomatrix.exr"), Region(0, 0, 2), o, &first), 0.75f);
    EXPECT_EQ(shadow_at(ts, texture_path("nomatrix.exr"), Region(0, 0, 2), o, &second), 0.75f);
    EXPECT_FALSE(first.ok);
    EXPECT_NE(first.warning.find("worldtocamera"), std::string::npos) << first.warning;
    EXPECT_TRUE(second.warning.empty());
    EXPECT_EQ(shadow_at(ts, "no/such/map.tx", Region(0, 0, 2), o, &first), 0.75f);
    EXPECT_NE(first.warning.find("no/such/map.tx"), std::string::npos) << first.warning;
}

} // namespace
} // namespace sljit::tex
