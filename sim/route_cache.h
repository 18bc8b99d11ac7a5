#pragma once
// Memoised shortest paths. A path is a pure function of (network, start, destination,
// excluded set), so answering a repeated query from memory gives exactly what Dijkstra
// would: traces stay byte-identical with or without the cache. Memory-less rerouting
// asks the same few questions over and over (blocked at A: around A; at B: around B),
// which is where the simulator spends its time.

#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "sim/router.h"

namespace loopscope {

class RouteCache {
 public:
  // "router" must outlive the cache. At most `max_entries` paths are kept; when full
  // the cache is emptied (results never change, only the time to get them).
  explicit RouteCache(Router* router, size_t max_entries = 1 << 16);

  // Same contract as Router::shortest_path. REQUIRES: `excluded` is ascending.
  bool shortest_path(int s, int d, std::span<const int> excluded, std::vector<int>* path);

  size_t hits() const { return hits_; }
  size_t misses() const { return misses_; }

 private:
  struct KeyHash {
    size_t operator()(const std::vector<int>& key) const;
  };
  struct Entry {
    bool found = false;
    std::vector<int> path;
  };

  Router* router_;
  size_t max_entries_;
  std::unordered_map<std::vector<int>, Entry, KeyHash> entries_;
  std::vector<int> key_;  // reused lookup key: s, d, excluded...
  size_t hits_ = 0, misses_ = 0;
};

}  // namespace loopscope
