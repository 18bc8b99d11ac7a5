#pragma once
// Typed reads of parsed JSON objects (header and summary lines) that name the field on
// error: `header.network.nodes[3].x: expected a number, got "abc"`. Internal to replay/.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/base/status.h"

namespace loopscope::json_fields {

using ojson = nlohmann::ordered_json;

// "<path>.<key>: <what>"
Status field_error(const std::string& path, const std::string& key, const std::string& what);
// A short rendering of a value for messages (long values are cut).
std::string describe(const ojson& value);

// REQUIRES: obj is an object. Missing keys are errors unless the read says optional.
Status require_object(const ojson& value, const std::string& path);
Status read_int(const ojson& obj, const std::string& path, const char* key, int* out);
Status read_uint64(const ojson& obj, const std::string& path, const char* key, uint64_t* out);
// Any JSON number; must be finite (JSON has no inf or nan; null is not a number).
Status read_number(const ojson& obj, const std::string& path, const char* key, double* out);
Status read_bool(const ojson& obj, const std::string& path, const char* key, bool* out);
Status read_string(const ojson& obj, const std::string& path, const char* key, std::string* out);
// The member `key`, which must be an array.
Status read_array(const ojson& obj, const std::string& path, const char* key, const ojson** out);

}  // namespace loopscope::json_fields
