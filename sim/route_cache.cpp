#include "sim/route_cache.h"

#include <algorithm>

namespace loopscope {

RouteCache::RouteCache(Router* router, size_t max_entries)
    : router_(router), max_entries_(max_entries) {}

size_t RouteCache::KeyHash::operator()(const std::vector<int>& key) const {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int v : key) {
    h ^= static_cast<uint64_t>(static_cast<uint32_t>(v)) + 0x9e3779b97f4a7c15ULL + (h << 6) +
         (h >> 2);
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
  if (key_.size() == 2 && path_from_tree(s, d, path)) {
    ++hits_;
    return !path->empty();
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

// Answers from s's tree, building it on the second query from s; false: ask the router.
bool RouteCache::path_from_tree(int s, int d, std::vector<int>* path) {
  auto tree = trees_.find(s);
  if (tree == trees_.end()) {
    if (++free_queries_[s] < 2) return false;
    const size_t n = router_->node_count();
    if (tree_nodes_ + n > kMaxTreeNodes) {
      trees_.clear();
      tree_nodes_ = 0;
    }
    tree = trees_.emplace(s, std::vector<int>()).first;
    router_->shortest_path_tree(s, &tree->second);
    tree_nodes_ += n;
  }
  const std::vector<int>& pred = tree->second;
  path->clear();
  if (pred[static_cast<size_t>(d)] == Router::kUnreached) return true;  // no route: empty path
  for (int v = d; v != -1; v = pred[static_cast<size_t>(v)]) path->push_back(v);
  std::reverse(path->begin(), path->end());
  return true;
}

}  // namespace loopscope
