#pragma once
// JSON values as text, with the project's number formatter (sim/base/number_text.h) instead
// of nlohmann-json's own, so a double is the same bytes in a trace, a CSV and a JSON file.
// Otherwise the bytes of nlohmann's dump(): compact, or with `indent` spaces a level;
// strings UTF-8 with \", \\, \b, \f, \n, \r, \t and \u00xx escapes (bytes that are not
// UTF-8 become \ufffd), but for one thing: an integer beyond +-2^53 is written as a string
// ("419170509131007882"), because a reader that holds numbers as doubles (JavaScript, jq)
// would round it. Readers take both forms (json_uint64).

#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace loopscope {

std::string json_text(const nlohmann::json& value, int indent = -1);
std::string json_text(const nlohmann::ordered_json& value, int indent = -1);
// Integers a double holds exactly: |v| <= 2^53.
inline constexpr uint64_t kMaxExactJsonInteger = uint64_t{1} << 53;

// An unsigned integer written either way: a JSON number, or a string of decimal digits
// (what json_text writes past 2^53). False for anything else.
bool json_uint64(const nlohmann::json& value, uint64_t* out);

// Appends a JSON string literal (quotes and escapes) for `text`.
void append_json_string(std::string* out, std::string_view text);

}  // namespace loopscope
