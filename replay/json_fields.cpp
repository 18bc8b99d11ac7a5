#include "replay/json_fields.h"

#include <cmath>
#include <limits>

namespace loopscope::json_fields {

Status field_error(const std::string& path, const std::string& key, const std::string& what) {
  return Status::Error(path + "." + key + ": " + what);
}

std::string describe(const ojson& value) {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

namespace {
Status find(const ojson& obj, const std::string& path, const char* key, const ojson** out) {
  auto it = obj.find(key);
  if (it == obj.end()) return field_error(path, key, "missing");
  *out = &*it;
  return Status::Ok();
}

Status expected(const std::string& path, const char* key, const char* what, const ojson& v) {
  return field_error(path, key, std::string("expected ") + what + ", got " + describe(v));
}
}  // namespace

Status require_object(const ojson& value, const std::string& path) {
  if (value.is_object()) return Status::Ok();
  return Status::Error(path + ": expected an object, got " + describe(value));
}

Status read_int(const ojson& obj, const std::string& path, const char* key, int* out) {
  const ojson* v = nullptr;
  if (Status s = find(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_number_integer()) return expected(path, key, "an integer", *v);
  if (v->is_number_unsigned() ? v->get<uint64_t>() > uint64_t{std::numeric_limits<int>::max()}
                              : (v->get<int64_t>() < std::numeric_limits<int>::min() ||
                                 v->get<int64_t>() > std::numeric_limits<int>::max())) {
    return field_error(path, key, describe(*v) + " is out of range");
  }
  *out = static_cast<int>(v->get<int64_t>());
  return Status::Ok();
}

Status read_uint64(const ojson& obj, const std::string& path, const char* key, uint64_t* out) {
  const ojson* v = nullptr;
  if (Status s = find(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_number_unsigned()) return expected(path, key, "an unsigned integer", *v);
  *out = v->get<uint64_t>();
  return Status::Ok();
}

Status read_number(const ojson& obj, const std::string& path, const char* key, double* out) {
  const ojson* v = nullptr;
  if (Status s = find(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_number()) return expected(path, key, "a number", *v);
  const double d = v->get<double>();
  if (!std::isfinite(d)) return field_error(path, key, describe(*v) + " is not finite");
  *out = d;
  return Status::Ok();
}

Status read_bool(const ojson& obj, const std::string& path, const char* key, bool* out) {
  const ojson* v = nullptr;
  if (Status s = find(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_boolean()) return expected(path, key, "true or false", *v);
  *out = v->get<bool>();
  return Status::Ok();
}

Status read_string(const ojson& obj, const std::string& path, const char* key, std::string* out) {
  const ojson* v = nullptr;
  if (Status s = find(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_string()) return expected(path, key, "a string", *v);
  *out = v->get<std::string>();
  return Status::Ok();
}

Status read_array(const ojson& obj, const std::string& path, const char* key, const ojson** out) {
  const ojson* v = nullptr;
  if (Status s = find(obj, path, key, &v); !s.ok()) return s;
  if (!v->is_array()) return expected(path, key, "an array", *v);
  *out = v;
  return Status::Ok();
}

}  // namespace loopscope::json_fields
