// A TrueType font baked into a one-channel atlas (stb_truetype), for HUD text.
// Covers U+0020..U+03C9: ASCII, Latin-1 (±, °) and Greek (Δ, σ).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mixsim::render {

struct GlyphQuad {
  float x0, y0, x1, y1;  // pixels, y down
  float u0, v0, u1, v1;
};

class HudFont {
 public:
  static constexpr int kAtlasSize = 1024;
  // Throws std::runtime_error when the font file cannot be read or baked.
  HudFont(const std::string& ttf_file, float pixel_height);

  // Quads for UTF-8 `text` with its baseline starting at (x, y); returns the advance.
  float Layout(const std::string& text, float x, float y, std::vector<GlyphQuad>* out) const;
  float Width(const std::string& text) const { return Layout(text, 0, 0, nullptr); }
  float pixel_height() const { return pixel_height_; }
  const std::vector<std::uint8_t>& atlas() const { return atlas_; }

 private:
  float pixel_height_;
  std::vector<std::uint8_t> atlas_;
  std::vector<unsigned char> chars_;  // stbtt_bakedchar[], kept opaque to keep stb out of the header
};

}  // namespace mixsim::render
