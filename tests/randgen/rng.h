// The random generator's source of choices: splitmix64, so a seed names the same program on
// every platform and standard library (std::uniform_*_distribution is not portable).
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace sljit::randgen {

class Rng {
public:
    // The seed goes through the output mix first: a plain multiple of the increment would
    // make seed n + 1's stream seed n's shifted by one draw (nearly the same program).
    explicit Rng(uint64_t seed) : state_(mix(seed ^ 0x632BE59BD9B4E019ull)) {}

    uint64_t next() { return mix(state_ += 0x9E3779B97F4A7C15ull); }
    // Uniform on [0, n); n > 0.
    size_t below(size_t n) { return static_cast<size_t>(next() % n); }
    // Uniform on [lo, hi], integers.
    int between(int lo, int hi) { return lo + static_cast<int>(below(size_t(hi - lo + 1))); }
    bool chance(double p) { return unit() < p; }
    // Uniform on [0, 1).
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

    template <typename T> const T& pick(const std::vector<T>& v) { return v[below(v.size())]; }
    template <typename T> T pick(std::initializer_list<T> v) { return v.begin()[below(v.size())]; }

    // Index chosen with the given weights (not all zero).
    size_t weighted(std::initializer_list<int> weights) {
        int total = 0;
        for (int w : weights) total += w;
        int r = static_cast<int>(below(size_t(total)));
        size_t i = 0;
        for (int w : weights) {
            if (r < w) return i;
            r -= w;
            ++i;
        }
        return 0;
    }

private:
    // splitmix64's output function (Steele, Lea, Flood: "Fast splittable pseudorandom
    // number generators", 2014).
    static uint64_t mix(uint64_t z) {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    uint64_t state_;
};

} // namespace sljit::randgen
