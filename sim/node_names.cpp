#include "sim/node_names.h"

namespace loopscope {

namespace {

bool ids_are_indices(const Network& network) {
  for (int v = 0; v < network.node_count(); ++v) {
    const std::string& id = network.node(v).id;
    if (!id.empty() && id != "n" + std::to_string(v)) return false;
  }
  return true;
}

}  // namespace

NodeNames::NodeNames(const Network& network) {
  if (ids_are_indices(network)) return;
  names_.reserve(static_cast<size_t>(network.node_count()));
  for (int v = 0; v < network.node_count(); ++v) {
    const std::string& id = network.node(v).id;
    names_.push_back(id.empty() ? std::to_string(v) : id);
  }
}

std::string NodeNames::operator()(int v) const {
  if (v >= 0 && static_cast<size_t>(v) < names_.size()) return names_[static_cast<size_t>(v)];
  return std::to_string(v);
}

std::string NodeNames::list(const std::vector<int>& nodes) const {
  if (nodes.empty()) return "-";
  std::string s;
  for (int v : nodes) s += (s.empty() ? "" : " ") + (*this)(v);
  return s;
}

}  // namespace loopscope
