// Varying control flow through the real pipeline: loops three deep with break/continue
// (one and two levels), an early return and an inlined function with an early return,
// checked lane by lane against the same program written as plain C++.
#include "jit/interp/test_util.h"

namespace sljit::interp {
namespace {

using testing::compile_shader;
using testing::kSizes;

const char* kShader = R"(
float f(float x) { if (x > 0.6) return x * 2; return x + 1; }
surface cf(output varying float o = 0; output varying float o2 = 0;) {
    float acc = 0, i, j, k;
    for (i = 0; i < 5; i += 1) {
        if (i > s * 8) break;
        j = 0;
        while (j < 4) {
            j += 1;
            if (j == 2 && s > 0.3) continue;
            for (k = 0; k < 3; k += 1) {
                if (k + j > t * 6) break 2;
                if (k == 1 && s < 0.5) continue 2;
                acc += k + j * 10 + i * 100;
                if (acc > 5000 * s + 300) { o2 = acc; o = -1; return; }
            }
        }
    }
    o = acc + f(s);
    o2 = 1;
}
)";

// The same program for one lane, in float with the same operation order.
void expect_lane(float s, float t, float& o, float& o2) {
    float acc = 0;
    o = 0;
    o2 = 0;
    for (float i = 0; i < 5; i += 1) {
        if (i > s * 8) break;
        float j = 0;
        bool leave_while = false;
        while (j < 4) {
            j += 1;
            if (j == 2 && s > 0.3f) continue;
            for (float k = 0; k < 3; k += 1) {
                if (k + j > t * 6) {
                    leave_while = true;
                    break;
                }
                if (k == 1 && s < 0.5f) break; // continue 2: on to the while's next turn
                acc += (k + j * 10) + i * 100;
                if (acc > 5000 * s + 300) {
                    o2 = acc;
                    o = -1;
                    return;
                }
            }
            if (leave_while) break;
        }
    }
    float fx = s > 0.6f ? s * 2 : s + 1;
    o = acc + fx;
    o2 = 1;
}

TEST(ControlFlow, ThreeDeepAgainstPerLane) {
    ir::Function fn = compile_shader(kShader);
    ASSERT_TRUE(fn.masked);
    for (size_t n : kSizes) {
        Batch b(n);
        b.add("P", 3);
        auto& s = b.add("s", 1);
        auto& t = b.add("t", 1);
        for (size_t i = 0; i < n; ++i) {
            // Spread (s, t) so that every path is taken by some lane.
            s.at(0, i) = float((i * 37) % 101) / 100.0f;
            t.at(0, i) = float((i * 59 + 13) % 97) / 96.0f;
        }
        ASSERT_TRUE(run(fn, b, {}).empty());
        for (size_t i = 0; i < n; ++i) {
            float o, o2;
            expect_lane(s.at(0, i), t.at(0, i), o, o2);
            EXPECT_EQ(b.find("o")->at(0, i), o) << "n " << n << " lane " << i;
            EXPECT_EQ(b.find("o2")->at(0, i), o2) << "n " << n << " lane " << i;
        }
    }
}

TEST(ControlFlow, PathsAreAllTaken) {
    // The inputs above do reach the early return and both ends of f (guards the test itself).
    int returned = 0, big = 0, small = 0;
    for (size_t i = 0; i < 100; ++i) {
        float s = float((i * 37) % 101) / 100.0f, t = float((i * 59 + 13) % 97) / 96.0f, o, o2;
        expect_lane(s, t, o, o2);
        returned += o == -1;
        big += o2 == 1 && s > 0.6f;
        small += o2 == 1 && s <= 0.6f;
    }
    EXPECT_GT(returned, 0);
    EXPECT_GT(big, 0);
    EXPECT_GT(small, 0);
}

TEST(ControlFlow, UniformLoopCounterUnderVaryingCondition) {
    // A uniform counter in a loop with a varying condition counts the batch's iterations.
    ir::Function fn = compile_shader(R"(
        surface u(output varying float o = 0;) {
            uniform float n = 0; float x = 0;
            while (x < s * 10) { x += 1; n += 1; }
            o = x;
            Ci = n;
        })");
    for (size_t n : kSizes) {
        Batch b = testing::make_batch<float>(n);
        ASSERT_TRUE(run(fn, b, {}).empty());
        float most = 0;
        for (size_t i = 0; i < n; ++i) {
            float s = b.find("s")->at(0, i), x = 0;
            while (x < s * 10) x += 1;
            EXPECT_EQ(b.find("o")->at(0, i), x);
            most = std::max(most, x);
        }
        for (size_t i = 0; i < n; ++i) EXPECT_EQ(b.find("Ci")->at(0, i), most);
    }
}

} // namespace
} // namespace sljit::interp
