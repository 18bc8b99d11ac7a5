#include "sim/base/json_text.h"

#include <charconv>
#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sim/base/number_text.h"

namespace loopscope {

namespace {

// Length of the valid UTF-8 sequence at text[i], or 0 when it is not one.
size_t utf8_length(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  size_t n = 0;
  uint32_t min = 0;
  if (c < 0x80) return 1;
  if ((c & 0xE0) == 0xC0) n = 2, min = 0x80;
  else if ((c & 0xF0) == 0xE0) n = 3, min = 0x800;
  else if ((c & 0xF8) == 0xF0) n = 4, min = 0x10000;
  else return 0;
  if (i + n > text.size()) return 0;
  uint32_t code = c & (0x7F >> n);
  for (size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return n;
}

template <typename Json>
void append_value(std::string* out, const Json& v, int indent, int level) {
  const auto newline = [&](int depth) {
    out->push_back('\n');
    out->append(static_cast<size_t>(indent * depth), ' ');
  };
  switch (v.type()) {
    case nlohmann::json::value_t::object: {
      if (v.empty()) {
        out->append("{}");
        return;
      }
      out->push_back('{');
      bool first = true;
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (!first) out->push_back(',');
        first = false;
        if (indent >= 0) newline(level + 1);
        append_json_string(out, it.key());
        out->append(indent >= 0 ? ": " : ":");
        append_value(out, it.value(), indent, level + 1);
      }
      if (indent >= 0) newline(level);
      out->push_back('}');
      return;
    }
    case nlohmann::json::value_t::array: {
      if (v.empty()) {
        out->append("[]");
        return;
      }
      out->push_back('[');
      bool first = true;
      for (const auto& item : v) {
        if (!first) out->push_back(',');
        first = false;
        if (indent >= 0) newline(level + 1);
        append_value(out, item, indent, level + 1);
      }
      if (indent >= 0) newline(level);
      out->push_back(']');
      return;
    }
    case nlohmann::json::value_t::string:
      append_json_string(out, v.template get_ref<const std::string&>());
      return;
    case nlohmann::json::value_t::boolean:
      out->append(v.template get<bool>() ? "true" : "false");
      return;
    case nlohmann::json::value_t::number_integer: {
      const int64_t x = v.template get<int64_t>();
      const bool exact = x >= -static_cast<int64_t>(kMaxExactJsonInteger) &&
                         x <= static_cast<int64_t>(kMaxExactJsonInteger);
      out->append(exact ? std::to_string(x) : "\"" + std::to_string(x) + "\"");
      return;
    }
    case nlohmann::json::value_t::number_unsigned: {
      const uint64_t x = v.template get<uint64_t>();
      out->append(x <= kMaxExactJsonInteger ? std::to_string(x) : "\"" + std::to_string(x) + "\"");
      return;
    }
    case nlohmann::json::value_t::number_float:
      append_json_number(out, v.template get<double>());
      return;
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
    case nlohmann::json::value_t::binary:
      out->append("null");
      return;
  }
}

template <typename Json>
std::string text_of(const Json& value, int indent) {
  std::string out;
  append_value(&out, value, indent, 0);
  return out;
}

}  // namespace

void append_json_string(std::string* out, std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  out->push_back('"');
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    switch (c) {
      case '"': out->append("\\\""); ++i; continue;
      case '\\': out->append("\\\\"); ++i; continue;
      case '\b': out->append("\\b"); ++i; continue;
      case '\f': out->append("\\f"); ++i; continue;
      case '\n': out->append("\\n"); ++i; continue;
      case '\r': out->append("\\r"); ++i; continue;
      case '\t': out->append("\\t"); ++i; continue;
      default: break;
    }
    if (c < 0x20) {
      out->append("\\u00");
      out->push_back(kHex[c >> 4]);
      out->push_back(kHex[c & 15]);
      ++i;
      continue;
    }
    const size_t n = utf8_length(text, i);
    if (n == 0) {
      out->append("\\ufffd");
      ++i;
      continue;
    }
    out->append(text.substr(i, n));
    i += n;
  }
  out->push_back('"');
}

bool json_uint64(const nlohmann::json& value, uint64_t* out) {
  if (value.is_number_unsigned()) {
    *out = value.get<uint64_t>();
    return true;
  }
  if (!value.is_string()) return false;
  const std::string& text = value.get_ref<const std::string&>();
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

std::string json_text(const nlohmann::json& value, int indent) { return text_of(value, indent); }
std::string json_text(const nlohmann::ordered_json& value, int indent) {
  return text_of(value, indent);
}

}  // namespace loopscope
