#include "cli/command_line.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace loopscope {
namespace {

TEST(NearestWord, TyposTranspositionsAndWordsCutShort) {
  const std::vector<std::string> subs = {"info", "state", "events", "loops", "verify", "clip"};
  EXPECT_EQ(nearest_word("lops", subs), "loops");
  EXPECT_EQ(nearest_word("lopos", subs), "loops");  // two letters swapped
  EXPECT_EQ(nearest_word("evnts", subs), "events");
  EXPECT_EQ(nearest_word("ver", subs), "verify");  // cut short
  EXPECT_EQ(nearest_word("zebra", subs), "");
  EXPECT_EQ(nearest_word("x", subs), "");
  EXPECT_EQ(nearest_word("--vehicle", {"--vehicles", "--obstacles"}), "--vehicles");
  EXPECT_EQ(nearest_word("--obstacle", {"--vehicles", "--obstacles"}), "--obstacles");
}

// A small tree like loopscope's: the first unknown word is found at any depth, and words
// that are values or positionals are not mistaken for commands.
class UnknownWords : public ::testing::Test {
 protected:
  UnknownWords() {
    CLI::App* replay = app_.add_subcommand("replay");
    CLI::App* state = replay->add_subcommand("state");
    state->add_option("trace", trace_);
    state->add_option("--at", at_);
    replay->add_subcommand("loops")->add_option("trace", trace_);
    CLI::App* run = app_.add_subcommand("run");
    run->add_option("--vehicles", vehicles_);
    run->add_option("--focus", focus_);
    run->add_flag("--json", json_);
  }
  std::string Check(std::vector<std::string> words) {
    words.insert(words.begin(), "loopscope");
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    return unknown_word_message(app_, static_cast<int>(argv.size()), argv.data());
  }
  CLI::App app_;
  std::string trace_;
  double at_ = 0;
  int vehicles_ = 0;
  std::vector<int> focus_;
  bool json_ = false;
};

TEST_F(UnknownWords, KnownCommandLinesPass) {
  EXPECT_EQ(Check({"replay", "state", "t.jsonl", "--at", "5"}), "");
  EXPECT_EQ(Check({"replay", "state", "--at=5", "t.jsonl"}), "");
  EXPECT_EQ(Check({"run", "--vehicles", "-3"}), "");  // a negative value, not an option
  EXPECT_EQ(Check({"run", "--focus", "1", "2", "3", "--json"}), "");
  EXPECT_EQ(Check({"run", "--", "--anything"}), "");
}

TEST_F(UnknownWords, TheFirstUnknownWordIsNamedWithItsLevel) {
  EXPECT_EQ(Check({"replay", "lops", "t.jsonl"}),
            "loopscope replay: unknown subcommand 'lops' (one of: state, loops); did you mean "
            "'loops'? (see loopscope replay --help)");
  EXPECT_EQ(Check({"rpelay"}),
            "loopscope: unknown subcommand 'rpelay' (one of: replay, run); did you mean "
            "'replay'? (see loopscope --help)");
  EXPECT_EQ(Check({"replay", "state", "t.jsonl", "--att", "5"}),
            "loopscope replay state: unknown option '--att'; did you mean '--at'? (see loopscope "
            "replay state --help)");
  EXPECT_EQ(Check({"run", "--vehicle=5"}),
            "loopscope run: unknown option '--vehicle'; did you mean '--vehicles'? (see "
            "loopscope run --help)");
}

}  // namespace
}  // namespace loopscope
