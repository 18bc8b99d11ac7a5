#pragma once
// Memoised shortest paths. A path is a pure function of (network, start, destination,
// excluded set), so answering a repeated query from memory gives exactly what Dijkstra
// would: traces stay byte-identical with or without the cache. Memory-less rerouting
// asks the same few questions over and over (blocked at A: around A; at B: around B),
// which is where the simulator spends its time.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "sim/router.h"

namespace loopscope {

class RouteCache {
 public:
  // "router" must outlive the cache. At most `max_entries` paths are kept; when full
  // the cache is emptied (results never change, only the time to get them).
  // `max_tree_nodes`: kMaxTreeNodes (below), or less for a test.
  explicit RouteCache(Router* router, size_t max_entries = 1 << 16,
                      size_t max_tree_nodes = kMaxTreeNodes);

  // Same contract as Router::shortest_path. REQUIRES: `excluded` is ascending.
  bool shortest_path(int s, int d, std::span<const int> excluded, std::vector<int>* path);

  // Queries with nothing excluded (every vehicle's first plan, when it knows of no obstacle)
  // are answered from the source's shortest-path tree (Router::shortest_path_tree) once a
  // source has been asked kTreeAfterQueries times: a city's vehicles start from few zones,
  // and one search from a zone answers every destination; a tree costs a search of the whole
  // network, so a source asked once or twice (random trips) keeps asking the router. Trees
  // are kept up to `max_tree_nodes` entries in all; once they are full, other sources ask
  // the router.
  static constexpr int kTreeAfterQueries = 8;
  static constexpr size_t kMaxTreeNodes = size_t{1} << 25;

  // One query, for prefetch.
  struct Query {
    int s = 0, d = 0;
    std::vector<int> excluded;  // ascending
  };
  // Answers the queries it does not hold yet (nor would answer from a tree) on `threads`
  // threads (a Router each, built like this cache's), and keeps the answers, so that the same
  // shortest_path calls made one by one afterwards find them. The answers are what one router would
  // give, on any number of threads. Does nothing with one thread.
  void prefetch(std::span<const Query> queries, int threads);

  // The answer when the cache holds it (a kept path, or a tree already built for a query with
  // nothing excluded), without asking the router or counting a query; false when it does not.
  // *found: whether d is reached.
  bool peek(int s, int d, std::span<const int> excluded, std::vector<int>* path, bool* found);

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

  bool path_from_tree(int s, int d, std::vector<int>* path);
  static void path_in_tree(const std::vector<int>& pred, int d, std::vector<int>* path);
  bool will_use_tree(int s) const;
  bool room_for_tree() const;
  void make_key(int s, int d, std::span<const int> excluded, std::vector<int>* key) const;

  Router* router_;
  std::unordered_map<int, std::vector<int>> trees_;  // by source: predecessors
  std::unordered_map<int, int> free_queries_;        // by source: queries with nothing excluded
  size_t tree_nodes_ = 0;
  std::vector<std::unique_ptr<Router>> helpers_;  // prefetch's routers, one per extra thread
  size_t max_entries_;
  size_t max_tree_nodes_;
  std::unordered_map<std::vector<int>, Entry, KeyHash> entries_;
  std::vector<int> key_;  // reused lookup key: s, d, excluded...
  size_t hits_ = 0, misses_ = 0;
};

}  // namespace loopscope
