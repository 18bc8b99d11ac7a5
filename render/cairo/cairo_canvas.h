#pragma once
// The Cairo rasterizer of draw lists: to an image in memory (then PNG), to SVG and to PDF.
// Text is drawn with the bundled fonts (never the system's), unhinted and grey-antialiased,
// so the same draw list gives the same pixels on every machine with the same Cairo.
//
// A canvas keeps its image and its Cairo font faces between calls: make one and reuse it
// for many figures or frames (glyphs are rasterized once). One canvas per thread.

#include <memory>
#include <string>

#include "render/draw/draw_list.h"
#include "render/draw/font.h"
#include "render/draw/image.h"
#include "render/png/png_io.h"
#include "sim/base/status.h"

namespace loopscope {

// Pixels a point at `dpi` dots an inch.
constexpr double scale_for_dpi(double dpi) { return dpi / 72.0; }

class CairoCanvas {
 public:
  explicit CairoCanvas(FontSet fonts);
  ~CairoCanvas();
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  // Draws `list` on an image of round(list.width * scale) x round(list.height * scale)
  // pixels, `scale` pixels a point. The image stays until the next call.
  // REQUIRES: scale > 0 and a page of at least one pixel.
  void rasterize(const DrawList& list, double scale);

  // The last rasterized image.
  Argb32View pixels() const;
  RgbaImage rgba() const { return rgba_from_argb32(pixels()); }
  Status write_png(const std::string& path) const { return loopscope::write_png(pixels(), path); }

  // Vector pages of list.width x list.height points, written atomically. Errors name `path`.
  Status write_svg(const DrawList& list, const std::string& path);
  Status write_pdf(const DrawList& list, const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopscope
