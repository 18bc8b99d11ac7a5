#pragma once
// An OpenGL 3.3 core context for drawing off screen, behind a small interface so the
// drawing code (render/gl/gl_rasterizer.h) never sees how the context was made. OSMesa is
// the one implementation today; Mesa 25.1 and newer no longer ship it, so an EGL context
// (surfaceless Mesa, or a GPU) is meant to be added as one more implementation of this
// interface and one more case of GlContextKind, with no change to the drawing code.
//
// A context is current on one thread at a time: make one per thread and keep it (creating
// one takes about 0.1 s on llvmpipe).

#include <memory>
#include <string>

#include "sim/base/status.h"

namespace loopscope {

// A GL entry point, as the loader hands it out; callers cast it to its PFNGL...PROC type.
using GlProc = void (*)();

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on the calling thread. Drawing renders into framebuffer
  // objects, so the context needs no window or default framebuffer of a useful size.
  virtual Status make_current() = 0;
  // The address of a GL function by name (nullptr if unknown). REQUIRES: current.
  virtual GlProc proc_address(const char* name) const = 0;
  // "OSMesa: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string description() const = 0;
};

enum class GlContextKind {
  kOsMesa,  // Mesa's off-screen renderer (llvmpipe): no display, no GPU
  kNone,    // no GL at all: what a machine without one sees (LOOPSCOPE_GL=none)
};

// The kind named by $LOOPSCOPE_GL ("osmesa", "none"); OSMesa when unset. Errors name the
// variable and the values it takes.
Status gl_context_kind_from_environment(GlContextKind* out);

// Creates a context of `kind` and makes it current on the calling thread. Errors say that
// no GL is available and that the Cairo backend works without one.
Status create_gl_context(GlContextKind kind, std::unique_ptr<GlContext>* out);

}  // namespace loopscope
