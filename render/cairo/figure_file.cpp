#include "render/cairo/figure_file.h"

#include <algorithm>
#include <cctype>

namespace loopscope {

Status figure_format_for_path(const std::string& path, FigureFormat* out) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  std::string ext;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) {
    ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  }
  if (ext == "png") {
    *out = FigureFormat::kPng;
  } else if (ext == "svg") {
    *out = FigureFormat::kSvg;
  } else if (ext == "pdf") {
    *out = FigureFormat::kPdf;
  } else {
    return Status::InvalidArgument(path + ": unknown figure format '" + ext +
                                   "' (the file name must end in .png, .svg or .pdf)");
  }
  return Status::Ok();
}

Status write_figure_file(CairoCanvas& canvas, const DrawList& list, const std::string& path,
                         const FigureFileOptions& options) {
  FigureFormat format;
  if (Status s = figure_format_for_path(path, &format); !s.ok()) return s;
  switch (format) {
    case FigureFormat::kSvg:
      return canvas.write_svg(list, path);
    case FigureFormat::kPdf:
      return canvas.write_pdf(list, path);
    case FigureFormat::kPng:
      break;
  }
  const double scale =
      options.width_px > 0 ? options.width_px / list.width : scale_for_dpi(options.dpi);
  if (!(scale > 0.0) || list.width * scale > 30000.0 || list.height * scale > 30000.0) {
    return Status::InvalidArgument(path + ": the image would be too large or empty (check --dpi)");
  }
  canvas.rasterize(list, scale);
  return canvas.write_png(path);
}

}  // namespace loopscope
