#pragma once
// The GlContext of Mesa's off-screen renderer: OSMesaCreateContextAttribs for a 3.3 core
// profile (Mesa 22 gives 4.5 core on llvmpipe). Needs no display.

#include <memory>

#include "render/gl/gl_context.h"
#include "sim/base/status.h"

namespace loopscope {

// Creates the context and makes it current on the calling thread.
Status create_osmesa_context(std::unique_ptr<GlContext>* out);

}  // namespace loopscope
