#include "sim/base/json_text.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace loopscope {
namespace {

TEST(JsonText, SameBytesAsDumpCompactAndIndented) {
  const nlohmann::ordered_json v = {
      {"type", "header"},   {"n", 3},         {"big", 9007199254740992ull},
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

TEST(JsonText, IntegersPast2To53AreStringsAndReadBackEitherWay) {
  EXPECT_EQ(json_text(nlohmann::json(9007199254740992ull)), "9007199254740992");
  EXPECT_EQ(json_text(nlohmann::json(9007199254740993ull)), "\"9007199254740993\"");
  EXPECT_EQ(json_text(nlohmann::json(419170509131007882ull)), "\"419170509131007882\"");
  EXPECT_EQ(json_text(nlohmann::json(int64_t{-9007199254740993})), "\"-9007199254740993\"");
  EXPECT_EQ(json_text(nlohmann::json(int64_t{-9007199254740992})), "-9007199254740992");
  uint64_t v = 0;
  ASSERT_TRUE(json_uint64(nlohmann::json::parse("\"419170509131007882\""), &v));
  EXPECT_EQ(v, 419170509131007882u);
  ASSERT_TRUE(json_uint64(nlohmann::json::parse("419170509131007882"), &v));
  EXPECT_EQ(v, 419170509131007882u);
  EXPECT_FALSE(json_uint64(nlohmann::json::parse("\"12x\""), &v));
  EXPECT_FALSE(json_uint64(nlohmann::json::parse("\"\""), &v));
  EXPECT_FALSE(json_uint64(nlohmann::json::parse("-3"), &v));
  EXPECT_FALSE(json_uint64(nlohmann::json::parse("\"99999999999999999999\""), &v));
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
