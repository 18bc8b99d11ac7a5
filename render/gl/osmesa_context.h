#pragma once
// The GlContext of Mesa's off-screen renderer: OSMesaCreateContextAttribs for a 3.3 core
// profile (Mesa 22 gives 4.5 core on llvmpipe). Needs no display.
//
// OSMesa (and the LLVM it pulls in) is loaded with dlopen on the first context, never
// linked: a process that draws nothing with GL never maps it, and a machine without it
// still renders with Cairo. Only four entry points are taken from it; every GL function
// comes through GlContext::proc_address (docs/rendering.md "OpenGL").

#include <memory>
#include <string>

#include "render/gl/gl_context.h"
#include "sim/base/status.h"

struct osmesa_context;  // Mesa's context (OSMesaContext in GL/osmesa.h)

namespace loopscope {

// The library opened when $LOOPSCOPE_OSMESA_LIBRARY is unset: Mesa's soname.
inline constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";

// $LOOPSCOPE_OSMESA_LIBRARY (a file name dlopen searches for, or a path) if set and not
// empty, else kOsMesaLibrary.
std::string osmesa_library_name();

// The OSMesa entry points loopscope uses, as loaded from the library.
struct OsMesaLibrary {
  using Context = ::osmesa_context*;
  using CreateContextAttribs = Context (*)(const int* attributes, Context share);
  using MakeCurrent = unsigned char (*)(Context, void* buffer, unsigned type, int width,
                                        int height);
  using GetProcAddress = void (*(*)(const char* name))();
  using DestroyContext = void (*)(Context);

  CreateContextAttribs create_context_attribs = nullptr;
  MakeCurrent make_current = nullptr;
  GetProcAddress get_proc_address = nullptr;
  DestroyContext destroy_context = nullptr;
};

// Opens the library `name` (kept open for the life of the process) and looks up the four
// entry points. Errors say OpenGL is not available, what dlopen or dlsym said, and that
// --backend cairo needs no GL.
Status load_osmesa_library(const std::string& name, OsMesaLibrary* out);

// Creates the context and makes it current on the calling thread. The library is loaded
// once a process (osmesa_library_name()); a failed load fails every call alike.
Status create_osmesa_context(std::unique_ptr<GlContext>* out);

}  // namespace loopscope
