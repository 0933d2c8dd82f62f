// PrintOrder: one open collector per thread (a thread shades one batch at a time).
#include "jit/interp/print_order.h"

#include "jit/interp/interpreter.h"

#include <algorithm>
#include <cstdio>
#include <mutex>

namespace sljit::interp {

namespace {

thread_local PrintOrder* open_order = nullptr;
std::mutex write_mutex; // slices shaded on several threads may share print_output

void write(const RunOptions& options, const std::string& text) {
    if (text.empty()) return;
    std::lock_guard<std::mutex> lock(write_mutex);
    if (options.print_output) {
        *options.print_output += text;
    } else {
        std::fwrite(text.data(), 1, text.size(), stdout);
        std::fflush(stdout);
    }
}

} // namespace

PrintOrder::PrintOrder(const RunOptions& options) : options_(options), owner_(!open_order) {
    if (owner_) open_order = this;
}

PrintOrder::~PrintOrder() {
    if (!owner_) return;
    try {
        flush();
    } catch (...) { // out of memory while joining the texts: they are lost, the run is not
    }
    open_order = nullptr;
}

void PrintOrder::flush() {
    std::stable_sort(texts_.begin(), texts_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string all;
    for (const auto& [point, text] : texts_) all += text;
    texts_.clear();
    write(options_, all);
}

void PrintOrder::print(const RunOptions& options, uint32_t point, std::string text) {
    if (open_order) {
        open_order->texts_.emplace_back(point, std::move(text));
    } else {
        write(options, text);
    }
}

} // namespace sljit::interp
