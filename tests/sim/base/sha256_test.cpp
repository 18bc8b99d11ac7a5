// SHA-256 against FIPS 180-4's examples (and the NIST "million a" vector), on the SHA
// extensions where the processor has them and on the portable code, fed whole and in pieces.
#include "sim/base/sha256.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace loopscope {
namespace {

struct Vector {
  std::string message;
  const char* digest;
};

std::vector<Vector> fips_vectors() {
  return {
      {"", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"},
      {"abc", "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"},
      {"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq",
       "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"},
      {"abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrl"
       "mnopqrsmnopqrstnopqrstu",
       "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1"},
      {std::string(1000000, 'a'),
       "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0"},
  };
}

class Sha256Test : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override { Sha256::force_portable(GetParam()); }
  void TearDown() override { Sha256::force_portable(false); }
};

TEST_P(Sha256Test, FipsExamples) {
  for (const Vector& v : fips_vectors()) {
    EXPECT_EQ(sha256_hex(v.message), v.digest) << v.message.substr(0, 60);
  }
}

TEST_P(Sha256Test, PiecesOfAnySizeGiveTheSameDigest) {
  for (const Vector& v : fips_vectors()) {
    for (size_t piece : {1, 3, 63, 64, 65, 1000}) {
      Sha256 h;
      for (size_t at = 0; at < v.message.size(); at += piece) {
        h.update(std::string_view(v.message).substr(at, piece));
      }
      EXPECT_EQ(sha256_hex(h.finish()), v.digest) << "pieces of " << piece;
    }
  }
}

TEST_P(Sha256Test, FinishResetsForTheNextMessage) {
  Sha256 h;
  h.update("abc");
  h.finish();
  h.update("abc");
  EXPECT_EQ(sha256_hex(h.finish()),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

INSTANTIATE_TEST_SUITE_P(Paths, Sha256Test, ::testing::Values(false, true),
                         [](const auto& param_info) {
                           return param_info.param ? "Portable" : "Native";
                         });

TEST(Sha256, BothPathsAgreeOnEveryLengthUpToThreeBlocks) {
  std::string data;
  for (int i = 0; i < 200; ++i) data.push_back(static_cast<char>((i * 37 + 11) & 0xff));
  for (size_t n = 0; n <= data.size(); ++n) {
    const std::string_view m(data.data(), n);
    Sha256::force_portable(true);
    const std::string portable = sha256_hex(m);
    Sha256::force_portable(false);
    EXPECT_EQ(sha256_hex(m), portable) << n << " bytes";
  }
}

TEST(Sha256, HexParsesBackAndRefusesWhatIsNotADigest) {
  const char* hex = "BA7816BF8F01CFEA414140DE5DAE2223B00361A396177A9CB410FF61F20015AD";
  Sha256Digest d{};
  ASSERT_TRUE(parse_sha256_hex(hex, &d));
  EXPECT_EQ(sha256_hex(d), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_FALSE(parse_sha256_hex("ba78", &d));
  EXPECT_FALSE(parse_sha256_hex(std::string(64, 'g'), &d));
  EXPECT_FALSE(parse_sha256_hex(std::string(65, 'a'), &d));
}

}  // namespace
}  // namespace loopscope
