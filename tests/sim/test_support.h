#pragma once
// Shared fixtures for the sim tests: an event recorder and small hand-built networks.

#include <string>
#include <vector>

#include "sim/event.h"
#include "sim/network.h"

namespace loopscope::testing {

// An Event with its spans copied, so it outlives the engine's buffers.
struct RecordedEvent {
  Event event;
  std::vector<int> route;
  std::vector<int> excluded;
};

class RecordingSink : public EventSink {
 public:
  void on_event(const Event& e) override {
    RecordedEvent r{e, {e.route.begin(), e.route.end()}, {e.excluded.begin(), e.excluded.end()}};
    r.event.route = {};
    r.event.excluded = {};
    events.push_back(std::move(r));
  }
  std::vector<const RecordedEvent*> of(EventType type, int vehicle = -2) const {
    std::vector<const RecordedEvent*> out;
    for (const RecordedEvent& r : events) {
      if (r.event.type == type && (vehicle == -2 || r.event.vehicle == vehicle)) out.push_back(&r);
    }
    return out;
  }
  std::vector<RecordedEvent> events;
};

struct Segment {
  int a, b;
  double travel_s;
};

// Nodes placed at the given coordinates, each segment as two arcs.
inline Network two_way_network(const std::vector<std::pair<double, double>>& xy,
                               const std::vector<Segment>& segments) {
  std::vector<Node> nodes;
  for (size_t i = 0; i < xy.size(); ++i) nodes.push_back({"n" + std::to_string(i), xy[i].first, xy[i].second});
  std::vector<Arc> arcs;
  for (const Segment& s : segments) {
    arcs.push_back({s.a, s.b, s.travel_s});
    arcs.push_back({s.b, s.a, s.travel_s});
  }
  return Network("test", std::move(nodes), std::move(arcs));
}

// The loop network: S=0 - P=1, then three ways from P to D=3: through A=2 (fast),
// B=4 (medium) and C=5 (slow). Obstacles on A and B trap a memory-less vehicle:
// blocked at A it routes around A alone (via B); blocked at B around B alone (via A).
inline Network loop_network() {
  return two_way_network({{0, 0}, {10, 0}, {20, 5}, {30, 0}, {20, 0}, {20, -5}},
                         {{0, 1, 2.0}, {1, 2, 2.0}, {2, 3, 2.0}, {1, 4, 3.0}, {4, 3, 3.0},
                          {1, 5, 6.0}, {5, 3, 6.0}});
}
constexpr int kLoopS = 0, kLoopP = 1, kLoopA = 2, kLoopD = 3, kLoopB = 4, kLoopC = 5;

}  // namespace loopscope::testing
