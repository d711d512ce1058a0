#include "render/png_image.h"

#include <fstream>
#include <stdexcept>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace mixsim::render {

Image FromRgba(const std::vector<std::uint8_t>& rgba, int width, int height) {
  Image im{width, height, {}};
  im.rgb.resize(static_cast<size_t>(width) * height * 3);
  for (size_t i = 0, n = static_cast<size_t>(width) * height; i < n; ++i) {
    for (int c = 0; c < 3; ++c) im.rgb[3 * i + c] = rgba[4 * i + c];
  }
  return im;
}

void WritePng(const std::string& path, const Image& im) {
  if (!stbi_write_png(path.c_str(), im.width, im.height, 3, im.rgb.data(), im.width * 3)) {
    throw std::runtime_error(path + ": cannot write PNG");
  }
}

Image ReadPng(const std::string& path) {
  int w = 0, h = 0, c = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &c, 3);
  if (!data) throw std::runtime_error(path + ": cannot read PNG: " + stbi_failure_reason());
  Image im{w, h, std::vector<std::uint8_t>(data, data + static_cast<size_t>(w) * h * 3)};
  stbi_image_free(data);
  return im;
}

std::pair<int, int> PngSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[24] = {};
  if (!in.read(reinterpret_cast<char*>(b), sizeof b)) return {0, 0};
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  for (int i = 0; i < 8; ++i)
    if (b[i] != sig[i]) return {0, 0};
  auto be32 = [&](int o) { return (b[o] << 24) | (b[o + 1] << 16) | (b[o + 2] << 8) | b[o + 3]; };
  return {be32(16), be32(20)};
}

}  // namespace mixsim::render
