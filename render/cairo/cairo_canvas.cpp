#include "render/cairo/cairo_canvas.h"

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <cassert>
#include <cmath>
#include <numbers>
#include <string_view>
#include <vector>

#include "sim/base/file_io.h"

namespace loopscope {

namespace {

// A FreeType face of our own for Cairo, apart from the one Font measures with, so the two
// never share FreeType state. Cairo may keep a font face in its caches after the canvas is
// gone; the face then owns this and frees it through its user data.
struct CairoFaceOwner {
  std::shared_ptr<const Font> font;  // keeps the file's bytes alive
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~CairoFaceOwner() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

const cairo_user_data_key_t kFaceOwnerKey{};

cairo_font_face_t* make_cairo_face(const std::shared_ptr<const Font>& font) {
  auto owner = std::make_unique<CairoFaceOwner>();
  owner->font = font;
  const auto data = font->data();
  const bool ok = FT_Init_FreeType(&owner->library) == 0 &&
                  FT_New_Memory_Face(owner->library, data.data(), static_cast<FT_Long>(data.size()),
                                     0, &owner->face) == 0;
  assert(ok && "a font that loaded once loads again");
  if (!ok) return nullptr;
  cairo_font_face_t* face = cairo_ft_font_face_create_for_ft_face(owner->face, FT_LOAD_NO_HINTING);
  cairo_font_face_set_user_data(face, &kFaceOwnerKey, owner.release(),
                                [](void* p) { delete static_cast<CairoFaceOwner*>(p); });
  return face;
}

void set_color(cairo_t* cr, Color c) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

}  // namespace

struct CairoCanvas::Impl {
  FontSet fonts;
  cairo_font_face_t* regular_face = nullptr;
  cairo_font_face_t* bold_face = nullptr;
  cairo_font_options_t* font_options = nullptr;
  cairo_surface_t* image = nullptr;

  // Per drawing: device pixels a point, and whether to snap (raster targets only).
  double scale = 1.0;
  bool raster = false;

  ~Impl() {
    if (image) cairo_surface_destroy(image);
    if (font_options) cairo_font_options_destroy(font_options);
    if (regular_face) cairo_font_face_destroy(regular_face);
    if (bold_face) cairo_font_face_destroy(bold_face);
  }

  void draw(cairo_t* cr, const DrawList& list);
  void stroke_current(cairo_t* cr, const Stroke& s, double width_units);
  void draw_path(cairo_t* cr, const PathShape& p);
  void draw_trail(cairo_t* cr, const TrailShape& t);
  void draw_rect(cairo_t* cr, const RectShape& r);
  void draw_circle(cairo_t* cr, const CircleShape& c);
  void draw_text(cairo_t* cr, const TextShape& t);
  // Snapping: a device coordinate on the pixel grid for a line `width_px` wide (centres of
  // pixels for odd widths, pixel edges for even ones), or a pixel edge for fills.
  double snap_px(double user, double width_px) const;
};

double CairoCanvas::Impl::snap_px(double user, double width_px) const {
  const double device = user * scale;
  const long w = std::lround(width_px);
  return (w % 2 == 1) ? std::floor(device) + 0.5 : std::round(device);
}

void CairoCanvas::Impl::stroke_current(cairo_t* cr, const Stroke& s, double width_units) {
  set_color(cr, s.color);
  cairo_set_line_width(cr, width_units);
  cairo_set_line_cap(cr, s.round_caps ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, s.round_caps ? CAIRO_LINE_JOIN_ROUND : CAIRO_LINE_JOIN_MITER);
  cairo_set_dash(cr, s.dash.empty() ? nullptr : s.dash.data(), static_cast<int>(s.dash.size()),
                 0.0);
  cairo_stroke(cr);
}

void CairoCanvas::Impl::draw_path(cairo_t* cr, const PathShape& p) {
  if (p.points.empty()) return;
  const bool snap = raster && p.snap;
  // Snapped paths are drawn in device pixels with a whole-pixel line width.
  const double width_px = std::max(1.0, std::round(p.stroke.width * scale));
  if (snap) {
    cairo_save(cr);
    cairo_identity_matrix(cr);
  }
  const auto place = [&](Point q) {
    return snap ? Point{snap_px(q.x, width_px), snap_px(q.y, width_px)} : q;
  };
  const auto trace = [&] {
    cairo_new_path(cr);
    for (size_t i = 0; i < p.points.size(); ++i) {
      const Point q = place(p.points[i]);
      if (i == 0) {
        cairo_move_to(cr, q.x, q.y);
      } else {
        cairo_line_to(cr, q.x, q.y);
      }
    }
    if (p.closed) cairo_close_path(cr);
  };
  if (p.closed && p.fill.visible()) {
    trace();
    set_color(cr, p.fill);
    cairo_fill(cr);
  }
  if (p.stroke.color.visible() && p.stroke.width > 0.0) {
    trace();
    Stroke s = p.stroke;
    if (snap) {
      for (double& d : s.dash) d *= scale;
    }
    stroke_current(cr, s, snap ? width_px : p.stroke.width);
  }
  if (snap) cairo_restore(cr);
}

void CairoCanvas::Impl::draw_rect(cairo_t* cr, const RectShape& r) {
  const bool snap = raster && r.snap;
  if (snap) {
    cairo_save(cr);
    cairo_identity_matrix(cr);
  }
  if (r.fill.visible()) {
    cairo_new_path(cr);
    if (snap) {
      const double x0 = std::round(r.rect.x * scale), y0 = std::round(r.rect.y * scale);
      const double x1 = std::round(r.rect.right() * scale);
      const double y1 = std::round(r.rect.bottom() * scale);
      cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
    } else {
      cairo_rectangle(cr, r.rect.x, r.rect.y, r.rect.width, r.rect.height);
    }
    set_color(cr, r.fill);
    cairo_fill(cr);
  }
  if (r.stroke.color.visible() && r.stroke.width > 0.0) {
    cairo_new_path(cr);
    if (snap) {
      const double w = std::max(1.0, std::round(r.stroke.width * scale));
      const double x0 = snap_px(r.rect.x, w), y0 = snap_px(r.rect.y, w);
      const double x1 = snap_px(r.rect.right(), w), y1 = snap_px(r.rect.bottom(), w);
      cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
      Stroke s = r.stroke;
      for (double& d : s.dash) d *= scale;
      stroke_current(cr, s, w);
    } else {
      cairo_rectangle(cr, r.rect.x, r.rect.y, r.rect.width, r.rect.height);
      stroke_current(cr, r.stroke, r.stroke.width);
    }
  }
  if (snap) cairo_restore(cr);
}

void CairoCanvas::Impl::draw_circle(cairo_t* cr, const CircleShape& c) {
  if (c.fill.visible()) {
    cairo_new_path(cr);
    cairo_arc(cr, c.center.x, c.center.y, c.radius, 0.0, 2.0 * std::numbers::pi);
    set_color(cr, c.fill);
    cairo_fill(cr);
  }
  if (c.stroke.color.visible() && c.stroke.width > 0.0) {
    cairo_new_path(cr);
    cairo_arc(cr, c.center.x, c.center.y, c.radius, 0.0, 2.0 * std::numbers::pi);
    stroke_current(cr, c.stroke, c.stroke.width);
  }
}

void CairoCanvas::Impl::draw_text(cairo_t* cr, const TextShape& t) {
  if (t.text.empty() || !t.color.visible()) return;
  const Font& font = fonts.get(t.weight);
  const GlyphRun run = font.layout(t.text, t.size);
  const Point origin = text_origin(font, t, run.width);
  std::vector<cairo_glyph_t> glyphs(run.glyphs.size());
  for (size_t i = 0; i < glyphs.size(); ++i) {
    glyphs[i] = cairo_glyph_t{run.glyphs[i], origin.x + run.x[i], origin.y};
  }
  cairo_save(cr);
  cairo_translate(cr, t.position.x, t.position.y);
  // y grows downwards, so a counter-clockwise turn on the page is a negative Cairo angle.
  if (t.rotation_deg != 0.0) cairo_rotate(cr, -t.rotation_deg * std::numbers::pi / 180.0);
  cairo_set_font_face(cr, t.weight == FontWeight::kBold ? bold_face : regular_face);
  cairo_set_font_size(cr, t.size);
  set_color(cr, t.color);
  cairo_show_glyphs(cr, glyphs.data(), static_cast<int>(glyphs.size()));
  cairo_restore(cr);
}

void CairoCanvas::Impl::draw_trail(cairo_t* cr, const TrailShape& t) {
  // Each piece exactly as the round-capped line it stands for.
  PathShape piece;
  piece.points.resize(2);
  piece.stroke = solid_stroke(kNoColor, t.width, true);
  for (size_t k = 0; k + 1 < t.points.size() && k < t.colors.size(); ++k) {
    piece.points[0] = t.points[k];
    piece.points[1] = t.points[k + 1];
    piece.stroke.color = t.colors[k];
    draw_path(cr, piece);
  }
}

void CairoCanvas::Impl::draw(cairo_t* cr, const DrawList& list) {
  cairo_scale(cr, scale, scale);
  cairo_set_font_options(cr, font_options);
  if (list.background.visible()) {
    set_color(cr, list.background);
    cairo_paint(cr);
  }
  int clip_depth = 0;
  for (const DrawCommand& command : list.commands) {
    if (const auto* p = std::get_if<PathShape>(&command)) {
      draw_path(cr, *p);
    } else if (const auto* trail = std::get_if<TrailShape>(&command)) {
      draw_trail(cr, *trail);
    } else if (const auto* r = std::get_if<RectShape>(&command)) {
      draw_rect(cr, *r);
    } else if (const auto* c = std::get_if<CircleShape>(&command)) {
      draw_circle(cr, *c);
    } else if (const auto* t = std::get_if<TextShape>(&command)) {
      draw_text(cr, *t);
    } else if (const auto* clip = std::get_if<PushClip>(&command)) {
      cairo_save(cr);
      cairo_new_path(cr);
      cairo_rectangle(cr, clip->rect.x, clip->rect.y, clip->rect.width, clip->rect.height);
      cairo_clip(cr);
      ++clip_depth;
    } else if (std::holds_alternative<PopClip>(command)) {
      assert(clip_depth > 0 && "PopClip without its PushClip");
      if (clip_depth > 0) {
        cairo_restore(cr);
        --clip_depth;
      }
    }
  }
  while (clip_depth-- > 0) cairo_restore(cr);  // a list that forgot its PopClip
}

CairoCanvas::CairoCanvas(FontSet fonts) : impl_(std::make_unique<Impl>()) {
  assert(fonts.regular && fonts.bold && "a canvas needs both font weights");
  impl_->fonts = std::move(fonts);
  impl_->regular_face = make_cairo_face(impl_->fonts.regular);
  impl_->bold_face = make_cairo_face(impl_->fonts.bold);
  impl_->font_options = cairo_font_options_create();
  cairo_font_options_set_antialias(impl_->font_options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(impl_->font_options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(impl_->font_options, CAIRO_HINT_METRICS_OFF);
}

CairoCanvas::~CairoCanvas() = default;

void CairoCanvas::rasterize(const DrawList& list, double scale) {
  assert(scale > 0.0 && "pixels a point must be positive");
  const int width = std::max(1, static_cast<int>(std::lround(list.width * scale)));
  const int height = std::max(1, static_cast<int>(std::lround(list.height * scale)));
  Impl& d = *impl_;
  if (!d.image || cairo_image_surface_get_width(d.image) != width ||
      cairo_image_surface_get_height(d.image) != height) {
    if (d.image) cairo_surface_destroy(d.image);
    d.image = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  }
  cairo_t* cr = cairo_create(d.image);
  cairo_set_operator(cr, CAIRO_OPERATOR_CLEAR);
  cairo_paint(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
  d.scale = scale;
  d.raster = true;
  d.draw(cr, list);
  cairo_destroy(cr);
  cairo_surface_flush(d.image);
}

Argb32View CairoCanvas::pixels() const {
  const Impl& d = *impl_;
  if (!d.image) return {};
  return Argb32View{cairo_image_surface_get_data(d.image), cairo_image_surface_get_width(d.image),
                    cairo_image_surface_get_height(d.image),
                    cairo_image_surface_get_stride(d.image)};
}

namespace {

// Cairo writes SVG and PDF through this, to a file we own: its own file output does not
// report every failed write (a PDF cut short by a full disk came back as success), and its
// status carries no errno. The file keeps the first failed write and reports it at commit.
cairo_status_t write_vector_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<AtomicFile*>(closure)->write(
      std::string_view(reinterpret_cast<const char*>(data), length));
  return CAIRO_STATUS_SUCCESS;
}

// Finishes the surface, then puts the file in place, or removes it on Cairo's error.
Status finish_vector(cairo_surface_t* surface, AtomicFile* file) {
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    file->discard();
    return Status::IoError("cannot write " + file->path() + ": " + cairo_status_to_string(status));
  }
  return file->commit();
}

}  // namespace

Status CairoCanvas::write_svg(const DrawList& list, const std::string& path) {
  AtomicFile file(path);
  if (Status s = file.open(); !s.ok()) return s;
  cairo_surface_t* surface =
      cairo_svg_surface_create_for_stream(write_vector_bytes, &file, list.width, list.height);
  cairo_svg_surface_restrict_to_version(surface, CAIRO_SVG_VERSION_1_1);
  cairo_t* cr = cairo_create(surface);
  impl_->scale = 1.0;
  impl_->raster = false;
  impl_->draw(cr, list);
  cairo_destroy(cr);
  return finish_vector(surface, &file);
}

Status CairoCanvas::write_pdf(const DrawList& list, const std::string& path) {
  AtomicFile file(path);
  if (Status s = file.open(); !s.ok()) return s;
  cairo_surface_t* surface =
      cairo_pdf_surface_create_for_stream(write_vector_bytes, &file, list.width, list.height);
  // Cairo stamps the current time as /CreationDate; an empty one is left out, so the same
  // draw list gives the same bytes.
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "");
  cairo_t* cr = cairo_create(surface);
  impl_->scale = 1.0;
  impl_->raster = false;
  impl_->draw(cr, list);
  cairo_destroy(cr);
  return finish_vector(surface, &file);
}

}  // namespace loopscope
