#pragma once
// The bundled fonts (assets/fonts/DejaVuSans*.ttf), read with FreeType, and the layout of
// one line of text with them. Chart builders measure text here and rasterizers draw the
// same glyphs at the same positions, so layout never depends on the machine's fonts.
//
// Layout is unhinted (advances and kerning in font units, scaled linearly), as the Cairo
// backend draws with hinting off: measured and drawn widths agree at any DPI.

#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "render/draw/draw_list.h"
#include "sim/base/status.h"

namespace loopscope {

// Glyph indices with their pen positions, in points from the start of the line.
struct GlyphRun {
  std::vector<uint32_t> glyphs;
  std::vector<double> x;
  double width = 0.0;
};

class Font {
 public:
  // Reads and parses a TrueType file. Errors name the file.
  static Status load(const std::string& path, std::shared_ptr<const Font>* out);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Lays out one line of UTF-8 (invalid bytes become U+FFFD) at `size` points.
  // Thread-safe.
  GlyphRun layout(std::string_view utf8, double size) const;
  double text_width(std::string_view utf8, double size) const { return layout(utf8, size).width; }
  // Vertical metrics at `size` points, positive upwards from the baseline.
  double ascent(double size) const { return size * ascender_; }
  double descent(double size) const { return size * descender_; }  // negative
  double cap_height(double size) const { return size * cap_height_; }

  // The file's bytes, for backends that make their own face of it (Cairo, a glyph atlas).
  std::span<const unsigned char> data() const { return {data_.data(), data_.size()}; }
  const std::string& path() const { return path_; }

 private:
  Font() = default;

  std::string path_;
  std::vector<unsigned char> data_;
  struct FreeType;  // the FreeType library and face, behind `mutex_`
  std::unique_ptr<FreeType> ft_;
  mutable std::mutex mutex_;
  std::vector<int32_t> advances_;  // per glyph, font units
  double units_per_em_ = 2048.0;
  double ascender_ = 0.0, descender_ = 0.0, cap_height_ = 0.0;  // per unit of size
  bool has_kerning_ = false;
};

// The two weights a chart uses.
struct FontSet {
  std::shared_ptr<const Font> regular;
  std::shared_ptr<const Font> bold;

  const Font& get(FontWeight weight) const {
    return weight == FontWeight::kBold ? *bold : *regular;
  }
};

// Loads DejaVuSans.ttf and DejaVuSans-Bold.ttf from `font_dir` (the assets' fonts/).
Status load_font_set(const std::string& font_dir, FontSet* out);

// The extent of a text shape once laid out: where its box starts and ends about its
// anchor, unrotated, in points. Builders use it to leave room for labels.
struct TextExtent {
  double left = 0.0, right = 0.0;  // x of the box relative to the anchor
  double top = 0.0, bottom = 0.0;  // y (downwards) relative to the anchor
  double width() const { return right - left; }
  double height() const { return bottom - top; }
};
TextExtent measure_text(const FontSet& fonts, const TextShape& text);

// The baseline origin of `text`'s first glyph relative to its anchor (before rotation).
Point text_origin(const Font& font, const TextShape& text, double width);

}  // namespace loopscope
