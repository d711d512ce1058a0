#include "render/hud_font.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include <stb/stb_truetype.h>

namespace mixsim::render {
namespace {

constexpr int kFirst = 0x20, kLast = 0x3C9;
constexpr int kCount = kLast - kFirst + 1;

// Decodes one UTF-8 sequence at s[*i]; malformed bytes read as '?'.
int NextCodepoint(const std::string& s, size_t* i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(*i);
  int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (len == 0 || *i + len > s.size()) {
    ++*i;
    return '?';
  }
  int cp = len == 1 ? c : c & (0x7F >> len);
  for (int k = 1; k < len; ++k) cp = (cp << 6) | (b(*i + k) & 0x3F);
  *i += len;
  return cp;
}

}  // namespace

HudFont::HudFont(const std::string& ttf_file, float pixel_height) : pixel_height_(pixel_height) {
  std::ifstream in(ttf_file, std::ios::binary);
  if (!in) throw std::runtime_error(ttf_file + ": cannot read the HUD font (install fonts-dejavu-core)");
  const std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  atlas_.assign(kAtlasSize * kAtlasSize, 0);
  chars_.resize(sizeof(stbtt_bakedchar) * kCount);
  const int r = stbtt_BakeFontBitmap(ttf.data(), 0, pixel_height, atlas_.data(), kAtlasSize, kAtlasSize,
                                     kFirst, kCount, reinterpret_cast<stbtt_bakedchar*>(chars_.data()));
  if (r == 0) throw std::runtime_error(ttf_file + ": not a TrueType font stb_truetype can read");
  if (r < 0) throw std::runtime_error(ttf_file + ": glyphs do not fit the atlas at this size");
}

float HudFont::Layout(const std::string& text, float x, float y, std::vector<GlyphQuad>* out) const {
  const auto* chars = reinterpret_cast<const stbtt_bakedchar*>(chars_.data());
  const float x_start = x;
  for (size_t i = 0; i < text.size();) {
    int cp = NextCodepoint(text, &i);
    if (cp < kFirst || cp > kLast) cp = '?';
    stbtt_aligned_quad q;
    stbtt_GetBakedQuad(chars, kAtlasSize, kAtlasSize, cp - kFirst, &x, &y, &q, 1);
    if (out) out->push_back({q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1});
  }
  return x - x_start;
}

}  // namespace mixsim::render
