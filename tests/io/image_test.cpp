// Images through OpenImageIO: a PNG round trip keeps every pixel to the nearest 1/255, the same
// image gives the same bytes, EXR keeps floats to half precision, a format that cannot be written
// is refused by name and leaves no file, and text draws (with the font setup.sh installs).
#include "pipeline/io/image.h"

#include <gtest/gtest.h>

#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {

Image gradient() {
  Image im(37, 23, {0, 0, 0});
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      float* p = im.at(x, y);
      p[0] = float(x) / 36;
      p[1] = float(y) / 22;
      p[2] = 0.3f;
    }
  return im;
}

TEST(Image, PngRoundTripAndSameBytes) {
  test::TempDir dir;
  const Image im = gradient();
  writeImage(dir / "a.png", im);
  writeImage(dir / "b.png", im);
  EXPECT_EQ(readFile(dir / "a.png"), readFile(dir / "b.png"));
  const Image back = readImage(dir / "a.png");
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 23);
  for (std::size_t i = 0; i < im.pixels.size(); ++i) EXPECT_NEAR(back.pixels[i], im.pixels[i], 0.5 / 255 + 1e-6);
}

TEST(Image, ExrKeepsHalfPrecision) {
  test::TempDir dir;
  const Image im = gradient();
  writeImage(dir / "a.exr", im);
  const Image back = readImage(dir / "a.exr");
  for (std::size_t i = 0; i < im.pixels.size(); ++i) EXPECT_NEAR(back.pixels[i], im.pixels[i], 1e-3);
}

TEST(Image, UnknownFormatIsRefusedAndLeavesNoFile) {
  test::TempDir dir;
  const auto path = dir / "a.nosuchformat";
  EXPECT_EQ(test::errorOf([](const std::filesystem::path& p) { writeImage(p, gradient()); }, path)
                .rfind(": OpenImageIO cannot write this format", 0),
            0u);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(Image, TextDraws) {
  Image im(120, 40, {1, 1, 1});
  ASSERT_TRUE(drawText(im, 4, 28, "Place", 20, {0, 0, 0})) << "DejaVu Sans missing (fonts-dejavu-core)";
  int dark = 0;
  for (std::size_t i = 0; i < im.pixels.size(); i += 3) dark += im.pixels[i] < 0.5f;
  EXPECT_GT(dark, 40);
  EXPECT_GT(textSize("Place", 20)[0], 30);
}

}  // namespace
}  // namespace aff
