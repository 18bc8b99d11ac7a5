#include "render/frames/frame_renderer.h"

#include <cmath>

#include "render/cairo/cairo_canvas.h"
#include "render/frames/composite.h"
#include "render/gl/gl_rasterizer.h"

namespace loopscope {

namespace {
// Cairo's image surfaces stop at 32767 pixels a side.
constexpr int kCairoMaxSide = 32767;
}  // namespace

const char* frame_backend_name(FrameBackend backend) {
  return backend == FrameBackend::kGl ? "gl" : "cairo";
}

bool parse_frame_backend(const std::string& text, FrameBackend* out) {
  if (text == "gl") {
    *out = FrameBackend::kGl;
  } else if (text == "cairo") {
    *out = FrameBackend::kCairo;
  } else {
    return false;
  }
  return true;
}

struct FrameRenderer::Impl {
  FrameBackend backend = FrameBackend::kCairo;
  std::unique_ptr<GlContext> context;        // GL only
  std::unique_ptr<GlRasterizer> rasterizer;  // GL only, before the context goes
  std::unique_ptr<CairoCanvas> canvas;       // the text layer (GL) or everything (Cairo)
  DrawList combined;                         // Cairo: shapes then text
  // GL: the base the rasterizer keeps, and the last frame's (held, so no other base takes
  // their addresses).
  std::shared_ptr<const DrawList> kept_base, last_base;

  ~Impl() {
    // The rasterizer frees its GL objects in its context: make it current here, whatever
    // thread this is (the worker that made it may be gone).
    if (rasterizer && context && context->make_current().ok()) rasterizer.reset();
  }
};

FrameRenderer::FrameRenderer() : impl_(std::make_unique<Impl>()) {}
FrameRenderer::~FrameRenderer() = default;

Status FrameRenderer::create(FrameBackend backend, const FontSet& fonts, GlContextKind gl_kind,
                             std::unique_ptr<FrameRenderer>* out) {
  std::unique_ptr<FrameRenderer> r(new FrameRenderer());
  Impl& d = *r->impl_;
  d.backend = backend;
  if (backend == FrameBackend::kGl) {
    if (Status s = create_gl_context(gl_kind, &d.context); !s.ok()) return s;
    if (Status s = GlRasterizer::create(*d.context, &d.rasterizer); !s.ok()) return s;
  }
  d.canvas = std::make_unique<CairoCanvas>(fonts);
  *out = std::move(r);
  return Status::Ok();
}

Status FrameRenderer::draw_gl_shapes(const FrameLayers& layers, RgbaImage* out) {
  Impl& d = *impl_;
  if (!layers.base) return d.rasterizer->rasterize(layers.shapes, 1.0, out);
  if (layers.base != d.kept_base) {
    // A new network, camera or obstacle state: draw the base. Keep it once a second frame
    // shares it (a camera following a vehicle makes a new base every frame: no copies then).
    const bool keep = layers.base == d.last_base;
    if (keep) d.kept_base.reset();
    if (Status s = d.rasterizer->draw_base(*layers.base, 1.0, keep); !s.ok()) return s;
    if (keep) d.kept_base = layers.base;
  }
  d.last_base = layers.base;
  return d.rasterizer->rasterize_over_base(layers.shapes, 1.0, out);
}

FrameBackend FrameRenderer::backend() const { return impl_->backend; }

int FrameRenderer::max_side() const {
  return impl_->rasterizer ? std::min(impl_->rasterizer->max_side(), kCairoMaxSide) : kCairoMaxSide;
}

Status FrameRenderer::render(const FrameLayers& layers, RgbaImage* out) {
  Impl& d = *impl_;
  const long width = std::lround(layers.shapes.width), height = std::lround(layers.shapes.height);
  if (width > max_side() || height > max_side()) {
    return Status::InvalidArgument("a " + std::to_string(width) + "x" + std::to_string(height) +
                                   " frame is too large for the " + frame_backend_name(d.backend) +
                                   " backend (at most " + std::to_string(max_side()) +
                                   " pixels a side)");
  }
  if (d.backend == FrameBackend::kCairo) {
    frame_shapes(layers, &d.combined);
    d.combined.commands.insert(d.combined.commands.end(), layers.text.commands.begin(),
                               layers.text.commands.end());
    d.canvas->rasterize(d.combined, 1.0);
    copy_argb32(d.canvas->pixels(), out);
    return Status::Ok();
  }
  if (Status s = draw_gl_shapes(layers, out); !s.ok()) return s;
  if (!layers.text.commands.empty()) {
    d.canvas->rasterize(layers.text, 1.0);
    composite_over(d.canvas->pixels(), out);
  }
  return Status::Ok();
}

}  // namespace loopscope
