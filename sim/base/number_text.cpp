#include "sim/base/number_text.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace loopscope {

void append_json_number(std::string* out, double value) {
  if (!std::isfinite(value)) {
    out->append("null");
    return;
  }
  // The shortest digits d1..dn and exponent from to_chars's scientific form, then the
  // layout: value = 0.d1..dn * 10^k.
  std::array<char, 32> buf;
  const auto result =
      std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::scientific);
  const char* p = buf.data();
  if (*p == '-') {
    out->push_back('-');
    ++p;
  }
  std::array<char, 20> digits;
  int n = 0;
  while (*p != 'e') {
    if (*p != '.') digits[n++] = *p;
    ++p;
  }
  int exponent = 0;
  std::from_chars(p + 1 + (p[1] == '+'), result.ptr, exponent);
  const int k = exponent + 1;
  constexpr int kMinExp = -4, kMaxExp = 15;
  if (n <= k && k <= kMaxExp) {  // 1200.0
    out->append(digits.data(), n);
    out->append(k - n, '0');
    out->append(".0");
  } else if (0 < k && k <= kMaxExp) {  // 12.34
    out->append(digits.data(), k);
    out->push_back('.');
    out->append(digits.data() + k, n - k);
  } else if (kMinExp < k && k <= 0) {  // 0.0012
    out->append("0.");
    out->append(-k, '0');
    out->append(digits.data(), n);
  } else {  // 1.2e+20, 1e-05
    out->push_back(digits[0]);
    if (n > 1) {
      out->push_back('.');
      out->append(digits.data() + 1, n - 1);
    }
    char e[16];
    const int x = k - 1;
    std::snprintf(e, sizeof(e), "e%c%02d", x < 0 ? '-' : '+', x < 0 ? -x : x);
    out->append(e);
  }
}

std::string json_number(double value) {
  std::string text;
  append_json_number(&text, value);
  return text;
}

std::string shortest_number(double value) {
  if (std::isnan(value)) return "";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 32> buf;
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return std::string(buf.data(), result.ptr);
}

std::string fixed_number(double value, int decimals) {
  if (std::isnan(value)) return "";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 400> buf;
  auto result =
      std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) return shortest_number(value);
  std::string text(buf.data(), result.ptr);
  // "-0.0" reads as a sign where there is no value; print it as "0.0".
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

}  // namespace loopscope
