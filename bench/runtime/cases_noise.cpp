// Report cases of the noise family: noise and pnoise in 1-D to 4-D, cellnoise, random().
#include <cstring>

#include "bench/runtime/cases.h"
#include "runtime/ref/noise.h"

namespace sljit::bench {
namespace {

using F3 = ref::Vec3<float>;
using D3 = ref::Vec3<double>;

D3 d3(const float* p) {
    return {p[0], p[1], p[2]};
}
F3 f3(const float* p) {
    return {p[0], p[1], p[2]};
}

template <int N> void coords(Sampler& s, float* in) {
    for (int i = 0; i < N; ++i)
        in[i] = s.value(-50.0f, 50.0f);
}

// Coordinates, then periods: small integers mostly, a few fractional or below 1 (not
// periodic); with extremes also huge periods, which take the 64-bit scalar path.
template <int N> void coords_periods(Sampler& s, float* in) {
    coords<N>(s, in);
    static constexpr float kPeriods[] = {2, 3, 4, 5, 8, 16, 32, 3.5f, 255.9f, 0.5f, 1e9f, 3e7f};
    std::uniform_int_distribution<size_t> pick(0, std::size(kPeriods) - (s.extremes ? 1 : 3));
    for (int i = 0; i < N; ++i)
        in[N + i] = kPeriods[pick(s.rng)];
}

void random_keys(Sampler& s, float* in) {
    uint32_t keys[4] = {uint32_t(s.rng()), uint32_t(s.rng()), uint32_t(s.rng()),
                        uint32_t(s.rng()) & 15u};
    std::memcpy(in, keys, sizeof keys);
}

uint32_t key(const float* in, int i) {
    uint32_t k;
    std::memcpy(&k, in + i, sizeof k);
    return k;
}

} // namespace

std::vector<ReportCase> noise_cases() {
    const std::string box = "coordinates in [-50, 50]";
    const std::string periodic = box + "; periods 2..32, 3.5, 255.9, 0.5 (extremes: 1e9, 3e7)";
    return {
        make_case(
            "noise 1-D", "noise.f.f", box, 1, 1, &coords<1>,
            [](const float* a, float* r) { r[0] = ref::noise(a[0]); },
            [](const float* a, double* r) { r[0] = ref::noise(double(a[0])); }),
        make_case(
            "noise 2-D", "noise.f.ff", box, 2, 1, &coords<2>,
            [](const float* a, float* r) { r[0] = ref::noise(a[0], a[1]); },
            [](const float* a, double* r) { r[0] = ref::noise(double(a[0]), double(a[1])); }),
        make_case(
            "noise 3-D", "noise.f.p", box, 3, 1, &coords<3>,
            [](const float* a, float* r) { r[0] = ref::noise(f3(a)); },
            [](const float* a, double* r) { r[0] = ref::noise(d3(a)); }),
        make_case(
            "noise 4-D", "noise.f.pf", box, 4, 1, &coords<4>,
            [](const float* a, float* r) { r[0] = ref::noise(f3(a), a[3]); },
            [](const float* a, double* r) { r[0] = ref::noise(d3(a), double(a[3])); }),
        make_case(
            "noise 3-D pair", "noise2.f.pp", box, 6, 2, &coords<6>,
            [](const float* a, float* r) { r[0] = ref::noise(f3(a)), r[1] = ref::noise(f3(a + 3)); },
            [](const float* a, double* r) { r[0] = ref::noise(d3(a)), r[1] = ref::noise(d3(a + 3)); }),
        make_case(
            "noise 3-D triple", "noise3.f.ppp", box, 9, 3, &coords<9>,
            [](const float* a, float* r) {
                r[0] = ref::noise(f3(a)), r[1] = ref::noise(f3(a + 3)), r[2] = ref::noise(f3(a + 6));
            },
            [](const float* a, double* r) {
                r[0] = ref::noise(d3(a)), r[1] = ref::noise(d3(a + 3)), r[2] = ref::noise(d3(a + 6));
            }),
        make_case(
            "color noise 3-D", "noise.c.p", box, 3, 3, &coords<3>,
            [](const float* a, float* r) {
                F3 v = ref::noise_vec3(f3(a));
                r[0] = v.x, r[1] = v.y, r[2] = v.z;
            },
            [](const float* a, double* r) {
                D3 v = ref::noise_vec3(d3(a));
                r[0] = v.x, r[1] = v.y, r[2] = v.z;
            }),
        make_case(
            "pnoise 1-D", "pnoise.f.ff", periodic, 2, 1, &coords_periods<1>,
            [](const float* a, float* r) { r[0] = ref::pnoise(a[0], a[1]); },
            [](const float* a, double* r) { r[0] = ref::pnoise(double(a[0]), double(a[1])); }),
        make_case(
            "pnoise 2-D", "pnoise.f.ffff", periodic, 4, 1, &coords_periods<2>,
            [](const float* a, float* r) { r[0] = ref::pnoise(a[0], a[1], a[2], a[3]); },
            [](const float* a, double* r) {
                r[0] = ref::pnoise(double(a[0]), double(a[1]), double(a[2]), double(a[3]));
            }),
        make_case(
            "pnoise 3-D", "pnoise.f.pp", periodic, 6, 1, &coords_periods<3>,
            [](const float* a, float* r) { r[0] = ref::pnoise(f3(a), f3(a + 3)); },
            [](const float* a, double* r) { r[0] = ref::pnoise(d3(a), d3(a + 3)); }),
        make_case(
            "pnoise 4-D", "pnoise.f.pfpf", periodic, 8, 1, &coords_periods<4>,
            [](const float* a, float* r) { r[0] = ref::pnoise(f3(a), a[3], f3(a + 4), a[7]); },
            [](const float* a, double* r) {
                r[0] = ref::pnoise(d3(a), double(a[3]), d3(a + 4), double(a[7]));
            }),
        make_case(
            "cellnoise 1-D", "cellnoise.f.f", box, 1, 1, &coords<1>,
            [](const float* a, float* r) { r[0] = ref::cellnoise(a[0]); },
            [](const float* a, double* r) { r[0] = ref::cellnoise(double(a[0])); }, true),
        make_case(
            "cellnoise 3-D", "cellnoise.f.p", box, 3, 1, &coords<3>,
            [](const float* a, float* r) { r[0] = ref::cellnoise(f3(a)); },
            [](const float* a, double* r) { r[0] = ref::cellnoise(d3(a)); }, true),
        make_case(
            "cellnoise 4-D", "cellnoise.f.pf", box, 4, 1, &coords<4>,
            [](const float* a, float* r) { r[0] = ref::cellnoise(f3(a), a[3]); },
            [](const float* a, double* r) { r[0] = ref::cellnoise(d3(a), double(a[3])); }, true),
        make_case(
            "random float", "random.f.", "random seed, point, site; count 0..15", 4, 1,
            &random_keys,
            [](const float* a, float* r) {
                r[0] = ref::random_value<float>(key(a, 0), key(a, 1), key(a, 2), key(a, 3));
            },
            [](const float* a, double* r) {
                r[0] = ref::random_value<double>(key(a, 0), key(a, 1), key(a, 2), key(a, 3));
            },
            true),
        make_case(
            "random color", "random.c.", "random seed, point, site; count 0..15", 4, 3,
            &random_keys,
            [](const float* a, float* r) {
                F3 v = ref::random_vec3<float>(key(a, 0), key(a, 1), key(a, 2), key(a, 3));
                r[0] = v.x, r[1] = v.y, r[2] = v.z;
            },
            [](const float* a, double* r) {
                D3 v = ref::random_vec3<double>(key(a, 0), key(a, 1), key(a, 2), key(a, 3));
                r[0] = v.x, r[1] = v.y, r[2] = v.z;
            },
            true),
    };
}

} // namespace sljit::bench
