#include "sim/vehicle_memory.h"

#include <gtest/gtest.h>

#include <vector>

#include "sim/rng.h"

namespace loopscope {
namespace {

void expect_same(const VehicleMemory& a, const VehicleMemory& b) {
  ASSERT_EQ(a.entries().size(), b.entries().size());
  for (size_t k = 0; k < a.entries().size(); ++k) {
    const VehicleMemory::Entry &x = a.entries()[k], &y = b.entries()[k];
    EXPECT_EQ(x.node, y.node);
    EXPECT_EQ(x.learned_s, y.learned_s);
    EXPECT_EQ(x.severity, y.severity);
    EXPECT_EQ(x.source, y.source);
    EXPECT_EQ(x.order, y.order);
  }
}

TEST(VehicleMemory, LearnsNodesAscendingAndRefreshesKeepingTheFirstSource) {
  VehicleMemory m;
  m.reset(0);
  bool added = false;
  m.learn(7, 1.0, 1.0, 3, &added);
  EXPECT_TRUE(added);
  m.learn(2, 2.0, 0.5, -1);
  m.learn(7, 5.0, 0.25, 9, &added);
  EXPECT_FALSE(added);
  ASSERT_EQ(m.entries().size(), 2u);
  EXPECT_EQ(m.entries()[0].node, 2);
  EXPECT_EQ(m.find(7)->learned_s, 5.0);
  EXPECT_EQ(m.find(7)->severity, 0.25);
  EXPECT_EQ(m.find(7)->source, 3) << "a refresh keeps who taught it first";
  EXPECT_TRUE(m.forget(2));
  EXPECT_FALSE(m.contains(2));
}

TEST(VehicleMemory, LearningABatchGivesTheEntriesOfLearningOneByOne) {
  for (int capacity : {0, 3}) {
    Rng rng(static_cast<uint64_t>(17 + capacity));
    VehicleMemory one_by_one, batched;
    one_by_one.reset(capacity);
    batched.reset(capacity);
    double t = 0;
    for (int round = 0; round < 30; ++round) {
      std::vector<VehicleMemory::Learned> batch;
      const int size = rng.uniform_int(0, 12);
      for (int k = 0; k < size; ++k) {
        t += 0.5;
        // Few nodes, so that batches repeat nodes and meet entries learned before.
        batch.push_back({rng.uniform_int(0, 20), t, rng.uniform01(), rng.uniform_int(-1, 5)});
      }
      for (const VehicleMemory::Learned& l : batch) {
        one_by_one.learn(l.node, l.t, l.severity, l.source);
      }
      batched.learn_all(batch);
      expect_same(one_by_one, batched);
      if (round % 7 == 3) {  // an own encounter between batches
        one_by_one.learn(5, t, 1.0, -1);
        batched.learn(5, t, 1.0, -1);
      }
    }
  }
}

}  // namespace
}  // namespace loopscope
