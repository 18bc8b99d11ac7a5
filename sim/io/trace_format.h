#pragma once
// The event trace's vocabulary, written once (docs/trace.md is the contract): the format's
// name and version, the line and event type names, every field key, the reroute reasons and
// unblock causes, and the header and summary lines. The writer (sim/io/trace_writer.h) and
// every reader (replay/) spell the trace only through these. Names are never renamed or
// dropped, only added to.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "sim/config.h"
#include "sim/event.h"
#include "sim/metrics.h"
#include "sim/network.h"
#include "sim/scenario.h"
#include "sim/scenario_file.h"

namespace loopscope {

inline constexpr char kTraceFormat[] = "loopscope-trace";
inline constexpr int kTraceVersion = 1;

// The keys of the trace's objects. One constant per word: "node" is an event's node, an
// obstacle's node; "vehicles" the header's list, the summary's and a clip's.
namespace trace_key {
// Every line.
inline constexpr char kType[] = "type";
inline constexpr char kT[] = "t";
// The header (line 1).
inline constexpr char kFormat[] = "format";
inline constexpr char kVersion[] = "version";
inline constexpr char kGenerator[] = "generator";
inline constexpr char kSeed[] = "seed";
inline constexpr char kConfig[] = "config";
inline constexpr char kNetwork[] = "network";  // the loopscope-network object (network_json.h)
inline constexpr char kVehicles[] = "vehicles";
inline constexpr char kObstacles[] = "obstacles";
inline constexpr char kReceiveEvents[] = "receive_events";
inline constexpr char kScenario[] = "scenario";
inline constexpr char kClip[] = "clip";
// Beyond the paper (written only when they say something; resolved_scenario for every run
// drawn from a scenario, which is every run of the command line).
inline constexpr char kResolvedScenario[] = "resolved_scenario";  // the scenario file object
inline constexpr char kFalseReports[] = "false_reports";          // [{vehicle, node, t}]
inline constexpr char kChannelSeed[] = "channel_seed";            // with comm.loss > 0
inline constexpr char kAttacker[] = "attacker";                   // header.vehicles[]
inline constexpr char kSeverity[] = "severity";                   // header.obstacles[]
// header.config
inline constexpr char kId[] = "id";
inline constexpr char kName[] = "name";
inline constexpr char kComm[] = "comm";
inline constexpr char kMemory[] = "memory";
inline constexpr char kSelfReroute[] = "self_reroute";
inline constexpr char kClearanceS[] = "clearance_s";
inline constexpr char kRerouteAfterS[] = "reroute_after_s";
inline constexpr char kHorizonS[] = "horizon_s";
// header.vehicles[], header.obstacles[]
inline constexpr char kSource[] = "source";
inline constexpr char kDestination[] = "destination";
inline constexpr char kDepartS[] = "depart_s";
inline constexpr char kNode[] = "node";
inline constexpr char kAppearS[] = "appear_s";
inline constexpr char kClearS[] = "clear_s";
// header.scenario
inline constexpr char kPattern[] = "pattern";
inline constexpr char kTrial[] = "trial";
inline constexpr char kCellSeed[] = "cell_seed";
// header.clip: also kSource, kVehicles
inline constexpr char kFrom[] = "from";
inline constexpr char kTo[] = "to";
// Event lines: also kNode, kFrom, kTo
inline constexpr char kVehicle[] = "vehicle";
inline constexpr char kArriveS[] = "arrive_s";
inline constexpr char kSender[] = "sender";
inline constexpr char kAt[] = "at";
inline constexpr char kReason[] = "reason";
inline constexpr char kExcluded[] = "excluded";
inline constexpr char kRoute[] = "route";
inline constexpr char kPenalized[] = "penalized";  // reroute: nodes that cost (when any)
// The summary (the last line): summary.vehicles[] and summary.mean
inline constexpr char kTravelS[] = "travel_s";
inline constexpr char kWaitS[] = "wait_s";
inline constexpr char kRecalculations[] = "recalculations";
inline constexpr char kEncounters[] = "encounters";
inline constexpr char kRepeatEncounters[] = "repeat_encounters";
inline constexpr char kBacktracks[] = "backtracks";
inline constexpr char kDistanceM[] = "distance_m";
inline constexpr char kFinished[] = "finished";
inline constexpr char kMean[] = "mean";
inline constexpr char kSuccessRate[] = "success_rate";
inline constexpr char kMessages[] = "messages";
inline constexpr char kMessageBytes[] = "message_bytes";
// With false reports in the header: the harm they did.
inline constexpr char kDetourS[] = "detour_s";
inline constexpr char kFalseAvoidances[] = "false_avoidances";
}  // namespace trace_key

// The "type" of the first and the last line.
inline constexpr char kHeaderLineType[] = "header";
inline constexpr char kSummaryLineType[] = "summary";

// The "type" of each event, in EventType order.
inline constexpr std::array<const char*, kEventTypeCount> kEventTypeNames = {
    "depart",  "move",      "arrive",    "blocked", "broadcast",    "receive",
    "reroute", "backtrack", "unblocked", "finish",  "obstacle_on",  "obstacle_off",
    "forget",  "lost",      "reject",    "relay",   "false_report", "refute"};
// A reroute's "reason", in RerouteReason order; an unblocked's, in UnblockReason order; and
// the reasons of forget, lost and reject.
inline constexpr std::array<const char*, 2> kRerouteReasonNames = {"message", "self"};
inline constexpr std::array<const char*, 4> kUnblockReasonNames = {"waited", "cleared", "rerouted",
                                                                   "passed"};
inline constexpr std::array<const char*, 2> kForgetReasonNames = {"expired", "refuted"};
inline constexpr std::array<const char*, 2> kLostReasonNames = {"range", "loss"};
inline constexpr std::array<const char*, 2> kRejectReasonNames = {"consensus", "reputation"};

const char* event_type_name(EventType type);
const char* reroute_reason_name(RerouteReason reason);
const char* unblock_reason_name(UnblockReason reason);
const char* forget_reason_name(ForgetReason reason);
const char* lost_reason_name(LostReason reason);
const char* reject_reason_name(RejectReason reason);
// The value the name stands for; nothing for a name the trace does not use.
std::optional<EventType> event_type_named(std::string_view name);
std::optional<RerouteReason> reroute_reason_named(std::string_view name);
std::optional<UnblockReason> unblock_reason_named(std::string_view name);

// Whether an event is a vehicle sending a message (every other vehicle may hear it): a clip
// keeps these of every vehicle, as it keeps broadcasts.
bool is_message_event(EventType type);

// How the scenario was drawn: the header's optional "scenario" (docs/trace.md).
struct TraceScenarioDraw {
  ScenarioSpec spec;  // vehicles, obstacles, pattern
  int trial = 0;
  uint64_t cell_seed = 0;
};

// What the header records besides the network, scenario and configuration.
struct TraceHeaderInfo {
  uint64_t seed = 0;
  bool receive_events = true;
  std::optional<TraceScenarioDraw> scenario;  // written as "scenario" when set
  // The scenario file the run was drawn from (its model keys are the configuration's, which
  // the header writes over them): written as "resolved_scenario" when set or when the
  // configuration plays a mechanism (then the defaults with the configuration's rules).
  std::optional<ScenarioSettings> settings;
};

// Whether the trace of `scenario` carries the harm metrics (it has false reports).
inline bool has_harm_metrics(const Scenario& scenario) { return !scenario.false_reports.empty(); }

// Line 1 of a trace, without its newline. Config 1 lists no obstacles (its draw's obstacles
// are removed).
std::string trace_header(const Network& network, const Scenario& scenario, const Config& config,
                         const TraceHeaderInfo& info);
// The header's "scenario" object alone (`loopscope run --json` prints it too).
std::string trace_scenario(const TraceScenarioDraw& draw);
// The last line, without its newline. `ids`: the header index of each of metrics.vehicles (a
// clip holds some of the vehicles); empty: 0, 1, 2, ... `harm`: with detour_s and
// false_avoidances (has_harm_metrics).
std::string trace_summary(const RunMetrics& metrics, std::span<const int> ids = {},
                          bool harm = false);

}  // namespace loopscope
