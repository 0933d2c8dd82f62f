// Splitting a shading grid into the batches a renderer would hand the shader: contiguous
// runs of points, each its own batch (copied, so timing the shading touches no shared data).
#pragma once

#include "sljit/batch.h"

#include <algorithm>
#include <vector>

namespace sljit::cli {

template <typename T> struct Slice {
    size_t first = 0; // index of the slice's point 0 in the grid (random()'s point index)
    BasicBatch<T> batch;
};

// Slices of at most `points` points (0: one slice) covering the whole batch, in order.
template <typename T>
std::vector<Slice<T>> slice_batch(const BasicBatch<T>& whole, size_t points) {
    std::vector<Slice<T>> out;
    if (points == 0) points = whole.count();
    for (size_t first = 0; first < whole.count(); first += points) {
        size_t n = std::min(points, whole.count() - first);
        Slice<T> s{first, BasicBatch<T>(n)};
        for (const auto& [name, var] : whole) {
            auto& dst = s.batch.add(name, var.components);
            for (int c = 0; c < var.components; ++c)
                for (size_t i = 0; i < n; ++i) dst.at(c, i) = var.at(c, first + i);
        }
        out.push_back(std::move(s));
    }
    return out;
}

// Copies every variable of the slices back into `whole` (adding the ones the shader added),
// the inverse of slice_batch.
template <typename T>
void gather_slices(const std::vector<Slice<T>>& slices, BasicBatch<T>& whole) {
    for (const Slice<T>& s : slices)
        for (const auto& [name, var] : s.batch) {
            auto& dst = whole.add(name, var.components);
            for (int c = 0; c < var.components; ++c)
                for (size_t i = 0; i < s.batch.count(); ++i) dst.at(c, s.first + i) = var.at(c, i);
        }
}

} // namespace sljit::cli
