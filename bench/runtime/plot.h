// The report's picture: one panel per kernel, error against time, one point per target and
// tier (and the scalar reference), log scales.
#pragma once

#include <string>
#include <vector>

namespace sljit::bench {

struct PlotPoint {
    std::string target; // "ref" for the scalar reference, else the SIMD target's name
    bool fast = false;
    double ns_per_lane = 0;
    double max_abs_error = 0; // 0 plots on the "exact" floor
};

struct PlotPanel {
    std::string title;
    std::vector<PlotPoint> points;
};

// Draws the panels in a grid with a legend and writes a PNG; false on an I/O error.
bool write_plot(const std::string& path, const std::vector<PlotPanel>& panels);

} // namespace sljit::bench
