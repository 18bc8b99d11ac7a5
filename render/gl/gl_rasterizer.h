#pragma once
// The OpenGL rasterizer of draw lists: the fast path for frame sequences. Draws a
// GlBatch (render/gl/gl_batch.h) with one shader program into a framebuffer object and reads
// the pixels back. Works in any GlContext (OSMesa today, EGL later): it loads every GL
// function through GlContext::proc_address and never names the context's kind.
//
// The same draw list gives the same pixels run to run and whatever LP_NUM_THREADS is
// (docs/rendering.md, "OpenGL"). Text is not drawn here: see render/frames/frame_renderer.h for
// text over GL.
//
// One rasterizer per context, used on the thread the context is current on.

#include <memory>

#include "render/draw/draw_list.h"
#include "render/draw/image.h"
#include "render/gl/gl_batch.h"
#include "render/gl/gl_context.h"
#include "sim/base/status.h"

namespace loopscope {

class GlRasterizer {
 public:
  // Compiles the shaders in `context`. REQUIRES: `context` is current on this thread and
  // outlives the rasterizer.
  static Status create(GlContext& context, std::unique_ptr<GlRasterizer>* out);
  ~GlRasterizer();
  GlRasterizer(const GlRasterizer&) = delete;
  GlRasterizer& operator=(const GlRasterizer&) = delete;

  // The largest image side this context can draw, in pixels.
  int max_side() const;

  // Draws `list`'s shapes at `scale` pixels a point into *out (straight alpha, rows top
  // to bottom), reusing its buffer. Errors: an image larger than max_side(), GL errors.
  Status rasterize(const DrawList& list, double scale, RgbaImage* out);
  // The same for a batch built already.
  Status draw(const GlBatch& batch, RgbaImage* out);

  // A base to draw over (render/frames/frame.h: a frame's roads and nodes): draws `base` as
  // rasterize() does, for the next rasterize_over_base, and with `keep` keeps its pixels
  // in the context for the ones after (replacing the base kept before). Keeping costs a copy
  // of the image: worth it only for a base that more frames share.
  Status draw_base(const DrawList& base, double scale, bool keep);
  // Draws `list`'s shapes over the base just drawn or else over a copy of the kept base,
  // instead of over list's background: the same pixels as rasterizing the base's and list's
  // shapes as one list. Errors: no base of list's size drawn or kept.
  Status rasterize_over_base(const DrawList& list, double scale, RgbaImage* out);

 private:
  GlRasterizer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopscope
