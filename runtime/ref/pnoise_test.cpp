// pnoise: every form (1-D to 4-D, float and triple) is exactly periodic in every dimension
// with period floor(p), independently per dimension, and no shorter shift repeats it.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "runtime/ref/noise.h"
#include "runtime/ref/test_util.h"

namespace sljit::ref {
namespace {

using test::make_rng;

template <typename T> class RefPnoise : public ::testing::Test {};
TYPED_TEST_SUITE(RefPnoise, test::FloatTypes);

template <typename T> using Coords = std::array<T, 4>;

// One pnoise form as a function of four coordinates and four periods (the unused ones
// ignored), giving a triple (the float forms repeat their value).
template <typename T> struct PnoiseForm {
    std::string name;
    int dims;
    std::function<Vec3<T>(const Coords<T>&, const Coords<T>&)> eval;
};

template <typename T> Vec3<T> same3(T v) {
    return {v, v, v};
}

template <typename T> std::vector<PnoiseForm<T>> pnoise_forms() {
    using C = const Coords<T>&;
    return {
        {"float 1-D", 1, [](C x, C p) { return same3(pnoise(x[0], p[0])); }},
        {"float 2-D", 2, [](C x, C p) { return same3(pnoise(x[0], x[1], p[0], p[1])); }},
        {"float 3-D", 3,
         [](C x, C p) {
             return same3(pnoise(Vec3<T>{x[0], x[1], x[2]}, Vec3<T>{p[0], p[1], p[2]}));
         }},
        {"float 4-D", 4,
         [](C x, C p) {
             return same3(pnoise(Vec3<T>{x[0], x[1], x[2]}, x[3], Vec3<T>{p[0], p[1], p[2]}, p[3]));
         }},
        {"triple 1-D", 1, [](C x, C p) { return pnoise_vec3(x[0], p[0]); }},
        {"triple 2-D", 2, [](C x, C p) { return pnoise_vec3(x[0], x[1], p[0], p[1]); }},
        {"triple 3-D", 3,
         [](C x, C p) {
             return pnoise_vec3(Vec3<T>{x[0], x[1], x[2]}, Vec3<T>{p[0], p[1], p[2]});
         }},
        {"triple 4-D", 4,
         [](C x, C p) {
             return pnoise_vec3(Vec3<T>{x[0], x[1], x[2]}, x[3], Vec3<T>{p[0], p[1], p[2]}, p[3]);
         }},
    };
}

// Coordinates on a 1/128 grid in [-32, 32), so x + k·P is exact in float for the shifts used.
template <typename T> Coords<T> random_coords(std::mt19937& rng) {
    std::uniform_int_distribution<int> grid(-32 * 128, 32 * 128 - 1);
    return {T(grid(rng)) / T(128), T(grid(rng)) / T(128), T(grid(rng)) / T(128),
            T(grid(rng)) / T(128)};
}

// Shifting any one dimension (and all of them together) by a multiple of its period gives
// the same bits in every component; periods differ per dimension and include non-integers
// (4.75 has period 4) so a form that mixed up its periods would fail.
TYPED_TEST(RefPnoise, EveryFormIsExactlyPeriodicInEveryDimension) {
    using T = TypeParam;
    auto rng = make_rng();
    const Coords<T> period_sets[] = {
        {T(2), T(3), T(5), T(7)},
        {T(4.75), T(1), T(6), T(2.5)},
        {T(16), T(9), T(1.5), T(3)},
    };
    for (const PnoiseForm<T>& form : pnoise_forms<T>())
        for (const Coords<T>& periods : period_sets)
            for (int trial = 0; trial < 40; ++trial) {
                Coords<T> x = random_coords<T>(rng);
                const Vec3<T> base = form.eval(x, periods);
                ASSERT_TRUE(base.x >= T(0) && base.x <= T(1)) << form.name;
                for (int k : {-2, 1, 3}) {
                    Coords<T> all = x;
                    for (int d = 0; d < form.dims; ++d) {
                        const T shift = T(k) * std::floor(periods[d]);
                        Coords<T> one = x;
                        one[d] += shift;
                        all[d] += shift;
                        ASSERT_EQ(form.eval(one, periods), base)
                            << form.name << ": dimension " << d << " shifted by " << shift;
                    }
                    ASSERT_EQ(form.eval(all, periods), base) << form.name << ": all shifted";
                }
            }
}

// The period is floor(p) and no less: for a period of 4 in one dimension, shifts of 1, 2 and
// 3 change the value at some of the sampled points (the lattice gradients of different cells
// are independent, so a coincidence at all 64 points has probability far below 1e-9).
TYPED_TEST(RefPnoise, ShorterShiftsDoNotRepeat) {
    using T = TypeParam;
    auto rng = make_rng();
    const Coords<T> periods{T(4), T(4), T(4), T(4)};
    for (const PnoiseForm<T>& form : pnoise_forms<T>())
        for (int d = 0; d < form.dims; ++d)
            for (int shift = 1; shift < 4; ++shift) {
                bool differs = false;
                for (int i = 0; i < 64 && !differs; ++i) {
                    Coords<T> x = random_coords<T>(rng), y = x;
                    y[d] += T(shift);
                    differs = !(form.eval(x, periods) == form.eval(y, periods));
                }
                EXPECT_TRUE(differs)
                    << form.name << ": dimension " << d << " repeats after " << shift;
            }
}

// The triple forms are three decorrelated periodic evaluations whose first component is the
// float form.
TYPED_TEST(RefPnoise, TripleFormsStartWithTheFloatForm) {
    using T = TypeParam;
    auto rng = make_rng();
    const auto forms = pnoise_forms<T>();
    const Coords<T> periods{T(3), T(5), T(2), T(4)};
    for (size_t f = 0; f < 4; ++f)
        for (int i = 0; i < 50; ++i) {
            Coords<T> x = random_coords<T>(rng);
            x[0] += T(0.3); // off the lattice in x, so the three seeds give three values
            Vec3<T> triple = forms[f + 4].eval(x, periods);
            EXPECT_EQ(triple.x, forms[f].eval(x, periods).x) << forms[f].name;
        }
}

} // namespace
} // namespace sljit::ref
