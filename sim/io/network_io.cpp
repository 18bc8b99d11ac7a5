#include "sim/io/network_io.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <span>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include <pugixml.hpp>

#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"

namespace loopscope {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------------------------------
// Shared helpers

std::string_view strip_bom(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

size_t first_non_space(std::string_view text) {
  size_t i = 0;
  while (i < text.size() && is_space(text[i])) ++i;
  return i;
}

// 1-based line of a byte offset.
int line_at(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(
                 std::count(text.begin(), text.begin() + static_cast<ptrdiff_t>(offset), '\n'));
}

// Parsers report "unexpected end" one past the last byte: name the last line then, not the
// empty one after the final newline.
int error_line(std::string_view text, size_t offset) {
  if (!text.empty() && offset >= text.size()) offset = text.size() - 1;
  return line_at(text, offset);
}

std::string where(const std::string& name, int line) {
  return name + ":" + std::to_string(line) + ": ";
}

// The network's name when the file gives none: "dir/paper86.graphml" -> "paper86".
std::string stem(const std::string& name) {
  const size_t slash = name.find_last_of('/');
  std::string base = slash == std::string::npos ? name : name.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base.resize(dot);
  return base;
}

// Quotes a value from the input for a message; long values are cut so a message stays a line.
std::string quote_value(std::string_view value) {
  constexpr size_t kMax = 40;
  if (value.size() > kMax) return "'" + std::string(value.substr(0, kMax)) + "...'";
  return "'" + std::string(value) + "'";
}

std::string format_double(double v) {
  std::array<char, 32> buf;
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), result.ptr);
}

// A limit such as 1e9 as the integer it is: "1000000000".
std::string limit_text(double limit) { return std::to_string(static_cast<int64_t>(limit)); }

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

Status read_network_file(const std::string& path, std::string* out) {
  return read_file(path, limits::kMaxNetworkFileBytes, "the network file", out);
}

// Readers of `path` (the simulator, a concurrent render) see the old file or the new one,
// never a torn one; fsync before rename so a crash cannot leave an empty file at `path`.
Status write_file_atomically(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    const int err = errno;
    return Status::Error("cannot write '" + path + "': cannot create '" + tmp +
                         "': " + std::strerror(err));
  }
  bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  ok = ok && std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  int err = errno;
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    std::remove(tmp.c_str());
    return Status::Error("cannot write '" + tmp + "': " + std::strerror(err));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    err = errno;
    std::remove(tmp.c_str());
    return Status::Error("cannot write '" + path + "': rename from '" + tmp +
                         "' failed: " + std::strerror(err));
  }
  return Status::Ok();
}

Status check_for_save(const Network& g, const std::string& path) {
  Status s = check_network(g.nodes(), g.arcs());
  if (!s.ok()) return Status::Error("cannot write '" + path + "': invalid network: " + s.message());
  return Status::Ok();
}

// ---------------------------------------------------------------------------------------
// GraphML reader

// The data fields read, per element kind; everything else (osmid, geometry, ...) is ignored.
enum NodeField { kX, kY, kNodeFieldCount };
enum EdgeField { kLength, kTravelTime, kTravelS, kSpeedKph, kEdgeFieldCount };
enum GraphField { kGraphName, kGraphFieldCount };
constexpr std::array<std::string_view, kNodeFieldCount> kNodeFields = {"x", "y"};
constexpr std::array<std::string_view, kEdgeFieldCount> kEdgeFields = {"length", "travel_time",
                                                                       "travel_s", "speed_kph"};
constexpr std::array<std::string_view, kGraphFieldCount> kGraphFields = {"name"};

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
    return Status::Error(where(name_, Line(at)) + what);
  }
  Status ReadKeys(pugi::xml_node root);
  Status ReadData(pugi::xml_node element, Domain domain, const std::string& what,
                  std::span<Value> values) const;
  // A present field as a finite number (> 0 when `positive`) of at most `max_magnitude`.
  Status Number(const Value& v, std::string_view field, const std::string& what, bool positive,
                double max_magnitude, double* out) const;
  Status ReadNodes(pugi::xml_node graph);
  Status ReadEdges(pugi::xml_node graph, bool default_directed);

  std::string_view text_;
  const std::string& name_;
  const NetworkLoadOptions& options_;
  std::unordered_map<std::string, Key> keys_;
  std::array<std::vector<Value>, kDomainCount> defaults_;
  std::vector<Node> nodes_;
  std::vector<pugi::xml_node> node_elements_;  // for "first at line" in messages
  std::unordered_map<std::string, int> node_index_;
  std::vector<Arc> arcs_;
};

Status GraphmlReader::Read(Network* out) {
  const size_t start = first_non_space(text_);
  if (start == text_.size()) return Status::Error(where(name_, 1) + "not XML: the file is empty");
  if (text_[start] != '<') {
    return Status::Error(where(name_, line_at(text_, start)) +
                         "not XML: GraphML must start with '<'");
  }
  pugi::xml_document doc;
  // encoding_utf8: no conversion, so offset_debug() offsets index text_ for line numbers.
  const pugi::xml_parse_result parsed =
      doc.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!parsed) {
    return Status::Error(where(name_, error_line(text_, static_cast<size_t>(parsed.offset))) +
                         "XML syntax error: " + parsed.description());
  }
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
  if (Status s = check_network(nodes_, arcs_, name_); !s.ok()) return s;

  const char* graph_name = graph_values[kGraphName].text;
  std::string network_name = graph_name != nullptr && *graph_name ? graph_name : stem(name_);
  *out = Network(std::move(network_name), std::move(nodes_), std::move(arcs_));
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
    const auto it = keys_.find(std::string(key_id));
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
    return Fail(v.source, prefix + quote_value(v.text) + " is too large (limit " +
                              limit_text(max_magnitude) + ")");
  }
  *out = value;
  return Status::Ok();
}

Status GraphmlReader::ReadNodes(pugi::xml_node graph) {
  for (pugi::xml_node element : graph.children("node")) {
    if (nodes_.size() >= static_cast<size_t>(limits::kMaxNodes)) {
      return Fail(element, "node: more than " + std::to_string(limits::kMaxNodes) +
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
      return Fail(element, "edge: more than " + std::to_string(limits::kMaxArcs) + " arcs (limit " +
                               std::to_string(limits::kMaxArcs) + ")");
    }
    const std::string_view id = element.attribute("id").as_string();
    const std::string what =
        id.empty() ? "edge #" + std::to_string(ordinal) : "edge " + quote_value(id);
    ++ordinal;

    std::array<int, 2> ends = {0, 0};
    for (int e = 0; e < 2; ++e) {
      const char* attribute = e == 0 ? "source" : "target";
      const std::string_view node_id = element.attribute(attribute).as_string();
      if (node_id.empty()) return Fail(element, what + ": missing " + attribute);
      const auto it = node_index_.find(std::string(node_id));
      if (it == node_index_.end()) {
        return Fail(element,
                    what + ": " + attribute + " " + quote_value(node_id) + " is not a node");
      }
      ends[e] = it->second;
    }

    bool directed = default_directed;
    if (const pugi::xml_attribute attr = element.attribute("directed")) {
      const std::string_view v = attr.as_string();
      if (v == "true" || v == "1") {
        directed = true;
      } else if (v == "false" || v == "0") {
        directed = false;
      } else {
        return Fail(element,
                    what + ": directed must be 'true' or 'false' (got " + quote_value(v) + ")");
      }
    }

    std::array<Value, kEdgeFieldCount> values;
    if (Status s = ReadData(element, kEdgeDomain, what, values); !s.ok()) return s;
    // Every present field is checked, used or not: a bad value means a bad file.
    std::array<double, kEdgeFieldCount> numbers = {0, 0, 0, 0};
    for (int f = 0; f < kEdgeFieldCount; ++f) {
      if (values[f].text == nullptr) continue;
      // Times have the time limit; a length can be as long as the coordinates allow, and a
      // speed gets the same generous bound (what matters is the travel time it gives).
      const bool time = f == kTravelTime || f == kTravelS;
      const double max = time ? limits::kMaxSeconds : limits::kMaxCoordinate;
      if (Status s = Number(values[f], kEdgeFields[f], what, true, max, &numbers[f]); !s.ok())
        return s;
    }
    double travel_s = 0;
    if (values[kTravelTime].text != nullptr) {
      travel_s = numbers[kTravelTime];
    } else if (values[kTravelS].text != nullptr) {
      travel_s = numbers[kTravelS];
    } else if (values[kLength].text != nullptr) {
      const bool has_speed = values[kSpeedKph].text != nullptr;
      const double speed_kph = has_speed ? numbers[kSpeedKph] : options_.default_speed_kph;
      if (!std::isfinite(speed_kph) || !(speed_kph > 0)) {
        return Fail(element, what + ": only a length is given and default_speed_kph (" +
                                 format_double(speed_kph) + ") is not a finite number > 0");
      }
      travel_s = numbers[kLength] / (speed_kph / 3.6);
      if (!std::isfinite(travel_s) || !(travel_s > 0)) {
        return Fail(element, what + ": travel time length / speed (" +
                                 format_double(numbers[kLength]) + " m at " +
                                 format_double(speed_kph) + " km/h) is not a finite number > 0");
      }
      if (travel_s > limits::kMaxSeconds) {
        return Fail(element, what + ": travel time length / speed (" +
                                 format_double(numbers[kLength]) + " m at " +
                                 format_double(speed_kph) + " km/h) is too large (limit " +
                                 limit_text(limits::kMaxSeconds) + " s)");
      }
    } else {
      return Fail(element,
                  what + ": missing length and travel_time (one is needed for the travel time)");
    }

    arcs_.push_back(Arc{ends[0], ends[1], travel_s});
    if (!directed) arcs_.push_back(Arc{ends[1], ends[0], travel_s});
  }
  return Status::Ok();
}

// ---------------------------------------------------------------------------------------
// GraphML writer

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

std::string graphml_text(const Network& g) {
  const std::optional<std::vector<int>> partner = pair_reverse_arcs(g.arcs());
  const bool undirected = partner.has_value();

  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "utf-8";
  pugi::xml_node root = doc.append_child("graphml");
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
  auto add_data = [](pugi::xml_node parent, const char* key, const std::string& value) {
    pugi::xml_node data = parent.append_child("data");
    data.append_attribute("key") = key;
    data.append_child(pugi::node_pcdata).set_value(value.c_str());
  };

  pugi::xml_node graph = root.append_child("graph");
  graph.append_attribute("edgedefault") = undirected ? "undirected" : "directed";
  if (!g.name().empty()) add_data(graph, "d0", g.name());
  for (const Node& v : g.nodes()) {
    pugi::xml_node node = graph.append_child("node");
    node.append_attribute("id") = v.id.c_str();
    add_data(node, "d1", format_double(v.x));
    add_data(node, "d2", format_double(v.y));
  }
  int edge_id = 0;
  for (size_t i = 0; i < g.arcs().size(); ++i) {
    if (undirected && (*partner)[i] < static_cast<int>(i)) continue;  // written with its pair
    const Arc& a = g.arcs()[i];
    pugi::xml_node edge = graph.append_child("edge");
    edge.append_attribute("source") = g.node(a.from).id.c_str();
    edge.append_attribute("target") = g.node(a.to).id.c_str();
    edge.append_attribute("id") = ("e" + std::to_string(edge_id++)).c_str();
    // The loader rejects a length that is not > 0 (coincident nodes): leave it out then,
    // the travel time alone is what matters.
    const double length = g.distance_m(a.from, a.to);
    const bool has_length = std::isfinite(length) && length > 0;
    if (has_length) add_data(edge, "d3", format_double(length));
    add_data(edge, "d4", format_double(a.travel_s));
    const double speed_kph = length / a.travel_s * 3.6;
    if (has_length && std::isfinite(speed_kph) && speed_kph > 0) {
      add_data(edge, "d5", format_double(speed_kph));
    }
  }
  StringWriter writer;
  doc.save(writer, "  ", pugi::format_indent, pugi::encoding_utf8);
  return std::move(writer.out);
}

// ---------------------------------------------------------------------------------------
// JSON reader

// Where things start in the JSON text, since nlohmann's DOM keeps no positions.
struct ElementLines {
  int line = 1;
  std::vector<std::pair<std::string, int>> fields;  // direct members and their lines
  // The member's line, or the element's for an absent member or an empty `key`. A repeated
  // member: the last one, the one nlohmann keeps.
  int field_line(std::string_view key) const {
    if (key.empty()) return line;
    for (auto it = fields.rbegin(); it != fields.rend(); ++it) {
      if (it->first == key) return it->second;
    }
    return line;
  }
};

struct JsonLayout {
  int top_line = 1;
  std::map<std::string, int, std::less<>> top_keys;
  std::vector<ElementLines> nodes, arcs;

  // The first number token that overflows a double (nlohmann refuses it without a position).
  bool found_overflow = false;
  int overflow_line = 1;
  std::string overflow_path;
  std::string overflow_token;

  int top_key_line(std::string_view key) const {
    const auto it = top_keys.find(key);
    return it == top_keys.end() ? top_line : it->second;
  }
};

// Decodes a JSON string token (quotes included); only keys with escapes take the slow path.
std::string decode_string_token(std::string_view token) {
  if (token.find('\\') == std::string_view::npos) {
    return std::string(token.substr(1, token.size() >= 2 ? token.size() - 2 : 0));
  }
  try {
    const json j = json::parse(token);
    if (j.is_string()) return j.get<std::string>();
  } catch (const json::exception&) {
  }
  return std::string(token);
}

// Whether a number token is too big for a double. from_chars says out of range for too small
// as well, which nlohmann accepts (as 0 or a denormal), so look at the decimal magnitude.
bool overflows(std::string_view token) {
  double v = 0;
  if (std::from_chars(token.data(), token.data() + token.size(), v).ec !=
      std::errc::result_out_of_range) {
    return false;
  }
  size_t i = token[0] == '-' ? 1 : 0;
  bool point = false;
  bool nonzero = false;
  long int_digits = 0;         // significant digits before the point
  long zeros_after_point = 0;  // zeros between the point and the first significant digit
  for (; i < token.size() && token[i] != 'e' && token[i] != 'E'; ++i) {
    const char c = token[i];
    if (c == '.') {
      point = true;
    } else if (!point) {
      if (nonzero || c != '0') {
        nonzero = true;
        ++int_digits;
      }
    } else if (!nonzero) {
      if (c == '0') {
        ++zeros_after_point;
      } else {
        nonzero = true;
      }
    }
  }
  if (!nonzero) return false;
  long exponent = 0;
  if (i + 1 < token.size()) {
    const bool negative = token[i + 1] == '-';
    const size_t digits = i + 1 + ((token[i + 1] == '+' || negative) ? 1 : 0);
    const auto result =
        std::from_chars(token.data() + digits, token.data() + token.size(), exponent);
    if (result.ec == std::errc::result_out_of_range) exponent = 1L << 40;
    if (negative) exponent = -exponent;
  }
  const long magnitude = int_digits > 0 ? int_digits - 1 : -(zeros_after_point + 1);
  return magnitude + exponent >= 0;
}

// A tokenizer that tracks strings, escapes and nesting: enough to place every element of
// the top-level "nodes" and "arcs" arrays and their members on a line. It tolerates any
// input (it only runs past text nlohmann has parsed, or up to its error).
JsonLayout scan_json(std::string_view text) {
  struct Frame {
    bool object = false;
    bool expect_key = false;
    int index = 0;
    std::string key;
  };
  JsonLayout layout;
  std::vector<Frame> stack;
  int line = 1;
  bool seen_top = false;

  auto element_list = [&](const std::string& key) -> std::vector<ElementLines>* {
    if (key == "nodes") return &layout.nodes;
    if (key == "arcs") return &layout.arcs;
    return nullptr;
  };
  auto in_top_array = [&]() { return stack.size() >= 2 && stack[0].object && !stack[1].object; };
  auto on_value = [&](int at_line) {
    if (stack.empty() && !seen_top) {
      layout.top_line = at_line;
      seen_top = true;
    }
    if (stack.size() == 2 && in_top_array()) {
      if (auto* list = element_list(stack[0].key);
          list && list->size() == static_cast<size_t>(stack[1].index)) {
        list->push_back(ElementLines{at_line, {}});
      }
    }
  };
  auto on_key = [&](std::string key, int at_line) {
    if (stack.size() == 1) {
      layout.top_keys[key] = at_line;
      if (auto* list = element_list(key)) list->clear();  // a repeated key: the last one wins
    } else if (stack.size() == 3 && in_top_array() && stack[2].object) {
      auto* list = element_list(stack[0].key);
      if (list && static_cast<size_t>(stack[1].index) < list->size()) {
        (*list)[stack[1].index].fields.emplace_back(key, at_line);
      }
    }
    stack.back().key = std::move(key);
    stack.back().expect_key = false;
  };
  auto path = [&]() {
    std::string p;
    for (const Frame& f : stack) {
      if (f.object) {
        if (!p.empty()) p += '.';
        p += f.key;
      } else {
        p += "[" + std::to_string(f.index) + "]";
      }
    }
    return p;
  };

  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (is_space(c) || c == ':') {
      ++i;
    } else if (c == '"') {
      const int start_line = line;
      size_t j = i + 1;
      while (j < text.size() && text[j] != '"') {
        if (text[j] == '\n') ++line;
        j += text[j] == '\\' ? 2 : 1;
      }
      j = std::min(j + 1, text.size());
      const std::string_view token = text.substr(i, j - i);
      if (!stack.empty() && stack.back().object && stack.back().expect_key) {
        on_key(decode_string_token(token), start_line);
      } else {
        on_value(start_line);
      }
      i = j;
    } else if (c == '{' || c == '[') {
      on_value(line);
      stack.push_back(Frame{c == '{', c == '{', 0, {}});
      ++i;
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
      ++i;
    } else if (c == ',') {
      if (!stack.empty()) {
        if (stack.back().object) {
          stack.back().expect_key = true;
        } else {
          ++stack.back().index;
        }
      }
      ++i;
    } else {
      on_value(line);
      size_t j = i;
      while (j < text.size() && !is_space(text[j]) &&
             std::string_view(",]}:\"{[").find(text[j]) == std::string_view::npos) {
        ++j;
      }
      const std::string_view token = text.substr(i, j - i);
      if (!layout.found_overflow && (c == '-' || (c >= '0' && c <= '9')) && overflows(token)) {
        layout.found_overflow = true;
        layout.overflow_line = line;
        layout.overflow_path = path();
        layout.overflow_token = std::string(token);
      }
      i = j;
    }
  }
  return layout;
}

std::string got(const json& v) {
  std::string s = v.dump();
  constexpr size_t kMax = 40;
  if (s.size() > kMax) s = s.substr(0, kMax) + "...";
  return "(got " + s + ")";
}

class JsonReader {
 public:
  JsonReader(std::string_view text, const std::string& name) : text_(text), name_(name) {}
  Status Read(Network* out);

 private:
  Status Fail(int line, const std::string& what) const {
    return Status::Error(where(name_, line) + what);
  }
  static int Line(const std::vector<ElementLines>& list, size_t i, std::string_view field,
                  int fallback) {
    return i < list.size() ? list[i].field_line(field) : fallback;
  }
  Status Parse(json* doc) const;
  Status ReadNodes(const json& nodes);
  Status ReadArcs(const json& arcs);
  Status Endpoint(const json& arc, size_t i, const char* field, int* out) const;

  std::string_view text_;
  const std::string& name_;
  JsonLayout layout_;
  std::vector<Node> nodes_;
  std::unordered_map<std::string, int> node_index_;
  std::vector<Arc> arcs_;
};

Status JsonReader::Parse(json* doc) const {
  if (const int line = limits::json_too_deep_line(text_); line > 0) {
    return Fail(line, "JSON nesting deeper than " + std::to_string(limits::kMaxJsonDepth) +
                          " (limit " + std::to_string(limits::kMaxJsonDepth) + ")");
  }
  try {
    *doc = json::parse(text_.begin(), text_.end());
    return Status::Ok();
  } catch (const json::parse_error& e) {
    // e.byte is 1-based: the character that broke the parse.
    const size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] parse error at line 3, column 5: ":
    // our own prefix says where.
    if (const size_t colon = what.find(": "); colon != std::string::npos) {
      what = what.substr(colon + 2);
    }
    return Fail(error_line(text_, offset), "JSON syntax error: " + what);
  } catch (const json::out_of_range&) {
    // A number too big for a double (e.g. 1e999): name where it is.
    const JsonLayout layout = scan_json(text_);
    const std::string field = layout.overflow_path.empty() ? "" : layout.overflow_path + ": ";
    return Fail(layout.overflow_line, field + "number " + quote_value(layout.overflow_token) +
                                          " overflows a double (must be a finite number)");
  } catch (const json::exception& e) {
    return Fail(1, std::string("JSON error: ") + e.what());
  }
}

Status JsonReader::Read(Network* out) {
  json doc;
  if (Status s = Parse(&doc); !s.ok()) return s;
  layout_ = scan_json(text_);
  if (!doc.is_object()) {
    return Fail(layout_.top_line,
                std::string("top level must be an object (got ") + doc.type_name() + ")");
  }
  if (const auto it = doc.find("format"); it != doc.end()) {
    if (!it->is_string() || it->get<std::string>() != "loopscope-network") {
      return Fail(layout_.top_key_line("format"),
                  "format: expected \"loopscope-network\" " + got(*it));
    }
  }
  if (const auto it = doc.find("version"); it != doc.end()) {
    if (!it->is_number_integer() || it->get<int64_t>() != 1) {
      return Fail(layout_.top_key_line("version"),
                  "version: unsupported version " + got(*it) + ", this build reads version 1");
    }
  }
  std::string network_name = stem(name_);
  if (const auto it = doc.find("name"); it != doc.end()) {
    if (!it->is_string()) {
      return Fail(layout_.top_key_line("name"), "name: must be a string " + got(*it));
    }
    network_name = it->get<std::string>();
  }
  const auto nodes = doc.find("nodes");
  if (nodes == doc.end()) {
    return Fail(layout_.top_line, "nodes: missing (an array of {\"id\",\"x\",\"y\"} is needed)");
  }
  if (Status s = ReadNodes(*nodes); !s.ok()) return s;
  const auto arcs = doc.find("arcs");
  if (arcs == doc.end()) {
    return Fail(layout_.top_line,
                "arcs: missing (an array of {\"from\",\"to\",\"travel_s\"} is needed)");
  }
  if (Status s = ReadArcs(*arcs); !s.ok()) return s;
  if (Status s = check_network(nodes_, arcs_, name_); !s.ok()) return s;
  *out = Network(std::move(network_name), std::move(nodes_), std::move(arcs_));
  return Status::Ok();
}

Status JsonReader::ReadNodes(const json& nodes) {
  const int key_line = layout_.top_key_line("nodes");
  if (!nodes.is_array()) return Fail(key_line, "nodes: must be an array " + got(nodes));
  if (nodes.empty()) return Fail(key_line, "nodes: empty graph: no nodes");
  if (nodes.size() > static_cast<size_t>(limits::kMaxNodes)) {
    return Fail(key_line, "nodes: " + std::to_string(nodes.size()) + " nodes (limit " +
                              std::to_string(limits::kMaxNodes) + ")");
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    const json& v = nodes[i];
    const std::string what = "nodes[" + std::to_string(i) + "]";
    auto line = [&](std::string_view field) { return Line(layout_.nodes, i, field, key_line); };
    if (!v.is_object()) return Fail(line(""), what + ": must be an object " + got(v));
    Node node;
    const auto id = v.find("id");
    if (id == v.end()) return Fail(line(""), what + ".id: missing");
    // OSM ids are often written as numbers; they are ids all the same.
    if (id->is_string()) {
      node.id = id->get<std::string>();
    } else if (id->is_number_integer()) {
      node.id = id->dump();
    }
    if (node.id.empty()) {
      return Fail(line("id"), what + ".id: must be a non-empty string " + got(*id));
    }
    for (auto [field, coordinate] : {std::pair{"x", &node.x}, std::pair{"y", &node.y}}) {
      const auto c = v.find(field);
      if (c == v.end()) return Fail(line(""), what + "." + field + ": missing");
      if (!c->is_number()) {
        return Fail(line(field), what + "." + field + ": must be a number " + got(*c));
      }
      *coordinate = c->get<double>();
      if (std::fabs(*coordinate) > limits::kMaxCoordinate) {
        return Fail(line(field), what + "." + field + ": " + c->dump() + " is too large (limit " +
                                     limit_text(limits::kMaxCoordinate) + ")");
      }
    }
    const auto [it, inserted] = node_index_.emplace(node.id, static_cast<int>(i));
    if (!inserted) {
      return Fail(
          line("id"),
          what + ".id: duplicate node id " + quote_value(node.id) + " (also nodes[" +
              std::to_string(it->second) + "], line " +
              std::to_string(Line(layout_.nodes, static_cast<size_t>(it->second), "id", key_line)) +
              ")");
    }
    nodes_.push_back(std::move(node));
  }
  return Status::Ok();
}

Status JsonReader::Endpoint(const json& arc, size_t i, const char* field, int* out) const {
  const std::string what = "arcs[" + std::to_string(i) + "]." + field;
  const int key_line = layout_.top_key_line("arcs");
  const auto v = arc.find(field);
  if (v == arc.end()) return Fail(Line(layout_.arcs, i, "", key_line), what + ": missing");
  const int line = Line(layout_.arcs, i, field, key_line);
  const int64_t n = static_cast<int64_t>(nodes_.size());
  if (v->is_number_unsigned()) {
    const uint64_t index = v->get<uint64_t>();
    if (index >= static_cast<uint64_t>(n)) {
      return Fail(line, what + ": node index " + v->dump() + " out of range (" + std::to_string(n) +
                            " nodes)");
    }
    *out = static_cast<int>(index);
  } else if (v->is_number_integer()) {  // negative
    return Fail(line, what + ": node index " + v->dump() + " out of range (" + std::to_string(n) +
                          " nodes)");
  } else if (v->is_string()) {
    const auto it = node_index_.find(v->get<std::string>());
    if (it == node_index_.end()) {
      return Fail(line, what + ": " + quote_value(v->get<std::string>()) + " is not a node id");
    }
    *out = it->second;
  } else {
    return Fail(line, what + ": must be a node index or a node id string " + got(*v));
  }
  return Status::Ok();
}

Status JsonReader::ReadArcs(const json& arcs) {
  const int key_line = layout_.top_key_line("arcs");
  if (!arcs.is_array()) return Fail(key_line, "arcs: must be an array " + got(arcs));
  if (static_cast<int64_t>(arcs.size()) > limits::kMaxArcs) {
    return Fail(key_line, "arcs: " + std::to_string(arcs.size()) + " arcs (limit " +
                              std::to_string(limits::kMaxArcs) + ")");
  }
  for (size_t i = 0; i < arcs.size(); ++i) {
    const json& a = arcs[i];
    const std::string what = "arcs[" + std::to_string(i) + "]";
    auto line = [&](std::string_view field) { return Line(layout_.arcs, i, field, key_line); };
    if (!a.is_object()) return Fail(line(""), what + ": must be an object " + got(a));
    Arc arc;
    if (Status s = Endpoint(a, i, "from", &arc.from); !s.ok()) return s;
    if (Status s = Endpoint(a, i, "to", &arc.to); !s.ok()) return s;
    const auto travel = a.find("travel_s");
    if (travel == a.end()) {
      return Fail(line(""), what + ".travel_s: missing (must be a number > 0)");
    }
    if (!travel->is_number() || !std::isfinite(travel->get<double>()) ||
        !(travel->get<double>() > 0)) {
      return Fail(line("travel_s"), what + ".travel_s: must be a number > 0 " + got(*travel));
    }
    arc.travel_s = travel->get<double>();
    if (arc.travel_s > limits::kMaxSeconds) {
      return Fail(line("travel_s"), what + ".travel_s: " + travel->dump() +
                                        " is too large (limit " + limit_text(limits::kMaxSeconds) +
                                        ")");
    }
    bool two_way = false;
    if (const auto t = a.find("two_way"); t != a.end()) {
      if (!t->is_boolean()) {
        return Fail(line("two_way"), what + ".two_way: must be true or false " + got(*t));
      }
      two_way = t->get<bool>();
    }
    arcs_.push_back(arc);
    if (two_way) arcs_.push_back(Arc{arc.to, arc.from, arc.travel_s});
  }
  return Status::Ok();
}

std::string network_json_text(const Network& g) {
  // One node or arc a line: diffs stay readable and error lines point somewhere useful.
  const json j = network_to_json(g);
  std::string out =
      "{\"format\":\"loopscope-network\",\"version\":1,\"name\":" + j.at("name").dump() +
      ",\n\"nodes\":[";
  const char* sep = "\n";
  for (const json& v : j.at("nodes")) {
    out += sep + v.dump();
    sep = ",\n";
  }
  out += "\n],\n\"arcs\":[";
  sep = "\n";
  for (const json& a : j.at("arcs")) {
    out += sep + a.dump();
    sep = ",\n";
  }
  out += "\n]}\n";
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Public API

Status parse_graphml(std::string_view text, const std::string& name, Network* out,
                     const NetworkLoadOptions& options) {
  return GraphmlReader(strip_bom(text), name, options).Read(out);
}

Status parse_network_json(std::string_view text, const std::string& name, Network* out) {
  return JsonReader(strip_bom(text), name).Read(out);
}

Status load_graphml(const std::string& path, Network* out, const NetworkLoadOptions& options) {
  std::string text;
  if (Status s = read_network_file(path, &text); !s.ok()) return s;
  return parse_graphml(text, path, out, options);
}

Status load_network_json(const std::string& path, Network* out) {
  std::string text;
  if (Status s = read_network_file(path, &text); !s.ok()) return s;
  return parse_network_json(text, path, out);
}

Status load_network(const std::string& path, Network* out, const NetworkLoadOptions& options) {
  std::string text;
  if (Status s = read_network_file(path, &text); !s.ok()) return s;
  const std::string_view body = strip_bom(text);
  const size_t start = first_non_space(body);
  if (start < body.size() && body[start] == '<') return parse_graphml(body, path, out, options);
  if (start < body.size() && body[start] == '{') return parse_network_json(body, path, out);
  return Status::Error(where(path, line_at(body, start)) +
                       "unknown network format: expected GraphML (starting with '<') or JSON "
                       "(starting with '{')" +
                       (start == body.size() ? ", the file is empty" : ""));
}

Status save_graphml(const Network& g, const std::string& path) {
  if (Status s = check_for_save(g, path); !s.ok()) return s;
  if (!xml_safe(g.name())) {
    return Status::Error("cannot write '" + path + "': network name has control characters");
  }
  for (const Node& v : g.nodes()) {
    if (!xml_safe(v.id)) {
      return Status::Error("cannot write '" + path + "': node id " + quote_value(v.id) +
                           " has control characters, which GraphML cannot hold");
    }
  }
  return write_file_atomically(path, graphml_text(g));
}

Status save_network_json(const Network& g, const std::string& path) {
  if (Status s = check_for_save(g, path); !s.ok()) return s;
  std::string text;
  try {
    text = network_json_text(g);
  } catch (const json::exception& e) {  // e.g. an id that is not valid UTF-8
    return Status::Error("cannot write '" + path + "': " + e.what());
  }
  return write_file_atomically(path, text);
}

json network_to_json(const Network& g) {
  json nodes = json::array();
  for (const Node& v : g.nodes()) nodes.push_back({{"id", v.id}, {"x", v.x}, {"y", v.y}});
  json arcs = json::array();
  for (const Arc& a : g.arcs()) {
    arcs.push_back({{"from", a.from}, {"to", a.to}, {"travel_s", a.travel_s}});
  }
  return {{"name", g.name()}, {"nodes", std::move(nodes)}, {"arcs", std::move(arcs)}};
}

}  // namespace loopscope
