#include "sim/vehicle_memory.h"

#include <algorithm>

namespace loopscope {

namespace {

bool by_node(const VehicleMemory::Entry& e, int node) { return e.node < node; }

}  // namespace

void VehicleMemory::reset(int capacity) {
  entries_.clear();
  capacity_ = capacity;
  next_order_ = 0;
}

int VehicleMemory::learn(int node, double t, double severity, int source, bool* added) {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), node, by_node);
  const bool fresh = it == entries_.end() || it->node != node;
  if (added) *added = fresh;
  if (!fresh) {
    it->learned_s = t;
    it->severity = severity;
    it->order = ++next_order_;
    return -1;
  }
  entries_.insert(it, Entry{.node = node,
                            .source = source,
                            .learned_s = t,
                            .severity = severity,
                            .order = ++next_order_});
  if (capacity_ <= 0 || static_cast<int>(entries_.size()) <= capacity_) return -1;
  auto oldest = std::min_element(entries_.begin(), entries_.end(),
                                 [](const Entry& a, const Entry& b) { return a.order < b.order; });
  const int evicted = oldest->node;
  entries_.erase(oldest);
  return evicted;
}

void VehicleMemory::learn_all(std::span<const Learned> batch) {
  if (capacity_ > 0) {
    for (const Learned& l : batch) learn(l.node, l.t, l.severity, l.source);
    return;
  }
  // The batch by node, each node's learns in batch order.
  order_scratch_.clear();
  for (size_t k = 0; k < batch.size(); ++k) {
    order_scratch_.emplace_back(batch[k].node, static_cast<uint32_t>(k));
  }
  std::sort(order_scratch_.begin(), order_scratch_.end());
  merged_.clear();
  merged_.reserve(entries_.size() + order_scratch_.size());
  auto old = entries_.begin();
  for (size_t a = 0; a < order_scratch_.size();) {
    const int node = order_scratch_[a].first;
    size_t b = a;
    while (b < order_scratch_.size() && order_scratch_[b].first == node) ++b;
    while (old != entries_.end() && old->node < node) merged_.push_back(*old++);
    const Learned& first = batch[order_scratch_[a].second];
    const Learned& last = batch[order_scratch_[b - 1].second];
    Entry e = old != entries_.end() && old->node == node ? *old++
                                                         : Entry{.node = node,
                                                                 .source = first.source,
                                                                 .learned_s = first.t,
                                                                 .severity = first.severity};
    e.learned_s = last.t;
    e.severity = last.severity;
    // learn() numbers each call; the entry keeps its last one's.
    e.order = next_order_ + 1 + order_scratch_[b - 1].second;
    merged_.push_back(e);
    a = b;
  }
  merged_.insert(merged_.end(), old, entries_.end());
  next_order_ += batch.size();
  entries_.swap(merged_);
}

bool VehicleMemory::forget(int node) {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), node, by_node);
  if (it == entries_.end() || it->node != node) return false;
  entries_.erase(it);
  return true;
}

const VehicleMemory::Entry* VehicleMemory::find(int node) const {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), node, by_node);
  return it == entries_.end() || it->node != node ? nullptr : &*it;
}

void VehicleMemory::nodes(std::vector<int>* out) const {
  out->clear();
  for (const Entry& e : entries_) out->push_back(e.node);
}

void VehicleMemory::plan_entries(int cause, std::vector<const Entry*>* out) const {
  out->clear();
  for (const Entry& e : entries_) {
    if (e.node != cause) out->push_back(&e);
  }
  const size_t keep = capacity_ > 0 ? static_cast<size_t>(capacity_ - 1) : out->size();
  if (out->size() <= keep) return;
  // The `keep` most recent, then back in node order.
  std::nth_element(out->begin(), out->begin() + static_cast<std::ptrdiff_t>(keep), out->end(),
                   [](const Entry* a, const Entry* b) { return a->order > b->order; });
  out->resize(keep);
  std::sort(out->begin(), out->end(),
            [](const Entry* a, const Entry* b) { return a->node < b->node; });
}

}  // namespace loopscope
