#pragma once
// Who hears a message (docs/model.md, "Communication"): the paper's channel reaches every
// vehicle at once and never loses anything; CommRules may limit its range (metres from the
// sender's position), delay it and lose it per receiver. Losses are a pure function of the
// run's channel seed, the message and the receiver (no random stream is consumed), and a
// receiver misses a message iff its own uniform draw u < loss, so a larger loss drops a
// superset: curves over the loss are smooth and paired.

#include <cstdint>

#include "sim/mechanisms.h"

namespace loopscope {

enum class Reach : uint8_t { kHeard, kOutOfRange, kLost };

class DeliveryModel {
 public:
  void reset(const CommRules& rules, uint64_t channel_seed);
  const CommRules& rules() const { return rules_; }

  // Whether `receiver`, `distance_m` from the sender, hears the message `key`.
  Reach reach(double distance_m, uint64_t key, int receiver) const;

  // A message's identity for the channel: what it says and who sends it, and how many
  // messages its sender sent before.
  static uint64_t message_key(int kind, int origin, int node, int sender, int sent_before);

 private:
  CommRules rules_;
  uint64_t seed_ = 0;
};

}  // namespace loopscope
