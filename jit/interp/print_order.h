// printf's text in an order that no backend's width decides: point by point, each point's
// texts in the order its statements ran. The interpreter runs a statement over the whole
// batch, a JIT block over 8 or 16 points; each run therefore collects the texts of its thread
// in a PrintOrder and writes them sorted when the stage ends.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sljit::interp {

struct RunOptions;

class PrintOrder {
public:
    // Collects the printf texts of this thread from here on, unless an outer PrintOrder
    // does already (then this one is a no-op and the outer one writes them).
    explicit PrintOrder(const RunOptions& options);
    ~PrintOrder(); // flush()
    PrintOrder(const PrintOrder&) = delete;
    PrintOrder& operator=(const PrintOrder&) = delete;

    // Writes what was collected, sorted by point (stable: a point keeps its statement
    // order), to RunOptions::print_output, else stdout.
    void flush();

    // printf's text for the batch's point `point`: collected when a PrintOrder is open on
    // this thread, else written at once.
    static void print(const RunOptions& options, uint32_t point, std::string text);

private:
    const RunOptions& options_;
    bool owner_;
    std::vector<std::pair<uint32_t, std::string>> texts_;
};

} // namespace sljit::interp
