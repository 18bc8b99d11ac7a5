#include "sim/delivery.h"

#include "sim/rng.h"

namespace loopscope {

void DeliveryModel::reset(const CommRules& rules, uint64_t channel_seed) {
  rules_ = rules;
  seed_ = channel_seed;
}

Reach DeliveryModel::reach(double distance_m, uint64_t key, int receiver) const {
  if (!(distance_m <= rules_.range_m)) return Reach::kOutOfRange;
  if (rules_.loss > 0) {
    const uint64_t bits =
        splitmix64_finalize(mix_seed(mix_seed(seed_, key), static_cast<uint64_t>(receiver)));
    const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;
    if (u < rules_.loss) return Reach::kLost;
  }
  return Reach::kHeard;
}

uint64_t DeliveryModel::message_key(int kind, int origin, int node, int sender, int sent_before) {
  return derive_seed(
      0x6c6f6f7073636f70ULL,
      {static_cast<uint64_t>(kind), static_cast<uint64_t>(origin), static_cast<uint64_t>(node),
       static_cast<uint64_t>(sender), static_cast<uint64_t>(sent_before)});
}

}  // namespace loopscope
