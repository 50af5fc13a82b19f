// Text through FreeType: each glyph rendered as 8-bit coverage and blended over the image.
#include "phong/sheet/contact_sheet.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdint>

namespace phong {

std::filesystem::path default_label_font() { return PHONG_LABEL_FONT; }

struct LabelFont::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int pixel_height = 0;
  ~Face() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

namespace {

// UTF-8 to code points; a malformed byte becomes U+FFFD rather than stopping the label.
std::vector<char32_t> decode_utf8(std::string_view text) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < text.size();) {
    auto byte = static_cast<unsigned char>(text[i]);
    int extra = byte < 0x80         ? 0
                : (byte >> 5) == 6  ? 1
                : (byte >> 4) == 14 ? 2
                : (byte >> 3) == 30 ? 3
                                    : -1;
    if (extra < 0 || i + std::size_t(extra) >= text.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? byte : byte & (0x3F >> extra);
    bool bad = false;
    for (int k = 1; k <= extra; ++k) {
      auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) bad = true;
      cp = (cp << 6) | (next & 0x3F);
    }
    out.push_back(bad ? 0xFFFD : cp);
    i += std::size_t(bad ? 1 : extra + 1);
  }
  return out;
}

// Lays the text out glyph by glyph with the font's kerning: each glyph is loaded with `load`
// and on_glyph(pen, slot) sees it at its pen position; a glyph that fails to load is skipped.
// Returns the pen position after the last glyph, the text's width.
template <class OnGlyph>
int lay_out(FT_Face face, std::string_view utf8, FT_Int32 load, OnGlyph&& on_glyph) {
  int pen = 0;
  FT_UInt previous = 0;
  for (char32_t cp : decode_utf8(utf8)) {
    FT_UInt glyph = FT_Get_Char_Index(face, cp);
    if (previous && glyph && FT_HAS_KERNING(face)) {
      FT_Vector k;
      FT_Get_Kerning(face, previous, glyph, FT_KERNING_DEFAULT, &k);
      pen += int(k.x >> 6);
    }
    previous = glyph;
    if (FT_Load_Glyph(face, glyph, load) != 0) continue;
    on_glyph(pen, face->glyph);
    pen += int(face->glyph->advance.x >> 6);
  }
  return pen;
}

}  // namespace

LabelFont::LabelFont(std::unique_ptr<Face> face) : face_(std::move(face)) {}
LabelFont::LabelFont(LabelFont&&) noexcept = default;
LabelFont& LabelFont::operator=(LabelFont&&) noexcept = default;
LabelFont::~LabelFont() = default;

Result<LabelFont> LabelFont::open(const std::filesystem::path& file, int pixel_height) {
  auto face = std::make_unique<Face>();
  if (FT_Init_FreeType(&face->library) != 0) return Error{"FreeType failed to start"};
  if (FT_New_Face(face->library, file.c_str(), 0, &face->face) != 0)
    return Error{file.string() +
                 ": cannot open the label font (install fonts-dejavu-core, or pass --font FILE)"};
  if (FT_Set_Pixel_Sizes(face->face, 0, FT_UInt(pixel_height)) != 0)
    return Error{file.string() + ": the font has no " + std::to_string(pixel_height) +
                 " pixel size"};
  face->pixel_height = pixel_height;
  return LabelFont(std::move(face));
}

int LabelFont::pixel_height() const { return face_->pixel_height; }

int LabelFont::text_width(std::string_view utf8) const {
  return lay_out(face_->face, utf8, FT_LOAD_DEFAULT, [](int, FT_GlyphSlot) {});
}

void LabelFont::draw(Image& image, int x, int baseline_y, std::string_view utf8,
                     Color color) const {
  lay_out(face_->face, utf8, FT_LOAD_RENDER, [&](int pen, FT_GlyphSlot slot) {
    const FT_Bitmap& bitmap = slot->bitmap;
    for (unsigned row = 0; row < bitmap.rows; ++row)
      for (unsigned column = 0; column < bitmap.width; ++column) {
        int px = x + pen + slot->bitmap_left + int(column),
            py = baseline_y - slot->bitmap_top + int(row);
        if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
        float coverage = bitmap.buffer[row * unsigned(bitmap.pitch) + column] / 255.0f;
        Color& dst = image.at(px, py);
        dst = (1 - coverage) * dst + coverage * color;
      }
  });
}

std::string LabelFont::fit(std::string_view utf8, int max_width) const {
  if (text_width(utf8) <= max_width) return std::string(utf8);
  const std::string ellipsis = "\xE2\x80\xA6";  // U+2026
  // Drop whole code points from the front until the rest fits after the ellipsis.
  for (std::size_t start = 1; start < utf8.size(); ++start) {
    if ((static_cast<unsigned char>(utf8[start]) & 0xC0) == 0x80) continue;
    std::string candidate = ellipsis + std::string(utf8.substr(start));
    if (text_width(candidate) <= max_width) return candidate;
  }
  return ellipsis;
}

}  // namespace phong
