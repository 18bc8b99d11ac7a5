#pragma once
// Shared by the network file tests (graphml_test, network_json_test, network_files_test):
// the fixture files, exact network comparison, tricky networks that a writer could get wrong,
// the table-driven bad-file check and a scratch folder per test.

#include <unistd.h>

#include <bit>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/base/status.h"
#include "sim/network.h"

namespace loopscope::testing {

namespace fs = std::filesystem;

inline std::string data_path(const std::string& relative) {
  return std::string(LOOPSCOPE_TEST_DATA) + "/networks/" + relative;
}

inline uint64_t bits(double v) { return std::bit_cast<uint64_t>(v); }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Exact comparison: the writers promise bit-identical doubles, so EXPECT_DOUBLE_EQ is too lax.
inline void ExpectSameNetwork(const Network& a, const Network& b) {
  EXPECT_EQ(a.name(), b.name());
  ASSERT_EQ(a.node_count(), b.node_count());
  for (int v = 0; v < a.node_count(); ++v) {
    SCOPED_TRACE("node " + std::to_string(v));
    EXPECT_EQ(a.node(v).id, b.node(v).id);
    EXPECT_EQ(bits(a.node(v).x), bits(b.node(v).x));
    EXPECT_EQ(bits(a.node(v).y), bits(b.node(v).y));
  }
  ASSERT_EQ(a.arc_count(), b.arc_count());
  for (int i = 0; i < a.arc_count(); ++i) {
    SCOPED_TRACE("arc " + std::to_string(i));
    EXPECT_EQ(a.arcs()[i].from, b.arcs()[i].from);
    EXPECT_EQ(a.arcs()[i].to, b.arcs()[i].to);
    EXPECT_EQ(bits(a.arcs()[i].travel_s), bits(b.arcs()[i].travel_s));
  }
}

inline void ExpectArc(const Network& g, int i, int from, int to, double travel_s) {
  SCOPED_TRACE("arc " + std::to_string(i));
  ASSERT_LT(i, g.arc_count());
  EXPECT_EQ(g.arcs()[i].from, from);
  EXPECT_EQ(g.arcs()[i].to, to);
  EXPECT_EQ(bits(g.arcs()[i].travel_s), bits(travel_s))
      << g.arcs()[i].travel_s << " vs " << travel_s;
}

// Doubles that shortest-form printing could get wrong, ids that need XML escaping, -0.0.
inline Network TrickyTwoWayNetwork() {
  const double third = 1.0 / 3.0;
  std::vector<Node> nodes = {{"25364271", -122.41700000000001, 37.776299999999999},
                             {"a<&>\"'b", 0.1 + 0.2, -0.0},
                             {"n 2", 1e15 + 0.5, third},
                             {"\xC3\xA9t\xC3\xA9", 5e-324, 123456789.123456789}};
  std::vector<Arc> arcs = {{0, 1, 0.1 + 0.2}, {1, 0, 0.1 + 0.2}, {1, 2, third}, {2, 1, third},
                           {2, 3, 1e-300},    {3, 2, 1e-300},    {3, 0, 2.4},   {0, 3, 2.4},
                           {0, 1, 7.0},       {1, 0, 7.0}};  // a parallel segment
  return Network("tricky \"one\" & <two>", std::move(nodes), std::move(arcs));
}

inline Network OneWayNetwork() {
  std::vector<Node> nodes = {{"a", 0, 0}, {"b", 3, 4}, {"c", 3, 4}};       // b and c coincide
  std::vector<Arc> arcs = {{0, 1, 5.0},       {1, 0, 5.0000000000000009},  // not the same time
                           {1, 2, 0.1 + 0.7}, {2, 0, 1.0 / 7.0},
                           {0, 1, 5.0},       {2, 2, 3.0}};  // parallel, self-loop
  return Network("one-way", std::move(nodes), std::move(arcs));
}

// A malformed fixture and what its error must say: every message names file, line and
// problem, and *out stays as it was.
struct BadInput {
  const char* file;  // under tests/data/networks/bad/
  int line;
  std::vector<std::string> words;
};

inline void PrintTo(const BadInput& c, std::ostream* os) { *os << c.file; }

// Loads the fixture with `load` into a sentinel network and checks the message and that the
// sentinel is untouched.
template <typename Load>
void ExpectRefused(const BadInput& c, Load load) {
  const std::string path = data_path(std::string("bad/") + c.file);
  ASSERT_TRUE(fs::exists(path)) << path;
  Network g("sentinel", {{"s", 1.0, 2.0}}, {});
  const Status s = load(path, &g);
  ASSERT_FALSE(s.ok()) << "loaded " << c.file;
  const std::string& m = s.message();
  EXPECT_NE(m.find(std::string(c.file) + ":" + std::to_string(c.line) + ": "), std::string::npos)
      << m;
  for (const std::string& w : c.words) EXPECT_NE(m.find(w), std::string::npos) << w << " in: " << m;
  EXPECT_EQ(g.name(), "sentinel");
  EXPECT_EQ(g.node_count(), 1);
  EXPECT_EQ(g.arc_count(), 0);
}

inline std::string CaseName(const ::testing::TestParamInfo<BadInput>& info) {
  std::string name = info.param.file;
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

// Text in memory that a reader must refuse, naming `line` and every one of `words`.
struct BadText {
  const char* label;
  std::string text;
  int line;
  std::vector<std::string> words;
};

template <typename Parse>
void ExpectTextRefused(const BadText& c, const std::string& name, Parse parse) {
  SCOPED_TRACE(c.label);
  Network g;
  const Status s = parse(c.text, name, &g);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(name + ":" + std::to_string(c.line) + ": "), std::string::npos)
      << s.message();
  for (const std::string& w : c.words) {
    EXPECT_NE(s.message().find(w), std::string::npos) << w << " in: " << s.message();
  }
  EXPECT_EQ(g.node_count(), 0);
}

// One scratch folder per test and process: ctest may run tests in parallel.
class NetworkFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("loopscope_network_io_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  bool OnlyFileIs(const std::string& name) const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    return names == std::vector<std::string>{name};
  }
  fs::path dir_;
};

}  // namespace loopscope::testing
