#include "sim/route_cache.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <unordered_set>

namespace loopscope {

RouteCache::RouteCache(Router* router, size_t max_entries, size_t max_tree_nodes)
    : router_(router), max_entries_(max_entries), max_tree_nodes_(max_tree_nodes) {}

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
  make_key(s, d, excluded, &key_);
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

bool RouteCache::peek(int s, int d, std::span<const int> excluded, std::vector<int>* path,
                      bool* found) {
  make_key(s, d, excluded, &key_);
  if (key_.size() == 2) {
    if (const auto tree = trees_.find(s); tree != trees_.end()) {
      path_in_tree(tree->second, d, path);
      *found = !path->empty();
      return true;
    }
  }
  const auto it = entries_.find(key_);
  if (it == entries_.end()) return false;
  *path = it->second.path;
  *found = it->second.found;
  return true;
}

void RouteCache::make_key(int s, int d, std::span<const int> excluded,
                          std::vector<int>* key) const {
  key->clear();
  key->push_back(s);
  key->push_back(d);
  for (int v : excluded) {
    if (v != s && v != d) key->push_back(v);  // O' = O \ {s, d}: same query, same key
  }
}

void RouteCache::prefetch(std::span<const Query> queries, int threads) {
  if (threads < 2) return;
  // The queries not held yet, each once.
  std::vector<std::vector<int>> keys;
  std::vector<size_t> todo;
  std::unordered_set<std::vector<int>, KeyHash> seen;
  for (size_t k = 0; k < queries.size(); ++k) {
    std::vector<int> key;
    make_key(queries[k].s, queries[k].d, queries[k].excluded, &key);
    if (entries_.count(key) > 0) continue;
    if (key.size() == 2 && will_use_tree(queries[k].s)) continue;  // trees answer free queries
    if (!seen.insert(key).second) continue;
    keys.push_back(std::move(key));
    todo.push_back(k);
  }
  if (todo.size() < 2) return;
  if (entries_.size() + todo.size() > max_entries_) entries_.clear();
  while (static_cast<int>(helpers_.size()) < threads - 1) {
    helpers_.push_back(std::make_unique<Router>(router_->network(), router_->landmarks()));
  }
  std::vector<Entry> answers(todo.size());
  std::atomic<size_t> next{0};
  const auto work = [&](Router* router) {
    for (size_t k = next++; k < todo.size(); k = next++) {
      const Query& q = queries[todo[k]];
      answers[k].found = router->shortest_path(q.s, q.d, q.excluded, &answers[k].path);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t + 1 < threads; ++t) {
    pool.emplace_back(work, helpers_[static_cast<size_t>(t)].get());
  }
  work(router_);
  for (std::thread& t : pool) t.join();
  for (size_t k = 0; k < todo.size(); ++k) {
    entries_.emplace(std::move(keys[k]), std::move(answers[k]));
  }
}

// Whether the next query from s with nothing excluded is answered from s's tree.
bool RouteCache::will_use_tree(int s) const {
  if (trees_.count(s) > 0) return true;
  const auto asked = free_queries_.find(s);
  const int before = asked == free_queries_.end() ? 0 : asked->second;
  return before + 1 >= kTreeAfterQueries && room_for_tree();
}

// Whether one more tree fits in max_tree_nodes_. The trees kept are never dropped for another:
// once more sources had been asked often than trees fit, emptying all of them made every
// such source build its tree again on its next query, a search of the whole network each
// time (on a 102,400-node grid, a second 100,000-vehicle run on one engine took 75 s instead
// of 44 s).
bool RouteCache::room_for_tree() const {
  return tree_nodes_ + router_->node_count() <= max_tree_nodes_;
}

// Answers from s's tree, building it on the kTreeAfterQueries-th query from s; false: ask the
// router.
bool RouteCache::path_from_tree(int s, int d, std::vector<int>* path) {
  auto tree = trees_.find(s);
  if (tree == trees_.end()) {
    const bool build = will_use_tree(s);  // one rule for this and prefetch
    ++free_queries_[s];
    if (!build) return false;
    tree = trees_.emplace(s, std::vector<int>()).first;
    router_->shortest_path_tree(s, &tree->second);
    tree_nodes_ += router_->node_count();
  }
  path_in_tree(tree->second, d, path);
  return true;
}

// The path to d in a tree of predecessors; empty when the tree does not reach d.
void RouteCache::path_in_tree(const std::vector<int>& pred, int d, std::vector<int>* path) {
  path->clear();
  if (pred[static_cast<size_t>(d)] == Router::kUnreached) return;
  for (int v = d; v != -1; v = pred[static_cast<size_t>(v)]) path->push_back(v);
  std::reverse(path->begin(), path->end());
}

}  // namespace loopscope
