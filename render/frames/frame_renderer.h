#pragma once
// Frame layers (render/frames/frame.h) to pixels, with either backend:
//  - GL: the shapes in an OpenGL context (render/gl/gl_rasterizer.h), then the text drawn by
//    Cairo on a transparent layer and composited over them (render/frames/composite.h);
//  - Cairo: shapes and text on one Cairo image.
// Both use the bundled fonts through FreeType, so text is the same on every machine.
//
// A renderer owns its GL context or Cairo canvas: make one per thread, on that thread
// (GL contexts are current on one thread), and reuse it for every frame.

#include <memory>
#include <string>

#include "render/draw/image.h"
#include "render/frames/frame.h"
#include "render/gl/gl_context.h"
#include "sim/base/status.h"

namespace loopscope {

enum class FrameBackend { kGl, kCairo };
const char* frame_backend_name(FrameBackend backend);  // "gl", "cairo"
bool parse_frame_backend(const std::string& text, FrameBackend* out);

class FrameRenderer {
 public:
  // GL makes a context of `gl_kind` on the calling thread; errors say when there is no GL.
  static Status create(FrameBackend backend, const FontSet& fonts, GlContextKind gl_kind,
                       std::unique_ptr<FrameRenderer>* out);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  FrameBackend backend() const;
  // The largest frame side this renderer draws, in pixels.
  int max_side() const;
  // Draws `layers` into *out (reusing its buffer). Errors: a frame too large, GL errors.
  // GL draws a frame's base once and keeps its pixels for the frames that share it
  // (render/frames/frame.h); the pixels are the same as drawing frame_shapes(layers).
  Status render(const FrameLayers& layers, RgbaImage* out);

 private:
  FrameRenderer();
  Status draw_gl_shapes(const FrameLayers& layers, RgbaImage* out);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopscope
