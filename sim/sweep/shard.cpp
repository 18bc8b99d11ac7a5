#include "sim/sweep/shard.h"

#include <charconv>

namespace loopscope {

int64_t ShardSpec::cells_in(int64_t cells) const {
  const int64_t k = index - 1;
  return cells > k ? (cells - 1 - k) / count + 1 : 0;
}

Status parse_shard(std::string_view text, ShardSpec* out) {
  const size_t slash = text.find('/');
  auto parse = [](std::string_view part, int* v) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), *v);
    return !part.empty() && ec == std::errc() && end == part.data() + part.size();
  };
  ShardSpec s;
  if (slash == std::string_view::npos || !parse(text.substr(0, slash), &s.index) ||
      !parse(text.substr(slash + 1), &s.count)) {
    return Status::InvalidArgument("'" + std::string(text) + "' is not K/N (for example 3/10)");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) {
    return Status::InvalidArgument("'" + std::string(text) + "' needs 1 <= K <= N");
  }
  *out = s;
  return Status::Ok();
}

}  // namespace loopscope
