// Shading the slices of a grid on several threads at once: a compiled shader is immutable,
// so each thread takes the next slice until none is left.
#pragma once

#include "tools/backends.h"
#include "tools/bench/slices.h"
#include "tools/bench/stats.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace sljit::cli {

// Shades every slice once on `threads` threads; returns seconds, or -1 with `error` set.
// Each thread collects its own run-time warnings; they are appended to base.warnings after.
template <typename T>
double shade_slices(const CompiledShader& shader, std::vector<Slice<T>>& slices,
                    const interp::RunOptions& base, int threads, std::string& error) {
    std::atomic<size_t> next{0};
    std::atomic<bool> failed{false};
    std::vector<std::string> first_errors;
    std::mutex merge;
    auto work = [&]() {
        interp::RunOptions opts = base;
        std::vector<std::string> warnings;
        if (base.warnings) opts.warnings = &warnings;
        for (size_t k; (k = next.fetch_add(1)) < slices.size();) {
            opts.first_point_index = base.first_point_index + static_cast<uint32_t>(slices[k].first);
            std::vector<std::string> e = shader.run(slices[k].batch, opts);
            if (!e.empty() && !failed.exchange(true)) first_errors = std::move(e);
        }
        std::lock_guard<std::mutex> lock(merge);
        if (base.warnings)
            for (std::string& w : warnings)
                if (std::find(base.warnings->begin(), base.warnings->end(), w) == base.warnings->end())
                    base.warnings->push_back(std::move(w));
    };
    double t0 = now_seconds();
    if (threads <= 1) {
        work();
    } else {
        std::vector<std::thread> pool;
        for (int i = 0; i < threads; ++i) pool.emplace_back(work);
        for (auto& t : pool) t.join();
    }
    double t1 = now_seconds();
    if (failed) {
        error = first_errors.empty() ? "run failed" : first_errors.front();
        return -1;
    }
    return t1 - t0;
}

} // namespace sljit::cli
