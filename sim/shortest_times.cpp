#include "sim/shortest_times.h"

#include <cstdint>
#include <limits>

namespace loopscope {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr size_t kArity = 4;
}  // namespace

ForwardArcs forward_arcs(const Network& network) {
  ForwardArcs f;
  f.first_out.resize(static_cast<size_t>(network.node_count()) + 1);
  for (int u = 0; u <= network.node_count(); ++u) f.first_out[u] = network.first_out(u);
  f.head.resize(static_cast<size_t>(network.arc_count()));
  f.travel.resize(static_cast<size_t>(network.arc_count()));
  for (int a = 0; a < network.arc_count(); ++a) {
    f.head[a] = network.head(a);
    f.travel[a] = network.travel(a);
  }
  return f;
}

ShortestTimes::ShortestTimes(int node_count)
    : dist_(static_cast<size_t>(node_count), kInf),
      position_(static_cast<size_t>(node_count), -1) {}

void ShortestTimes::sift_up(size_t i, Entry e) {
  while (i > 0) {
    const size_t parent = (i - 1) / kArity;
    if (!(e.key < heap_[parent].key)) break;
    heap_[i] = heap_[parent];
    position_[static_cast<size_t>(heap_[i].node)] = static_cast<int>(i);
    i = parent;
  }
  heap_[i] = e;
  position_[static_cast<size_t>(e.node)] = static_cast<int>(i);
}

void ShortestTimes::sift_down(size_t i, Entry e) {
  const size_t n = heap_.size();
  for (;;) {
    const size_t child = kArity * i + 1;
    if (child >= n) break;
    size_t best = child;
    const size_t end = child + kArity < n ? child + kArity : n;
    for (size_t c = child + 1; c < end; ++c) {
      if (heap_[c].key < heap_[best].key) best = c;
    }
    if (!(heap_[best].key < e.key)) break;
    heap_[i] = heap_[best];
    position_[static_cast<size_t>(heap_[i].node)] = static_cast<int>(i);
    i = best;
  }
  heap_[i] = e;
  position_[static_cast<size_t>(e.node)] = static_cast<int>(i);
}

// v's time drops to `key`: into the heap, or up in it.
void ShortestTimes::reach(int v, double key) {
  const size_t at = static_cast<size_t>(v);
  if (dist_[at] == kInf) touched_.push_back(v);
  dist_[at] = key;
  if (position_[at] < 0) {
    heap_.push_back(Entry{key, v});
    sift_up(heap_.size() - 1, heap_.back());
  } else {
    sift_up(static_cast<size_t>(position_[at]), Entry{key, v});
  }
}

int ShortestTimes::pop() {
  const int top = heap_.front().node;
  position_[static_cast<size_t>(top)] = -1;
  const Entry last = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) sift_down(0, last);
  return top;
}

void ShortestTimes::choose_queue(const CsrArcs& arcs) {
  if (arcs.travel.data() == chosen_for_ && arcs.travel.size() == chosen_size_) return;
  chosen_for_ = arcs.travel.data();
  chosen_size_ = arcs.travel.size();
  bucket_width_ = 0;
  ring_.clear();
  if (arcs.travel.empty()) return;
  double least = arcs.travel[0], most = arcs.travel[0];
  for (double t : arcs.travel) {
    least = t < least ? t : least;
    most = t > most ? t : most;
  }
  // Half the least time: a time's rounding can never bring an arc's end back into the
  // bucket it left (times are far below 2^50 widths).
  const double width = least / 2;
  if (!(width > 0) || most / width > kMaxBucketsPerArc) return;
  bucket_width_ = width;
  // An arc from bucket b ends in bucket b + 1 to b + most / width + 1 (+ 1 for rounding):
  // never in the bucket being emptied, never past the ring.
  ring_.resize(static_cast<size_t>(most / width) + 3);
}

void ShortestTimes::reset() {
  for (int v : touched_) dist_[static_cast<size_t>(v)] = kInf;
  touched_.clear();
  for (const Entry& e : heap_) position_[static_cast<size_t>(e.node)] = -1;  // an early stop's
  heap_.clear();
  for (std::vector<Entry>& b : ring_) b.clear();
}

void ShortestTimes::run(const CsrArcs& arcs, int source, std::span<const char> no_through,
                        std::span<const char> is_target, int targets) {
  choose_queue(arcs);
  reset();
  if (bucket_width_ > 0) {
    run_buckets(arcs, source, no_through, is_target, targets);
  } else {
    run_heap(arcs, source, no_through, is_target, targets);
  }
}

void ShortestTimes::run_heap(const CsrArcs& arcs, int source, std::span<const char> no_through,
                             std::span<const char> is_target, int targets) {
  reach(source, 0.0);
  int left = targets;
  const bool stops = targets > 0 && !is_target.empty();
  while (!heap_.empty()) {
    const int u = pop();
    const size_t at = static_cast<size_t>(u);
    if (stops && is_target[at] && --left == 0) break;
    if (u != source && !no_through.empty() && no_through[at]) continue;
    const double d = dist_[at];
    const int end = arcs.first[at + 1];
    for (int a = arcs.first[at]; a < end; ++a) {
      const int v = arcs.other[static_cast<size_t>(a)];
      const double nd = d + arcs.travel[static_cast<size_t>(a)];
      // A settled node never improves (nd >= d >= its time), so no settled flag is needed.
      if (nd < dist_[static_cast<size_t>(v)]) reach(v, nd);
    }
  }
}

void ShortestTimes::run_buckets(const CsrArcs& arcs, int source, std::span<const char> no_through,
                                std::span<const char> is_target, int targets) {
  const size_t ring = ring_.size();
  const double width = bucket_width_;
  const auto bucket_of = [width](double t) { return static_cast<uint64_t>(t / width); };
  dist_[static_cast<size_t>(source)] = 0.0;
  touched_.push_back(source);
  ring_[0].push_back(Entry{0.0, source});
  size_t queued = 1;
  int left = targets;
  const bool stops = targets > 0 && !is_target.empty();
  for (uint64_t b = 0; queued > 0; ++b) {
    std::vector<Entry>& bucket = ring_[b % ring];
    // Arcs from this bucket lead to later buckets only, so it does not grow while emptied.
    while (!bucket.empty()) {
      const Entry e = bucket.back();
      bucket.pop_back();
      --queued;
      const size_t at = static_cast<size_t>(e.node);
      // Reached again at a lower time (or settled from that later entry): stale.
      if (e.key != dist_[at]) continue;
      if (stops && is_target[at] && --left == 0) return;
      if (e.node != source && !no_through.empty() && no_through[at]) continue;
      const double d = e.key;
      const int end = arcs.first[at + 1];
      for (int a = arcs.first[at]; a < end; ++a) {
        const size_t v = static_cast<size_t>(arcs.other[static_cast<size_t>(a)]);
        const double nd = d + arcs.travel[static_cast<size_t>(a)];
        if (nd < dist_[v]) {
          if (dist_[v] == kInf) touched_.push_back(static_cast<int>(v));
          dist_[v] = nd;
          ring_[bucket_of(nd) % ring].push_back(Entry{nd, static_cast<int>(v)});
          ++queued;
        }
      }
    }
  }
}

std::vector<double> shortest_times(const CsrArcs& arcs, int source,
                                   std::span<const char> no_through) {
  ShortestTimes search(arcs.node_count());
  search.run(arcs, source, no_through);
  return search.times();
}

}  // namespace loopscope
