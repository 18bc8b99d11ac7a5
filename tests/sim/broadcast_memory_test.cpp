#include "sim/broadcast_memory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "sim/rng.h"
#include "sim/vehicle_memory.h"

namespace loopscope {
namespace {

using Entry = VehicleMemory::Entry;

void expect_same_entry(const Entry& x, const Entry& y) {
  EXPECT_EQ(x.node, y.node);
  EXPECT_EQ(x.source, y.source) << "node " << x.node;
  EXPECT_EQ(x.learned_s, y.learned_s) << "node " << x.node;
  EXPECT_EQ(x.severity, y.severity) << "node " << x.node;
  EXPECT_EQ(x.order, y.order) << "node " << x.node;
}

// Every view of the shared memory is the per-vehicle one's: entries, find, nodes and the
// entries a plan avoids besides each cause.
void expect_same(const VehicleMemory& expected, const BroadcastMemory& shared, int max_node) {
  std::vector<Entry> entries;
  shared.entries(&entries);
  ASSERT_EQ(entries.size(), expected.entries().size());
  for (size_t k = 0; k < entries.size(); ++k) expect_same_entry(entries[k], expected.entries()[k]);
  std::vector<int> a, b;
  shared.nodes(&a);
  expected.nodes(&b);
  EXPECT_EQ(a, b);
  for (int node = 0; node <= max_node; ++node) {
    Entry found;
    const Entry* want = expected.find(node);
    ASSERT_EQ(shared.find(node, &found), want != nullptr) << "node " << node;
    if (want) expect_same_entry(found, *want);
    std::vector<const Entry*> plan;
    expected.plan_entries(node, &plan);
    std::vector<int> plan_nodes, shared_plan;
    for (const Entry* e : plan) plan_nodes.push_back(e->node);
    for (const Entry& e : entries) {
      if (e.node != node) shared_plan.push_back(e.node);
    }
    EXPECT_EQ(shared_plan, plan_nodes) << "cause " << node;
  }
}

// What the engine does with deferred learning, by hand: vehicles catch up with the log (the
// per-vehicle memory with learn_all of the reports others sent), learn their own encounters
// and report some of them; reports repeat nodes with other times, severities and sources.
TEST(BroadcastMemory, GivesTheEntriesOfAVehicleMemoryFedTheSameLearns) {
  constexpr int kVehicles = 6, kNodes = 25;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    BroadcastLog log;
    std::vector<BroadcastMemory> shared(kVehicles);
    std::vector<VehicleMemory> own(kVehicles);
    for (int i = 0; i < kVehicles; ++i) {
      shared[i].reset(&log, i);
      own[i].reset(0);
    }
    std::vector<VehicleMemory::Learned> batch;
    // The log's reports with their senders, as the engine's message list holds them.
    std::vector<std::pair<VehicleMemory::Learned, int>> reports;
    std::vector<size_t> upto(kVehicles, 0);
    const auto look = [&](int i, size_t until) {
      batch.clear();
      for (size_t k = upto[i]; k < until; ++k) {
        if (reports[k].second != i) batch.push_back(reports[k].first);
      }
      own[i].learn_all(batch);
      shared[i].catch_up(until);
      upto[i] = std::max(upto[i], until);
    };
    double t = 0;
    for (int step = 0; step < 300; ++step) {
      t += 0.25;
      const int i = rng.uniform_int(0, kVehicles - 1);
      const int node = rng.uniform_int(0, kNodes - 1);
      const double severity = rng.uniform01() < 0.5 ? 1.0 : rng.uniform01();
      const int what = rng.uniform_int(0, 9);
      if (what < 4) {  // an encounter: caught up first, learned, maybe reported
        look(i, reports.size());
        own[i].learn(node, t, severity, -1);
        shared[i].learn(node, t, severity, -1);
        if (what < 3) reports.push_back({{node, t, severity, i}, i});
      } else if (what < 6) {  // a report by a vehicle outside these six
        reports.push_back({{node, t, severity, kVehicles + node % 3}, kVehicles + node % 3});
      } else if (what < 8) {  // looks at its memory (a plan): caught up with everything
        look(i, reports.size());
      } else {  // caught up only part of the way (a finished vehicle heard no more)
        look(i, std::min(reports.size(), upto[i] + static_cast<size_t>(rng.uniform_int(0, 2))));
      }
      if (reports.size() > log.size()) log.append(reports.back().first, reports.back().second);
      ASSERT_NO_FATAL_FAILURE(expect_same(own[i], shared[i], kNodes)) << "seed " << seed;
    }
    for (int i = 0; i < kVehicles; ++i) {
      look(i, reports.size());
      ASSERT_NO_FATAL_FAILURE(expect_same(own[i], shared[i], kNodes)) << "seed " << seed;
    }
  }
}

TEST(BroadcastMemory, KeepsOnlyWhereAVehicleDiffersFromTheLog) {
  BroadcastLog log;
  BroadcastMemory listener, reporter;
  listener.reset(&log, 0);
  reporter.reset(&log, 1);
  // Vehicle 1 is blocked at node 4 and reports it; others report 7, then 4 again, partial.
  reporter.learn(4, 2.0, 1.0, -1);
  log.append({4, 2.0, 1.0, 1}, 1);
  log.append({7, 3.0, 1.0, 2}, 2);
  log.append({4, 5.0, 0.5, 3}, 3);
  listener.catch_up(log.size());
  reporter.catch_up(log.size());
  EXPECT_EQ(listener.own_entries(), 0u) << "a vehicle that only listened holds the log's";
  Entry e;
  ASSERT_TRUE(listener.find(4, &e));
  EXPECT_EQ(e.source, 1) << "the first report's sender taught it";
  EXPECT_EQ(e.learned_s, 5.0) << "the last report refreshed it";
  EXPECT_EQ(e.severity, 0.5);
  EXPECT_EQ(e.order, 3u);
  ASSERT_TRUE(reporter.find(4, &e));
  EXPECT_EQ(e.source, -1) << "its own encounter";
  EXPECT_EQ(e.learned_s, 5.0);
  EXPECT_EQ(e.order, 3u) << "its own report is not learned: learn, 7, then 4";
  EXPECT_EQ(reporter.own_entries(), 1u);
  // A listener that encounters a node it was told of refreshes it, keeping the source.
  listener.learn(7, 9.0, 1.0, -1);
  ASSERT_TRUE(listener.find(7, &e));
  EXPECT_EQ(e.source, 2);
  EXPECT_EQ(e.learned_s, 9.0);
  EXPECT_EQ(e.order, 4u);
  // A report it has not caught up with is not known yet.
  log.append({9, 10.0, 1.0, 2}, 2);
  EXPECT_FALSE(listener.find(9, &e));
  listener.catch_up(log.size());
  EXPECT_TRUE(listener.find(9, &e));
  EXPECT_EQ(e.order, 5u);
}

}  // namespace
}  // namespace loopscope
