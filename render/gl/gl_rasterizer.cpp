#include "render/gl/gl_rasterizer.h"

#include <GL/glcorearb.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <string>

namespace loopscope {

namespace {

// The GL functions the rasterizer uses, loaded by name from the context.
#define LOOPSCOPE_GL_FUNCTIONS(X)                              \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                         \
  X(PFNGLGETERRORPROC, GetError)                               \
  X(PFNGLCREATESHADERPROC, CreateShader)                       \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                       \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                     \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                         \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)               \
  X(PFNGLDELETESHADERPROC, DeleteShader)                       \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                     \
  X(PFNGLATTACHSHADERPROC, AttachShader)                       \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                         \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                       \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)             \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                     \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                           \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)           \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                             \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                 \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                 \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)           \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                           \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                           \
  X(PFNGLBUFFERDATAPROC, BufferData)                           \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                     \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                     \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)         \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                 \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                 \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)   \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)           \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)               \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)               \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)         \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)         \
  X(PFNGLVIEWPORTPROC, Viewport)                               \
  X(PFNGLCLEARCOLORPROC, ClearColor)                           \
  X(PFNGLCLEARPROC, Clear)                                     \
  X(PFNGLENABLEPROC, Enable)                                   \
  X(PFNGLDISABLEPROC, Disable)                                 \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                             \
  X(PFNGLSCISSORPROC, Scissor)                                 \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                           \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                         \
  X(PFNGLCOPYIMAGESUBDATAPROC, CopyImageSubData)               \
  X(PFNGLREADPIXELSPROC, ReadPixels)

struct GlApi {
#define LOOPSCOPE_GL_DECLARE(type, name) type name = nullptr;
  LOOPSCOPE_GL_FUNCTIONS(LOOPSCOPE_GL_DECLARE)
#undef LOOPSCOPE_GL_DECLARE

  Status load(const GlContext& context) {
#define LOOPSCOPE_GL_LOAD(type, name)                              \
  name = reinterpret_cast<type>(context.proc_address("gl" #name)); \
  if (!name) return Status::IoError("OpenGL: the context has no gl" #name);
    LOOPSCOPE_GL_FUNCTIONS(LOOPSCOPE_GL_LOAD)
#undef LOOPSCOPE_GL_LOAD
    return Status::Ok();
  }
};

// Positions are device pixels with y downwards. The projection maps y = 0 to the bottom of
// the framebuffer, so glReadPixels (which reads bottom-up) returns rows top to bottom: the
// image comes out the right way up with no flip.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 pos;
layout(location = 1) in vec2 local;
layout(location = 2) in vec2 ab;
layout(location = 3) in vec3 dash;
layout(location = 4) in float kind;
layout(location = 5) in vec4 color;
uniform vec2 viewport;
out vec2 v_local;
flat out vec3 v_shape;
flat out vec3 v_dash;
flat out vec4 v_color;
out vec4 v_smooth_color;  // a strip's, interpolated along it
out float v_edge2;        // a feathered triangle's distance to its third edge
void main() {
  gl_Position = vec4(2.0 * pos.x / viewport.x - 1.0, 2.0 * pos.y / viewport.y - 1.0, 0.0, 1.0);
  v_local = local;
  v_shape = vec3(ab, kind);
  v_dash = dash;
  v_color = vec4(color.rgb * color.a, color.a);  // premultiplied
  v_smooth_color = v_color;
  v_edge2 = dash.x;
}
)";

// Coverage is the box filter of the shape: the length of [lo, hi] inside the pixel's
// one-pixel window about c, across (and along, for butt caps) the stroke. The pixel's
// position in the shape's frame comes interpolated (v_local), so this is all per pixel.
// Compiled twice, with DASHES and without: llvmpipe shades every branch of a pixel block
// under a mask, so the dashes' arithmetic costs every pixel of every shape (at city scale
// an eighth of a frame's time) unless the range has no dashes (GlDrawRange::dashed).
constexpr const char* kFragmentShader = R"(
in vec2 v_local;
flat in vec3 v_shape;
flat in vec3 v_dash;
flat in vec4 v_color;
in vec4 v_smooth_color;
in float v_edge2;
out vec4 frag;
float box(float lo, float hi, float c) {
  return clamp(min(hi, c + 0.5) - max(lo, c - 0.5), 0.0, 1.0);
}
float capsule(float s, float p, float lo, float hi) {
  if (hi < lo) return 1e9;
  return length(vec2(s - clamp(s, lo, hi), p));
}
void main() {
  float kind = v_shape.z;
  float s = v_local.x;
  float p = v_local.y;
  float a = v_shape.x;  // a segment's length, a circle's radius
  float b = v_shape.y;  // a segment's or strip's half width, a ring's
  // Every kind but a fill is factor * box(lo, hi, x), chosen without branches: llvmpipe
  // shades every branch of a pixel block anyway, so one box for all costs least. A
  // segment: across (x = p) times along (butt caps), or the distance to the segment
  // (round caps); a circle: the distance to its centre (the capsule of no length); a
  // strip: across.
  bool circle = kind > 2.5 && kind < 3.5;
  bool ring = circle && b > 0.0;
  float x = kind < 1.5 || kind > 3.5 ? p : capsule(s, p, 0.0, kind < 2.5 ? a : 0.0);
  float lo = ring ? a - b : (circle ? -a : -b);
  float hi = ring ? a + b : (circle ? a : b);
  float factor = kind < 1.5 ? box(0.0, a, s) : 1.0;
  float coverage = kind < 0.5 ? v_local.x : factor * box(lo, hi, x);
  // A feathered triangle: (s, p, v_edge2) are the pixel's distances outside its edges.
  if (kind > 4.5) coverage = clamp(0.5 - max(max(s, p), v_edge2), 0.0, 1.0);
#ifdef DASHES
  if (kind > 0.5 && kind < 2.5 && v_dash.x > 0.0) {
    // The dashes nearest s (the one it is in or follows, and the next) within [0, len].
    float len = a;
    float hw = b;
    float period = v_dash.x + v_dash.y;
    float start = floor((v_dash.z + s) / period) * period - v_dash.z;
    float lo0 = max(start, 0.0), hi0 = min(start + v_dash.x, len);
    float lo1 = max(start + period, 0.0), hi1 = min(start + period + v_dash.x, len);
    if (kind < 1.5) {
      coverage = min(box(lo0, hi0, s) + box(lo1, hi1, s), 1.0) * box(-hw, hw, p);
    } else {
      coverage = box(-hw, hw, min(capsule(s, p, lo0, hi0), capsule(s, p, lo1, hi1)));
    }
  }
#endif
  if (coverage <= 0.0) discard;
  // premultiplied, for ONE, ONE_MINUS_SRC_ALPHA
  frag = (kind < 3.5 || kind > 4.5 ? v_color : v_smooth_color) * coverage;
}
)";

}  // namespace

struct GlRasterizer::Impl {
  GlApi gl;
  // [0]: without dashes, [1]: with (kFragmentShader).
  GLuint programs[2] = {0, 0};
  GLint viewport_uniforms[2] = {-1, -1};
  GLuint vao = 0, vbo = 0, fbo = 0, colour = 0;
  size_t vbo_capacity = 0;  // bytes of vertex storage the buffer has
  int fbo_width = 0, fbo_height = 0;
  int max_side = 0;
  GlBatch batch;  // reused between frames
  // The kept base's pixels (draw_base), premultiplied as in the framebuffer.
  GLuint base_colour = 0;
  int base_width = 0, base_height = 0;  // 0: none kept
  Color base_background;
  bool framebuffer_holds_base = false;  // draw_base drew it and nothing since
  Color drawn_base_background;

  ~Impl() {
    if (!gl.DeleteProgram) return;  // functions never loaded: nothing was made
    if (base_colour) gl.DeleteRenderbuffers(1, &base_colour);
    if (colour) gl.DeleteRenderbuffers(1, &colour);
    if (fbo) gl.DeleteFramebuffers(1, &fbo);
    if (vbo) gl.DeleteBuffers(1, &vbo);
    if (vao) gl.DeleteVertexArrays(1, &vao);
    for (GLuint program : programs) {
      if (program) gl.DeleteProgram(program);
    }
  }

  Status compile(GLenum type, const char* source, GLuint* out);
  Status check_size(const GlBatch& batch) const;
  // Draws the batch's ranges into the framebuffer, over its background or (clear false)
  // over what the framebuffer holds.
  void draw_ranges(const GlBatch& batch, bool clear);
  // The framebuffer's pixels as straight RGBA; `background` says whether any can be
  // translucent.
  Status read_back(int width, int height, Color background, RgbaImage* out);
  Status build_program(bool dashes, GLuint* program, GLint* viewport_uniform);
  Status build_programs();
  Status ensure_framebuffer(int width, int height);
  Status check(const char* what);
};

Status GlRasterizer::Impl::check(const char* what) {
  const GLenum e = gl.GetError();
  if (e == GL_NO_ERROR) return Status::Ok();
  return Status::IoError(std::string("OpenGL: ") + what + " failed (error 0x" + [&] {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04X", e);
    return std::string(buf);
  }() + ")");
}

Status GlRasterizer::Impl::compile(GLenum type, const char* source, GLuint* out) {
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = "";
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    gl.DeleteShader(shader);
    return Status::IoError(std::string("OpenGL: the shader does not compile: ") + log);
  }
  *out = shader;
  return Status::Ok();
}

Status GlRasterizer::Impl::build_program(bool dashes, GLuint* program, GLint* viewport_uniform) {
  GLuint vs = 0, fs = 0;
  if (Status s = compile(GL_VERTEX_SHADER, kVertexShader, &vs); !s.ok()) return s;
  const std::string fragment =
      std::string("#version 330 core\n") + (dashes ? "#define DASHES\n" : "") + kFragmentShader;
  if (Status s = compile(GL_FRAGMENT_SHADER, fragment.c_str(), &fs); !s.ok()) {
    gl.DeleteShader(vs);
    return s;
  }
  *program = gl.CreateProgram();
  gl.AttachShader(*program, vs);
  gl.AttachShader(*program, fs);
  gl.LinkProgram(*program);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(*program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = "";
    gl.GetProgramInfoLog(*program, sizeof log, nullptr, log);
    return Status::IoError(std::string("OpenGL: the shaders do not link: ") + log);
  }
  *viewport_uniform = gl.GetUniformLocation(*program, "viewport");
  return Status::Ok();
}

Status GlRasterizer::Impl::build_programs() {
  for (int dashes = 0; dashes < 2; ++dashes) {
    if (Status s = build_program(dashes == 1, &programs[dashes], &viewport_uniforms[dashes]);
        !s.ok()) {
      return s;
    }
  }
  gl.GenVertexArrays(1, &vao);
  gl.BindVertexArray(vao);
  gl.GenBuffers(1, &vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  const auto attribute = [&](GLuint index, GLint count, GLenum type, GLboolean normalized,
                             size_t offset) {
    gl.EnableVertexAttribArray(index);
    gl.VertexAttribPointer(index, count, type, normalized, sizeof(GlVertex),
                           reinterpret_cast<const void*>(offset));
  };
  attribute(0, 2, GL_FLOAT, GL_FALSE, offsetof(GlVertex, x));
  attribute(1, 2, GL_FLOAT, GL_FALSE, offsetof(GlVertex, u));
  attribute(2, 2, GL_FLOAT, GL_FALSE, offsetof(GlVertex, a));
  attribute(3, 3, GL_FLOAT, GL_FALSE, offsetof(GlVertex, dash_on));
  attribute(4, 1, GL_FLOAT, GL_FALSE, offsetof(GlVertex, kind));
  attribute(5, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(GlVertex, r));
  return check("setting up the shader program");
}

Status GlRasterizer::Impl::ensure_framebuffer(int width, int height) {
  if (fbo && width == fbo_width && height == fbo_height) return Status::Ok();
  if (!fbo) gl.GenFramebuffers(1, &fbo);
  if (!colour) gl.GenRenderbuffers(1, &colour);
  gl.BindRenderbuffer(GL_RENDERBUFFER, colour);
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    fbo_width = fbo_height = 0;
    return Status::IoError("OpenGL: cannot make a " + std::to_string(width) + "x" +
                           std::to_string(height) + " framebuffer");
  }
  fbo_width = width;
  fbo_height = height;
  return check("making the framebuffer");
}

GlRasterizer::GlRasterizer() : impl_(std::make_unique<Impl>()) {}
GlRasterizer::~GlRasterizer() = default;

Status GlRasterizer::create(GlContext& context, std::unique_ptr<GlRasterizer>* out) {
  std::unique_ptr<GlRasterizer> r(new GlRasterizer());
  Impl& d = *r->impl_;
  if (Status s = d.gl.load(context); !s.ok()) return s;
  if (Status s = d.build_programs(); !s.ok()) return s;
  GLint renderbuffer = 0, viewport[2] = {0, 0};
  d.gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  d.gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  d.max_side = std::min({renderbuffer, viewport[0], viewport[1]});
  *out = std::move(r);
  return Status::Ok();
}

int GlRasterizer::max_side() const { return impl_->max_side; }

Status GlRasterizer::rasterize(const DrawList& list, double scale, RgbaImage* out) {
  build_gl_batch(list, scale, &impl_->batch);
  return draw(impl_->batch, out);
}

Status GlRasterizer::Impl::check_size(const GlBatch& b) const {
  if (b.width <= max_side && b.height <= max_side) return Status::Ok();
  return Status::IoError("OpenGL: a " + std::to_string(b.width) + "x" + std::to_string(b.height) +
                         " image is too large (at most " + std::to_string(max_side) +
                         " pixels a side)");
}

void GlRasterizer::Impl::draw_ranges(const GlBatch& b, bool clear) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.Viewport(0, 0, b.width, b.height);
  gl.Disable(GL_SCISSOR_TEST);
  if (clear) {
    const Color bg = b.background;
    const float bg_alpha = bg.a / 255.0f;
    gl.ClearColor(bg.r / 255.0f * bg_alpha, bg.g / 255.0f * bg_alpha, bg.b / 255.0f * bg_alpha,
                  bg_alpha);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  }

  for (int dashes = 0; dashes < 2; ++dashes) {
    gl.UseProgram(programs[dashes]);
    gl.Uniform2f(viewport_uniforms[dashes], static_cast<float>(b.width),
                 static_cast<float>(b.height));
  }
  int in_use = 1;
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  // The buffer's storage is kept and grown, never made anew per frame: at city scale a frame
  // has ~25 MB of vertices, and fresh storage of that size (llvmpipe zeroes and faults it in)
  // cost a tenth of the frame's time.
  const size_t bytes = b.vertices.size() * sizeof(GlVertex);
  if (bytes > vbo_capacity) {
    vbo_capacity = std::max(bytes, vbo_capacity + vbo_capacity / 2);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vbo_capacity), nullptr, GL_STREAM_DRAW);
  }
  if (bytes > 0) {
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), b.vertices.data());
  }
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  for (const GlDrawRange& range : b.ranges) {
    if (range.clipped) {
      if (range.clip_width <= 0 || range.clip_height <= 0) continue;
      gl.Enable(GL_SCISSOR_TEST);
      // Window y equals image y here (see the vertex shader), so no flip.
      gl.Scissor(range.clip_x, range.clip_y, range.clip_width, range.clip_height);
    } else {
      gl.Disable(GL_SCISSOR_TEST);
    }
    const int wanted = range.dashed ? 1 : 0;
    if (wanted != in_use) {
      gl.UseProgram(programs[wanted]);
      in_use = wanted;
    }
    gl.DrawArrays(GL_TRIANGLES, static_cast<GLint>(range.first), static_cast<GLsizei>(range.count));
  }
  gl.Disable(GL_SCISSOR_TEST);
}

Status GlRasterizer::Impl::read_back(int width, int height, Color background, RgbaImage* out) {
  if (out->width != width || out->height != height) *out = RgbaImage(width, height);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out->pixels.data());
  if (Status s = check("drawing"); !s.ok()) return s;
  if (background.a != 255) {  // premultiplied in the framebuffer; RgbaImage is straight
    uint8_t* p = out->pixels.data();
    for (size_t i = 0, n = out->pixels.size(); i < n; i += 4) {
      const uint32_t a = p[i + 3];
      if (a == 0 || a == 255) continue;
      for (int c = 0; c < 3; ++c) {
        p[i + c] = static_cast<uint8_t>(std::min<uint32_t>(255, (p[i + c] * 255u + a / 2) / a));
      }
    }
  }
  return Status::Ok();
}

Status GlRasterizer::draw(const GlBatch& batch, RgbaImage* out) {
  Impl& d = *impl_;
  if (Status s = d.check_size(batch); !s.ok()) return s;
  if (Status s = d.ensure_framebuffer(batch.width, batch.height); !s.ok()) return s;
  d.framebuffer_holds_base = false;
  d.draw_ranges(batch, /*clear=*/true);
  return d.read_back(batch.width, batch.height, batch.background, out);
}

Status GlRasterizer::draw_base(const DrawList& base, double scale, bool keep) {
  Impl& d = *impl_;
  GlApi& gl = d.gl;
  build_gl_batch(base, scale, &d.batch);
  const GlBatch& b = d.batch;
  if (Status s = d.check_size(b); !s.ok()) return s;
  if (Status s = d.ensure_framebuffer(b.width, b.height); !s.ok()) return s;
  d.draw_ranges(b, /*clear=*/true);
  d.framebuffer_holds_base = true;
  d.drawn_base_background = b.background;
  if (!keep) return d.check("drawing the base");
  if (!d.base_colour) gl.GenRenderbuffers(1, &d.base_colour);
  if (d.base_width != b.width || d.base_height != b.height) {
    gl.BindRenderbuffer(GL_RENDERBUFFER, d.base_colour);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, b.width, b.height);
  }
  // A copy of the pixels as they are (premultiplied): drawing over it later is drawing on.
  gl.CopyImageSubData(d.colour, GL_RENDERBUFFER, 0, 0, 0, 0, d.base_colour, GL_RENDERBUFFER, 0, 0,
                      0, 0, b.width, b.height, 1);
  if (Status s = d.check("keeping the base"); !s.ok()) {
    d.base_width = d.base_height = 0;
    return s;
  }
  d.base_width = b.width;
  d.base_height = b.height;
  d.base_background = b.background;
  return Status::Ok();
}

Status GlRasterizer::rasterize_over_base(const DrawList& list, double scale, RgbaImage* out) {
  Impl& d = *impl_;
  build_gl_batch(list, scale, &d.batch);
  const GlBatch& b = d.batch;
  Color background = d.drawn_base_background;
  if (!d.framebuffer_holds_base || d.fbo_width != b.width || d.fbo_height != b.height) {
    if (d.base_width != b.width || d.base_height != b.height) {
      return Status::IoError("OpenGL: no " + std::to_string(b.width) + "x" +
                             std::to_string(b.height) + " base is drawn or kept to draw over");
    }
    if (Status s = d.ensure_framebuffer(b.width, b.height); !s.ok()) return s;
    d.gl.CopyImageSubData(d.base_colour, GL_RENDERBUFFER, 0, 0, 0, 0, d.colour, GL_RENDERBUFFER, 0,
                          0, 0, 0, b.width, b.height, 1);
    background = d.base_background;
  }
  d.framebuffer_holds_base = false;
  d.draw_ranges(b, /*clear=*/false);
  return d.read_back(b.width, b.height, background, out);
}

}  // namespace loopscope
