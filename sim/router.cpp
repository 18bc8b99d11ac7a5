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
  if (landmarks_) {
    bound_.resize(network.node_count(), 0.0);
    back_settled_stamp_.resize(network.node_count(), 0);
    back_seen_stamp_.resize(network.node_count(), 0);
    back_dist_.resize(network.node_count(), 0.0);
    back_bound_.resize(network.node_count(), 0.0);
    bounds_stamp_.resize(network.node_count(), 0);
    bounds_.resize(network.node_count());
    chain_ = chain_flags(network, landmarks_->reverse());
  }
}

// A node on a chain: passable, with exactly two passable neighbours (counting arcs both
// ways), at most one arc to and one from each, none of them free. Entered from one, its only
// way on is to the other, so the search walks it instead of settling it. Arcs to and from
// no-through nodes (zones) do not count: a route passes none, so only the query's own end
// among them is ever offered (relax_astar, settle_backward).
std::vector<char> Router::chain_flags(const Network& network, const ReverseArcs& reverse) {
  const std::vector<char>& no_through = network.no_through_flags();
  const auto passable = [&](int v) { return no_through.empty() || !no_through[v]; };
  std::vector<char> flags(static_cast<size_t>(network.node_count()), 0);
  for (int v = 0; v < network.node_count(); ++v) {
    if (!passable(v)) continue;
    int neighbours[2] = {-1, -1}, count = 0;
    bool chain = true;
    // Each side's passable ends, at most two and no two alike (two arcs to one neighbour
    // would be two ways on).
    const auto take_side = [&](auto arcs) {
      int ends[2] = {-1, -1}, n = 0;
      arcs([&](int w, double travel) {
        if (!passable(w)) return;
        if (w == v || !(travel > 0.0) || n == 2 || w == ends[0]) {
          chain = false;
          return;
        }
        ends[n++] = w;
        if (w == neighbours[0] || w == neighbours[1]) return;
        if (count == 2) {
          chain = false;
        } else {
          neighbours[count++] = w;
        }
      });
    };
    take_side([&](auto take) {
      for (int a = network.first_out(v); a < network.first_out(v + 1); ++a) {
        take(network.head(a), network.travel(a));
      }
    });
    take_side([&](auto take) {
      for (int a = reverse.first_in[v]; a < reverse.first_in[v + 1]; ++a) {
        take(reverse.tail[a], reverse.travel[a]);
      }
    });
    flags[static_cast<size_t>(v)] = chain && count == 2 ? 1 : 0;
  }
  return flags;
}

// A 4-ary heap: half as deep as a binary one, and a node's four children share a cache line
// or two. (key, node) orders items totally, so any heap pops them in the same order, and the
// paths do not depend on its shape.
constexpr size_t kHeapArity = 4;

void Router::push(std::vector<HeapItem>& heap, HeapItem item) {
  heap.push_back(item);
  size_t i = heap.size() - 1;
  while (i > 0) {
    const size_t parent = (i - 1) / kHeapArity;
    if (!before(item, heap[parent])) break;
    heap[i] = heap[parent];
    i = parent;
  }
  heap[i] = item;
}

Router::HeapItem Router::pop(std::vector<HeapItem>& heap) {
  const HeapItem top = heap.front();
  const HeapItem last = heap.back();
  heap.pop_back();
  const size_t n = heap.size();
  if (n == 0) return top;
  size_t i = 0;
  for (;;) {
    const size_t first = kHeapArity * i + 1;
    if (first >= n) break;
    size_t best = first;
    for (size_t c = first + 1; c < std::min(first + kHeapArity, n); ++c) {
      if (before(heap[c], heap[best])) best = c;
    }
    if (!before(heap[best], last)) break;
    heap[i] = heap[best];
    i = best;
  }
  heap[i] = last;
  return top;
}

void Router::begin_query(int s, int d, std::span<const int> excluded) {
  if (++stamp_ == 0) {  // wrapped: clear the stamps once every 2^32 queries
    std::fill(seen_stamp_.begin(), seen_stamp_.end(), 0);
    std::fill(excluded_stamp_.begin(), excluded_stamp_.end(), 0);
    std::fill(settled_stamp_.begin(), settled_stamp_.end(), 0);
    std::fill(back_settled_stamp_.begin(), back_settled_stamp_.end(), 0);
    std::fill(back_seen_stamp_.begin(), back_seen_stamp_.end(), 0);
    std::fill(bounds_stamp_.begin(), bounds_stamp_.end(), 0);
    stamp_ = 1;
  }
  for (int v : excluded) {
    if (v != s && v != d) excluded_stamp_[v] = stamp_;
  }
  heap_.clear();
  source_ = s;
  last_settled_ = 0;
  last_walked_ = 0;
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

void Router::shortest_path_tree(int s, std::vector<int>* pred) {
  begin_query(s, -1, {});
  dijkstra(s, -1);
  pred->assign(static_cast<size_t>(network_.node_count()), kUnreached);
  for (int v = 0; v < network_.node_count(); ++v) {
    if (settled_stamp_[v] == stamp_) (*pred)[static_cast<size_t>(v)] = pred_[v];
  }
}

void Router::write_path(int d, std::vector<int>* path) const {
  for (int v = d; v != -1; v = pred_[v]) path->push_back(v);
  std::reverse(path->begin(), path->end());
}

bool Router::dijkstra(int s, int d) {
  const uint32_t stamp = stamp_;
  push(heap_, {0.0, 0.0, s});
  while (!heap_.empty()) {
    const HeapItem item = pop(heap_);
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
        push(heap_, {nd, nd, v});
      }
    }
  }
  return false;
}

// The landmarks whose bounds are best at the source; the source's and the destination's rows
// read once. At a no-through end (a zone) the rows are its connectors' (end_times).
void Router::choose_landmarks(int s, int d) {
  const int k_count = landmarks_->count();
  from_to_d_.assign(landmarks_->from_row(d), landmarks_->from_row(d) + k_count);
  s_to_.assign(landmarks_->to_row(s), landmarks_->to_row(s) + k_count);
  end_times(d, /*into_d=*/true, &d_to_);
  end_times(s, /*into_d=*/false, &from_to_s_);
  std::vector<std::pair<double, int>> ranked;
  ranked.reserve(static_cast<size_t>(k_count));
  for (int k = 0; k < k_count; ++k) {
    const double a = from_to_s_[k] == kInf ? -kInf : from_to_d_[k] - from_to_s_[k];
    const double b = d_to_[k] == kInf ? -kInf : s_to_[k] - d_to_[k];
    ranked.push_back({-std::max(a, b), k});  // best first, then the lower index
  }
  std::sort(ranked.begin(), ranked.end());
  active_.clear();
  for (int k = 0; k < std::min(k_count, kActiveLandmarks); ++k) active_.push_back(ranked[k].second);
}

// The times a bound through a landmark L joins at an end e of the query: d(e,L) at the
// destination (into_d), d(L,e) at the source. A bound joins two paths at that node, so it must
// be passable; a zone (no-through) is not, but every path to it ends with one of its in-arcs
// (u, e) and every path from it starts with an out-arc (e, w), and those connectors' nodes
// may be joined at (or are the path's other end). So for a zone
//   d(v,e) >= d(v,L) - max over u of (d(u,L) - travel(u,e))   (v != e), and
//   d(e,v) >= d(L,v) - max over w of (d(L,w) - travel(e,w))   (v != e):
// the max stands for d(e,L) (d(L,e)) in the bounds; +infinity (no bound) when a connector's
// time is. Without this every bound at a zone end would be lost (its connectors are often
// free, so the zone's own times would bound nothing).
void Router::end_times(int e, bool into_d, std::vector<double>* out) const {
  const int k_count = landmarks_->count();
  if (passable(e)) {
    const double* row = into_d ? landmarks_->to_row(e) : landmarks_->from_row(e);
    out->assign(row, row + k_count);
    return;
  }
  out->assign(static_cast<size_t>(k_count), -kInf);
  const auto take = [&](int joined, double travel) {
    const double* row = into_d ? landmarks_->to_row(joined) : landmarks_->from_row(joined);
    for (int k = 0; k < k_count; ++k) {
      const double t = row[k] == kInf ? kInf : row[k] - travel;
      (*out)[static_cast<size_t>(k)] = std::max((*out)[static_cast<size_t>(k)], t);
    }
  };
  if (into_d) {
    const ReverseArcs& r = landmarks_->reverse();
    for (int a = r.first_in[e]; a < r.first_in[e + 1]; ++a) take(r.tail[a], r.travel[a]);
  } else {
    for (int a = network_.first_out(e); a < network_.first_out(e + 1); ++a) {
      take(network_.head(a), network_.travel(a));
    }
  }
  for (double& t : *out) {
    if (t == -kInf) t = kInf;  // no connector: no bound
  }
}

bool Router::passable(int v) const { return no_through_.empty() || !no_through_[v]; }

// Lower bounds on the time from v to d and from s to v, each the max over the active
// landmarks L of the two triangle bounds (sim/landmarks.h):
//   to d:   d(L,d) - d(L,v) and d(v,L) - d(d,L);
//   from s: d(L,v) - d(L,s) and d(s,L) - d(v,L);
// where defined; +infinity when v provably cannot reach d (be reached from s). Not shrunk.
// Computed once per node and query (both searches and both phases ask).
const Router::NodeBounds& Router::node_bounds(int v) {
  NodeBounds& b = bounds_[v];
  if (bounds_stamp_[v] == stamp_) return b;
  bounds_stamp_[v] = stamp_;
  b = {0.0, 0.0};
  // A bound through d(L,v) or d(v,L) joins at v, which needs v passable: at a no-through
  // source (a zone) L's way to d may need to pass it, and the bound would be too large.
  const bool join_at_v = passable(v);
  const double* from_v = landmarks_->from_row(v);
  const double* to_v = landmarks_->to_row(v);
  const bool at_d = v == target_, at_s = v == source_;
  // An infinite time makes its term -infinity or NaN, which std::max(best, term) ignores, so
  // only the joins need a test (the common passable node takes the loop without one).
  if (join_at_v && !at_d && !at_s) {
    double to_d = 0.0, from_s = 0.0;
    for (int k : active_) {
      const double from = from_v[k], to = to_v[k];
      to_d = std::max(to_d, from_to_d_[k] - from);
      to_d = std::max(to_d, to - d_to_[k]);
      from_s = std::max(from_s, from - from_to_s_[k]);
      from_s = std::max(from_s, s_to_[k] - to);
    }
    b = {to_d, from_s};
    return b;
  }
  for (int k : active_) {
    const double from = from_v[k], to = to_v[k];
    if (!at_d) {
      if (join_at_v) b.to_d = std::max(b.to_d, from_to_d_[k] - from);
      b.to_d = std::max(b.to_d, to - d_to_[k]);
    }
    if (!at_s) {
      b.from_s = std::max(b.from_s, from - from_to_s_[k]);
      if (join_at_v) b.from_s = std::max(b.from_s, s_to_[k] - to);
    }
  }
  return b;
}

// One line of each row: the processor fetches the next line along (16 doubles are two), and
// asking for both was no faster on either benchmark network.
void Router::prefetch_bounds(int v) const {
  __builtin_prefetch(landmarks_->from_row(v));
  __builtin_prefetch(landmarks_->to_row(v));
}

double Router::shrunk(double bound) { return bound == kInf ? kInf : bound * (1.0 - kBoundShrink); }

// The potential of the first phase: half the bound to d less half the bound from s (Ikeda's
// average potential, consistent both ways, so each search settles nodes at their exact
// times); +infinity when v cannot be on an s-d path. The search back uses its negation.
double Router::potential(int v) {
  if (v != source_ && v != target_ && !passable(v)) return 0.0;  // never expanded: no need
  const NodeBounds& b = node_bounds(v);
  if (b.to_d == kInf || b.from_s == kInf) return kInf;
  return 0.5 * (b.to_d - b.from_s);
}

// The forward search's key offset for v: the potential in the first phase; in the second a
// lower bound (shrunk) from what the search back proved: exact inside it, and outside it its
// radius less v's backward potential, or the landmarks' bound if larger.
double Router::lower_bound(int v) {
  if (!second_phase_) return potential(v);
  // A node that may not be passed is never expanded, so it needs no bound (and the
  // landmarks' would join paths at it).
  if (v != source_ && !passable(v)) return 0.0;
  if (back_settled_stamp_[v] == stamp_) return shrunk(back_dist_[v]);
  // The radius bounds a node because the search back would have put it in its heap before
  // the node's shortest way on was proved; a chain node it only walks, so the radius bounds
  // none of them. (The forward search puts one in its heap only when it leads from a zone
  // source: relax_astar.)
  if (walks(v)) return shrunk(node_bounds(v).to_d);
  if (back_radius_ == kInf) return kInf;  // the search back found every node that reaches d
  double best = node_bounds(v).to_d;
  if (best == kInf) return kInf;
  const double p = potential(v);
  if (p != kInf) best = std::max(best, back_radius_ + p);  // back key >= radius: -p is v's
  return shrunk(best);
}

void Router::meet(int v) {
  if (back_seen_stamp_[v] == stamp_ && seen_stamp_[v] == stamp_ &&
      (passable(v) || v == source_ || v == target_)) {
    meeting_ = std::min(meeting_, dist_[v] + back_dist_[v]);
  }
}

bool Router::walks(int v) const { return chain_[v] && v != source_ && v != target_; }

// Offers v the distance nd through u, as Dijkstra's relaxation of the arc (u, v) would; true
// when v's distance fell (or v was first seen), so the arcs out of it need relaxing too. A
// node the search walks (`walk`) is not put in the heap and needs no bound. Inline: it is the
// search's inner loop, and a call per arc cost the grid's queries 5%.
inline bool Router::offer_forward(int u, int v, double nd, bool walk) {
  const uint32_t stamp = stamp_;
  if (seen_stamp_[v] != stamp) {
    const double h = walk ? kInf : lower_bound(v);
    seen_stamp_[v] = stamp;
    bound_[v] = h;
    dist_[v] = nd;
    pred_[v] = u;
    if (h != kInf) push(heap_, {nd + h, nd, v});
    meet(v);
    return true;
  }
  if (nd < dist_[v]) {
    dist_[v] = nd;
    pred_[v] = u;
    settled_stamp_[v] = 0;  // settled too early (a rounding-level inconsistency): again
    if (bound_[v] != kInf) push(heap_, {nd + bound_[v], nd, v});
    meet(v);
    return true;
  }
  if (nd == dist_[v] && pred_[v] != u) {
    // Dijkstra's tie rule: the predecessor first in (dist, index) order, and only one
    // Dijkstra would have settled before v.
    const int p = pred_[v];
    const double du = dist_[u];
    const bool before_pred = du < dist_[p] || (du == dist_[p] && u < p);
    const bool before_v = du < nd || u < v;
    if (before_pred && before_v) pred_[v] = u;
  }
  return false;
}

// Relaxes u's out-arcs. A node that may not be passed is offered only when it is the
// destination: Dijkstra would settle it, but never expand it, so it is no one's predecessor.
// Along a chain (chain_flags) the relaxation goes on at once, node by node, to the chain's
// far end, which is put in the heap: Dijkstra would settle the chain's nodes in turn, each
// with one arc on, and reach the same distances and predecessors. Their distances are final
// when they matter: a chain node is a tie's predecessor only at the distance it was walked
// with (a shorter one would have come through the node it leads to).
void Router::relax_astar(int u) {
  const uint32_t stamp = stamp_;
  // The neighbours' landmark rows, asked for together before the first is needed: on a city
  // network they are not in cache, and one load after another would wait for each in turn.
  // (A chain's nodes need no bound.)
  for (int a = network_.first_out(u); a < network_.first_out(u + 1); ++a) {
    if (!chain_[network_.head(a)]) prefetch_bounds(network_.head(a));
  }
  for (int a = network_.first_out(u); a < network_.first_out(u + 1); ++a) {
    int from = u, v = network_.head(a);
    double nd = dist_[u] + network_.travel(a);
    // The source keeps no predecessor, as in Dijkstra (settled first, never updated): a
    // zero-time arc back into it (a zone's free connectors) would otherwise be a tie.
    while (excluded_stamp_[v] != stamp && v != source_ && (passable(v) || v == target_)) {
      // Entered from a zone (the source), a chain node has two ways on: settled as others.
      const bool walk = walks(v) && passable(from);
      if (!offer_forward(from, v, nd, walk) || !walk) break;
      int on = -1;
      for (int b = network_.first_out(v); b < network_.first_out(v + 1); ++b) {
        const int w = network_.head(b);
        if (passable(w)) {
          if (w != from) on = b;
        } else if (w == target_) {  // never excluded
          offer_forward(v, w, dist_[v] + network_.travel(b), false);
        }
      }
      if (on < 0) break;
      ++last_walked_;
      from = v;
      nd = dist_[v] + network_.travel(on);
      v = network_.head(on);
    }
  }
}

// Offers u the time nd to the destination, as the search back relaxes an arc into u; true
// when u's time fell (or u was first seen). As offer_forward.
inline bool Router::offer_backward(int u, double nd, bool walk) {
  if (back_seen_stamp_[u] != stamp_) {
    back_seen_stamp_[u] = stamp_;
    const double p = walk ? kInf : potential(u);
    back_bound_[u] = p == kInf ? kInf : -p;
  } else if (!(nd < back_dist_[u])) {
    return false;
  }
  back_dist_[u] = nd;
  back_settled_stamp_[u] = 0;
  if (back_bound_[u] != kInf) push(back_heap_, {nd + back_bound_[u], nd, u});
  meet(u);
  return true;
}

// One step of the search back from d along reversed arcs, an A* towards s, with the
// query's exclusions; a node is passed when its in-arcs are followed (d, the path's end,
// may be a no-through node).
void Router::settle_backward() {
  const ReverseArcs& r = landmarks_->reverse();
  const uint32_t stamp = stamp_;
  const HeapItem item = pop(back_heap_);
  const int v = item.node;
  back_settled_stamp_[v] = stamp;
  ++last_settled_;
  if (v != target_ && !passable(v)) return;
  for (int a = r.first_in[v]; a < r.first_in[v + 1]; ++a) {
    if (!chain_[r.tail[a]]) prefetch_bounds(r.tail[a]);
  }
  for (int a = r.first_in[v]; a < r.first_in[v + 1]; ++a) {
    int from = v, u = r.tail[a];
    double nd = item.dist + r.travel[a];
    // Zones and chains as the forward search has them (relax_astar).
    while (excluded_stamp_[u] != stamp && (passable(u) || u == source_)) {
      const bool walk = walks(u) && passable(from);
      if (!offer_backward(u, nd, walk) || !walk) break;
      int on = -1;
      for (int b = r.first_in[u]; b < r.first_in[u + 1]; ++b) {
        const int w = r.tail[b];
        if (passable(w)) {
          if (w != from) on = b;
        } else if (w == source_) {  // never excluded
          offer_backward(w, back_dist_[u] + r.travel[b], false);
        }
      }
      if (on < 0) break;
      ++last_walked_;
      from = u;
      nd = back_dist_[u] + r.travel[on];
      u = r.tail[on];
    }
  }
}

void Router::settle_forward() {
  const HeapItem item = pop(heap_);
  const int u = item.node;
  settled_stamp_[u] = stamp_;
  ++last_settled_;
  if (u == target_ || (u != source_ && !passable(u))) return;
  relax_astar(u);
}

// Drops the entries at the top of a heap that a shorter distance or a settle made stale.
void Router::drop_stale() {
  while (!heap_.empty() && (settled_stamp_[heap_.front().node] == stamp_ ||
                            heap_.front().dist != dist_[heap_.front().node])) {
    pop(heap_);
  }
  while (!back_heap_.empty() && (back_settled_stamp_[back_heap_.front().node] == stamp_ ||
                                 back_heap_.front().dist != back_dist_[back_heap_.front().node])) {
    pop(back_heap_);
  }
}

// Phase 1: both searches in turn, until their next keys add up to the best s-d length met.
// False when one runs out before they meet: d cannot be reached.
bool Router::search_both_ways(int s, int d) {
  second_phase_ = false;
  meeting_ = kInf;
  const double hs = lower_bound(s);
  if (hs == kInf) return false;
  bound_[s] = hs;
  push(heap_, {hs, 0.0, s});
  back_seen_stamp_[d] = stamp_;
  back_dist_[d] = 0.0;
  const double pd = potential(d);
  if (pd == kInf) return false;
  back_bound_[d] = -pd;
  push(back_heap_, {back_bound_[d], 0.0, d});
  meet(d);
  for (bool forward = true;; forward = !forward) {
    drop_stale();
    if (heap_.empty() || back_heap_.empty()) return meeting_ != kInf;
    if (heap_.front().key + back_heap_.front().key >= meeting_) return true;
    if (forward) {
      settle_forward();
    } else {
      settle_backward();
    }
  }
}

// Phase 2: the forward search goes on with what the search back proved, its open nodes
// given their new bounds.
void Router::start_second_phase() {
  drop_stale();
  back_radius_ = back_heap_.empty() ? kInf : back_heap_.front().key;
  second_phase_ = true;
  std::vector<HeapItem> open;
  open.swap(heap_);
  heap_.clear();
  for (const HeapItem& item : open) {
    const int v = item.node;
    if (settled_stamp_[v] == stamp_ || item.dist != dist_[v]) continue;
    bound_[v] = lower_bound(v);
    if (bound_[v] != kInf) push(heap_, {item.dist + bound_[v], item.dist, v});
  }
  open.clear();
  open.swap(heap_spare_);  // keep the capacity of both buffers
  heap_spare_.swap(open);
}

bool Router::astar(int s, int d) {
  target_ = d;
  if (s == d) return true;
  back_heap_.clear();
  choose_landmarks(s, d);
  if (!search_both_ways(s, d)) return false;
  start_second_phase();
  bool found = settled_stamp_[d] == stamp_;
  // Once d is settled: the largest key still worth settling (tie predecessors).
  double limit = found ? dist_[d] + kTieMargin * std::max(1.0, dist_[d]) : kInf;
  while (!heap_.empty()) {
    const HeapItem item = pop(heap_);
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
    if (u != s && !passable(u)) continue;
    relax_astar(u);
  }
  return found;
}

}  // namespace loopscope
