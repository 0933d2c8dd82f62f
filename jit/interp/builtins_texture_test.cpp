// The texture built-ins without OpenImageIO: what they hand a TextureService (parameters,
// corners, world-space shadow points, lanes) through a recording fake, and the fallback
// when a run has no service. ri/texture tests them against the real OIIO service.
#include "jit/interp/builtins.h"
#include "jit/interp/test_util.h"

#include <gtest/gtest.h>

namespace sljit::interp {
namespace {

using testing::compile_shader;

// Answers every lookup with a value made from what it was given, and keeps the last call.
class RecordingService final : public TextureService {
public:
    mutable std::string name;
    mutable TextureOptions options;
    mutable std::vector<float> corners; // lane 0: s0, t0, s1, t1, … or x0, y0, z0, x1, …
    mutable size_t calls = 0, lanes = 0;

    LookupStatus texture(const std::string& n, const TextureOptions& o, const LaneSet& l,
                         const TextureQuad& q, int channels, float* const* out) const override {
        record(n, o, l);
        for (int k = 0; k < 4; ++k)
            corners.insert(corners.end(), {q.s[k][0], q.t[k][0]});
        // Result: channel c of lane i is s of corner 0 + 10·c.
        for (size_t i = 0; i < l.count; ++i)
            for (int c = 0; c < channels; ++c)
                out[c][i] = q.s[0][i] + 10.f * float(c);
        return {};
    }
    LookupStatus environment(const std::string& n, const TextureOptions& o, const LaneSet& l,
                             const VectorQuad& q, int channels, float* const* out) const override {
        record(n, o, l);
        for (size_t i = 0; i < l.count; ++i)
            for (int c = 0; c < channels; ++c)
                out[c][i] = q.x[0][i];
        return {};
    }
    LookupStatus shadow(const std::string& n, const TextureOptions& o, const LaneSet& l,
                        const VectorQuad& q, float* out) const override {
        record(n, o, l);
        for (int k = 0; k < 4; ++k)
            corners.insert(corners.end(), {q.x[k][0], q.y[k][0], q.z[k][0]});
        for (size_t i = 0; i < l.count; ++i)
            out[i] = q.z[0][i];
        return {};
    }
    bool texture_info(const std::string& n, const std::string& query,
                      TextureInfoValue& out) const override {
        name = n;
        if (query == "resolution")
            out.numbers = {640, 480};
        else if (query == "type")
            out.text = "shadow", out.is_text = true;
        else if (query == "viewingmatrix")
            out.numbers = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}; // translate (5, 6, 7)
        else
            return false;
        return true;
    }

private:
    void record(const std::string& n, const TextureOptions& o, const LaneSet& l) const {
        name = n;
        options = o;
        corners.clear();
        ++calls;
        lanes = l.count;
    }
};

Batch run_shader(const std::string& src, const RunOptions& opts, size_t n = 4) {
    ir::Function fn = compile_shader(src);
    Batch b = testing::make_batch<float>(n);
    auto errors = run(fn, b, opts);
    EXPECT_TRUE(errors.empty()) << (errors.empty() ? "" : errors[0]);
    return b;
}

TEST(TextureBuiltins, ParametersReachTheService) {
    RecordingService ts;
    RunOptions opts;
    opts.textures = &ts;
    Batch b = run_shader(R"(surface p() {
        Ci = texture("a.tx"[2], s, t, "blur", 0.25, "twidth", 3, "samples", 8.9, "fill", 0.5,
                     "filter", "box");
    })",
                         opts);
    EXPECT_EQ(ts.name, "a.tx");
    EXPECT_EQ(ts.options.first_channel, 2);
    EXPECT_EQ(ts.options.sblur, 0.25f);
    EXPECT_EQ(ts.options.tblur, 0.25f);
    EXPECT_EQ(ts.options.swidth, 1.f);
    EXPECT_EQ(ts.options.twidth, 3.f);
    EXPECT_EQ(ts.options.samples, 8);
    EXPECT_EQ(ts.options.fill, 0.5f);
    EXPECT_EQ(ts.options.filter, TextureFilter::Box);
    EXPECT_EQ(ts.calls, 1u); // uniform parameters: one batched call
    EXPECT_EQ(ts.lanes, 4u);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(b.find("Ci")->at(0, i), b.find("s")->at(0, i));
        EXPECT_EQ(b.find("Ci")->at(2, i), b.find("s")->at(0, i) + 20.f);
    }
}

TEST(TextureBuiltins, CornersArriveInOrder) {
    RecordingService ts;
    RunOptions opts;
    opts.textures = &ts;
    run_shader("surface c() { Ci = texture(\"a.tx\", 1, 2, 3, 4, 5, 6, 7, 8); }", opts, 1);
    EXPECT_EQ(ts.corners, (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8}));
    run_shader("surface c() { Ci = texture(\"a.tx\", 1, 2); }", opts, 1);
    EXPECT_EQ(ts.corners, (std::vector<float>{1, 2, 1, 2, 1, 2, 1, 2})); // a zero-width quad
}

TEST(TextureBuiltins, VaryingParametersGoLaneByLane) {
    RecordingService ts;
    RunOptions opts;
    opts.textures = &ts;
    run_shader("surface v() { Ci = texture(\"a.tx\", s, t, \"blur\", s); }", opts);
    EXPECT_EQ(ts.calls, 4u);
    EXPECT_EQ(ts.lanes, 1u);
    EXPECT_EQ(ts.options.sblur, 0.75f); // the last lane's s (make_batch: i / n)
}

TEST(TextureBuiltins, ShadowPointsAreInWorldSpace) {
    RecordingService ts;
    RunOptions opts;
    opts.textures = &ts;
    opts.spaces["world"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 10, 1}; // world + 10 z
    run_shader("surface s() { Ci = shadow(\"m.tx\", point(1, 2, 3), \"bias\", 0.5); }", opts, 1);
    EXPECT_EQ(ts.corners, (std::vector<float>{1, 2, -7, 1, 2, -7, 1, 2, -7, 1, 2, -7}));
    EXPECT_EQ(ts.options.bias, 0.5f);
}

TEST(TextureBuiltins, TextureInfoFitsTheOutput) {
    RecordingService ts;
    RunOptions opts;
    opts.textures = &ts;
    opts.spaces["world"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 10, 1};
    Batch b = run_shader(R"(surface i(output uniform float fits = 0; output uniform float wrong = 0;
                                      output uniform float tz = 0) {
        uniform float res[2];
        uniform float one = 0;
        uniform string kind = "";
        uniform matrix m = 0;
        fits = textureinfo("a.tx", "resolution", res) + textureinfo("a.tx", "type", kind) +
               textureinfo("a.tx", "viewingmatrix", m);
        wrong = textureinfo("a.tx", "resolution", one) + textureinfo("a.tx", "type", one) +
                textureinfo("a.tx", "nothing", one);
        tz = comp(m, 3, 2);
        Ci = color(res[0], res[1], one);
    })",
                         opts, 1);
    EXPECT_EQ(b.find("fits")->at(0, 0), 3.f);
    EXPECT_EQ(b.find("wrong")->at(0, 0), 0.f);
    EXPECT_EQ(b.find("tz")->at(0, 0), -3.f); // current → world (z − 10), then the map's + 7
    EXPECT_EQ(b.find("Ci")->at(0, 0), 640.f);
    EXPECT_EQ(b.find("Ci")->at(1, 0), 480.f);
    EXPECT_EQ(b.find("Ci")->at(2, 0), 0.f); // untouched by the failed queries
}

TEST(TextureBuiltins, NoServiceWarnsOncePerNameAndFills) {
    std::vector<std::string> warnings;
    RunOptions opts;
    opts.warnings = &warnings;
    Batch b = run_shader(R"(surface n(output varying float sh = 1; output uniform float info = 1) {
        Ci = texture("a.tx", s, t, "fill", 0.5) + texture("a.tx") + environment("e.tx", N);
        sh = shadow("m.tx", P);
        uniform float r[2];
        info = textureinfo("a.tx", "resolution", r);
    })",
                         opts);
    ASSERT_EQ(warnings.size(), 4u); // a.tx, e.tx, m.tx, and a.tx's textureinfo
    for (const std::string& w : warnings)
        EXPECT_NE(w.find("no texture service"), std::string::npos) << w;
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(b.find("Ci")->at(0, i), 0.5f);
        EXPECT_EQ(b.find("sh")->at(0, i), 0.f);
    }
    EXPECT_EQ(b.find("info")->at(0, 0), 0.f);
}

} // namespace
} // namespace sljit::interp
