#pragma once
// Writing a draw list to a file whose format its name gives: .png (raster, at a DPI or a
// pixel width), .svg or .pdf (vector, the page size in points). Always atomic.

#include <string>

#include "render/cairo/cairo_canvas.h"
#include "render/draw/draw_list.h"
#include "sim/base/status.h"

namespace loopscope {

enum class FigureFormat { kPng, kSvg, kPdf };

// By the extension, case-insensitive. Errors name the path and the formats known.
Status figure_format_for_path(const std::string& path, FigureFormat* out);

struct FigureFileOptions {
  double dpi = 200.0;  // PNG: pixels an inch of the page
  int width_px = 0;    // PNG: > 0 gives this width instead (height in proportion)
};

Status write_figure_file(CairoCanvas& canvas, const DrawList& list, const std::string& path,
                         const FigureFileOptions& options = FigureFileOptions());

}  // namespace loopscope
