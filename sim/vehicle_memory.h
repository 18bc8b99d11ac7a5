#pragma once
// O_i: the obstacles one vehicle knows, and when it last learned each (docs/model.md,
// "Memory" and "Beyond the paper"). The paper's memory keeps every entry for the whole trip;
// MemoryRules may keep only the k most recently learned (capacity) or let entries lapse
// (decay: the engine schedules each entry's end and calls forget()). The engine keeps one per
// vehicle (under the paper's channel and memory rules a BroadcastMemory instead, with the same
// entries: sim/broadcast_memory.h), and so does replay's timeline (replay/timeline.h), which
// rebuilds memory from a trace's events by these same rules: a capacity's evictions are not
// trace lines of their own.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "sim/mechanisms.h"

namespace loopscope {

class VehicleMemory {
 public:
  // 32 bytes (the two ints side by side): 100,000 vehicles may each hold hundreds.
  struct Entry {
    int node = -1;
    int source = -1;         // the vehicle whose report taught it; -1: its own encounter
    double learned_s = 0.0;  // when it was last observed or received
    double severity = 1.0;   // of the obstacle reported there (1: it blocks)
    uint64_t order = 0;      // learning order: the larger, the more recent
  };

  // Empties the memory; keeps at most `capacity` entries (0: unbounded).
  void reset(int capacity);

  // Learns `node` at t, or refreshes it (it becomes the most recent). With a capacity, the
  // least recently learned entry makes room: its node is returned, else -1. *added says
  // whether the node is new.
  int learn(int node, double t, double severity, int source, bool* added = nullptr);
  // What one learn() call is given.
  struct Learned {
    int node = -1;
    double t = 0.0;
    double severity = 1.0;
    int source = -1;
  };
  // The same entries as learn() for each of `batch` in order (a refreshed entry keeps its
  // source and takes the last time and severity), sorting the batch and merging it once
  // instead of inserting one by one. With a capacity it is those learn() calls.
  void learn_all(std::span<const Learned> batch);

  // Drops `node`; false when it was not there.
  bool forget(int node);

  const Entry* find(int node) const;
  bool contains(int node) const { return find(node) != nullptr; }
  bool empty() const { return entries_.empty(); }
  // Ascending by node.
  std::span<const Entry> entries() const { return entries_; }
  // The nodes, ascending.
  void nodes(std::vector<int>* out) const;

  // The entries a plan avoids: every entry, or with a capacity k the k - 1 most recent ones
  // other than `cause` (the obstacle at hand, which the plan avoids besides: docs/model.md
  // "Memory capacity"). In ascending node order.
  void plan_entries(int cause, std::vector<const Entry*>* out) const;

 private:
  std::vector<Entry> entries_;  // ascending by node
  std::vector<Entry> merged_;   // learn_all's buffers
  std::vector<std::pair<int, uint32_t>> order_scratch_;
  int capacity_ = 0;
  uint64_t next_order_ = 0;
};

}  // namespace loopscope
