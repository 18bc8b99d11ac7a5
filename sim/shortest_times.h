#pragma once
// Free-flow shortest times from one node to every other (Dijkstra, no exclusions): the one
// search behind the landmarks' tables (sim/landmarks.h), the west-east trip times of
// `network info` (sim/boundary_trips.h) and the generator's scaling (sim/io/network_generator.h).
//
// A time is the sum of arc times along a path, added from the search's start outwards; the
// time kept is the least such sum over all paths. That least sum does not depend on the
// order ties are settled in, the heap, or where the search stops once its targets are
// settled, so every caller gets the same doubles a plain binary-heap Dijkstra gives.
// No-through nodes (sim/network.h) are reached but never passed, unless the search starts
// there.

#include <span>
#include <vector>

#include "sim/network.h"

namespace loopscope {

// A graph as CSR arrays: the arcs of node u are [first[u], first[u+1]) in other/travel,
// `other` being the head (forward arcs) or the tail (reversed arcs).
struct CsrArcs {
  std::span<const int> first;  // node_count + 1
  std::span<const int> other;
  std::span<const double> travel;
  int node_count() const { return first.empty() ? 0 : static_cast<int>(first.size()) - 1; }
};

// The network's arcs as a CSR of their own (Network hands out one arc at a time).
struct ForwardArcs {
  std::vector<int> first_out, head;
  std::vector<double> travel;
  CsrArcs view() const { return CsrArcs{first_out, head, travel}; }
};
ForwardArcs forward_arcs(const Network& network);

// One search at a time with buffers kept between searches (one per thread); only the nodes
// a search touched are reset before the next. Two queues, chosen by the arcs' times:
//  - buckets of width w/2, w the least arc time (Dial's queue widened to real times): a
//    node's bucket is final when it is reached, since every arc from it leads at least one
//    bucket further, so a bucket's nodes are settled in any order with no comparisons.
//    Taken when the longest arc spans at most kMaxBucketsPerArc buckets (the ring of
//    buckets stays small and few are empty);
//  - otherwise a 4-ary heap with decrease-key.
// Both settle each node at its least left-fold sum (the equations that fix it have one
// solution when every arc adds to a time), so they give the same doubles.
class ShortestTimes {
 public:
  static constexpr double kMaxBucketsPerArc = 4096;

  explicit ShortestTimes(int node_count);

  // Times from `source` along `arcs`. `no_through`: empty, or one flag per node. With
  // `is_target` (one flag per node) and `targets` > 0, stops once that many flagged nodes
  // are settled: then only settled nodes' times are final.
  void run(const CsrArcs& arcs, int source, std::span<const char> no_through,
           std::span<const char> is_target = {}, int targets = 0);
  // The time to v: +infinity when the search did not reach it.
  double time(int v) const { return dist_[static_cast<size_t>(v)]; }
  // Every node's time (a full search, no targets).
  const std::vector<double>& times() const { return dist_; }

 private:
  struct Entry {
    double key;
    int node;
  };
  // Which queue `arcs` get (computed once per set of arcs).
  void choose_queue(const CsrArcs& arcs);
  void reset();
  void run_heap(const CsrArcs& arcs, int source, std::span<const char> no_through,
                std::span<const char> is_target, int targets);
  void run_buckets(const CsrArcs& arcs, int source, std::span<const char> no_through,
                   std::span<const char> is_target, int targets);
  void reach(int v, double key);
  int pop();
  void sift_up(size_t i, Entry e);
  void sift_down(size_t i, Entry e);

  std::vector<double> dist_;
  std::vector<int> touched_;
  // The heap.
  std::vector<int> position_;  // in heap_, or -1
  std::vector<Entry> heap_;
  // The buckets: a ring, bucket b at ring_[b % ring_.size()]; an entry goes stale when its
  // node is reached again at a lower time.
  const double* chosen_for_ = nullptr;  // the arcs' travel times the choice was made for
  size_t chosen_size_ = 0;
  double bucket_width_ = 0;  // 0: the heap
  std::vector<std::vector<Entry>> ring_;
};

// A whole search's times (+infinity where unreachable).
std::vector<double> shortest_times(const CsrArcs& arcs, int source,
                                   std::span<const char> no_through);

}  // namespace loopscope
