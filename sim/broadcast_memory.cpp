#include "sim/broadcast_memory.h"

#include <algorithm>
#include <cassert>

namespace loopscope {

namespace {

using Entry = VehicleMemory::Entry;

bool entry_before(const Entry& e, int node) { return e.node < node; }

// How many of the ascending `positions` are <= p.
size_t count_upto(const std::vector<uint32_t>& positions, uint32_t p) {
  return static_cast<size_t>(std::upper_bound(positions.begin(), positions.end(), p) -
                             positions.begin());
}

bool same(const Entry& a, const Entry& b) {
  return a.node == b.node && a.source == b.source && a.learned_s == b.learned_s &&
         a.severity == b.severity && a.order == b.order;
}

}  // namespace

void BroadcastLog::clear() {
  reports_.clear();
  nodes_.clear();
}

void BroadcastLog::append(const VehicleMemory::Learned& report, int sender) {
  const auto position = static_cast<uint32_t>(reports_.size());
  reports_.push_back({report, sender});
  auto it = std::lower_bound(nodes_.begin(), nodes_.end(), report.node,
                             [](const Reported& r, int node) { return r.node < node; });
  if (it == nodes_.end() || it->node != report.node) {
    it = nodes_.insert(it, Reported{.node = report.node, .reports = {}});
  }
  it->reports.push_back(position);
}

const BroadcastLog::Reported* BroadcastLog::reported(int node) const {
  auto it = std::lower_bound(nodes_.begin(), nodes_.end(), node,
                             [](const Reported& r, int n) { return r.node < n; });
  return it == nodes_.end() || it->node != node ? nullptr : &*it;
}

void BroadcastMemory::reset(const BroadcastLog* log, int self) {
  log_ = log;
  self_ = self;
  cursor_ = 0;
  learns_ = 0;
  own_.clear();
  sent_.clear();
  learned_.clear();
}

// A report at position p is the vehicle's (p + 1 - reports of its own up to p)-th report
// learned, and every learn() call made with the cursor at or before p came before it.
uint64_t BroadcastMemory::order_of(uint32_t position) const {
  return position + 1 - count_upto(sent_, position) + count_upto(learned_, position);
}

Entry BroadcastMemory::logged(const BroadcastLog::Reported& node, size_t upto) const {
  const std::vector<uint32_t>& at = node.reports;
  assert(!at.empty() && at.front() < upto && "a node the log has reported before `upto`");
  const uint32_t last =
      at.back() < upto ? at.back() : *(std::lower_bound(at.begin(), at.end(), upto) - 1);
  const VehicleMemory::Learned& first = log_->reports_[at.front()].learned;
  const VehicleMemory::Learned& latest = log_->reports_[last].learned;
  return Entry{.node = node.node,
               .source = first.source,
               .learned_s = latest.t,
               .severity = latest.severity,
               .order = order_of(last)};
}

void BroadcastMemory::drop_if_logged(std::vector<Entry>::iterator it, size_t upto) {
  const BroadcastLog::Reported* node = log_->reported(it->node);
  if (node && node->reports.front() < upto && same(*it, logged(*node, upto))) own_.erase(it);
}

// The invariant: a node's entry is its own entry if it has one, else what the log gives with
// the reports before the cursor, if any reported it, else it is not known. A report by
// someone else refreshes an own entry (which may then be the log's); one of its own, which it
// does not learn, moves the log's entry past what the vehicle holds, so that becomes its own.
void BroadcastMemory::catch_up(size_t until) {
  assert(until <= log_->size());
  for (size_t k = cursor_; k < until; ++k) {
    const BroadcastLog::Report& r = log_->reports_[k];
    const int node = r.learned.node;
    auto it = std::lower_bound(own_.begin(), own_.end(), node, entry_before);
    const bool has_own = it != own_.end() && it->node == node;
    if (r.sender == self_) {
      if (!has_own) {
        const BroadcastLog::Reported* reported = log_->reported(node);
        assert(reported && reported->reports.front() < k && "it reports what it knows");
        it = own_.insert(it, logged(*reported, k));
      }
      sent_.push_back(static_cast<uint32_t>(k));
    } else {
      ++learns_;
      if (!has_own) continue;  // the log's entry: it is what the vehicle learns
      it->learned_s = r.learned.t;
      it->severity = r.learned.severity;
      it->order = learns_;
    }
    drop_if_logged(it, k + 1);
  }
  cursor_ = std::max(cursor_, until);
}

void BroadcastMemory::learn(int node, double t, double severity, int source) {
  ++learns_;
  learned_.push_back(static_cast<uint32_t>(cursor_));
  auto it = std::lower_bound(own_.begin(), own_.end(), node, entry_before);
  if (it == own_.end() || it->node != node) {
    const BroadcastLog::Reported* reported = log_->reported(node);
    const bool logged_before = reported && reported->reports.front() < cursor_;
    it = own_.insert(
        it, logged_before ? logged(*reported, cursor_) : Entry{.node = node, .source = source});
  }
  // Never the log's entry after: its order is the latest of all the vehicle has learned.
  it->learned_s = t;
  it->severity = severity;
  it->order = learns_;
}

bool BroadcastMemory::find(int node, Entry* out) const {
  auto it = std::lower_bound(own_.begin(), own_.end(), node, entry_before);
  if (it != own_.end() && it->node == node) {
    *out = *it;
    return true;
  }
  const BroadcastLog::Reported* reported = log_->reported(node);
  if (!reported || reported->reports.front() >= cursor_) return false;
  *out = logged(*reported, cursor_);
  return true;
}

void BroadcastMemory::entries(std::vector<Entry>* out) const {
  out->clear();
  auto own = own_.begin();
  for (const BroadcastLog::Reported& node : log_->nodes_) {
    if (node.reports.front() >= cursor_) continue;  // reported after it last looked
    while (own != own_.end() && own->node < node.node) out->push_back(*own++);
    if (own != own_.end() && own->node == node.node) {
      out->push_back(*own++);
    } else {
      out->push_back(logged(node, cursor_));
    }
  }
  out->insert(out->end(), own, own_.end());
}

void BroadcastMemory::nodes(std::vector<int>* out) const {
  out->clear();
  auto own = own_.begin();
  for (const BroadcastLog::Reported& node : log_->nodes_) {
    if (node.reports.front() >= cursor_) continue;
    while (own != own_.end() && own->node < node.node) out->push_back((own++)->node);
    if (own != own_.end() && own->node == node.node) ++own;
    out->push_back(node.node);
  }
  for (; own != own_.end(); ++own) out->push_back(own->node);
}

}  // namespace loopscope
