// PNG files for frames and golden images (stb_image / stb_image_write).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mixsim::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row 0 at the top
};

// Drops alpha: the renderer's alpha is blending bookkeeping, not transparency.
Image FromRgba(const std::vector<std::uint8_t>& rgba, int width, int height);
void WritePng(const std::string& path, const Image& image);  // throws std::runtime_error
Image ReadPng(const std::string& path);                      // throws std::runtime_error

// Width and height from a PNG's IHDR without decoding it; {0, 0} if not a PNG.
std::pair<int, int> PngSize(const std::string& path);

}  // namespace mixsim::render
