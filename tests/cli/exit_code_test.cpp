#include "cli/exit_code.h"

#include <gtest/gtest.h>

namespace loopscope {
namespace {

TEST(ExitCode, ABadArgumentIsAUsageErrorAndEverythingElseARuntimeError) {
  EXPECT_EQ(exit_code(Status::Ok()), 0);
  EXPECT_EQ(exit_code(Status::InvalidArgument("x")), 2);
  EXPECT_EQ(exit_code(Status::NotFound("x")), 1);
  EXPECT_EQ(exit_code(Status::IoError("x")), 1);
  EXPECT_EQ(exit_code(Status::Corrupt("x")), 1);
  EXPECT_EQ(exit_code(Status::LimitExceeded("x")), 1);
}

TEST(ExitCode, AFailureNamesTheCommand) {
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(report_failure("sweep", Status::InvalidArgument("trials: must be at least 1")), 2);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "loopscope sweep: trials: must be at least 1\n");
}

TEST(ExitCode, PrefixKeepsTheKind) {
  const Status s = Status::NotFound("no loop").prefixed("trace.jsonl: ");
  EXPECT_EQ(s.kind(), StatusKind::kNotFound);
  EXPECT_EQ(s.message(), "trace.jsonl: no loop");
  EXPECT_TRUE(Status::Ok().prefixed("x").ok());
}

}  // namespace
}  // namespace loopscope
