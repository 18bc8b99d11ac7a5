#include "sim/route_crossings.h"

#include <algorithm>
#include <utility>

namespace loopscope {

void RouteCrossings::reset(int vehicles, std::vector<char> watched) {
  watched_ = std::move(watched);
  version_.assign(static_cast<size_t>(vehicles), 0);
  on_node_.resize(watched_.size());
  for (std::vector<Entry>& entries : on_node_) entries.clear();
}

void RouteCrossings::set_route(int vehicle, std::span<const int> route) {
  const uint32_t version = ++version_[static_cast<size_t>(vehicle)];
  for (int node : route) {
    if (watched(node)) on_node_[static_cast<size_t>(node)].push_back({vehicle, version});
  }
}

void RouteCrossings::vehicles_on(int node, std::vector<int>* out) {
  out->clear();
  std::vector<Entry>& entries = on_node_[static_cast<size_t>(node)];
  size_t kept = 0;
  for (const Entry& e : entries) {
    if (version_[static_cast<size_t>(e.vehicle)] != e.version) continue;  // an earlier route
    entries[kept++] = e;
    out->push_back(e.vehicle);
  }
  entries.resize(kept);
  std::sort(out->begin(), out->end());
  out->erase(std::unique(out->begin(), out->end()), out->end());
}

}  // namespace loopscope
