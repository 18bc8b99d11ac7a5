#pragma once
// JSON values as text, with the project's number formatter (sim/base/number_text.h) instead
// of nlohmann-json's own, so a double is the same bytes in a trace, a CSV and a JSON file.
// Otherwise the bytes of nlohmann's dump(): compact, or with `indent` spaces a level;
// strings UTF-8 with \", \\, \b, \f, \n, \r, \t and \u00xx escapes (bytes that are not
// UTF-8 become \ufffd).

#include <string>

#include <nlohmann/json_fwd.hpp>

namespace loopscope {

std::string json_text(const nlohmann::json& value, int indent = -1);
std::string json_text(const nlohmann::ordered_json& value, int indent = -1);
// Appends a JSON string literal (quotes and escapes) for `text`.
void append_json_string(std::string* out, std::string_view text);

}  // namespace loopscope
