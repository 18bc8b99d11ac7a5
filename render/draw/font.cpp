#include "render/draw/font.h"

#include <cstdint>
#include <string>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_ADVANCES_H
#include FT_TRUETYPE_TABLES_H

#include "sim/base/file_io.h"

namespace loopscope {

struct Font::FreeType {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~FreeType() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

Font::~Font() = default;

namespace {

// A font file larger than this is refused before it is read (DejaVu Sans is 0.7 MB).
constexpr int64_t kMaxFontFileBytes = int64_t{64} << 20;

// Decodes one code point at `*i`, advancing it; malformed sequences give U+FFFD.
char32_t next_code_point(std::string_view s, size_t* i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte((*i)++);
  if (b0 < 0x80) return b0;
  int extra = b0 >= 0xF0 && b0 < 0xF8 ? 3 : b0 >= 0xE0 ? 2 : b0 >= 0xC0 ? 1 : -1;
  if (extra < 0) return 0xFFFD;
  char32_t cp = b0 & (0x3F >> extra);
  for (int k = 0; k < extra; ++k) {
    if (*i >= s.size() || (byte(*i) & 0xC0) != 0x80) return 0xFFFD;
    cp = (cp << 6) | (byte((*i)++) & 0x3F);
  }
  return cp;
}

}  // namespace

Status Font::load(const std::string& path, std::shared_ptr<const Font>* out) {
  std::shared_ptr<Font> font(new Font());
  font->path_ = path;
  std::string bytes;
  if (Status s = read_file(path, kMaxFontFileBytes, "the font file", &bytes); !s.ok()) return s;
  if (bytes.empty()) return Status::Corrupt(path + ": the font file is empty");
  font->data_.assign(bytes.begin(), bytes.end());
  font->ft_ = std::make_unique<FreeType>();
  FreeType& ft = *font->ft_;
  if (FT_Init_FreeType(&ft.library) != 0) return Status::IoError(path + ": FreeType did not start");
  if (FT_New_Memory_Face(ft.library, font->data_.data(), static_cast<FT_Long>(font->data_.size()),
                         0, &ft.face) != 0) {
    return Status::Corrupt(path + ": not a font FreeType can read");
  }
  FT_Face face = ft.face;
  if (!FT_IS_SCALABLE(face)) return Status::Corrupt(path + ": not a scalable (outline) font");
  font->units_per_em_ = face->units_per_EM;
  font->ascender_ = face->ascender / font->units_per_em_;
  font->descender_ = face->descender / font->units_per_em_;
  font->has_kerning_ = FT_HAS_KERNING(face);

  std::vector<FT_Fixed> advances(static_cast<size_t>(face->num_glyphs));
  if (FT_Get_Advances(face, 0, static_cast<FT_UInt>(face->num_glyphs), FT_LOAD_NO_SCALE,
                      advances.data()) != 0) {
    return Status::Corrupt(path + ": cannot read the glyph advances");
  }
  font->advances_.assign(advances.begin(), advances.end());

  // Capital height from the OS/2 table; else the height of 'H'.
  const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2));
  if (os2 && os2->version >= 2 && os2->sCapHeight > 0) {
    font->cap_height_ = os2->sCapHeight / font->units_per_em_;
  } else if (FT_Load_Char(face, 'H', FT_LOAD_NO_SCALE) == 0) {
    font->cap_height_ = static_cast<double>(face->glyph->metrics.height) / font->units_per_em_;
  } else {
    font->cap_height_ = 0.7 * font->ascender_;
  }
  *out = std::move(font);
  return Status::Ok();
}

GlyphRun Font::layout(std::string_view utf8, double size) const {
  GlyphRun run;
  const double scale = size / units_per_em_;
  std::lock_guard<std::mutex> lock(mutex_);
  FT_Face face = ft_->face;
  long pen = 0;  // font units
  FT_UInt previous = 0;
  for (size_t i = 0; i < utf8.size();) {
    const FT_UInt glyph = FT_Get_Char_Index(face, next_code_point(utf8, &i));
    if (has_kerning_ && previous != 0 && glyph != 0) {
      FT_Vector kern{0, 0};
      if (FT_Get_Kerning(face, previous, glyph, FT_KERNING_UNSCALED, &kern) == 0) pen += kern.x;
    }
    run.glyphs.push_back(glyph);
    run.x.push_back(static_cast<double>(pen) * scale);
    pen += glyph < advances_.size() ? advances_[glyph] : 0;
    previous = glyph;
  }
  run.width = static_cast<double>(pen) * scale;
  return run;
}

Status load_font_set(const std::string& font_dir, FontSet* out) {
  FontSet set;
  if (Status s = Font::load(font_dir + "/DejaVuSans.ttf", &set.regular); !s.ok()) return s;
  if (Status s = Font::load(font_dir + "/DejaVuSans-Bold.ttf", &set.bold); !s.ok()) return s;
  *out = std::move(set);
  return Status::Ok();
}

Point text_origin(const Font& font, const TextShape& text, double width) {
  Point p;
  switch (text.halign) {
    case HAlign::kLeft:
      p.x = 0.0;
      break;
    case HAlign::kCenter:
      p.x = -0.5 * width;
      break;
    case HAlign::kRight:
      p.x = -width;
      break;
  }
  switch (text.valign) {
    case VAlign::kTop:
      p.y = font.cap_height(text.size);
      break;
    case VAlign::kMiddle:
      p.y = 0.5 * font.cap_height(text.size);
      break;
    case VAlign::kBaseline:
      p.y = 0.0;
      break;
    case VAlign::kBottom:
      p.y = font.descent(text.size);
      break;
  }
  return p;
}

TextExtent measure_text(const FontSet& fonts, const TextShape& text) {
  const Font& font = fonts.get(text.weight);
  const double width = font.text_width(text.text, text.size);
  const Point origin = text_origin(font, text, width);
  TextExtent e;
  e.left = origin.x;
  e.right = origin.x + width;
  e.top = origin.y - font.ascent(text.size);
  e.bottom = origin.y - font.descent(text.size);
  return e;
}

}  // namespace loopscope
