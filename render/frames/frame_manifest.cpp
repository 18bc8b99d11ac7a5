#include "render/frames/frame_manifest.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "sim/base/file_io.h"
#include "sim/base/json_text.h"
#include "sim/base/number_text.h"

namespace loopscope {

namespace {

using ojson = nlohmann::ordered_json;

Status field_error(const std::string& name, const std::string& field, const std::string& why) {
  return Status::Corrupt(name + ": " + field + ": " + why);
}

// The object `key` of `j` as text, or an error naming it.
Status object_text(const ojson& j, const char* key, const std::string& name, std::string* out) {
  if (!j.contains(key) || !j[key].is_object()) return field_error(name, key, "must be an object");
  *out = json_text(j[key]);
  return Status::Ok();
}

Status string_field(const ojson& j, const char* key, const std::string& name, std::string* out) {
  if (!j.contains(key) || !j[key].is_string()) return field_error(name, key, "must be a string");
  *out = j[key].get<std::string>();
  return Status::Ok();
}

Status int_field(const ojson& j, const char* key, const std::string& name, int lo, int* out) {
  if (!j.contains(key) || !j[key].is_number_integer() || j[key].get<int64_t>() < lo ||
      j[key].get<int64_t>() > (int64_t{1} << 30)) {
    return field_error(name, key, "must be a whole number of at least " + std::to_string(lo));
  }
  *out = j[key].get<int>();
  return Status::Ok();
}

Status parse_frame(const ojson& f, size_t k, const std::string& name, FrameRecord* out) {
  const std::string where = "frames[" + std::to_string(k) + "]";
  if (!f.is_object()) return field_error(name, where, "must be an object");
  if (!f.contains("index") || !f["index"].is_number_integer() ||
      f["index"].get<int64_t>() != static_cast<int64_t>(k)) {
    return field_error(name, where + ".index", "must be " + std::to_string(k));
  }
  out->index = static_cast<int>(k);
  if (!f.contains("t") || !f["t"].is_number() || !std::isfinite(f["t"].get<double>())) {
    return field_error(name, where + ".t", "must be a finite number");
  }
  out->t = f["t"].get<double>();
  if (!f.contains("part") || !f["part"].is_string()) {
    return field_error(name, where + ".part", "must be a string");
  }
  out->part = f["part"].get<std::string>();
  if (out->part != "frame" && out->part != "title" && out->part != "clip" && out->part != "end") {
    return field_error(name, where + ".part",
                       "must be frame, title, clip or end (got \"" + out->part + "\")");
  }
  if (!f.contains("sha256") || !f["sha256"].is_string() ||
      !parse_sha256_hex(f["sha256"].get<std::string>(), &out->sha256)) {
    return field_error(name, where + ".sha256", "must be 64 hex digits");
  }
  return Status::Ok();
}

Status parse_header_fields(const ojson& j, const std::string& name, FrameManifest* m) {
  std::string format;
  if (Status s = string_field(j, "format", name, &format); !s.ok()) return s;
  if (format != kFrameManifestFormat) {
    return field_error(
        name, "format",
        "not a frame manifest (\"" + format + "\", expected \"" + kFrameManifestFormat + "\")");
  }
  if (!j.contains("version") || !j["version"].is_number_integer() ||
      j["version"].get<int64_t>() != kFrameManifestVersion) {
    return field_error(name, "version",
                       "this loopscope reads version " + std::to_string(kFrameManifestVersion));
  }
  if (Status s = string_field(j, "loopscope", name, &m->loopscope_version); !s.ok()) return s;
  if (Status s = string_field(j, "command", name, &m->command); !s.ok()) return s;
  if (Status s = string_field(j, "output", name, &m->output); !s.ok()) return s;
  if (Status s = object_text(j, "source", name, &m->source_json); !s.ok()) return s;
  if (Status s = object_text(j, "options", name, &m->options_json); !s.ok()) return s;
  if (Status s = int_field(j, "width", name, 1, &m->width); !s.ok()) return s;
  if (Status s = int_field(j, "height", name, 1, &m->height); !s.ok()) return s;
  if (!j.contains("fps") || !j["fps"].is_number() || !(j["fps"].get<double>() > 0)) {
    return field_error(name, "fps", "must be a positive number");
  }
  m->fps = j["fps"].get<double>();
  return Status::Ok();
}

}  // namespace

std::string frame_manifest_path(const std::string& output) {
  std::string base = output;
  while (base.size() > 1 && base.back() == '/') base.pop_back();
  return base + ".frames.json";
}

std::string frame_manifest_json(const FrameManifest& m) {
  const auto field = [](std::string* out, const char* key, const std::string& value_json) {
    *out += "  \"";
    *out += key;
    *out += "\": " + value_json + ",\n";
  };
  const auto str = [](const std::string& s) {
    std::string q;
    append_json_string(&q, s);
    return q;
  };
  std::string out = "{\n";
  field(&out, "format", str(kFrameManifestFormat));
  field(&out, "version", std::to_string(kFrameManifestVersion));
  field(&out, "loopscope", str(m.loopscope_version));
  field(&out, "command", str(m.command));
  field(&out, "output", str(m.output));
  field(&out, "source", json_text(ojson::parse(m.source_json)));
  field(&out, "options", json_text(ojson::parse(m.options_json)));
  field(&out, "width", std::to_string(m.width));
  field(&out, "height", std::to_string(m.height));
  field(&out, "fps", json_number(m.fps));
  field(&out, "count", std::to_string(m.frames.size()));
  out += "  \"frames\": [";
  for (size_t k = 0; k < m.frames.size(); ++k) {
    const FrameRecord& f = m.frames[k];
    out += k ? ",\n    " : "\n    ";
    out += "{\"index\": " + std::to_string(f.index) + ", \"t\": " + json_number(f.t) +
           ", \"part\": " + str(f.part) + ", \"sha256\": \"" + sha256_hex(f.sha256) + "\"}";
  }
  out += m.frames.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

Status parse_frame_manifest(std::string_view text, const std::string& name, FrameManifest* out) {
  const ojson j = ojson::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    return Status::Corrupt(name + ": not a JSON object (a frame manifest is one)");
  }
  FrameManifest m;
  if (Status s = parse_header_fields(j, name, &m); !s.ok()) return s;
  if (!j.contains("frames") || !j["frames"].is_array()) {
    return field_error(name, "frames", "must be an array");
  }
  const ojson& frames = j["frames"];
  m.frames.resize(frames.size());
  for (size_t k = 0; k < frames.size(); ++k) {
    if (Status s = parse_frame(frames[k], k, name, &m.frames[k]); !s.ok()) return s;
  }
  if (j.contains("count") && (!j["count"].is_number_integer() ||
                              j["count"].get<int64_t>() != static_cast<int64_t>(frames.size()))) {
    return field_error(
        name, "count",
        "must be the number of frames listed (" + std::to_string(frames.size()) + ")");
  }
  *out = std::move(m);
  return Status::Ok();
}

Status read_frame_manifest(const std::string& path, FrameManifest* out) {
  std::string text;
  if (Status s = read_file(path, kMaxFrameManifestBytes, "the frame manifest", &text); !s.ok()) {
    return s;
  }
  return parse_frame_manifest(text, path, out);
}

Status write_frame_manifest(const std::string& path, const FrameManifest& manifest) {
  return write_file(path, frame_manifest_json(manifest));
}

Sha256Digest rgba_digest(const RgbaImage& image) {
  Sha256 h;
  h.update(image.pixels.data(), image.pixels.size());
  return h.finish();
}

}  // namespace loopscope
