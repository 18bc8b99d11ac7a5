#include "replay/json_fields.h"

#include <cmath>
#include <limits>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sim/base/input_limits.h"
#include "sim/base/json_text.h"

namespace loopscope::json_fields {

Status field_error(const std::string& path, const std::string& key, const std::string& what) {
  return Status::Corrupt(path + "." + key + ": " + what);
}

std::string describe(const json& value) {
  std::string text = json_text(value);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

namespace {
Status expected(const std::string& path, const char* key, const char* what, const json& v) {
  return field_error(path, key, std::string("expected ") + what + ", got " + describe(v));
}
}  // namespace

Status read_member(const json& obj, const std::string& path, const char* key, const json** out) {
  auto it = obj.find(key);
  if (it == obj.end()) return field_error(path, key, "missing");
  *out = &*it;
  return Status::Ok();
}

Status require_object(const json& value, const std::string& path) {
  if (value.is_object()) return Status::Ok();
  return Status::Corrupt(path + ": expected an object, got " + describe(value));
}

Status read_int(const json& obj, const std::string& path, const char* key, int* out) {
  const json* v = nullptr;
  if (Status s = read_member(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_number_integer()) return expected(path, key, "an integer", *v);
  if (v->is_number_unsigned() ? v->get<uint64_t>() > uint64_t{std::numeric_limits<int>::max()}
                              : (v->get<int64_t>() < std::numeric_limits<int>::min() ||
                                 v->get<int64_t>() > std::numeric_limits<int>::max())) {
    return field_error(path, key, describe(*v) + " is out of range");
  }
  *out = static_cast<int>(v->get<int64_t>());
  return Status::Ok();
}

Status read_uint64(const json& obj, const std::string& path, const char* key, uint64_t* out) {
  const json* v = nullptr;
  if (Status s = read_member(obj, path, key, &v); !s.ok()) return s;
  // A number, or the string json_text writes past 2^53.
  if (!json_uint64(*v, out)) return expected(path, key, "an unsigned integer", *v);
  return Status::Ok();
}

Status read_number(const json& obj, const std::string& path, const char* key, double* out) {
  const json* v = nullptr;
  if (Status s = read_member(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_number()) return expected(path, key, "a number", *v);
  const double d = v->get<double>();
  if (!std::isfinite(d)) return field_error(path, key, describe(*v) + " is not finite");
  *out = d;
  return Status::Ok();
}

Status read_bool(const json& obj, const std::string& path, const char* key, bool* out) {
  const json* v = nullptr;
  if (Status s = read_member(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_boolean()) return expected(path, key, "true or false", *v);
  *out = v->get<bool>();
  return Status::Ok();
}

Status read_string(const json& obj, const std::string& path, const char* key, std::string* out) {
  const json* v = nullptr;
  if (Status s = read_member(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_string()) return expected(path, key, "a string", *v);
  *out = v->get<std::string>();
  return Status::Ok();
}

Status read_array(const json& obj, const std::string& path, const char* key, const json** out) {
  const json* v = nullptr;
  if (Status s = read_member(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_array()) return expected(path, key, "an array", *v);
  *out = v;
  return Status::Ok();
}

Status parse_line(std::string_view line, const char* what, json* out) {
  if (limits::json_too_deep_line(line) > 0) {
    return Status::LimitExceeded(std::string(what) + ": JSON nesting deeper than " +
                                 std::to_string(limits::kMaxJsonDepth) + " (limit " +
                                 std::to_string(limits::kMaxJsonDepth) + ")");
  }
  try {
    *out = json::parse(line.begin(), line.end());
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    return Status::Corrupt(std::string(what) + ": not valid JSON (" + e.what() + ")");
  }
  return Status::Ok();
}

}  // namespace loopscope::json_fields
