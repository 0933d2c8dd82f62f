// The PNG writer and the error statistics of the runtime report.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bench/runtime/canvas.h"
#include "bench/runtime/measure.h"
#include "bench/runtime/png.h"

namespace sljit::bench {
namespace {

uint32_t be32(const std::vector<uint8_t>& b, size_t at) {
    return uint32_t(b[at]) << 24 | uint32_t(b[at + 1]) << 16 | uint32_t(b[at + 2]) << 8 | b[at + 3];
}

TEST(Png, StructureAndChecksums) {
    Canvas c(3, 2, {10, 20, 30});
    c.set(2, 1, {255, 0, 0});
    const std::vector<uint8_t> png = encode_png(c.width(), c.height(), c.pixels());
    const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    ASSERT_TRUE(std::equal(signature, signature + 8, png.begin()));
    EXPECT_EQ(be32(png, 8), 13u); // IHDR length
    EXPECT_EQ(be32(png, 16), 3u); // width
    EXPECT_EQ(be32(png, 20), 2u); // height
    // IEND is the last 12 bytes; its CRC is the well-known 0xAE426082 (PNG spec examples).
    EXPECT_EQ(be32(png, png.size() - 4), 0xAE426082u);
    // IDAT: zlib header, one final stored block of 2 rows · (1 + 3·3) bytes, Adler-32.
    const size_t idat = 8 + 25;
    EXPECT_EQ(be32(png, idat), 2u + 5u + 20u + 4u);
    EXPECT_EQ(png[idat + 8], 0x78);
    EXPECT_EQ(png[idat + 10], 1); // BFINAL, stored
    EXPECT_EQ(png[idat + 15], 0); // row 0 filter byte
    EXPECT_EQ(png[idat + 16], 10);
}

TEST(Png, LargeImagesSplitIntoStoredBlocks) {
    Canvas c(200, 200, {1, 2, 3});
    const std::vector<uint8_t> png = encode_png(c.width(), c.height(), c.pixels());
    const size_t raw = 200 * (1 + 600);
    const size_t blocks = (raw + 65534) / 65535;
    EXPECT_EQ(be32(png, 33), 2 + raw + 5 * blocks + 4);
}

TEST(ErrorStats, UlpsAbsoluteRmsAndMismatches) {
    const float one_ulp = std::nextafter(1.0f, 2.0f) - 1.0f;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<float> got = {1.0f + one_ulp, 2.0f, float(nan), 5.0f, float(nan)};
    std::vector<double> want = {1.0, 2.0, nan, nan, 3.0};
    ErrorStats s = errors_of(got, want);
    EXPECT_EQ(s.compared, 2u);
    EXPECT_EQ(s.mismatches, 2u);
    EXPECT_DOUBLE_EQ(s.max_ulp, 1.0);
    EXPECT_DOUBLE_EQ(s.max_abs, double(one_ulp));
    EXPECT_DOUBLE_EQ(s.rms, double(one_ulp) / std::sqrt(2.0));
}

} // namespace
} // namespace sljit::bench
