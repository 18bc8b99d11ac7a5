#include "sim/io/network_text.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/base/number_text.h"

namespace loopscope::network_text {

std::string_view strip_bom(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool is_utf8(std::string_view text) {
  size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const size_t n = c < 0x80             ? 1
                     : (c & 0xE0) == 0xC0 ? 2
                     : (c & 0xF0) == 0xE0 ? 3
                     : (c & 0xF8) == 0xF0 ? 4
                                          : 0;
    if (n == 0 || i + n > text.size()) return false;
    uint32_t code = n == 1 ? c : c & (0x7F >> n);
    for (size_t k = 1; k < n; ++k) {
      const unsigned char b = static_cast<unsigned char>(text[i + k]);
      if ((b & 0xC0) != 0x80) return false;
      code = (code << 6) | (b & 0x3F);
    }
    constexpr uint32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < kMin[n] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += n;
  }
  return true;
}

size_t first_non_space(std::string_view text) {
  size_t i = 0;
  while (i < text.size() && is_space(text[i])) ++i;
  return i;
}

int line_at(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(
                 std::count(text.begin(), text.begin() + static_cast<ptrdiff_t>(offset), '\n'));
}

int error_line(std::string_view text, size_t offset) {
  if (!text.empty() && offset >= text.size()) offset = text.size() - 1;
  return line_at(text, offset);
}

std::string where(const std::string& name, int line) {
  return name + ":" + std::to_string(line) + ": ";
}

std::string stem(const std::string& name) {
  const size_t slash = name.find_last_of('/');
  std::string base = slash == std::string::npos ? name : name.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base.resize(dot);
  return base;
}

std::string quote_value(std::string_view value) {
  constexpr size_t kMax = 40;
  if (value.size() > kMax) return "'" + std::string(value.substr(0, kMax)) + "...'";
  return "'" + std::string(value) + "'";
}

std::string message_number(double value) {
  return std::isnan(value) ? std::string("nan") : shortest_number(value);
}

std::string limit_text(double limit) { return std::to_string(static_cast<int64_t>(limit)); }

Status read_network_file(const std::string& path, std::string* out) {
  return read_file(path, limits::kMaxNetworkFileBytes, "the network file", out);
}

Status check_for_save(const Network& network, const std::string& path) {
  const Status s = check_network(network.nodes(), network.arcs());
  if (s.ok()) return s;
  return Status::InvalidArgument("cannot write " + path + ": invalid network: " + s.message());
}

}  // namespace loopscope::network_text
