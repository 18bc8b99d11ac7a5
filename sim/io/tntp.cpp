#include "sim/io/tntp.h"

#include <sys/stat.h>

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <unordered_map>
#include <utility>

#include "sim/base/input_limits.h"
#include "sim/io/network_text.h"
#include "sim/io/projection.h"

namespace loopscope {

namespace {

using network_text::quote_value;
using network_text::where;

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

// The whitespace-separated words of a line, ';' dropped (it ends fields and lines).
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (network_text::is_space(line[i]) || line[i] == ';')) ++i;
    size_t j = i;
    while (j < line.size() && !network_text::is_space(line[j]) && line[j] != ';') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

std::optional<double> number(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Lines of a text with their 1-based numbers.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(network_text::strip_bom(text)) {}
  bool next(std::string_view* line) {
    if (pos_ >= text_.size()) return false;
    const size_t nl = text_.find('\n', pos_);
    const size_t end = nl == std::string_view::npos ? text_.size() : nl;
    *line = text_.substr(pos_, end - pos_);
    if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int number_ = 0;
};

// The metadata block: "<KEY> value" lines up to <END OF METADATA>.
struct Metadata {
  std::optional<int64_t> nodes, zones, first_thru, links;
};

Status read_metadata(Lines* lines, const std::string& name, Metadata* out) {
  std::string_view line;
  while (lines->next(&line)) {
    const size_t start = network_text::first_non_space(line);
    if (start == line.size() || line[start] == '~') continue;
    if (line[start] != '<') {
      return Status::Corrupt(where(name, lines->number()) +
                             "metadata: expected a <KEY> line or <END OF METADATA>");
    }
    const size_t close = line.find('>', start);
    if (close == std::string_view::npos) {
      return Status::Corrupt(where(name, lines->number()) + "metadata: '<' without '>'");
    }
    const std::string_view key = line.substr(start + 1, close - start - 1);
    if (key == "END OF METADATA") return Status::Ok();
    std::optional<int64_t>* slot = key == "NUMBER OF NODES"   ? &out->nodes
                                   : key == "NUMBER OF ZONES" ? &out->zones
                                   : key == "FIRST THRU NODE" ? &out->first_thru
                                   : key == "NUMBER OF LINKS" ? &out->links
                                                              : nullptr;
    if (!slot) continue;  // other metadata (<ORIGINAL HEADER>, <TOTAL OD FLOW>) is not needed
    const std::vector<std::string_view> w = words(line.substr(close + 1));
    const std::optional<double> v = w.empty() ? std::nullopt : number(w[0]);
    if (!v || *v < 0 || *v != std::floor(*v) || *v > 1e12) {
      return Status::Corrupt(where(name, lines->number()) + std::string(key) +
                             ": must be a whole number >= 0 (got " +
                             quote_value(w.empty() ? "" : w[0]) + ")");
    }
    *slot = static_cast<int64_t>(*v);
  }
  return Status::Corrupt(where(name, lines->number()) + "metadata: no <END OF METADATA> line");
}

// The columns of a link line read, and where they are.
enum LinkColumn { kInit, kTerm, kLength, kTime, kLinkColumns };
constexpr std::array<std::string_view, kLinkColumns> kLinkColumnNames = {
    "init_node", "term_node", "length", "free_flow_time"};

struct LinkLayout {
  std::array<int, kLinkColumns> at = {0, 1, 3, 4};  // the standard order
};

// A "~ init_node term_node ..." comment names the columns.
void read_column_names(std::string_view comment, LinkLayout* layout) {
  std::vector<std::string_view> w = words(comment.substr(comment.find('~') + 1));
  bool any = false;
  for (size_t i = 0; i < w.size(); ++i) {
    for (int c = 0; c < kLinkColumns; ++c) {
      if (w[i] == kLinkColumnNames[c]) {
        layout->at[c] = static_cast<int>(i);
        any = true;
      }
    }
  }
  (void)any;
}

class NetReader {
 public:
  NetReader(std::string_view text, const std::string& name, const TntpUnits& units)
      : lines_(text), name_(name), units_(units) {}

  Status Read(std::vector<Node>* nodes, std::vector<Arc>* arcs, NetworkExtras* extras);

 private:
  Status Fail(const std::string& field, const std::string& what) const {
    return Status::Corrupt(where(name_, lines_.number()) + field + ": " + what);
  }
  Status ReadLink(std::string_view line, const LinkLayout& layout, int node_count,
                  std::vector<Arc>* arcs, NetworkExtras* extras);

  Lines lines_;
  const std::string& name_;
  const TntpUnits& units_;
};

Status NetReader::Read(std::vector<Node>* nodes, std::vector<Arc>* arcs, NetworkExtras* extras) {
  Metadata meta;
  if (Status s = read_metadata(&lines_, name_, &meta); !s.ok()) return s;
  if (!meta.nodes || *meta.nodes == 0) {
    return Status::Corrupt(where(name_, 1) +
                           "NUMBER OF NODES: missing (the metadata must give it)");
  }
  if (*meta.nodes > limits::kMaxNodes) {
    return Status::LimitExceeded(where(name_, 1) +
                                 "NUMBER OF NODES: " + std::to_string(*meta.nodes) +
                                 " nodes (limit " + std::to_string(limits::kMaxNodes) + ")");
  }
  const int n = static_cast<int>(*meta.nodes);
  nodes->resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) (*nodes)[i] = {std::to_string(i + 1), 0.0, 0.0};
  const int64_t first_thru = meta.first_thru.value_or(1);
  if (first_thru > 1) {
    extras->no_through.assign(static_cast<size_t>(n), 0);
    for (int64_t v = 1; v < first_thru && v <= n; ++v) extras->no_through[v - 1] = 1;
  }
  LinkLayout layout;
  std::string_view line;
  while (lines_.next(&line)) {
    const size_t start = network_text::first_non_space(line);
    if (start == line.size()) continue;
    if (line[start] == '~') {
      read_column_names(line, &layout);
      continue;
    }
    if (Status s = ReadLink(line, layout, n, arcs, extras); !s.ok()) return s;
  }
  if (meta.links && *meta.links != static_cast<int64_t>(arcs->size())) {
    return Status::Corrupt(where(name_, lines_.number()) + "NUMBER OF LINKS: the metadata says " +
                           std::to_string(*meta.links) + ", the file has " +
                           std::to_string(arcs->size()) + " links");
  }
  return Status::Ok();
}

Status NetReader::ReadLink(std::string_view line, const LinkLayout& layout, int node_count,
                           std::vector<Arc>* arcs, NetworkExtras* extras) {
  const std::vector<std::string_view> w = words(line);
  std::array<double, kLinkColumns> v{};
  for (int c = 0; c < kLinkColumns; ++c) {
    const std::string field(kLinkColumnNames[c]);
    const size_t at = static_cast<size_t>(layout.at[c]);
    if (at >= w.size()) {
      return Fail(field, "missing (the line has " + std::to_string(w.size()) + " columns)");
    }
    const std::optional<double> x = number(w[at]);
    if (!x) return Fail(field, "not a number (got " + quote_value(w[at]) + ")");
    v[c] = *x;
  }
  for (int c : {kInit, kTerm}) {
    if (v[c] != std::floor(v[c]) || v[c] < 1 || v[c] > node_count) {
      return Fail(std::string(kLinkColumnNames[c]),
                  "node " + quote_value(w[layout.at[c]]) + " is not a node (" +
                      std::to_string(node_count) + " nodes, numbered from 1)");
    }
  }
  if (v[kTime] < 0)
    return Fail("free_flow_time", "must be >= 0 (got " + quote_value(w[layout.at[kTime]]) + ")");
  if (v[kLength] < 0)
    return Fail("length", "must be >= 0 (got " + quote_value(w[layout.at[kLength]]) + ")");
  if (static_cast<int64_t>(arcs->size()) >= limits::kMaxArcs) {
    return Status::LimitExceeded(where(name_, lines_.number()) + "link: more than " +
                                 std::to_string(limits::kMaxArcs) + " links (limit " +
                                 std::to_string(limits::kMaxArcs) + ")");
  }
  const double seconds = v[kTime] * units_.seconds_per_time;
  if (seconds > limits::kMaxSeconds) {
    return Status::LimitExceeded(
        where(name_, lines_.number()) + "free_flow_time: " + quote_value(w[layout.at[kTime]]) +
        " is too large (limit " + network_text::limit_text(limits::kMaxSeconds) + " s)");
  }
  arcs->push_back({static_cast<int>(v[kInit]) - 1, static_cast<int>(v[kTerm]) - 1,
                   seconds > 0 ? std::max(seconds, kMinLinkSeconds) : kMinLinkSeconds});
  extras->arc_length_m.push_back(v[kLength] * units_.metres_per_length);
  return Status::Ok();
}

// The node file: "node x y" lines, maybe a header line first.
Status read_node_file(std::string_view text, const std::string& name, std::vector<Node>* nodes) {
  Lines lines(text);
  std::vector<char> seen(nodes->size(), 0);
  std::string_view line;
  bool first = true;
  while (lines.next(&line)) {
    const std::vector<std::string_view> w = words(line);
    if (w.empty() || w[0].front() == '~') continue;
    const std::optional<double> id = number(w[0]);
    if (first && !id) {  // a header line ("node x y ;", "Node X Y ;")
      first = false;
      continue;
    }
    first = false;
    const auto fail = [&](const char* field, const std::string& what) {
      return Status::Corrupt(where(name, lines.number()) + field + ": " + what);
    };
    if (!id || *id != std::floor(*id) || *id < 1 || *id > static_cast<double>(nodes->size())) {
      return fail("node", quote_value(w[0]) + " is not a node of the network (" +
                              std::to_string(nodes->size()) + " nodes, numbered from 1)");
    }
    const size_t i = static_cast<size_t>(*id) - 1;
    if (seen[i]) return fail("node", "node " + quote_value(w[0]) + " is listed twice");
    seen[i] = 1;
    for (size_t c = 1; c <= 2; ++c) {
      const char* field = c == 1 ? "x" : "y";
      if (c >= w.size())
        return fail(field, "missing (the line has " + std::to_string(w.size()) + " columns)");
      const std::optional<double> x = number(w[c]);
      if (!x) return fail(field, "not a number (got " + quote_value(w[c]) + ")");
      (c == 1 ? (*nodes)[i].x : (*nodes)[i].y) = *x;
    }
  }
  for (size_t i = 0; i < seen.size(); ++i) {
    if (!seen[i]) {
      return Status::Corrupt(where(name, lines.number()) + "node: node " + std::to_string(i + 1) +
                             " is missing (the network has " + std::to_string(nodes->size()) +
                             " nodes)");
    }
  }
  return Status::Ok();
}

// Coordinates to metres: scaled, or projected from longitude and latitude.
Status coordinates_to_metres(const TntpUnits& units, const std::string& node_name,
                             std::vector<Node>* nodes, NetworkExtras* extras) {
  if (units.geographic) {
    ProjectionResult result;
    if (Status s = project_network("EPSG:4326", nodes, nullptr, &result); !s.ok()) {
      return s.prefixed(node_name + ": ");
    }
    extras->projection = result.projection;
    return Status::Ok();
  }
  for (Node& v : *nodes) {
    v.x *= units.metres_per_coordinate;
    v.y *= units.metres_per_coordinate;
  }
  return Status::Ok();
}

}  // namespace

bool is_tntp_network_path(const std::string& path) { return ends_with(path, "_net.tntp"); }

std::string tntp_node_path(const std::string& net_path) {
  if (!is_tntp_network_path(net_path)) return "";
  return net_path.substr(0, net_path.size() - 9) + "_node.tntp";
}

std::string tntp_trips_path(const std::string& net_path) {
  if (!is_tntp_network_path(net_path)) return "";
  return net_path.substr(0, net_path.size() - 9) + "_trips.tntp";
}

Status parse_tntp_network(std::string_view net_text, const std::string& net_name,
                          std::string_view node_text, const std::string& node_name,
                          const TntpUnits& units, Network* out) {
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  NetworkExtras extras;
  if (Status s = NetReader(net_text, net_name, units).Read(&nodes, &arcs, &extras); !s.ok())
    return s;
  if (!node_text.empty()) {
    if (Status s = read_node_file(node_text, node_name, &nodes); !s.ok()) return s;
    if (Status s = coordinates_to_metres(units, node_name, &nodes, &extras); !s.ok()) return s;
  }
  if (Status s = check_network(nodes, arcs, net_name); !s.ok()) return s;
  if (Status s = check_network_extras(extras, nodes.size(), arcs.size(), net_name); !s.ok())
    return s;
  std::string name = network_text::stem(net_name);
  if (ends_with(name, "_net")) name.resize(name.size() - 4);
  *out = Network(std::move(name), std::move(nodes), std::move(arcs), std::move(extras));
  return Status::Ok();
}

Status load_tntp_network(const std::string& net_path, const TntpUnits& units, Network* out) {
  std::string net_text, node_text;
  if (Status s = network_text::read_network_file(net_path, &net_text); !s.ok()) return s;
  const std::string node_path = tntp_node_path(net_path);
  if (!node_path.empty() && file_exists(node_path)) {
    if (Status s = network_text::read_network_file(node_path, &node_text); !s.ok()) return s;
  }
  Network network;
  if (Status s = parse_tntp_network(net_text, net_path, node_text, node_path, units, &network);
      !s.ok()) {
    return s;
  }
  // The set's demand, for the od pattern: read with the network so that every command that
  // loads it (run, sweep, study, render loop) can draw from it.
  const std::string trips_path = tntp_trips_path(net_path);
  if (!trips_path.empty() && file_exists(trips_path)) {
    TripTable trips;
    std::vector<OdWeight> demand;
    if (Status s = load_tntp_trips(trips_path, &trips); !s.ok()) return s;
    if (Status s = od_weights_from_trips(network, trips, &demand); !s.ok()) {
      return s.prefixed(trips_path + ": ");
    }
    network.set_demand(std::move(demand));
  }
  *out = std::move(network);
  return Status::Ok();
}

Status parse_tntp_trips(std::string_view text, const std::string& name, TripTable* out) {
  Lines lines(text);
  Metadata meta;
  if (Status s = read_metadata(&lines, name, &meta); !s.ok()) return s;
  if (!meta.zones || *meta.zones == 0 || *meta.zones > limits::kMaxNodes) {
    return Status::Corrupt(where(name, 1) + "NUMBER OF ZONES: missing or out of range");
  }
  TripTable table;
  table.zones = static_cast<int>(*meta.zones);
  int origin = 0;
  std::string_view line;
  while (lines.next(&line)) {
    std::vector<std::string_view> w = words(line);
    if (w.empty() || w[0].front() == '~') continue;
    const auto fail = [&](const char* field, const std::string& what) {
      return Status::Corrupt(where(name, lines.number()) + field + ": " + what);
    };
    const auto zone = [&](std::string_view word, const char* field, int* z) {
      const std::optional<double> v = number(word);
      if (!v || *v != std::floor(*v) || *v < 1 || *v > table.zones) {
        return fail(field,
                    quote_value(word) + " is not a zone (1.." + std::to_string(table.zones) + ")");
      }
      *z = static_cast<int>(*v);
      return Status::Ok();
    };
    if (w[0] == "Origin") {
      if (w.size() < 2) return fail("Origin", "missing its zone number");
      if (Status s = zone(w[1], "Origin", &origin); !s.ok()) return s;
      continue;
    }
    if (origin == 0) return fail("Origin", "a destination before the first \"Origin\" line");
    // "j : flow" pairs; the ':' may stand alone or stick to a number.
    std::vector<std::string_view> parts;
    for (std::string_view word : w) {
      while (!word.empty()) {
        const size_t colon = word.find(':');
        if (colon == std::string_view::npos) {
          parts.push_back(word);
          break;
        }
        if (colon > 0) parts.push_back(word.substr(0, colon));
        parts.push_back(":");
        word.remove_prefix(colon + 1);
      }
    }
    for (size_t i = 0; i < parts.size(); i += 3) {
      if (i + 2 >= parts.size() || parts[i + 1] != ":") {
        return fail("flow", "expected \"destination : flow;\" pairs");
      }
      int destination = 0;
      if (Status s = zone(parts[i], "destination", &destination); !s.ok()) return s;
      const std::optional<double> flow = number(parts[i + 2]);
      if (!flow || *flow < 0)
        return fail("flow", "must be a number >= 0 (got " + quote_value(parts[i + 2]) + ")");
      if (*flow > 0) {
        table.flows.push_back({origin, destination, *flow});
        table.total += *flow;
      }
    }
  }
  *out = std::move(table);
  return Status::Ok();
}

Status od_weights_from_trips(const Network& network, const TripTable& trips,
                             std::vector<OdWeight>* out) {
  std::unordered_map<std::string, int> index;
  index.reserve(static_cast<size_t>(network.node_count()));
  for (int v = 0; v < network.node_count(); ++v) index.emplace(network.node(v).id, v);
  out->clear();
  out->reserve(trips.flows.size());
  for (const OdFlow& f : trips.flows) {
    const auto o = index.find(std::to_string(f.origin));
    const auto d = index.find(std::to_string(f.destination));
    if (o == index.end() || d == index.end()) {
      const int zone = o == index.end() ? f.origin : f.destination;
      return Status::InvalidArgument("trip table: zone " + std::to_string(zone) +
                                     " is no node of the network " + network.name());
    }
    out->push_back({o->second, d->second, f.flow});
  }
  return Status::Ok();
}

Status load_tntp_trips(const std::string& path, TripTable* out) {
  std::string text;
  if (Status s = network_text::read_network_file(path, &text); !s.ok()) return s;
  return parse_tntp_trips(text, path, out);
}

}  // namespace loopscope
