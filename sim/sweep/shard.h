#pragma once
// Slicing a sweep into N disjoint shards for a cluster (docs/sweep.md "Sharding").
// The unit is the cell, so the six configurations of a cell stay together and share one draw
// (common random numbers); cells go to shards round-robin by cell index: cell c belongs to
// shard (c mod N) + 1. Round-robin rather than contiguous blocks because grid order puts the
// heavy (many-vehicle) cells last: each shard gets a similar mix.

#include <cstdint>
#include <string>
#include <string_view>

#include "sim/base/status.h"

namespace loopscope {

struct ShardSpec {
  int index = 1;  // K, 1-based
  int count = 1;  // N

  bool whole() const { return count == 1; }
  bool contains_cell(int64_t cell) const { return cell % count == index - 1; }
  // The number of the first `cells` cells that belong to this shard.
  int64_t cells_in(int64_t cells) const;
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// Parses "K/N" with 1 <= K <= N.
Status parse_shard(std::string_view text, ShardSpec* out);

}  // namespace loopscope
