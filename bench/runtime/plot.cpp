// Error-against-time panels of the runtime report, drawn on a Canvas and saved as PNG.
#include "bench/runtime/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/runtime/canvas.h"
#include "bench/runtime/png.h"

namespace sljit::bench {
namespace {

constexpr int kPanelW = 230, kPanelH = 170, kColumns = 6, kLegendH = 40;
constexpr Rgb kWhite{255, 255, 255}, kBlack{0, 0, 0}, kGrid{225, 225, 225};
// Errors are plotted on log10 from 1e-10 (where exact results sit) to 1.
constexpr double kLogErrorFloor = -10, kLogErrorTop = 0;

Rgb colour_of(const std::string& target) {
    if (target == "avx2") return {30, 90, 220};
    if (target == "avx512") return {210, 40, 40};
    if (target == "neon") return {20, 150, 60};
    return {120, 120, 120}; // the scalar reference
}

void marker(Canvas& c, int x, int y, Rgb colour, bool hollow) {
    if (hollow) {
        c.frame_rect(x - 3, y - 3, 7, 7, colour);
        c.frame_rect(x - 2, y - 2, 5, 5, colour);
    } else {
        c.fill_rect(x - 3, y - 3, 7, 7, colour);
    }
}

std::string short_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, v < 10 ? "%.2g" : "%.0f", v);
    return buf;
}

void draw_panel(Canvas& c, int left, int top, const PlotPanel& panel) {
    const int x0 = left + 34, x1 = left + kPanelW - 10, y0 = top + 16, y1 = top + kPanelH - 24;
    c.text(left + 6, top + 4, panel.title, kBlack);
    c.frame_rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1, kBlack);
    for (int e = -8; e <= -2; e += 2) { // grid lines at 1e-8, 1e-6, …
        int y = y1 - int((e - kLogErrorFloor) / (kLogErrorTop - kLogErrorFloor) * (y1 - y0));
        c.line(x0 + 1, y, x1 - 1, y, kGrid);
    }
    c.text(left + 2, y0, "1", kBlack);
    c.text(left + 2, (y0 + y1) / 2 - 3, "1e-5", kBlack);
    c.text(left + 2, y1 - 7, "0", kBlack);
    if (panel.points.empty()) return;
    double lo = panel.points[0].ns_per_lane, hi = lo;
    for (const PlotPoint& p : panel.points) {
        lo = std::min(lo, p.ns_per_lane);
        hi = std::max(hi, p.ns_per_lane);
    }
    const double log_lo = std::log10(lo / 1.5), log_hi = std::log10(hi * 1.5);
    c.text(x0, y1 + 4, short_number(lo / 1.5), kBlack);
    const std::string right = short_number(hi * 1.5) + " ns";
    c.text(x1 - 6 * int(right.size()), y1 + 4, right, kBlack);
    for (const PlotPoint& p : panel.points) {
        const double lx = (std::log10(p.ns_per_lane) - log_lo) / (log_hi - log_lo);
        double le = p.max_abs_error > 0 ? std::log10(p.max_abs_error) : kLogErrorFloor;
        le = std::clamp(le, kLogErrorFloor, kLogErrorTop);
        const int x = x0 + int(lx * (x1 - x0));
        const int y = y1 - int((le - kLogErrorFloor) / (kLogErrorTop - kLogErrorFloor) * (y1 - y0));
        marker(c, x, std::clamp(y, y0 + 3, y1 - 3), colour_of(p.target), p.fast);
    }
}

void draw_legend(Canvas& c) {
    int x = 8;
    for (const char* t : {"ref", "avx2", "avx512", "neon"}) {
        marker(c, x + 3, 12, colour_of(t), false);
        c.text(x + 10, 9, std::string(t) == "ref" ? "scalar ref" : t, kBlack);
        x += 90;
    }
    marker(c, x + 3, 12, kBlack, true);
    c.text(x + 10, 9, "hollow: fast tier, filled: exact", kBlack);
    c.text(8, 24,
           "x: ns per lane (log), y: max abs error vs the double reference (log, 1e-10 .. 1; "
           "0 at the bottom)",
           kBlack);
}

} // namespace

bool write_plot(const std::string& path, const std::vector<PlotPanel>& panels) {
    const int rows = (int(panels.size()) + kColumns - 1) / kColumns;
    Canvas canvas(kColumns * kPanelW, kLegendH + std::max(rows, 1) * kPanelH, kWhite);
    draw_legend(canvas);
    for (size_t i = 0; i < panels.size(); ++i)
        draw_panel(canvas, int(i % kColumns) * kPanelW, kLegendH + int(i / kColumns) * kPanelH,
                   panels[i]);
    return write_png(path, canvas.width(), canvas.height(), canvas.pixels());
}

} // namespace sljit::bench
