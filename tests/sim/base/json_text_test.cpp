#include "sim/base/json_text.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace loopscope {
namespace {

TEST(JsonText, SameBytesAsDumpCompactAndIndented) {
  const nlohmann::ordered_json v = {
      {"type", "header"},   {"n", 3},         {"big", 18446744073709551615ull},
      {"neg", -12},         {"x", 36.5},      {"flag", true},
      {"none", nullptr},    {"empty", nlohmann::ordered_json::object()},
      {"list", {1, 2.0, "a\"b\\c\n\t\x01"}}, {"nested", {{"e", nlohmann::ordered_json::array()}}},
      {"utf8", "Zürich → Köln"}};
  EXPECT_EQ(json_text(v), v.dump());
  EXPECT_EQ(json_text(v, 2), v.dump(2));
  EXPECT_EQ(json_text(v, 0), v.dump(0));
  const nlohmann::json sorted = nlohmann::json::parse(v.dump());
  EXPECT_EQ(json_text(sorted, 4), sorted.dump(4));
}

TEST(JsonText, BytesThatAreNotUtf8BecomeTheReplacementCharacter) {
  std::string out;
  append_json_string(&out, std::string("a\xff" "b\xc3", 4));
  EXPECT_EQ(out, "\"a\\ufffdb\\ufffd\"");
  EXPECT_TRUE(nlohmann::json::accept(out));
}

TEST(JsonText, NumbersUseTheSharedFormatter) {
  EXPECT_EQ(json_text(nlohmann::json(41.124461579442404)), "41.1244615794424");
  EXPECT_EQ(json_text(nlohmann::json::array({2.0, 0.0001})), "[2.0,0.0001]");
}

}  // namespace
}  // namespace loopscope
