#include "sim/io/graphml.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string_view>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include <pugixml.hpp>

#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/base/number_text.h"
#include "sim/io/network_text.h"
#include "sim/io/projection.h"

namespace loopscope {
namespace {

using network_text::error_line;
using network_text::first_non_space;
using network_text::is_space;
using network_text::limit_text;
using network_text::line_at;
using network_text::message_number;
using network_text::quote_value;
using network_text::where;

// ---------------------------------------------------------------------------------------
// Reader

enum class NumberParse { kOk, kNotNumber, kOutOfRange };

// Locale-independent (unlike strtod), and exact: from_chars rounds correctly, which the
// bit-identical round trip relies on.
NumberParse parse_number(std::string_view s, double* value) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  // from_chars refuses a leading '+', which other writers may emit.
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  if (s.empty()) return NumberParse::kNotNumber;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) return NumberParse::kOutOfRange;
  if (ec != std::errc() || end != s.data() + s.size()) return NumberParse::kNotNumber;
  *value = v;
  return NumberParse::kOk;
}

// The data fields read, per element kind; everything else (osmid, highway, ...) is ignored.
// The edge fields before kGeometry are numbers.
enum NodeField { kX, kY, kNodeFieldCount };
enum EdgeField { kLength, kTravelTime, kTravelS, kSpeedKph, kGeometry, kEdgeFieldCount };
enum GraphField { kGraphName, kGraphCrs, kGraphFieldCount };
constexpr std::array<std::string_view, kNodeFieldCount> kNodeFields = {"x", "y"};
constexpr std::array<std::string_view, kEdgeFieldCount> kEdgeFields = {
    "length", "travel_time", "travel_s", "speed_kph", "geometry"};
constexpr std::array<std::string_view, kGraphFieldCount> kGraphFields = {"name", "crs"};

enum Domain { kNodeDomain, kEdgeDomain, kGraphDomain, kDomainCount };
constexpr std::array<std::string_view, kDomainCount> kDomainNames = {"node", "edge", "graph"};

int field_index(std::span<const std::string_view> fields, std::string_view name) {
  for (size_t i = 0; i < fields.size(); ++i) {
    if (fields[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::span<const std::string_view> fields_of(Domain d) {
  switch (d) {
    case kNodeDomain:
      return kNodeFields;
    case kEdgeDomain:
      return kEdgeFields;
    default:
      return kGraphFields;
  }
}

struct Key {
  std::string domain;  // the `for` attribute
  std::string name;    // attr.name
  // Field index for each domain the key applies to, -1 when not read there.
  std::array<int, kDomainCount> field = {-1, -1, -1};
  pugi::xml_node element;
};

// A field's text and the element it came from (a <data>, or the <key> of a default).
struct Value {
  const char* text = nullptr;
  pugi::xml_node source;
  bool from_data = false;
};

using EdgeValues = std::array<Value, kEdgeFieldCount>;

// Maps by string that find by string_view with no copy (one lookup per <data> and per edge
// end: a copy each made a big file's load much slower).
struct TextHash {
  using is_transparent = void;
  size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};
template <typename T>
using TextMap = std::unordered_map<std::string, T, TextHash, std::equal_to<>>;

class GraphmlReader {
 public:
  GraphmlReader(std::string_view text, const std::string& name, const NetworkLoadOptions& options)
      : text_(text), name_(name), options_(options) {}

  Status Read(Network* out);

 private:
  int Line(pugi::xml_node n) const {
    const ptrdiff_t offset = n.offset_debug();
    return offset < 0 ? 1 : line_at(text_, static_cast<size_t>(offset));
  }
  Status Fail(pugi::xml_node at, const std::string& what) const {
    return Status::Corrupt(where(name_, Line(at)) + what);
  }
  Status OverLimit(pugi::xml_node at, const std::string& what) const {
    return Status::LimitExceeded(where(name_, Line(at)) + what);
  }
  Status Parse(pugi::xml_document* doc) const;
  Status ReadKeys(pugi::xml_node root);
  Status ReadData(pugi::xml_node element, Domain domain, const std::string& what,
                  std::span<Value> values) const;
  // A present field as a finite number (> 0 when `positive`) of at most `max_magnitude`.
  Status Number(const Value& v, std::string_view field, const std::string& what, bool positive,
                double max_magnitude, double* out) const;
  Status ReadNodes(pugi::xml_node graph);
  Status ReadEdges(pugi::xml_node graph, bool default_directed);
  Status ReadEnds(pugi::xml_node edge, const std::string& what, std::array<int, 2>* ends) const;
  Status ReadDirected(pugi::xml_node edge, const std::string& what, bool* directed) const;
  Status ReadTravelTime(pugi::xml_node edge, const std::string& what, const EdgeValues& values,
                        double* travel_s) const;
  // An edge's `geometry` (WKT LINESTRING, OSMnx's) as the points between its ends.
  Status ReadGeometry(const Value& value, const std::string& what,
                      std::vector<ShapePoint>* via) const;
  // The graph's `crs`: coordinates projected to metres (sim/io/projection.h).
  Status Project(const Value& crs);
  Status TravelFromLength(pugi::xml_node edge, const std::string& what, double length,
                          double speed_kph, double* travel_s) const;

  std::string_view text_;
  const std::string& name_;
  const NetworkLoadOptions& options_;
  TextMap<Key> keys_;
  std::array<std::vector<Value>, kDomainCount> defaults_;
  std::vector<Node> nodes_;
  std::vector<pugi::xml_node> node_elements_;  // for "first at line" in messages
  TextMap<int> node_index_;
  std::vector<Arc> arcs_;
  std::vector<std::vector<ShapePoint>> via_;  // one per arc
  bool any_via_ = false;
  NetworkExtras extras_;
};

Status GraphmlReader::Parse(pugi::xml_document* doc) const {
  const size_t start = first_non_space(text_);
  if (start == text_.size()) return Status::Corrupt(where(name_, 1) + "not XML: the file is empty");
  if (text_[start] != '<') {
    return Status::Corrupt(where(name_, line_at(text_, start)) +
                           "not XML: GraphML must start with '<'");
  }
  // encoding_utf8: no conversion, so offset_debug() offsets index text_ for line numbers.
  const pugi::xml_parse_result parsed =
      doc->load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!parsed) {
    return Status::Corrupt(where(name_, error_line(text_, static_cast<size_t>(parsed.offset))) +
                           "XML syntax error: " + parsed.description());
  }
  return Status::Ok();
}

Status GraphmlReader::Read(Network* out) {
  pugi::xml_document doc;
  if (Status s = Parse(&doc); !s.ok()) return s;
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "graphml") {
    return Fail(root, "root element is <" + std::string(root.name()) + ">, expected <graphml>");
  }
  if (Status s = ReadKeys(root); !s.ok()) return s;
  const pugi::xml_node graph = root.child("graph");
  if (!graph) return Fail(root, "no <graph> element in <graphml>");

  // GraphML's default is directed; OSMnx writes undirected graphs as two-way segments.
  const std::string_view edgedefault = graph.attribute("edgedefault").as_string("directed");
  if (edgedefault != "directed" && edgedefault != "undirected") {
    return Fail(graph, "graph: edgedefault must be 'directed' or 'undirected' (got " +
                           quote_value(edgedefault) + ")");
  }
  std::array<Value, kGraphFieldCount> graph_values;
  if (Status s = ReadData(graph, kGraphDomain, "graph", graph_values); !s.ok()) return s;

  if (Status s = ReadNodes(graph); !s.ok()) return s;
  if (nodes_.empty()) return Fail(graph, "empty graph: no <node> in <graph>");
  if (Status s = ReadEdges(graph, edgedefault == "directed"); !s.ok()) return s;
  if (any_via_) extras_.arc_via = std::move(via_);
  if (Status s = Project(graph_values[kGraphCrs]); !s.ok()) return s;
  if (Status s = check_network(nodes_, arcs_, name_); !s.ok()) return s;
  if (Status s = check_network_extras(extras_, nodes_.size(), arcs_.size(), name_); !s.ok()) {
    return s;
  }

  const char* graph_name = graph_values[kGraphName].text;
  std::string network_name =
      graph_name != nullptr && *graph_name ? graph_name : network_text::stem(name_);
  *out = Network(std::move(network_name), std::move(nodes_), std::move(arcs_), std::move(extras_));
  return Status::Ok();
}

Status GraphmlReader::ReadKeys(pugi::xml_node root) {
  for (auto& d : defaults_) d.clear();
  defaults_[kNodeDomain].resize(kNodeFieldCount);
  defaults_[kEdgeDomain].resize(kEdgeFieldCount);
  defaults_[kGraphDomain].resize(kGraphFieldCount);
  for (pugi::xml_node element : root.children("key")) {
    const std::string id = element.attribute("id").as_string();
    if (id.empty()) return Fail(element, "<key> without id");
    Key key;
    key.domain = element.attribute("for").as_string("all");
    key.name = element.attribute("attr.name").as_string(id.c_str());
    key.element = element;
    const pugi::xml_node default_element = element.child("default");
    for (int d = 0; d < kDomainCount; ++d) {
      if (key.domain != "all" && key.domain != kDomainNames[d]) continue;
      const int field = field_index(fields_of(static_cast<Domain>(d)), key.name);
      key.field[d] = field;
      if (field >= 0 && default_element) {
        defaults_[d][field] = Value{default_element.child_value(), default_element, false};
      }
    }
    const auto [it, inserted] = keys_.emplace(id, std::move(key));
    if (!inserted) {
      return Fail(element, "duplicate key id " + quote_value(id) + " (first at line " +
                               std::to_string(Line(it->second.element)) + ")");
    }
  }
  return Status::Ok();
}

Status GraphmlReader::ReadData(pugi::xml_node element, Domain domain, const std::string& what,
                               std::span<Value> values) const {
  std::copy(defaults_[domain].begin(), defaults_[domain].end(), values.begin());
  for (pugi::xml_node data : element.children("data")) {
    const std::string_view key_id = data.attribute("key").as_string();
    if (key_id.empty()) return Fail(data, what + ": <data> without key");
    const auto it = keys_.find(key_id);
    // An undeclared key is most likely a typo; reading on would only report a missing field.
    if (it == keys_.end()) {
      return Fail(data, what + ": data key " + quote_value(key_id) + " is not declared by a <key>");
    }
    const Key& key = it->second;
    if (key.domain != "all" && key.domain != kDomainNames[domain]) {
      return Fail(data, what + ": data key " + quote_value(key_id) + " is declared for " +
                            key.domain + ", not " + std::string(kDomainNames[domain]));
    }
    const int field = key.field[domain];
    if (field < 0) continue;
    if (values[field].from_data) {
      return Fail(data, what + ": more than one value for " + key.name + " (first at line " +
                            std::to_string(Line(values[field].source)) + ")");
    }
    values[field] = Value{data.child_value(), data, true};
  }
  return Status::Ok();
}

Status GraphmlReader::Number(const Value& v, std::string_view field, const std::string& what,
                             bool positive, double max_magnitude, double* out) const {
  const std::string prefix = what + ": " + std::string(field) + ": ";
  double value = 0;
  switch (parse_number(v.text, &value)) {
    case NumberParse::kNotNumber:
      return Fail(v.source, prefix + "not a number (got " + quote_value(v.text) + ")");
    case NumberParse::kOutOfRange:
      return Fail(v.source,
                  prefix + "out of the range of a double (got " + quote_value(v.text) + ")");
    case NumberParse::kOk:
      break;
  }
  if (!std::isfinite(value) || (positive && !(value > 0))) {
    return Fail(v.source,
                prefix + (positive ? "must be a finite number > 0" : "must be a finite number") +
                    " (got " + quote_value(v.text) + ")");
  }
  if (std::fabs(value) > max_magnitude) {
    return OverLimit(v.source, prefix + quote_value(v.text) + " is too large (limit " +
                                   limit_text(max_magnitude) + ")");
  }
  *out = value;
  return Status::Ok();
}

Status GraphmlReader::ReadNodes(pugi::xml_node graph) {
  for (pugi::xml_node element : graph.children("node")) {
    if (nodes_.size() >= static_cast<size_t>(limits::kMaxNodes)) {
      return OverLimit(element, "node: more than " + std::to_string(limits::kMaxNodes) +
                                    " nodes (limit " + std::to_string(limits::kMaxNodes) + ")");
    }
    const std::string id = element.attribute("id").as_string();
    if (id.empty()) return Fail(element, "node without id");
    const std::string what = "node " + quote_value(id);
    const auto [it, inserted] = node_index_.emplace(id, static_cast<int>(nodes_.size()));
    if (!inserted) {
      return Fail(element, "duplicate node id " + quote_value(id) + " (first at line " +
                               std::to_string(Line(node_elements_[it->second])) + ")");
    }
    std::array<Value, kNodeFieldCount> values;
    if (Status s = ReadData(element, kNodeDomain, what, values); !s.ok()) return s;
    Node node{id, 0.0, 0.0};
    for (int f = 0; f < kNodeFieldCount; ++f) {
      if (values[f].text == nullptr) {
        return Fail(element, what + ": missing " + std::string(kNodeFields[f]) + " coordinate");
      }
    }
    if (Status s = Number(values[kX], "x", what, false, limits::kMaxCoordinate, &node.x); !s.ok())
      return s;
    if (Status s = Number(values[kY], "y", what, false, limits::kMaxCoordinate, &node.y); !s.ok())
      return s;
    nodes_.push_back(std::move(node));
    node_elements_.push_back(element);
  }
  return Status::Ok();
}

Status GraphmlReader::ReadEdges(pugi::xml_node graph, bool default_directed) {
  int ordinal = 0;
  for (pugi::xml_node element : graph.children("edge")) {
    if (static_cast<int64_t>(arcs_.size()) >= limits::kMaxArcs) {
      return OverLimit(element, "edge: more than " + std::to_string(limits::kMaxArcs) +
                                    " arcs (limit " + std::to_string(limits::kMaxArcs) + ")");
    }
    const std::string_view id = element.attribute("id").as_string();
    const std::string what =
        id.empty() ? "edge #" + std::to_string(ordinal) : "edge " + quote_value(id);
    ++ordinal;
    std::array<int, 2> ends = {0, 0};
    bool directed = default_directed;
    double travel_s = 0;
    if (Status s = ReadEnds(element, what, &ends); !s.ok()) return s;
    if (Status s = ReadDirected(element, what, &directed); !s.ok()) return s;
    EdgeValues values;
    if (Status s = ReadData(element, kEdgeDomain, what, values); !s.ok()) return s;
    if (Status s = ReadTravelTime(element, what, values, &travel_s); !s.ok()) return s;
    std::vector<ShapePoint> via;
    if (Status s = ReadGeometry(values[kGeometry], what, &via); !s.ok()) return s;
    any_via_ = any_via_ || !via.empty();
    arcs_.push_back(Arc{ends[0], ends[1], travel_s});
    if (!directed) {
      arcs_.push_back(Arc{ends[1], ends[0], travel_s});
      via_.push_back(via);
      std::reverse(via.begin(), via.end());  // the reverse arc's shape, right after
    }
    via_.push_back(std::move(via));
  }
  return Status::Ok();
}

Status GraphmlReader::ReadEnds(pugi::xml_node edge, const std::string& what,
                               std::array<int, 2>* ends) const {
  for (int e = 0; e < 2; ++e) {
    const char* attribute = e == 0 ? "source" : "target";
    const std::string_view node_id = edge.attribute(attribute).as_string();
    if (node_id.empty()) return Fail(edge, what + ": missing " + attribute);
    const auto it = node_index_.find(node_id);
    if (it == node_index_.end()) {
      return Fail(edge, what + ": " + attribute + " " + quote_value(node_id) + " is not a node");
    }
    (*ends)[e] = it->second;
  }
  return Status::Ok();
}

Status GraphmlReader::ReadDirected(pugi::xml_node edge, const std::string& what,
                                   bool* directed) const {
  const pugi::xml_attribute attr = edge.attribute("directed");
  if (!attr) return Status::Ok();
  const std::string_view v = attr.as_string();
  if (v == "true" || v == "1") {
    *directed = true;
  } else if (v == "false" || v == "0") {
    *directed = false;
  } else {
    return Fail(edge, what + ": directed must be 'true' or 'false' (got " + quote_value(v) + ")");
  }
  return Status::Ok();
}

Status GraphmlReader::ReadTravelTime(pugi::xml_node edge, const std::string& what,
                                     const EdgeValues& values, double* travel_s) const {
  // Every present field is checked, used or not: a bad value means a bad file.
  std::array<double, kEdgeFieldCount> numbers = {0, 0, 0, 0, 0};
  for (int f = 0; f < kGeometry; ++f) {
    if (values[f].text == nullptr) continue;
    // Times have the time limit; a length can be as long as the coordinates allow, and a
    // speed gets the same generous bound (what matters is the travel time it gives).
    const bool time = f == kTravelTime || f == kTravelS;
    const double max = time ? limits::kMaxSeconds : limits::kMaxCoordinate;
    if (Status s = Number(values[f], kEdgeFields[f], what, true, max, &numbers[f]); !s.ok())
      return s;
  }
  if (values[kTravelTime].text != nullptr) {
    *travel_s = numbers[kTravelTime];
  } else if (values[kTravelS].text != nullptr) {
    *travel_s = numbers[kTravelS];
  } else if (values[kLength].text != nullptr) {
    const bool has_speed = values[kSpeedKph].text != nullptr;
    const double speed_kph = has_speed ? numbers[kSpeedKph] : options_.default_speed_kph;
    return TravelFromLength(edge, what, numbers[kLength], speed_kph, travel_s);
  } else {
    return Fail(edge,
                what + ": missing length and travel_time (one is needed for the travel time)");
  }
  return Status::Ok();
}

// "LINESTRING (x y, x y, ...)": the points between the first and the last, which are the
// edge's ends (OSMnx writes them so).
Status GraphmlReader::ReadGeometry(const Value& value, const std::string& what,
                                   std::vector<ShapePoint>* via) const {
  via->clear();
  if (value.text == nullptr) return Status::Ok();
  std::string_view text = value.text;
  const auto bad = [&](const std::string& why) {
    return Fail(value.source, what + ": geometry: " + why + " (got " + quote_value(text) + ")");
  };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  if (text.empty()) return Status::Ok();
  if (text.substr(0, 10) != "LINESTRING") return bad("expected a WKT LINESTRING");
  const size_t open = text.find('('), close = text.rfind(')');
  if (open == std::string_view::npos || close == std::string_view::npos || close < open) {
    return bad("expected LINESTRING (x y, ...)");
  }
  std::vector<ShapePoint> points;
  std::string_view body = text.substr(open + 1, close - open - 1);
  while (!body.empty()) {
    const size_t comma = body.find(',');
    std::string_view pair = body.substr(0, comma);
    while (!pair.empty() && is_space(pair.front())) pair.remove_prefix(1);
    const size_t space = pair.find_first_of(" \t");
    double x = 0, y = 0;
    if (space == std::string_view::npos ||
        parse_number(pair.substr(0, space), &x) != NumberParse::kOk ||
        parse_number(pair.substr(space + 1), &y) != NumberParse::kOk || !std::isfinite(x) ||
        !std::isfinite(y) || std::fabs(x) > limits::kMaxCoordinate ||
        std::fabs(y) > limits::kMaxCoordinate) {
      return bad("a point is not two finite numbers");
    }
    points.push_back({x, y});
    if (comma == std::string_view::npos) break;
    body.remove_prefix(comma + 1);
  }
  if (points.size() < 2) return bad("a line needs two points");
  via->assign(points.begin() + 1, points.end() - 1);
  return Status::Ok();
}

Status GraphmlReader::Project(const Value& crs) {
  if (crs.text == nullptr || *crs.text == '\0') return Status::Ok();  // metres, as given
  ProjectionResult result;
  std::vector<std::vector<ShapePoint>>* via = extras_.arc_via.empty() ? nullptr : &extras_.arc_via;
  if (Status s = project_network(crs.text, &nodes_, via, &result); !s.ok()) {
    // The message starts with the field ("crs: ..."): put the file and line before it.
    return s.prefixed(where(name_, Line(crs.source)));
  }
  extras_.projection = result.projection;
  return Status::Ok();
}

// Only a length is given: the travel time is length / speed, at the edge's speed_kph or the
// default one.
Status GraphmlReader::TravelFromLength(pugi::xml_node edge, const std::string& what, double length,
                                       double speed_kph, double* travel_s) const {
  if (!std::isfinite(speed_kph) || !(speed_kph > 0)) {
    return Status::InvalidArgument(where(name_, Line(edge)) + what +
                                   ": only a length is given and default_speed_kph (" +
                                   message_number(speed_kph) + ") is not a finite number > 0");
  }
  const double travel = length / (speed_kph / 3.6);
  const std::string given =
      "(" + message_number(length) + " m at " + message_number(speed_kph) + " km/h)";
  if (!std::isfinite(travel) || !(travel > 0)) {
    return Fail(edge,
                what + ": travel time length / speed " + given + " is not a finite number > 0");
  }
  if (travel > limits::kMaxSeconds) {
    return OverLimit(edge, what + ": travel time length / speed " + given +
                               " is too large (limit " + limit_text(limits::kMaxSeconds) + " s)");
  }
  *travel_s = travel;
  return Status::Ok();
}

// ---------------------------------------------------------------------------------------
// Writer

struct StringWriter : pugi::xml_writer {
  std::string out;
  void write(const void* data, size_t size) override {
    out.append(static_cast<const char*>(data), size);
  }
};

// Control characters other than tab, CR and LF cannot appear in XML 1.0, even escaped.
bool xml_safe(std::string_view s) {
  return std::none_of(s.begin(), s.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r';
  });
}

// partner[a] = the arc that a's two-way edge pairs it with, or nothing when some arc has no
// reverse of identical travel time (then the file is directed).
std::optional<std::vector<int>> pair_reverse_arcs(const std::vector<Arc>& arcs) {
  using ArcKey = std::tuple<int, int, uint64_t>;  // from, to, travel time bits
  struct Candidates {
    std::vector<int> arcs;  // in arc order
    size_t next = 0;        // arcs before it are all paired
  };
  std::map<ArcKey, Candidates> by_key;
  for (size_t i = 0; i < arcs.size(); ++i) {
    const Arc& a = arcs[i];
    by_key[{a.from, a.to, std::bit_cast<uint64_t>(a.travel_s)}].arcs.push_back(static_cast<int>(i));
  }
  std::vector<int> partner(arcs.size(), -1);
  for (size_t i = 0; i < arcs.size(); ++i) {
    if (partner[i] >= 0) continue;
    const Arc& a = arcs[i];
    const ArcKey reverse{a.to, a.from, std::bit_cast<uint64_t>(a.travel_s)};
    const auto it = by_key.find(reverse);
    if (it == by_key.end()) return std::nullopt;
    // All arcs before i are paired, so the candidates are the unpaired ones after i.
    size_t& k = it->second.next;
    const std::vector<int>& candidates = it->second.arcs;
    while (k < candidates.size() && partner[candidates[k]] >= 0) ++k;
    size_t j = k;
    while (j < candidates.size() &&
           (partner[candidates[j]] >= 0 || candidates[j] <= static_cast<int>(i))) {
      ++j;
    }
    if (j == candidates.size()) return std::nullopt;
    partner[i] = candidates[j];
    partner[candidates[j]] = static_cast<int>(i);
  }
  return partner;
}

void add_data(pugi::xml_node parent, const char* key, const std::string& value) {
  pugi::xml_node data = parent.append_child("data");
  data.append_attribute("key") = key;
  data.append_child(pugi::node_pcdata).set_value(value.c_str());
}

// The <graphml> element with its namespaces and the keys the writer uses: crs and geometry
// only for a network that has them, so the files of others stay as they were.
pugi::xml_node add_root(pugi::xml_document* doc, bool crs, bool geometry) {
  pugi::xml_node decl = doc->append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "utf-8";
  pugi::xml_node root = doc->append_child("graphml");
  root.append_attribute("xmlns") = "http://graphml.graphdrawing.org/xmlns";
  root.append_attribute("xmlns:xsi") = "http://www.w3.org/2001/XMLSchema-instance";
  root.append_attribute("xsi:schemaLocation") =
      "http://graphml.graphdrawing.org/xmlns http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd";
  struct KeySpec {
    const char* id;
    const char* domain;
    const char* name;
    const char* type;
  };
  for (const KeySpec& k :
       {KeySpec{"d0", "graph", "name", "string"}, KeySpec{"d1", "node", "x", "double"},
        KeySpec{"d2", "node", "y", "double"}, KeySpec{"d3", "edge", "length", "double"},
        KeySpec{"d4", "edge", "travel_time", "double"},
        KeySpec{"d5", "edge", "speed_kph", "double"}}) {
    pugi::xml_node key = root.append_child("key");
    key.append_attribute("id") = k.id;
    key.append_attribute("for") = k.domain;
    key.append_attribute("attr.name") = k.name;
    key.append_attribute("attr.type") = k.type;
  }
  for (const KeySpec& k :
       {KeySpec{"d6", "graph", "crs", "string"}, KeySpec{"d7", "edge", "geometry", "string"}}) {
    if (std::string_view(k.name) == "crs" ? !crs : !geometry) continue;
    pugi::xml_node key = root.append_child("key");
    key.append_attribute("id") = k.id;
    key.append_attribute("for") = k.domain;
    key.append_attribute("attr.name") = k.name;
    key.append_attribute("attr.type") = k.type;
  }
  return root;
}

// An arc's shape as OSMnx writes it: "LINESTRING (x y, ...)" from its tail to its head.
std::string linestring(const Network& g, int arc) {
  const Arc& a = g.arcs()[static_cast<size_t>(arc)];
  std::string out =
      "LINESTRING (" + shortest_number(g.node(a.from).x) + " " + shortest_number(g.node(a.from).y);
  for (const ShapePoint& p : g.arc_via(arc)) {
    out += ", " + shortest_number(p.x) + " " + shortest_number(p.y);
  }
  return out + ", " + shortest_number(g.node(a.to).x) + " " + shortest_number(g.node(a.to).y) + ")";
}

// Whether arc b's shape is arc a's reversed (so one undirected edge can hold both).
bool reversed_shapes(const Network& g, int a, int b) {
  const std::span<const ShapePoint> va = g.arc_via(a), vb = g.arc_via(b);
  return va.size() == vb.size() && std::equal(va.begin(), va.end(), vb.rbegin());
}

void add_edge(pugi::xml_node graph, const Network& g, int arc, int edge_id) {
  const Arc& a = g.arcs()[static_cast<size_t>(arc)];
  pugi::xml_node edge = graph.append_child("edge");
  edge.append_attribute("source") = g.node(a.from).id.c_str();
  edge.append_attribute("target") = g.node(a.to).id.c_str();
  edge.append_attribute("id") = ("e" + std::to_string(edge_id)).c_str();
  // The reader refuses a length that is not > 0 (coincident nodes): leave it out then, the
  // travel time alone is what matters.
  const double length = g.has_arc_lengths() ? g.arc_length_m(arc) : g.distance_m(a.from, a.to);
  const bool has_length = std::isfinite(length) && length > 0;
  if (has_length) add_data(edge, "d3", shortest_number(length));
  add_data(edge, "d4", shortest_number(a.travel_s));
  const double speed_kph = length / a.travel_s * 3.6;
  if (has_length && std::isfinite(speed_kph) && speed_kph > 0) {
    add_data(edge, "d5", shortest_number(speed_kph));
  }
  if (!g.arc_via(arc).empty()) add_data(edge, "d7", linestring(g, arc));
}

std::string graphml_text(const Network& g) {
  std::optional<std::vector<int>> partner = pair_reverse_arcs(g.arcs());
  for (int i = 0; partner && g.has_shapes() && i < g.arc_count(); ++i) {
    if (!reversed_shapes(g, i, (*partner)[static_cast<size_t>(i)])) partner.reset();
  }
  const bool undirected = partner.has_value();
  pugi::xml_document doc;
  // The coordinates are in metres now: the crs they are in is the projected one.
  const std::string crs = g.projection().to;
  pugi::xml_node graph = add_root(&doc, !crs.empty(), g.has_shapes()).append_child("graph");
  graph.append_attribute("edgedefault") = undirected ? "undirected" : "directed";
  if (!g.name().empty()) add_data(graph, "d0", g.name());
  if (!crs.empty()) add_data(graph, "d6", crs);
  for (const Node& v : g.nodes()) {
    pugi::xml_node node = graph.append_child("node");
    node.append_attribute("id") = v.id.c_str();
    add_data(node, "d1", shortest_number(v.x));
    add_data(node, "d2", shortest_number(v.y));
  }
  int edge_id = 0;
  for (size_t i = 0; i < g.arcs().size(); ++i) {
    if (undirected && (*partner)[i] < static_cast<int>(i)) continue;  // written with its pair
    add_edge(graph, g, static_cast<int>(i), edge_id++);
  }
  StringWriter writer;
  doc.save(writer, "  ", pugi::format_indent, pugi::encoding_utf8);
  return std::move(writer.out);
}

}  // namespace

Status parse_graphml(std::string_view text, const std::string& name, Network* out,
                     const NetworkLoadOptions& options) {
  return GraphmlReader(network_text::strip_bom(text), name, options).Read(out);
}

Status load_graphml(const std::string& path, Network* out, const NetworkLoadOptions& options) {
  std::string text;
  if (Status s = network_text::read_network_file(path, &text); !s.ok()) return s;
  return parse_graphml(text, path, out, options);
}

Status save_graphml(const Network& g, const std::string& path) {
  if (Status s = network_text::check_for_save(g, path); !s.ok()) return s;
  if (!xml_safe(g.name())) {
    return Status::InvalidArgument("cannot write " + path +
                                   ": network name has control characters");
  }
  for (const Node& v : g.nodes()) {
    if (!xml_safe(v.id)) {
      return Status::InvalidArgument("cannot write " + path + ": node id " + quote_value(v.id) +
                                     " has control characters, which GraphML cannot hold");
    }
  }
  return write_file(path, graphml_text(g));
}

}  // namespace loopscope
