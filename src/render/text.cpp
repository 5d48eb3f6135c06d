#include "text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "scole/core/error.hpp"
#include "scole/render/renderer.hpp"

namespace scole::render {
namespace {

constexpr const char* kDejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// UTF-8 to code points; a malformed sequence becomes U+FFFD.
std::vector<char32_t> DecodeUtf8(const std::string& s) {
  std::vector<char32_t> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    char32_t cp = n == 0 ? c : n == 1 ? (c & 0x1Fu) : n == 2 ? (c & 0x0Fu) : (c & 0x07u);
    bool ok = n >= 0 && i + n < s.size();
    for (int k = 1; ok && k <= n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      ok = (d >> 6) == 2;
      cp = (cp << 6) | (d & 0x3Fu);
    }
    out.push_back(ok ? cp : char32_t(0xFFFD));
    i += ok ? std::size_t(n) + 1 : 1;
  }
  return out;
}

// Horizontal kerning between two glyphs [px].
double Kerning(FT_Face face, FT_UInt left, FT_UInt right) {
  if (!left || !FT_HAS_KERNING(face)) return 0;
  FT_Vector k{0, 0};
  FT_Get_Kerning(face, left, right, FT_KERNING_DEFAULT, &k);
  return k.x / 64.0;
}

}  // namespace

std::string FindFont() {
  std::string tried;
  if (const char* env = std::getenv("SCOLE_FONT"); env && *env) {
    if (std::filesystem::is_regular_file(env)) return env;
    throw InputError({env}, "SCOLE_FONT", "the font file named by $SCOLE_FONT does not exist");
  }
  if (std::filesystem::is_regular_file(kDejaVuSans)) return kDejaVuSans;
  throw InputError({kDejaVuSans}, "", "no font for labels: install fonts-dejavu-core or set $SCOLE_FONT "
                   "to a TrueType file (tried $SCOLE_FONT (unset), " + std::string(kDejaVuSans) + ")");
}

struct TextRasterizer::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

TextRasterizer::TextRasterizer(const std::string& font_path) : impl_(std::make_unique<Impl>()) {
  if (const FT_Error e = FT_Init_FreeType(&impl_->library))
    throw NumericalError("FreeType: cannot initialise", "FT_Init_FreeType " + std::to_string(e));
  if (const FT_Error e = FT_New_Face(impl_->library, font_path.c_str(), 0, &impl_->face))
    throw InputError({font_path}, "", "FreeType cannot load the font (FreeType error " +
                                          std::to_string(e) + ")");
}

TextRasterizer::~TextRasterizer() = default;

void TextRasterizer::Draw(Image& image, const Label& label) {
  FT_Face face = impl_->face;
  FT_Set_Char_Size(face, 0, static_cast<FT_F26Dot6>(std::lround(label.size * 64)), 72, 72);
  std::vector<FT_UInt> glyphs;
  for (char32_t cp : DecodeUtf8(label.text)) glyphs.push_back(FT_Get_Char_Index(face, cp));

  double width = 0;  // the advance width, to align the line
  for (std::size_t i = 0; i < glyphs.size(); ++i) {
    width += Kerning(face, i ? glyphs[i - 1] : 0, glyphs[i]);
    if (!FT_Load_Glyph(face, glyphs[i], FT_LOAD_DEFAULT)) width += face->glyph->advance.x / 64.0;
  }
  double pen = label.x - (label.align == Label::Align::kCenter ? width / 2
                          : label.align == Label::Align::kRight ? width : 0);
  const double baseline = label.y + face->size->metrics.ascender / 64.0;
  const float c[3] = {label.color.r * 255, label.color.g * 255, label.color.b * 255};
  for (std::size_t i = 0; i < glyphs.size(); ++i) {
    pen += Kerning(face, i ? glyphs[i - 1] : 0, glyphs[i]);
    if (FT_Load_Glyph(face, glyphs[i], FT_LOAD_RENDER)) continue;
    const FT_GlyphSlot glyph = face->glyph;
    const FT_Bitmap& bm = glyph->bitmap;
    const int x0 = static_cast<int>(std::lround(pen)) + glyph->bitmap_left;
    const int y0 = static_cast<int>(std::lround(baseline)) - glyph->bitmap_top;
    for (unsigned r = 0; r < bm.rows; ++r) {
      const int y = y0 + static_cast<int>(r);
      if (y < 0 || y >= image.height) continue;
      for (unsigned q = 0; q < bm.width; ++q) {
        const int x = x0 + static_cast<int>(q);
        if (x < 0 || x >= image.width) continue;
        const float a = bm.buffer[static_cast<int>(r) * bm.pitch + static_cast<int>(q)] / 255.0f * label.color.a;
        if (a <= 0) continue;
        std::uint8_t* p = image.at(x, y);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(p[k] * (1 - a) + c[k] * a));
        p[3] = static_cast<std::uint8_t>(std::lround(255 * a + p[3] * (1 - a)));
      }
    }
    pen += glyph->advance.x / 64.0;
  }
}

}  // namespace scole::render
