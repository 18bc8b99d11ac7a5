#include "render/gl/osmesa_context.h"

#include <dlfcn.h>

#include <GL/osmesa.h>

#include <array>
#include <cstdlib>
#include <string>
#include <type_traits>

namespace loopscope {

// The entry points' types must be those of the header the library was built with.
static_assert(std::is_same_v<OsMesaLibrary::Context, OSMesaContext>);
static_assert(
    std::is_same_v<OsMesaLibrary::CreateContextAttribs, decltype(&OSMesaCreateContextAttribs)>);
static_assert(std::is_same_v<OsMesaLibrary::MakeCurrent, decltype(&OSMesaMakeCurrent)>);
static_assert(std::is_same_v<OsMesaLibrary::GetProcAddress, decltype(&OSMesaGetProcAddress)>);
static_assert(std::is_same_v<OsMesaLibrary::DestroyContext, decltype(&OSMesaDestroyContext)>);

namespace {

constexpr const char* kUseCairo = "use --backend cairo, which needs no GL";

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(const OsMesaLibrary& library, OSMesaContext context)
      : library_(library), context_(context) {}
  ~OsMesaContext() override { library_.destroy_context(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  Status make_current() override {
    // OSMesa insists on a colour buffer of its own; drawing goes to framebuffer objects,
    // so a few pixels do.
    if (!library_.make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
      return Status::IoError("OpenGL: OSMesaMakeCurrent failed");
    }
    return Status::Ok();
  }

  GlProc proc_address(const char* name) const override {
    return reinterpret_cast<GlProc>(library_.get_proc_address(name));
  }

  std::string description() const override {
    using GetString = const GLubyte* (*)(GLenum);
    const auto get_string = reinterpret_cast<GetString>(library_.get_proc_address("glGetString"));
    if (!get_string) return "OSMesa";
    const auto text = [&](GLenum e) {
      const GLubyte* s = get_string(e);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return "OSMesa: " + text(GL_VERSION) + ", " + text(GL_RENDERER);
  }

 private:
  static constexpr int kSide = 4;
  const OsMesaLibrary& library_;
  OSMesaContext context_;
  std::array<unsigned char, kSide * kSide * 4> buffer_{};
};

// The process's one load of the library, and its outcome.
struct LoadedOsMesa {
  Status status;
  OsMesaLibrary library;
};

const LoadedOsMesa& loaded_osmesa() {
  static const LoadedOsMesa loaded = [] {
    LoadedOsMesa l;
    l.status = load_osmesa_library(osmesa_library_name(), &l.library);
    return l;
  }();
  return loaded;
}

}  // namespace

std::string osmesa_library_name() {
  const char* name = std::getenv("LOOPSCOPE_OSMESA_LIBRARY");
  return name && *name ? name : kOsMesaLibrary;
}

Status load_osmesa_library(const std::string& name, OsMesaLibrary* out) {
  // Never closed: Mesa keeps per-thread state and JIT code that must outlive any context.
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    return Status::NotFound("OpenGL is not available: cannot load OSMesa (" +
                            std::string(why ? why : name) + "): " + kUseCairo);
  }
  OsMesaLibrary library;
  const char* missing = nullptr;  // the first entry point not found
  const auto find = [&](const char* symbol, auto* entry) {
    *entry = reinterpret_cast<std::remove_pointer_t<decltype(entry)>>(dlsym(handle, symbol));
    if (!*entry && !missing) missing = symbol;
  };
  find("OSMesaCreateContextAttribs", &library.create_context_attribs);
  find("OSMesaMakeCurrent", &library.make_current);
  find("OSMesaGetProcAddress", &library.get_proc_address);
  find("OSMesaDestroyContext", &library.destroy_context);
  if (missing) {
    return Status::NotFound("OpenGL is not available: " + name + " has no " + missing +
                            " (not OSMesa?): " + kUseCairo);
  }
  *out = library;
  return Status::Ok();
}

Status create_osmesa_context(std::unique_ptr<GlContext>* out) {
  const LoadedOsMesa& osmesa = loaded_osmesa();
  if (!osmesa.status.ok()) return osmesa.status;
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
  OSMesaContext context = osmesa.library.create_context_attribs(attributes, nullptr);
  if (!context) {
    return Status::NotFound(
        "OpenGL is not available: OSMesa could not create a 3.3 core context "
        "(use --backend cairo, which needs no GL)");
  }
  auto result = std::make_unique<OsMesaContext>(osmesa.library, context);
  if (Status s = result->make_current(); !s.ok()) return s;
  *out = std::move(result);
  return Status::Ok();
}

}  // namespace loopscope
