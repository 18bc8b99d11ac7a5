#pragma once
// The names outputs give nodes: the ids of the network's file (a GraphML's `n12`, an OSM
// id, a TNTP node number), not the internal index, which means nothing to whoever made the
// file. One exception: when every id is `n<index>` (loopscope's own generated networks,
// paper86 among them) the id says no more than the index, and outputs show the number, as
// the paper does ("blocked at 41"). docs/model.md, "Node names".

#include <string>
#include <vector>

#include "sim/network.h"

namespace loopscope {

class NodeNames {
 public:
  NodeNames() = default;
  explicit NodeNames(const Network& network);

  // The name of node `v`; the index itself for a node outside the network (so a message
  // about a bad index still says which).
  std::string operator()(int v) const;
  // "41 32 27", or "-" for none.
  std::string list(const std::vector<int>& nodes) const;
  // Whether names are the indices (`n<index>` ids, or no ids).
  bool numeric() const { return names_.empty(); }

 private:
  std::vector<std::string> names_;  // empty: the index is the name
};

}  // namespace loopscope
