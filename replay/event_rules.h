#pragma once
// The order docs/trace.md and docs/model.md put each vehicle's events in, checked line by line, so
// that a trace that loads can be replayed to any moment: a move starts where the vehicle
// stands and follows an arc and its planned route, an arrival is where and when its move
// said, a blocked vehicle is at an active obstacle, unblocked ends that spell for one of
// the three reasons, a finish is at the destination, obstacle windows are the header's.
// Internal to replay/ (the trace reader applies it).

#include <cstdint>
#include <memory>

#include "replay/trace_header.h"
#include "sim/base/status.h"
#include "sim/event.h"

namespace loopscope {

class EventRules {
 public:
  // "header" must outlive the rules.
  explicit EventRules(const TraceHeader& header);
  ~EventRules();
  EventRules(const EventRules&) = delete;
  EventRules& operator=(const EventRules&) = delete;

  // Checks `event` (on line `line`) against everything before it and takes it in. The
  // message names the field: "arrive.node: vehicle 0 is on its way to 2 (line 7), not 3".
  Status apply(const Event& event, int64_t line);
  // At the end of a complete trace: every vehicle finished what it started (an arrival
  // is followed by its finish, blocked or move...) and every vehicle that departs within
  // the horizon did depart.
  Status check_end() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopscope
