// An RGB raster with the few drawing operations the report's plot needs: rectangles, lines,
// square markers and text in a built-in 5×7 font.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace sljit::bench {

struct Rgb {
    uint8_t r, g, b;
};

class Canvas {
public:
    Canvas(int width, int height, Rgb background);
    int width() const { return width_; }
    int height() const { return height_; }
    const std::vector<uint8_t>& pixels() const { return rgb_; }

    void set(int x, int y, Rgb c); // ignores points outside
    void fill_rect(int x, int y, int w, int h, Rgb c);
    void frame_rect(int x, int y, int w, int h, Rgb c);
    void line(int x0, int y0, int x1, int y1, Rgb c);
    // Text with its top-left corner at (x, y), 6 pixels per character; letters are drawn
    // lower-case, characters without a glyph as blanks.
    void text(int x, int y, std::string_view s, Rgb c);

private:
    int width_, height_;
    std::vector<uint8_t> rgb_;
};

} // namespace sljit::bench
