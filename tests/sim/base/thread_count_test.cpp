#include "sim/base/thread_count.h"

#include <gtest/gtest.h>

#include <thread>

namespace loopscope {
namespace {

TEST(ThreadCount, ZeroOrLessMeansOnePerCore) {
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  EXPECT_EQ(core_count(), cores > 0 ? cores : 1);
  EXPECT_EQ(threads_or_cores(0), core_count());
  EXPECT_EQ(threads_or_cores(-3), core_count());
  EXPECT_EQ(threads_or_cores(5), 5);
}

TEST(ThreadCount, NoMoreThreadsThanItems) {
  EXPECT_EQ(threads_for_items(8, 3), 3);
  EXPECT_EQ(threads_for_items(2, 100), 2);
  EXPECT_EQ(threads_for_items(4, 0), 1);  // nothing to do still takes one thread
  EXPECT_EQ(threads_for_items(0, 1'000'000), core_count());
}

}  // namespace
}  // namespace loopscope
