// The presenter's pixel conversion: rows flipped from bottom-first to top-first, channels
// swizzled for BGRA swapchains, images of another shape letterboxed without distortion.
#include <gtest/gtest.h>

#include <vector>

#include "letterbox.h"

namespace ro::gpu {
namespace {

// Same size: a pure flip. Row 0 of the source is the bottom, so it lands on the target's last row.
TEST(Letterbox, SameSizeFlipsRowsAndForcesAlpha) {
  const std::vector<std::uint32_t> src = {0x00000001, 0x00000002,   // bottom row
                                          0x00000003, 0x00000004};  // top row
  std::vector<std::uint32_t> dst(4);
  letterbox(src.data(), 2, 2, dst.data(), 2, 2, false);
  EXPECT_EQ(dst, (std::vector<std::uint32_t>{0xff000003, 0xff000004, 0xff000001, 0xff000002}));
}

// BGRA: R and B trade bytes, G stays.
TEST(Letterbox, BgraSwapsRedAndBlue) {
  const std::uint32_t red_green = 0x00002211;  // R=0x11, G=0x22, B=0
  std::uint32_t out = 0;
  letterbox(&red_green, 1, 1, &out, 1, 1, true);
  EXPECT_EQ(out, 0xff112200u);
}

// A taller image (a heatmap with its legend) in a wide window: scaled to the window's height,
// centred, black bars left and right; the aspect ratio survives.
TEST(Letterbox, TallImageIsPillarboxed) {
  const LetterboxRect r = letterbox_rect(640, 384, 640, 360);
  EXPECT_EQ(r.height, 360);
  EXPECT_EQ(r.width, 600);
  EXPECT_EQ(r.x, 20);
  EXPECT_EQ(r.y, 0);
  const LetterboxRect wide = letterbox_rect(200, 100, 100, 100);
  EXPECT_EQ(wide.width, 100);
  EXPECT_EQ(wide.height, 50);
  EXPECT_EQ(wide.y, 25);
  EXPECT_EQ(letterbox_rect(0, 10, 10, 10).width, 0);
}

// A 1x2 image (white bottom, grey top) in a 3x4 target: scaled by 2 to 2x4 at x = 0 (centring
// rounds down), the last column a black bar, and the flip still holds.
TEST(Letterbox, ScaledNearestSampleKeepsOrientation) {
  const std::vector<std::uint32_t> src = {0x00ffffff, 0x00808080};  // bottom, top
  std::vector<std::uint32_t> dst(3 * 4, 0x12345678);
  letterbox(src.data(), 1, 2, dst.data(), 3, 4, false);
  const LetterboxRect r = letterbox_rect(1, 2, 3, 4);
  ASSERT_EQ(r.width, 2);
  ASSERT_EQ(r.height, 4);
  ASSERT_EQ(r.x, 0);
  for (int y = 0; y < 4; ++y) {
    const std::uint32_t want = y < 2 ? 0xff808080 : 0xffffffff;  // top half is the source's top row
    EXPECT_EQ(dst[y * 3 + 0], want) << y;
    EXPECT_EQ(dst[y * 3 + 1], want) << y;
    EXPECT_EQ(dst[y * 3 + 2], 0xff000000u) << y;  // the bar
  }
}

}  // namespace
}  // namespace ro::gpu
