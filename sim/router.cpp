#include "sim/router.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace loopscope {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Landmarks used per query: those with the best bounds at the source. More tighten the
// bound a little and cost a little more per node.
constexpr int kActiveLandmarks = 6;
// Lower bounds are shrunk by this fraction, so that rounding in the landmark times (sums of
// doubles in another order) can never make a bound exceed the true remaining time.
constexpr double kBoundShrink = 1e-9;
// After the destination, nodes whose key is within this fraction of its distance are still
// settled: they may be a tie's predecessor (see shortest_path).
constexpr double kTieMargin = 1e-9;

}  // namespace

Router::Router(const Network& network, const Landmarks* landmarks)
    : network_(network),
      landmarks_(landmarks != nullptr && landmarks->count() > 0 ? landmarks : nullptr),
      no_through_(network.no_through_flags()),
      seen_stamp_(network.node_count(), 0),
      excluded_stamp_(network.node_count(), 0),
      settled_stamp_(network.node_count(), 0),
      dist_(network.node_count(), 0.0),
      pred_(network.node_count(), -1) {
  heap_.reserve(network.arc_count() + 1);
  if (landmarks_) bound_.resize(network.node_count(), 0.0);
}

void Router::push(HeapItem item) {
  heap_.push_back(item);
  size_t i = heap_.size() - 1;
  while (i > 0) {
    const size_t parent = (i - 1) / 2;
    if (!before(heap_[i], heap_[parent])) break;
    std::swap(heap_[i], heap_[parent]);
    i = parent;
  }
}

Router::HeapItem Router::pop() {
  const HeapItem top = heap_.front();
  heap_.front() = heap_.back();
  heap_.pop_back();
  const size_t n = heap_.size();
  size_t i = 0;
  for (;;) {
    const size_t l = 2 * i + 1;
    if (l >= n) break;
    size_t best = l;
    if (l + 1 < n && before(heap_[l + 1], heap_[l])) best = l + 1;
    if (!before(heap_[best], heap_[i])) break;
    std::swap(heap_[i], heap_[best]);
    i = best;
  }
  return top;
}

void Router::begin_query(int s, int d, std::span<const int> excluded) {
  if (++stamp_ == 0) {  // wrapped: clear the stamps once every 2^32 queries
    std::fill(seen_stamp_.begin(), seen_stamp_.end(), 0);
    std::fill(excluded_stamp_.begin(), excluded_stamp_.end(), 0);
    std::fill(settled_stamp_.begin(), settled_stamp_.end(), 0);
    stamp_ = 1;
  }
  for (int v : excluded) {
    if (v != s && v != d) excluded_stamp_[v] = stamp_;
  }
  heap_.clear();
  source_ = s;
  last_settled_ = 0;
  seen_stamp_[s] = stamp_;
  dist_[s] = 0.0;
  pred_[s] = -1;
}

bool Router::shortest_path(int s, int d, std::span<const int> excluded, std::vector<int>* path) {
  path->clear();
  begin_query(s, d, excluded);
  const bool found = landmarks_ ? astar(s, d) : dijkstra(s, d);
  if (!found) return false;
  last_distance_ = dist_[d];
  write_path(d, path);
  return true;
}

void Router::write_path(int d, std::vector<int>* path) const {
  for (int v = d; v != -1; v = pred_[v]) path->push_back(v);
  std::reverse(path->begin(), path->end());
}

bool Router::dijkstra(int s, int d) {
  const uint32_t stamp = stamp_;
  push({0.0, 0.0, s});
  while (!heap_.empty()) {
    const HeapItem item = pop();
    const int u = item.node;
    if (settled_stamp_[u] == stamp || item.dist > dist_[u]) continue;  // stale entry
    settled_stamp_[u] = stamp;
    ++last_settled_;
    if (u == d) return true;
    if (u != s && !no_through_.empty() && no_through_[u]) continue;  // may end here, not pass
    for (int a = network_.first_out(u); a < network_.first_out(u + 1); ++a) {
      const int v = network_.head(a);
      if (excluded_stamp_[v] == stamp || settled_stamp_[v] == stamp) continue;
      const double nd = item.dist + network_.travel(a);
      if (seen_stamp_[v] != stamp || nd < dist_[v]) {
        seen_stamp_[v] = stamp;
        dist_[v] = nd;
        pred_[v] = u;
        push({nd, nd, v});
      }
    }
  }
  return false;
}

// The landmarks whose bounds are best at the source; the destination's rows read once.
void Router::choose_landmarks(int s, int d) {
  const int k_count = landmarks_->count();
  from_to_d_.assign(landmarks_->from_row(d), landmarks_->from_row(d) + k_count);
  d_to_.assign(landmarks_->to_row(d), landmarks_->to_row(d) + k_count);
  std::vector<std::pair<double, int>> ranked;
  ranked.reserve(static_cast<size_t>(k_count));
  const double* from_s = landmarks_->from_row(s);
  const double* to_s = landmarks_->to_row(s);
  for (int k = 0; k < k_count; ++k) {
    const double a = from_s[k] == kInf ? -kInf : from_to_d_[k] - from_s[k];
    const double b = d_to_[k] == kInf ? -kInf : to_s[k] - d_to_[k];
    ranked.push_back({-std::max(a, b), k});  // best first, then the lower index
  }
  std::sort(ranked.begin(), ranked.end());
  active_.clear();
  for (int k = 0; k < std::min(k_count, kActiveLandmarks); ++k) active_.push_back(ranked[k].second);
}

// max over the active landmarks L of d(L,d) - d(L,v) and d(v,L) - d(d,L), where defined
// (docs in sim/landmarks.h); +infinity when v provably cannot reach d.
double Router::lower_bound(int v) const {
  const double* from_v = landmarks_->from_row(v);
  const double* to_v = landmarks_->to_row(v);
  double best = 0.0;
  for (int k : active_) {
    if (from_v[k] != kInf) best = std::max(best, from_to_d_[k] - from_v[k]);
    if (d_to_[k] != kInf) best = std::max(best, to_v[k] - d_to_[k]);
  }
  return best == kInf ? kInf : best * (1.0 - kBoundShrink);
}

void Router::relax_astar(int u, double du) {
  const uint32_t stamp = stamp_;
  for (int a = network_.first_out(u); a < network_.first_out(u + 1); ++a) {
    const int v = network_.head(a);
    if (excluded_stamp_[v] == stamp) continue;
    const double nd = du + network_.travel(a);
    if (seen_stamp_[v] != stamp) {
      const double h = lower_bound(v);
      seen_stamp_[v] = stamp;
      bound_[v] = h;
      dist_[v] = nd;
      pred_[v] = u;
      if (h != kInf) push({nd + h, nd, v});
    } else if (nd < dist_[v]) {
      dist_[v] = nd;
      pred_[v] = u;
      settled_stamp_[v] = 0;  // settled too early (a rounding-level inconsistency): again
      if (bound_[v] != kInf) push({nd + bound_[v], nd, v});
    } else if (nd == dist_[v] && pred_[v] != u) {
      // Dijkstra's tie rule: the predecessor first in (dist, index) order, and only one
      // Dijkstra would have settled before v.
      const int p = pred_[v];
      const bool before_pred = du < dist_[p] || (du == dist_[p] && u < p);
      const bool before_v = du < nd || u < v;
      if (before_pred && before_v) pred_[v] = u;
    }
  }
}

bool Router::astar(int s, int d) {
  choose_landmarks(s, d);
  const double hs = lower_bound(s);
  if (hs == kInf) return false;
  bound_[s] = hs;
  push({hs, 0.0, s});
  double limit = kInf;  // once d is settled: the largest key still worth settling
  bool found = false;
  while (!heap_.empty()) {
    const HeapItem item = pop();
    if (item.key > limit) break;
    const int u = item.node;
    if (settled_stamp_[u] == stamp_ || item.dist != dist_[u]) continue;  // stale entry
    settled_stamp_[u] = stamp_;
    ++last_settled_;
    if (u == d) {
      found = true;
      limit = dist_[d] + kTieMargin * std::max(1.0, dist_[d]);
      continue;
    }
    if (u != s && !no_through_.empty() && no_through_[u]) continue;
    relax_astar(u, dist_[u]);
  }
  return found;
}

}  // namespace loopscope
