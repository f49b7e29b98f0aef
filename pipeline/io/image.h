// Raster images: an RGB float image in display values [0, 1], written by OpenImageIO in the format
// its extension names (.png 8-bit by default, .exr half float, any other OpenImageIO knows) through
// the atomic-file path, and text drawn on it with OpenImageIO's font rendering (the legends and
// captions of renders). OpenImageIO stays inside image.cpp.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace aff {

using Rgb = std::array<float, 3>;

struct Image {
  int width = 0, height = 0;
  std::vector<float> pixels;  // row-major from the top-left, 3 floats per pixel

  Image() = default;
  Image(int w, int h, const Rgb& fill);
  float* at(int x, int y) { return &pixels[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))]; }
  const float* at(int x, int y) const { return &pixels[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))]; }
};

/// Writes `image` to `path` in the format of its extension (8 bits per channel for PNG, half floats
/// for EXR), atomically. The same image gives the same bytes. Throws aff::Error naming the file when
/// OpenImageIO cannot write the format or the write fails.
void writeImage(const std::filesystem::path& path, const Image& image);

/// Reads an image file (any format OpenImageIO reads) as RGB; a grey image is spread to three
/// channels, alpha is dropped. Throws aff::Error naming the file.
Image readImage(const std::filesystem::path& path);

/// `image` resampled to `width` x `height` (OpenImageIO's filtered resize).
Image resized(const Image& image, int width, int height);

/// Draws `text` with its baseline's left end at (x, y), `size` pixels high, in DejaVu Sans (Debian's
/// fonts-dejavu-core). Returns false, drawing nothing, when no font can be found.
bool drawText(Image& image, int x, int y, const std::string& text, int size, const Rgb& color);

/// The width and height in pixels `text` would take at `size`; {0, 0} when no font can be found.
std::array<int, 2> textSize(const std::string& text, int size);

}  // namespace aff
