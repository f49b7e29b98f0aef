#include "pipeline/io/image.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace fs = std::filesystem;

namespace {
// The font OpenImageIO searches for under /usr/share/fonts (fonts-dejavu-core installs it).
const char* kFont = "DejaVuSans";

std::string lowerExtension(const fs::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}
}  // namespace

Image::Image(int w, int h, const Rgb& fill) : width(w), height(h), pixels(3 * std::size_t(w) * std::size_t(h)) {
  for (std::size_t i = 0; i < pixels.size(); i += 3)
    for (int c = 0; c < 3; ++c) pixels[i + std::size_t(c)] = fill[std::size_t(c)];
}

void writeImage(const fs::path& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != 3 * std::size_t(image.width) * image.height)
    throw Error(path.string() + ": cannot write an empty or inconsistent image");
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) throw Error(path.string() + ": OpenImageIO cannot write this format: " + OIIO::geterror());
  if (!out->supports("ioproxy"))
    throw Error(path.string() + ": OpenImageIO's " + out->format_name() +
                " writer cannot write to memory (needed to write atomically); use .png or .exr");
  const bool eightBit = lowerExtension(path) == ".png" || lowerExtension(path) == ".jpg" ||
                        lowerExtension(path) == ".jpeg" || lowerExtension(path) == ".tif";
  OIIO::ImageSpec spec(image.width, image.height, 3, eightBit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF);
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  out->set_ioproxy(&proxy);
  if (!out->open(path.string(), spec)) throw Error(path.string() + ": " + out->geterror());
  bool ok;
  if (eightBit) {
    // Quantised here, not by OpenImageIO, so the rounding is fixed: same image, same bytes.
    std::vector<std::uint8_t> q(image.pixels.size());
    for (std::size_t i = 0; i < q.size(); ++i)
      q[i] = std::uint8_t(std::lround(std::clamp(image.pixels[i], 0.f, 1.f) * 255.f));
    ok = out->write_image(OIIO::TypeDesc::UINT8, q.data());
  } else {
    ok = out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data());
  }
  if (!ok || !out->close()) throw Error(path.string() + ": " + out->geterror());
  writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Image readImage(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw Error(path.string() + ": cannot read the image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw Error(path.string() + ": the image has no pixels");
  std::vector<float> raw(std::size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, raw.data()))
    throw Error(path.string() + ": " + in->geterror());
  Image image(spec.width, spec.height, {0, 0, 0});
  const std::size_t n = std::size_t(spec.nchannels);
  for (std::size_t i = 0; i < std::size_t(spec.width) * spec.height; ++i)
    for (std::size_t c = 0; c < 3; ++c) image.pixels[3 * i + c] = raw[n * i + std::min(c, n < 3 ? 0 : c)];
  return image;
}

Image resized(const Image& image, int width, int height) {
  if (width < 1 || height < 1 || image.width < 1 || image.height < 1)
    throw Error("resize: sizes must be positive (" + std::to_string(image.width) + " x " +
                std::to_string(image.height) + " to " + std::to_string(width) + " x " + std::to_string(height) + ")");
  OIIO::ImageBuf src(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT),
                     const_cast<float*>(image.pixels.data()));
  Image out(width, height, {0, 0, 0});
  OIIO::ImageBuf dst(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT), out.pixels.data());
  if (!OIIO::ImageBufAlgo::resize(dst, src, "", 0, {}, 1)) throw Error("resize failed: " + dst.geterror());
  return out;
}

bool drawText(Image& image, int x, int y, const std::string& text, int size, const Rgb& color) {
  if (!OIIO::ImageBufAlgo::text_size(text, size, kFont).defined()) return false;
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buf(spec, image.pixels.data());
  // One thread: the glyphs are composited in a fixed order, so the bytes never depend on the pool.
  return OIIO::ImageBufAlgo::render_text(buf, x, y, text, size, kFont, {color.data(), 3},
                                         OIIO::ImageBufAlgo::TextAlignX::Left, OIIO::ImageBufAlgo::TextAlignY::Baseline,
                                         0, {}, 1);
}

std::array<int, 2> textSize(const std::string& text, int size) {
  const OIIO::ROI roi = OIIO::ImageBufAlgo::text_size(text, size, kFont);
  if (!roi.defined()) return {0, 0};
  return {roi.width(), roi.height()};
}

}  // namespace aff
