#include "replay/verify.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim/base/json_text.h"
#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

VerifyReport verify(const std::string& path, bool rerun = true) {
  VerifyOptions options;
  options.rerun = rerun;
  VerifyReport r;
  const Status s = verify_trace(path, options, &r);
  EXPECT_TRUE(s.ok()) << s.message();
  return r;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

TEST(Verify, TracesTheEngineWritesVerifyByMetricsAndByReRunning) {
  for (const char* name : {"two_c6.jsonl", "loop_c4.jsonl", "loop_c6.jsonl"}) {
    const VerifyReport r = verify(testing::fixture(name));
    EXPECT_TRUE(r.ok()) << name << ": " << r.trace_text << " / " << r.rerun_text;
  }
  const Scenario s = testing::paper_draw(55, 20, Pattern::kLeftRight, 0);
  for (int id = 1; id <= 6; ++id) {
    for (bool receive : {true, false}) {
      SCOPED_TRACE("config " + std::to_string(id) + (receive ? "" : " without receive lines"));
      const std::string path = testing::scratch_path("verify_ok.jsonl");
      testing::write_trace(testing::default_network(), s, config_by_id(id), path, receive);
      const VerifyReport r = verify(path);
      EXPECT_TRUE(r.complete);
      EXPECT_TRUE(r.metrics_ok()) << (r.metric_mismatches.empty() ? "" : r.metric_mismatches[0]);
      EXPECT_TRUE(r.rerun_done) << r.rerun_note;
      EXPECT_EQ(r.divergence_line, 0) << r.trace_text << "\n" << r.rerun_text;
      EXPECT_EQ(r.rerun_summary_mismatch_count, 0);
      EXPECT_TRUE(r.ok());
    }
  }
}

TEST(Verify, ASummaryNumberThatTheEventsDoNotGiveIsNamed) {
  std::vector<std::string> lines = testing::read_lines(testing::fixture("two_c6.jsonl"));
  nlohmann::ordered_json summary = nlohmann::ordered_json::parse(lines.back());
  summary["vehicles"][1]["wait_s"] = 15.5;  // the events give 16
  summary["messages"] = 3;                  // two broadcasts
  lines.back() = json_text(summary);
  const std::string path = testing::scratch_path("bad_summary.jsonl");
  testing::write_text(path, joined(lines));
  const VerifyReport r = verify(path);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.metrics_ok());
  EXPECT_EQ(r.metric_mismatch_count, 2);
  ASSERT_EQ(r.metric_mismatches.size(), 2u);
  EXPECT_EQ(r.metric_mismatches[0],
            "summary.vehicles[1].wait_s: the trace says 15.5, the events give 16.0");
  EXPECT_EQ(r.metric_mismatches[1], "summary.messages: the trace says 3, the events give 2");
  EXPECT_EQ(r.divergence_line, 0);  // the events themselves are reproduced
  EXPECT_EQ(r.rerun_summary_mismatch_count, 2);
  // Without the re-run the metric check alone still fails.
  EXPECT_FALSE(verify(path, false).ok());
}

TEST(Verify, TheReRunSaysWhereTheEventStreamDiverges) {
  // Two obstacle windows open at t 0: the engine opens them in header order. Swapped,
  // the trace is still valid, but not what the header plays back to.
  std::vector<std::string> lines = testing::read_lines(testing::fixture("two_c6.jsonl"));
  std::swap(lines[1], lines[2]);
  const std::string path = testing::scratch_path("swapped.jsonl");
  testing::write_text(path, joined(lines));
  const VerifyReport r = verify(path);
  EXPECT_TRUE(r.metrics_ok());  // same events, same metrics
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.divergence_line, 2);
  EXPECT_EQ(r.trace_text, R"({"type":"obstacle_on","t":0.0,"node":4})");
  EXPECT_EQ(r.rerun_text, R"({"type":"obstacle_on","t":0.0,"node":2})");
  EXPECT_TRUE(verify(path, false).ok());  // the metric check alone cannot see it
}

TEST(Verify, ReceiveLinesLeftOutWithoutTheHeaderSayingSoAreADivergence) {
  std::vector<std::string> lines = testing::read_lines(testing::fixture("two_c6.jsonl"));
  std::vector<std::string> kept;
  int64_t first_receive = 0;
  for (size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].find("\"type\":\"receive\"") != std::string::npos) {
      if (!first_receive) first_receive = static_cast<int64_t>(k + 1);
      continue;
    }
    kept.push_back(lines[k]);
  }
  ASSERT_GT(first_receive, 0);
  const std::string path = testing::scratch_path("no_receives.jsonl");
  testing::write_text(path, joined(kept));
  const VerifyReport r = verify(path);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.divergence_line, first_receive);
  EXPECT_EQ(r.rerun_text, R"({"type":"receive","t":4.0,"vehicle":1,"node":2,"sender":0})");

  // Saying so in the header makes it the engine's trace again.
  nlohmann::ordered_json header = nlohmann::ordered_json::parse(kept[0]);
  header["receive_events"] = false;
  kept[0] = json_text(header);
  testing::write_text(path, joined(kept));
  EXPECT_TRUE(verify(path).ok());
}

TEST(Verify, ATraceCutShortCannotVerify) {
  const VerifyReport r = verify(testing::fixture("cut_after_line_30.jsonl"));
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.complete);
  EXPECT_FALSE(r.metrics_checked);
  EXPECT_EQ(r.rerun_note, "the trace was cut short");
  EXPECT_EQ(r.divergence_line, 31);  // where its events end and the re-run's go on
  EXPECT_TRUE(r.trace_text.empty());
  ASSERT_FALSE(r.warnings.empty());
}

TEST(Verify, AMalformedTraceIsAnErrorNotAReport) {
  VerifyReport r;
  const Status s = verify_trace(testing::fixture("bad/move_no_arc.jsonl"), {}, &r);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("move_no_arc.jsonl:9: move: no arc"), std::string::npos);
}

}  // namespace
}  // namespace loopscope
