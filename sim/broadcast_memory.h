#pragma once
// O_i under the paper's channel and memory rules (docs/model.md, "Rules" and "Memory"): no
// capacity, no decay, every report at once to every vehicle that talks, and believed. Then a
// vehicle's O_i is every report broadcast before it last looked (but its own), plus its own
// encounters, so the reports are kept once, in order, in one BroadcastLog, and each vehicle's
// BroadcastMemory keeps a cursor into it and only the entries where it differs from what the
// log alone would give (its own encounters, mostly). Every entry it gives (node, source,
// learned_s, severity, order) is the one a VehicleMemory without capacity would hold after
// the same learns (tests/sim/broadcast_memory_test.cpp), in a few entries per vehicle instead
// of one per report: at 100,000 vehicles and 500 reports, 50 million entries fewer.
// Where the rules make what vehicles hear differ (capacity, decay, trust, range, latency,
// loss, relays, false reports) the engine keeps a VehicleMemory per vehicle instead.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/vehicle_memory.h"

namespace loopscope {

// The run's reports in sending order, each stored once; append-only.
class BroadcastLog {
 public:
  void clear();
  // A report: what its listeners learn (source: who first sent it), and who sent this copy,
  // who does not learn it from the log.
  void append(const VehicleMemory::Learned& report, int sender);
  size_t size() const { return reports_.size(); }

 private:
  friend class BroadcastMemory;
  struct Report {
    VehicleMemory::Learned learned;
    int sender = -1;
  };
  // A reported node and its reports' positions in the log, ascending.
  struct Reported {
    int node = -1;
    std::vector<uint32_t> reports;
  };
  const Reported* reported(int node) const;

  std::vector<Report> reports_;
  std::vector<Reported> nodes_;  // ascending by node
};

// One vehicle's O_i: the log's reports before its cursor that others sent, and its own learns,
// in the order they came.
class BroadcastMemory {
 public:
  using Entry = VehicleMemory::Entry;

  // Empty, at the log's start. `self`: the vehicle, whose own reports it does not learn.
  // `log` must outlive it.
  void reset(const BroadcastLog* log, int self);

  // Learns the log's reports from the cursor up to `until` (at most its size), but the ones
  // `self` sent, in order: VehicleMemory::learn_all of them.
  // REQUIRES: `self` sent reports only of nodes it had learned (an encounter is learned
  // before it is reported).
  void catch_up(size_t until);
  size_t cursor() const { return cursor_; }

  // VehicleMemory::learn (no capacity): learns `node` at t, or refreshes it keeping its source.
  void learn(int node, double t, double severity, int source);

  // The entry of `node` into *out; false when it is not known.
  bool find(int node, Entry* out) const;
  // Every entry, ascending by node (VehicleMemory::entries, which without a capacity are
  // also its plan_entries, besides the cause).
  void entries(std::vector<Entry>* out) const;
  // The nodes, ascending.
  void nodes(std::vector<int>* out) const;
  // How many entries it holds of its own, where it differs from the log (for tests).
  size_t own_entries() const { return own_.size(); }

 private:
  // What the log gives for `node` with the reports before `upto` read: the first report's
  // source, the last one's time and severity, and the vehicle's order of learning it.
  Entry logged(const BroadcastLog::Reported& node, size_t upto) const;
  // The vehicle's order number of its learn of the log's report at `position`.
  uint64_t order_of(uint32_t position) const;
  // Drops its own entry at `it` when the log gives the same (cursor: upto).
  void drop_if_logged(std::vector<Entry>::iterator it, size_t upto);

  const BroadcastLog* log_ = nullptr;
  int self_ = -1;
  size_t cursor_ = 0;
  uint64_t learns_ = 0;            // learn() calls and reports learned: VehicleMemory's order
  std::vector<Entry> own_;         // where it differs from the log, ascending by node
  std::vector<uint32_t> sent_;     // positions before the cursor of reports it sent
  std::vector<uint32_t> learned_;  // the cursor at each learn() call, ascending
};

}  // namespace loopscope
