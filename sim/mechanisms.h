#pragma once
// The rules beyond the paper that the engine plays (docs/model.md, "Beyond the paper"):
// how memory lapses or is bounded, how long a vehicle holds its own obstacle down, how
// messages travel and whom a vehicle believes. Each is off by default: a Mechanisms with its
// defaults is exactly the paper's model, and the engine then runs the paper's code path.
//
// What is drawn rather than played (obstacle windows, partial obstacles, who adopts, who
// attacks) is the scenario's (sim/scenario.h).

#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

namespace loopscope {

// What happens to an entry of O_i over time.
enum class MemoryPolicy : uint8_t {
  kPersistent,    // the paper: kept for the whole trip
  kExpiry,        // forgotten delta_s after it was last observed or received
  kConfirmation,  // as expiry, and every encounter of an active obstacle is broadcast again
  kSoft,          // not excluded: passing it costs a penalty falling to 0 at delta_s
};

struct MemoryRules {
  MemoryPolicy policy = MemoryPolicy::kPersistent;
  double delta_s = 60.0;         // expiry, confirmation, soft: an entry's lifetime
  double soft_penalty_s = 60.0;  // soft: the cost of passing an entry just learned
  int capacity = 0;              // keep the k most recently learned entries; 0: unbounded

  bool decays() const { return policy != MemoryPolicy::kPersistent; }
  bool bounded() const { return capacity > 0; }
  bool operator==(const MemoryRules&) const = default;
};

// How a broadcast reaches the others. The default is the paper's: instantaneous, to every
// vehicle, never lost.
struct CommRules {
  double range_m = std::numeric_limits<double>::infinity();  // from the sender's position
  double latency_s = 0.0;                                    // from sending to receiving
  double loss = 0.0;   // each receiver independently misses a message with this probability
  bool relay = false;  // a receiver passes a report it believes on once (one hop)

  bool instant_global() const {
    return range_m == std::numeric_limits<double>::infinity() && latency_s == 0 && loss == 0 &&
           !relay;
  }
  bool operator==(const CommRules&) const = default;
};

// Whom a receiver believes.
enum class TrustDefence : uint8_t {
  kAcceptAll,     // the paper: every report
  kConsensus,     // a node once `consensus` distinct vehicles have reported it
  kPlausibility,  // every report, but a vehicle that finds a remembered node open refutes it
  kReputation,    // plausibility, and reports from a vehicle refuted before are ignored
};

struct TrustRules {
  TrustDefence defence = TrustDefence::kAcceptAll;
  int consensus = 2;  // kConsensus: distinct reporters needed

  // How many distinct vehicles report one obstacle window (1: the paper's one message).
  int reporters_per_window() const { return defence == TrustDefence::kConsensus ? consensus : 1; }
  bool refutes() const {
    return defence == TrustDefence::kPlausibility || defence == TrustDefence::kReputation;
  }
  bool operator==(const TrustRules&) const = default;
};

struct Mechanisms {
  MemoryRules memory;
  double hold_down_s = 0.0;  // a vehicle's own obstacle stays excluded this long after it leaves
  CommRules comm;
  TrustRules trust;

  // Whether every rule is the paper's.
  bool paper() const { return *this == Mechanisms{}; }
  // Whether every report reaches every vehicle with comm at once and is believed: then who
  // heard what follows from the broadcasts alone (a trace may leave its receive lines out).
  bool reports_reach_all() const {
    return comm.instant_global() && (trust.defence == TrustDefence::kAcceptAll ||
                                     trust.defence == TrustDefence::kPlausibility);
  }
  bool operator==(const Mechanisms&) const = default;
};

// The names the scenario file and the trace use: "persistent", "expiry", "confirmation",
// "soft"; "accept-all", "consensus", "plausibility", "reputation".
const char* memory_policy_name(MemoryPolicy policy);
std::optional<MemoryPolicy> memory_policy_named(std::string_view name);
const char* trust_defence_name(TrustDefence defence);
std::optional<TrustDefence> trust_defence_named(std::string_view name);

}  // namespace loopscope
