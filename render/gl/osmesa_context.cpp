#include "render/gl/osmesa_context.h"

#include <GL/osmesa.h>

#include <array>
#include <string>

namespace loopscope {

namespace {

class OsMesaContext final : public GlContext {
 public:
  explicit OsMesaContext(OSMesaContext context) : context_(context) {}
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  Status make_current() override {
    // OSMesa insists on a colour buffer of its own; drawing goes to framebuffer objects,
    // so a few pixels do.
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
      return Status::Error("OpenGL: OSMesaMakeCurrent failed");
    }
    return Status::Ok();
  }

  GlProc proc_address(const char* name) const override {
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
  }

  std::string description() const override {
    using GetString = const GLubyte* (*)(GLenum);
    const auto get_string = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
    if (!get_string) return "OSMesa";
    const auto text = [&](GLenum e) {
      const GLubyte* s = get_string(e);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return "OSMesa: " + text(GL_VERSION) + ", " + text(GL_RENDERER);
  }

 private:
  static constexpr int kSide = 4;
  OSMesaContext context_;
  std::array<unsigned char, kSide * kSide * 4> buffer_{};
};

}  // namespace

Status create_osmesa_context(std::unique_ptr<GlContext>* out) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) {
    return Status::Error(
        "OpenGL is not available: OSMesa could not create a 3.3 core context "
        "(use --backend cairo, which needs no GL)");
  }
  auto result = std::make_unique<OsMesaContext>(context);
  if (Status s = result->make_current(); !s.ok()) return s;
  *out = std::move(result);
  return Status::Ok();
}

}  // namespace loopscope
