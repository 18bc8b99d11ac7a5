#pragma once
// Typed reads of parsed JSON objects (the trace's header and summary lines) that name the
// field on error: "header.vehicles[2].source: expected an integer, got \"8\"". Internal to
// replay/: the values cross only between its .cpp files (trace_header.cpp, trace_summary.cpp).

#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "sim/base/status.h"

namespace loopscope::json_fields {

using json = nlohmann::json;

// "<path>.<key>: <what>"
Status field_error(const std::string& path, const std::string& key, const std::string& what);
// A short rendering of a value for messages (long values are cut).
std::string describe(const json& value);

// REQUIRES: obj is an object. Missing keys are errors unless the read says optional.
Status require_object(const json& value, const std::string& path);
Status read_int(const json& obj, const std::string& path, const char* key, int* out);
Status read_uint64(const json& obj, const std::string& path, const char* key, uint64_t* out);
// Any JSON number; must be finite (JSON has no inf or nan; null is not a number).
Status read_number(const json& obj, const std::string& path, const char* key, double* out);
Status read_bool(const json& obj, const std::string& path, const char* key, bool* out);
Status read_string(const json& obj, const std::string& path, const char* key, std::string* out);
// The member `key`, which must be an array.
Status read_array(const json& obj, const std::string& path, const char* key, const json** out);
// The member `key`: "<path>.<key>: missing" when it is not there.
Status read_member(const json& obj, const std::string& path, const char* key, const json** out);

// Parses one line of the trace: refused past the nesting limit, then by nlohmann.
// `what` ("header", "summary") starts the messages: "header: not valid JSON (...)".
Status parse_line(std::string_view line, const char* what, json* out);

}  // namespace loopscope::json_fields
