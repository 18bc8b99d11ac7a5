#include "sim/mechanisms.h"

#include <array>
#include <cstddef>

namespace loopscope {

namespace {

constexpr std::array<const char*, 4> kPolicyNames = {"persistent", "expiry", "confirmation",
                                                     "soft"};
constexpr std::array<const char*, 4> kDefenceNames = {"accept-all", "consensus", "plausibility",
                                                      "reputation"};

template <typename Enum, size_t N>
std::optional<Enum> named(const std::array<const char*, N>& names, std::string_view name) {
  for (size_t k = 0; k < N; ++k) {
    if (name == names[k]) return static_cast<Enum>(k);
  }
  return std::nullopt;
}

}  // namespace

const char* memory_policy_name(MemoryPolicy policy) {
  return kPolicyNames[static_cast<size_t>(policy)];
}

std::optional<MemoryPolicy> memory_policy_named(std::string_view name) {
  return named<MemoryPolicy>(kPolicyNames, name);
}

const char* trust_defence_name(TrustDefence defence) {
  return kDefenceNames[static_cast<size_t>(defence)];
}

std::optional<TrustDefence> trust_defence_named(std::string_view name) {
  return named<TrustDefence>(kDefenceNames, name);
}

}  // namespace loopscope
