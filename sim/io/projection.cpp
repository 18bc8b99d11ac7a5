#include "sim/io/projection.h"

#include <dlfcn.h>
#include <proj.h>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace loopscope {

namespace {

// The PROJ functions used, loaded by name from the shared library.
#define LOOPSCOPE_PROJ_FUNCTIONS(X)   \
  X(proj_context_create)              \
  X(proj_context_destroy)             \
  X(proj_log_level)                   \
  X(proj_create)                      \
  X(proj_destroy)                     \
  X(proj_get_type)                    \
  X(proj_crs_get_coordinate_system)   \
  X(proj_cs_get_axis_info)            \
  X(proj_create_crs_to_crs)           \
  X(proj_normalize_for_visualization) \
  X(proj_trans)                       \
  X(proj_context_errno)               \
  X(proj_context_errno_string)

struct ProjApi {
#define LOOPSCOPE_PROJ_DECLARE(name) decltype(&::name) name = nullptr;
  LOOPSCOPE_PROJ_FUNCTIONS(LOOPSCOPE_PROJ_DECLARE)
#undef LOOPSCOPE_PROJ_DECLARE
  std::string error;  // why it could not be loaded; empty when it was
};

const ProjApi& proj_api() {
  static ProjApi api;
  static std::once_flag once;
  std::call_once(once, [] {
    void* lib = nullptr;
    for (const char* name : {LOOPSCOPE_PROJ_SONAME, "libproj.so"}) {
      lib = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (lib) break;
    }
    if (!lib) {
      api.error = std::string("PROJ (") + LOOPSCOPE_PROJ_SONAME +
                  ") is not installed, and it is needed to project geographic coordinates";
      return;
    }
#define LOOPSCOPE_PROJ_LOAD(name)                                                  \
  api.name = reinterpret_cast<decltype(&::name)>(dlsym(lib, #name));               \
  if (!api.name) {                                                                 \
    api.error = std::string("PROJ (") + LOOPSCOPE_PROJ_SONAME + ") has no " #name; \
    return;                                                                        \
  }
    LOOPSCOPE_PROJ_FUNCTIONS(LOOPSCOPE_PROJ_LOAD)
#undef LOOPSCOPE_PROJ_LOAD
  });
  return api;
}

// A PJ that is destroyed with its scope.
class Pj {
 public:
  Pj(const ProjApi& api, PJ* p) : api_(api), p_(p) {}
  ~Pj() {
    if (p_) api_.proj_destroy(p_);
  }
  Pj(const Pj&) = delete;
  Pj& operator=(const Pj&) = delete;
  PJ* get() const { return p_; }
  explicit operator bool() const { return p_ != nullptr; }

 private:
  const ProjApi& api_;
  PJ* p_;
};

// One PROJ context for one projection, quiet: errors come back as Status, not on stderr.
class Context {
 public:
  explicit Context(const ProjApi& api) : api_(api), ctx_(api.proj_context_create()) {
    if (ctx_) api_.proj_log_level(ctx_, PJ_LOG_NONE);
  }
  ~Context() {
    if (ctx_) api_.proj_context_destroy(ctx_);
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  PJ_CONTEXT* get() const { return ctx_; }
  std::string last_error() const {
    const char* text = api_.proj_context_errno_string(ctx_, api_.proj_context_errno(ctx_));
    return text ? text : "unknown error";
  }

 private:
  const ProjApi& api_;
  PJ_CONTEXT* ctx_;
};

bool is_geographic(PJ_TYPE type) {
  return type == PJ_TYPE_GEOGRAPHIC_2D_CRS || type == PJ_TYPE_GEOGRAPHIC_3D_CRS;
}

// Whether a projected CRS's first axis is in metres.
bool in_metres(const ProjApi& api, const Context& ctx, PJ* crs) {
  Pj cs(api, api.proj_crs_get_coordinate_system(ctx.get(), crs));
  if (!cs) return false;
  double factor = 0;
  if (!api.proj_cs_get_axis_info(ctx.get(), cs.get(), 0, nullptr, nullptr, nullptr, &factor,
                                 nullptr, nullptr, nullptr)) {
    return false;
  }
  return factor == 1.0;
}

// A transformation from `from` to `to` with x = longitude / easting first, whatever the
// authorities' axis order.
Status make_transform(const ProjApi& api, const Context& ctx, const std::string& from,
                      const std::string& to, PJ** out) {
  PJ* raw = api.proj_create_crs_to_crs(ctx.get(), from.c_str(), to.c_str(), nullptr);
  if (!raw) {
    return Status::Corrupt("crs: no transformation from '" + from + "' to " + to +
                           " (PROJ: " + ctx.last_error() + ")");
  }
  *out = api.proj_normalize_for_visualization(ctx.get(), raw);
  api.proj_destroy(raw);
  if (!*out) {
    return Status::Corrupt("crs: cannot order the axes of '" + from +
                           "' (PROJ: " + ctx.last_error() + ")");
  }
  return Status::Ok();
}

// The centre of the nodes' bounding box, in longitude and latitude.
Status centre_lon_lat(const ProjApi& api, const Context& ctx, const std::string& crs,
                      bool geographic, const std::vector<Node>& nodes, double* lon, double* lat) {
  double min_x = nodes.front().x, max_x = min_x, min_y = nodes.front().y, max_y = min_y;
  for (const Node& v : nodes) {
    min_x = std::min(min_x, v.x);
    max_x = std::max(max_x, v.x);
    min_y = std::min(min_y, v.y);
    max_y = std::max(max_y, v.y);
  }
  *lon = 0.5 * (min_x + max_x);
  *lat = 0.5 * (min_y + max_y);
  if (!geographic) {
    PJ* raw = nullptr;
    if (Status s = make_transform(api, ctx, crs, "EPSG:4326", &raw); !s.ok()) return s;
    Pj to_degrees(api, raw);
    const PJ_COORD c = api.proj_trans(raw, PJ_FWD, PJ_COORD{{*lon, *lat, 0.0, 0.0}});
    *lon = c.xy.x;
    *lat = c.xy.y;
  }
  if (!std::isfinite(*lon) || !std::isfinite(*lat) || std::fabs(*lat) > 90) {
    return Status::Corrupt("crs: the network's centre (" + std::to_string(*lon) + ", " +
                           std::to_string(*lat) + ") is no longitude and latitude in '" + crs +
                           "'");
  }
  return Status::Ok();
}

Status transform_points(const ProjApi& api, PJ* transform, std::vector<Node>* nodes,
                        std::vector<std::vector<ShapePoint>>* via) {
  const auto project = [&](double* x, double* y, const std::string& what) {
    const PJ_COORD c = api.proj_trans(transform, PJ_FWD, PJ_COORD{{*x, *y, 0.0, 0.0}});
    if (!std::isfinite(c.xy.x) || !std::isfinite(c.xy.y)) {
      return Status::Corrupt(what + ": (" + std::to_string(*x) + ", " + std::to_string(*y) +
                             ") cannot be projected");
    }
    *x = c.xy.x;
    *y = c.xy.y;
    return Status::Ok();
  };
  for (Node& v : *nodes) {
    if (Status s = project(&v.x, &v.y, "node '" + v.id + "'"); !s.ok()) return s;
  }
  if (!via) return Status::Ok();
  for (size_t a = 0; a < via->size(); ++a) {
    for (ShapePoint& p : (*via)[a]) {
      if (Status s = project(&p.x, &p.y, "arc " + std::to_string(a) + " shape"); !s.ok()) return s;
    }
  }
  return Status::Ok();
}

}  // namespace

std::string utm_crs_for(double lon, double lat) {
  const double wrapped = lon - 360.0 * std::floor((lon + 180.0) / 360.0);  // [-180, 180)
  const int zone = std::clamp(static_cast<int>(std::floor((wrapped + 180.0) / 6.0)) + 1, 1, 60);
  return "EPSG:" + std::to_string((lat >= 0 ? 32600 : 32700) + zone);
}

Status project_network(const std::string& crs, std::vector<Node>* nodes,
                       std::vector<std::vector<ShapePoint>>* via, ProjectionResult* out) {
  const ProjApi& api = proj_api();
  if (!api.error.empty()) return Status::IoError(api.error + " (crs '" + crs + "')");
  const Context ctx(api);
  if (!ctx.get()) return Status::IoError("PROJ: cannot create a context");
  Pj source(api, api.proj_create(ctx.get(), crs.c_str()));
  if (!source) {
    return Status::Corrupt("crs: unknown coordinate reference system '" + crs +
                           "' (PROJ does not know it)");
  }
  const PJ_TYPE type = api.proj_get_type(source.get());
  const bool geographic = is_geographic(type);
  if (!geographic && type != PJ_TYPE_PROJECTED_CRS) {
    return Status::Corrupt("crs: '" + crs +
                           "' is neither a geographic nor a projected coordinate reference "
                           "system (loopscope needs x, y on a map)");
  }
  out->projection.from = crs;
  if (!geographic && in_metres(api, ctx, source.get())) {
    out->projection.to = crs;
    out->changed = false;
    return Status::Ok();
  }
  if (nodes->empty()) return Status::Corrupt("crs: no nodes to project");
  double lon = 0, lat = 0;
  if (Status s = centre_lon_lat(api, ctx, crs, geographic, *nodes, &lon, &lat); !s.ok()) return s;
  const std::string target = utm_crs_for(lon, lat);
  PJ* raw = nullptr;
  if (Status s = make_transform(api, ctx, crs, target, &raw); !s.ok()) return s;
  Pj transform(api, raw);
  if (Status s = transform_points(api, raw, nodes, via); !s.ok()) return s;
  out->projection.to = target;
  out->changed = true;
  return Status::Ok();
}

}  // namespace loopscope
