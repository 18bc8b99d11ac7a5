#include "render/gl/gl_context.h"

#include <cstdlib>

#include "render/gl/osmesa_context.h"

namespace loopscope {

Status gl_context_kind_from_environment(GlContextKind* out) {
  const char* value = std::getenv("LOOPSCOPE_GL");
  const std::string kind = value ? value : "";
  if (kind.empty() || kind == "osmesa") {
    *out = GlContextKind::kOsMesa;
  } else if (kind == "none") {
    *out = GlContextKind::kNone;
  } else {
    return Status::InvalidArgument("LOOPSCOPE_GL: unknown GL context '" + kind +
                                   "' (known: osmesa, none)");
  }
  return Status::Ok();
}

Status create_gl_context(GlContextKind kind, std::unique_ptr<GlContext>* out) {
  switch (kind) {
    case GlContextKind::kOsMesa:
      return create_osmesa_context(out);
    case GlContextKind::kNone:
      break;
  }
  return Status::NotFound(
      "OpenGL is not available (LOOPSCOPE_GL=none): use --backend cairo, which needs no GL");
}

}  // namespace loopscope
