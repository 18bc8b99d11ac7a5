#include "sim/route_cache.h"

namespace loopscope {

RouteCache::RouteCache(Router* router, size_t max_entries)
    : router_(router), max_entries_(max_entries) {}

size_t RouteCache::KeyHash::operator()(const std::vector<int>& key) const {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int v : key) {
    h ^= static_cast<uint64_t>(static_cast<uint32_t>(v)) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  }
  return static_cast<size_t>(h);
}

bool RouteCache::shortest_path(int s, int d, std::span<const int> excluded,
                               std::vector<int>* path) {
  key_.clear();
  key_.push_back(s);
  key_.push_back(d);
  for (int v : excluded) {
    if (v != s && v != d) key_.push_back(v);  // O' = O \ {s, d}: same query, same key
  }
  if (auto it = entries_.find(key_); it != entries_.end()) {
    ++hits_;
    *path = it->second.path;
    return it->second.found;
  }
  ++misses_;
  const bool found = router_->shortest_path(s, d, excluded, path);
  if (entries_.size() >= max_entries_) entries_.clear();
  entries_.emplace(key_, Entry{found, *path});
  return found;
}

}  // namespace loopscope
