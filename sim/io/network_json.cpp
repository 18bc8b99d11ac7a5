#include "sim/io/network_json.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/base/json_text.h"
#include "sim/io/network_json_direct.h"
#include "sim/io/network_text.h"

namespace loopscope {
namespace {

using network_text::error_line;
using network_text::is_space;
using network_text::is_utf8;
using network_text::limit_text;
using network_text::quote_value;
using network_text::where;
using nlohmann::json;

constexpr char kFormat[] = "loopscope-network";
constexpr int kVersion = 1;

// ---------------------------------------------------------------------------------------
// Where things are in a file's text, since nlohmann's DOM keeps no positions.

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
class LayoutScanner {
 public:
  explicit LayoutScanner(std::string_view text) : text_(text) {}

  JsonLayout Scan() {
    size_t i = 0;
    while (i < text_.size()) {
      const char c = text_[i];
      if (c == '\n') {
        ++line_;
        ++i;
      } else if (is_space(c) || c == ':') {
        ++i;
      } else if (c == '"') {
        i = ScanString(i);
      } else if (c == '{' || c == '[') {
        OnValue(line_);
        stack_.push_back(Frame{c == '{', c == '{', 0, {}});
        ++i;
      } else if (c == '}' || c == ']') {
        if (!stack_.empty()) stack_.pop_back();
        ++i;
      } else if (c == ',') {
        OnComma();
        ++i;
      } else {
        i = ScanScalar(i);
      }
    }
    return std::move(layout_);
  }

 private:
  struct Frame {
    bool object = false;
    bool expect_key = false;
    int index = 0;
    std::string key;
  };

  std::vector<ElementLines>* ElementList(const std::string& key) {
    if (key == "nodes") return &layout_.nodes;
    if (key == "arcs") return &layout_.arcs;
    return nullptr;
  }
  bool InTopArray() const { return stack_.size() >= 2 && stack_[0].object && !stack_[1].object; }

  void OnValue(int at_line) {
    if (stack_.empty() && !seen_top_) {
      layout_.top_line = at_line;
      seen_top_ = true;
    }
    if (stack_.size() == 2 && InTopArray()) {
      if (auto* list = ElementList(stack_[0].key);
          list && list->size() == static_cast<size_t>(stack_[1].index)) {
        list->push_back(ElementLines{at_line, {}});
      }
    }
  }

  void OnKey(std::string key, int at_line) {
    if (stack_.size() == 1) {
      layout_.top_keys[key] = at_line;
      if (auto* list = ElementList(key)) list->clear();  // a repeated key: the last one wins
    } else if (stack_.size() == 3 && InTopArray() && stack_[2].object) {
      auto* list = ElementList(stack_[0].key);
      if (list && static_cast<size_t>(stack_[1].index) < list->size()) {
        (*list)[stack_[1].index].fields.emplace_back(key, at_line);
      }
    }
    stack_.back().key = std::move(key);
    stack_.back().expect_key = false;
  }

  void OnComma() {
    if (stack_.empty()) return;
    if (stack_.back().object) {
      stack_.back().expect_key = true;
    } else {
      ++stack_.back().index;
    }
  }

  // "nodes[3].x": where the scanner is, for the overflow message.
  std::string Path() const {
    std::string p;
    for (const Frame& f : stack_) {
      if (f.object) {
        if (!p.empty()) p += '.';
        p += f.key;
      } else {
        p += "[" + std::to_string(f.index) + "]";
      }
    }
    return p;
  }

  // A string token from its opening quote; returns the index after it.
  size_t ScanString(size_t i) {
    const int start_line = line_;
    size_t j = i + 1;
    while (j < text_.size() && text_[j] != '"') {
      if (text_[j] == '\n') ++line_;
      j += text_[j] == '\\' ? 2 : 1;
    }
    j = std::min(j + 1, text_.size());
    const std::string_view token = text_.substr(i, j - i);
    if (!stack_.empty() && stack_.back().object && stack_.back().expect_key) {
      OnKey(decode_string_token(token), start_line);
    } else {
      OnValue(start_line);
    }
    return j;
  }

  // A number or literal; returns the index after it.
  size_t ScanScalar(size_t i) {
    OnValue(line_);
    size_t j = i;
    while (j < text_.size() && !is_space(text_[j]) &&
           std::string_view(",]}:\"{[").find(text_[j]) == std::string_view::npos) {
      ++j;
    }
    const std::string_view token = text_.substr(i, j - i);
    const char c = text_[i];
    if (!layout_.found_overflow && (c == '-' || (c >= '0' && c <= '9')) && overflows(token)) {
      layout_.found_overflow = true;
      layout_.overflow_line = line_;
      layout_.overflow_path = Path();
      layout_.overflow_token = std::string(token);
    }
    return j;
  }

  std::string_view text_;
  JsonLayout layout_;
  std::vector<Frame> stack_;
  int line_ = 1;
  bool seen_top_ = false;
};

// Parses a network file's text: the nesting limit first, then nlohmann, its errors placed
// on a line.
Status parse_text(std::string_view text, const std::string& name, json* doc) {
  const auto fail = [&](int line, const std::string& what) {
    return Status::Corrupt(where(name, line) + what);
  };
  if (const int line = limits::json_too_deep_line(text); line > 0) {
    return Status::LimitExceeded(where(name, line) + "JSON nesting deeper than " +
                                 std::to_string(limits::kMaxJsonDepth) + " (limit " +
                                 std::to_string(limits::kMaxJsonDepth) + ")");
  }
  try {
    *doc = json::parse(text.begin(), text.end());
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
    return fail(error_line(text, offset), "JSON syntax error: " + what);
  } catch (const json::out_of_range&) {
    // A number too big for a double (e.g. 1e999): name where it is.
    const JsonLayout layout = LayoutScanner(text).Scan();
    const std::string field = layout.overflow_path.empty() ? "" : layout.overflow_path + ": ";
    return fail(layout.overflow_line, field + "number " + quote_value(layout.overflow_token) +
                                          " overflows a double (must be a finite number)");
  } catch (const json::exception& e) {
    return fail(1, std::string("JSON error: ") + e.what());
  }
}

// ---------------------------------------------------------------------------------------
// The reader, on a parsed value: a whole file or a member of another document.

std::string got(const json& v) {
  std::string s = json_text(v);
  constexpr size_t kMax = 40;
  if (s.size() > kMax) s = s.substr(0, kMax) + "...";
  return "(got " + s + ")";
}

enum class List { kNodes, kArcs };

class NetworkJsonReader {
 public:
  // A file: messages "name:line: field: ..." with lines from `layout`.
  NetworkJsonReader(const std::string& file, const JsonLayout& layout)
      : file_(&file), layout_(&layout), default_name_(network_text::stem(file)) {}
  // A member at `path` of a document: messages "path.field: ...".
  NetworkJsonReader(std::string path, std::string default_name)
      : path_(std::move(path)), default_name_(std::move(default_name)) {}

  Status Read(const json& doc, Network* out);

 private:
  // The field's full path: "nodes[3].x", or "header.network.nodes[3].x" in a member.
  std::string Field(std::string_view field) const {
    if (path_.empty()) return std::string(field);
    return field.empty() ? path_ : path_ + "." + std::string(field);
  }
  std::string Where(int line) const { return file_ ? where(*file_, line) : std::string(); }
  Status Fail(int line, std::string_view field, const std::string& what) const {
    return Status::Corrupt(Where(line) + Field(field) + ": " + what);
  }
  Status OverLimit(int line, std::string_view field, const std::string& what) const {
    return Status::LimitExceeded(Where(line) + Field(field) + ": " + what);
  }
  // The line of a list element's member (or of the element, for an absent member or "").
  int Line(List list, size_t i, std::string_view field) const {
    if (!layout_) return 0;
    const std::vector<ElementLines>& lines = list == List::kNodes ? layout_->nodes : layout_->arcs;
    const int fallback = TopLine(list == List::kNodes ? "nodes" : "arcs");
    return i < lines.size() ? lines[i].field_line(field) : fallback;
  }
  int TopLine(std::string_view key = {}) const {
    if (!layout_) return 0;
    return key.empty() ? layout_->top_line : layout_->top_key_line(key);
  }

  Status ReadHead(const json& doc, std::string* name) const;
  Status ReadNodes(const json& nodes);
  Status ReadNode(const json& v, size_t i, Node* node) const;
  Status ReadArcs(const json& arcs);
  Status ReadArc(const json& a, size_t i);
  Status Endpoint(const json& arc, size_t i, const char* field, int* out) const;
  // The optional members (docs/trace.md): an arc's "length_m" and "via", the network's
  // "no_through" and "projection".
  Status ReadArcExtras(const json& a, size_t i, bool two_way);
  Status ReadNetworkExtras(const json& doc);

  const std::string* file_ = nullptr;
  const JsonLayout* layout_ = nullptr;
  std::string path_;
  std::string default_name_;
  std::vector<Node> nodes_;
  std::unordered_map<std::string, int> node_index_;
  std::vector<Arc> arcs_;
  NetworkExtras extras_;
  std::vector<double> lengths_;               // one per arc; NaN where none was given
  std::vector<std::vector<ShapePoint>> via_;  // one per arc
  bool any_length_ = false, any_via_ = false;
};

Status NetworkJsonReader::Read(const json& doc, Network* out) {
  if (!doc.is_object()) {
    const std::string what = std::string("must be an object (got ") + doc.type_name() + ")";
    if (path_.empty()) return Status::Corrupt(Where(TopLine()) + "top level " + what);
    return Status::Corrupt(path_ + ": " + what);
  }
  std::string network_name = default_name_;
  if (Status s = ReadHead(doc, &network_name); !s.ok()) return s;
  const auto nodes = doc.find("nodes");
  if (nodes == doc.end()) {
    return Fail(TopLine(), "nodes", "missing (an array of {\"id\",\"x\",\"y\"} is needed)");
  }
  if (Status s = ReadNodes(*nodes); !s.ok()) return s;
  const auto arcs = doc.find("arcs");
  if (arcs == doc.end()) {
    return Fail(TopLine(), "arcs",
                "missing (an array of {\"from\",\"to\",\"travel_s\"} is needed)");
  }
  if (Status s = ReadArcs(*arcs); !s.ok()) return s;
  if (Status s = ReadNetworkExtras(doc); !s.ok()) return s;
  // What is left for check_network (nothing the checks above let through) it names itself.
  if (Status s = check_network(nodes_, arcs_, file_ ? *file_ : path_); !s.ok()) return s;
  if (Status s = check_network_extras(extras_, nodes_.size(), arcs_.size(), file_ ? *file_ : path_);
      !s.ok())
    return s;
  *out = Network(std::move(network_name), std::move(nodes_), std::move(arcs_), std::move(extras_));
  return Status::Ok();
}

// "format", "version" and "name", each optional.
Status NetworkJsonReader::ReadHead(const json& doc, std::string* name) const {
  if (const auto it = doc.find("format"); it != doc.end()) {
    if (!it->is_string() || it->get<std::string>() != kFormat) {
      return Fail(TopLine("format"), "format",
                  std::string("expected \"") + kFormat + "\" " + got(*it));
    }
  }
  if (const auto it = doc.find("version"); it != doc.end()) {
    if (!it->is_number_integer() || it->get<int64_t>() != kVersion) {
      return Fail(TopLine("version"), "version",
                  "unsupported version " + got(*it) + ", this build reads version " +
                      std::to_string(kVersion));
    }
  }
  if (const auto it = doc.find("name"); it != doc.end()) {
    if (!it->is_string()) return Fail(TopLine("name"), "name", "must be a string " + got(*it));
    *name = it->get<std::string>();
  }
  return Status::Ok();
}

Status NetworkJsonReader::ReadNodes(const json& nodes) {
  const int key_line = TopLine("nodes");
  if (!nodes.is_array()) return Fail(key_line, "nodes", "must be an array " + got(nodes));
  if (nodes.empty()) return Fail(key_line, "nodes", "empty graph: no nodes");
  if (nodes.size() > static_cast<size_t>(limits::kMaxNodes)) {
    return OverLimit(
        key_line, "nodes",
        std::to_string(nodes.size()) + " nodes (limit " + std::to_string(limits::kMaxNodes) + ")");
  }
  nodes_.reserve(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    Node node;
    if (Status s = ReadNode(nodes[i], i, &node); !s.ok()) return s;
    const auto [it, inserted] = node_index_.emplace(node.id, static_cast<int>(i));
    if (!inserted) {
      const size_t first = static_cast<size_t>(it->second);
      const std::string line =
          layout_ ? ", line " + std::to_string(Line(List::kNodes, first, "id")) : "";
      return Fail(Line(List::kNodes, i, "id"), "nodes[" + std::to_string(i) + "].id",
                  "duplicate node id " + quote_value(node.id) + " (also " +
                      Field("nodes[" + std::to_string(first) + "]") + line + ")");
    }
    nodes_.push_back(std::move(node));
  }
  return Status::Ok();
}

Status NetworkJsonReader::ReadNode(const json& v, size_t i, Node* node) const {
  const std::string what = "nodes[" + std::to_string(i) + "]";
  auto line = [&](std::string_view field) { return Line(List::kNodes, i, field); };
  if (!v.is_object()) return Fail(line(""), what, "must be an object " + got(v));
  const auto id = v.find("id");
  if (id == v.end()) return Fail(line(""), what + ".id", "missing");
  // OSM ids are often written as numbers; they are ids all the same.
  if (id->is_string()) {
    node->id = id->get<std::string>();
  } else if (id->is_number_integer()) {
    node->id = json_text(*id);
  }
  if (node->id.empty()) {
    return Fail(line("id"), what + ".id", "must be a non-empty string " + got(*id));
  }
  for (auto [field, coordinate] : {std::pair{"x", &node->x}, std::pair{"y", &node->y}}) {
    const std::string name = what + "." + field;
    const auto c = v.find(field);
    if (c == v.end()) return Fail(line(""), name, "missing");
    if (!c->is_number()) return Fail(line(field), name, "must be a number " + got(*c));
    *coordinate = c->get<double>();
    if (std::fabs(*coordinate) > limits::kMaxCoordinate) {
      return OverLimit(
          line(field), name,
          json_text(*c) + " is too large (limit " + limit_text(limits::kMaxCoordinate) + ")");
    }
  }
  return Status::Ok();
}

Status NetworkJsonReader::Endpoint(const json& arc, size_t i, const char* field, int* out) const {
  const std::string what = "arcs[" + std::to_string(i) + "]." + field;
  const auto v = arc.find(field);
  if (v == arc.end()) return Fail(Line(List::kArcs, i, ""), what, "missing");
  const int line = Line(List::kArcs, i, field);
  const int64_t n = static_cast<int64_t>(nodes_.size());
  const auto out_of_range = [&] {
    return Fail(line, what,
                "node index " + json_text(*v) + " out of range (" + std::to_string(n) + " nodes)");
  };
  if (v->is_number_unsigned()) {
    const uint64_t index = v->get<uint64_t>();
    if (index >= static_cast<uint64_t>(n)) return out_of_range();
    *out = static_cast<int>(index);
  } else if (v->is_number_integer()) {  // negative
    return out_of_range();
  } else if (v->is_string()) {
    const auto it = node_index_.find(v->get<std::string>());
    if (it == node_index_.end()) {
      return Fail(line, what, quote_value(v->get<std::string>()) + " is not a node id");
    }
    *out = it->second;
  } else {
    return Fail(line, what, "must be a node index or a node id string " + got(*v));
  }
  return Status::Ok();
}

Status NetworkJsonReader::ReadArcs(const json& arcs) {
  const int key_line = TopLine("arcs");
  if (!arcs.is_array()) return Fail(key_line, "arcs", "must be an array " + got(arcs));
  if (static_cast<int64_t>(arcs.size()) > limits::kMaxArcs) {
    return OverLimit(
        key_line, "arcs",
        std::to_string(arcs.size()) + " arcs (limit " + std::to_string(limits::kMaxArcs) + ")");
  }
  arcs_.reserve(arcs.size());
  for (size_t i = 0; i < arcs.size(); ++i) {
    if (Status s = ReadArc(arcs[i], i); !s.ok()) return s;
  }
  return Status::Ok();
}

Status NetworkJsonReader::ReadArc(const json& a, size_t i) {
  const std::string what = "arcs[" + std::to_string(i) + "]";
  auto line = [&](std::string_view field) { return Line(List::kArcs, i, field); };
  if (!a.is_object()) return Fail(line(""), what, "must be an object " + got(a));
  Arc arc;
  if (Status s = Endpoint(a, i, "from", &arc.from); !s.ok()) return s;
  if (Status s = Endpoint(a, i, "to", &arc.to); !s.ok()) return s;
  const auto travel = a.find("travel_s");
  if (travel == a.end())
    return Fail(line(""), what + ".travel_s", "missing (must be a number > 0)");
  if (!travel->is_number() || !std::isfinite(travel->get<double>()) ||
      !(travel->get<double>() > 0)) {
    return Fail(line("travel_s"), what + ".travel_s", "must be a number > 0 " + got(*travel));
  }
  arc.travel_s = travel->get<double>();
  if (arc.travel_s > limits::kMaxSeconds) {
    return OverLimit(
        line("travel_s"), what + ".travel_s",
        json_text(*travel) + " is too large (limit " + limit_text(limits::kMaxSeconds) + ")");
  }
  bool two_way = false;
  if (const auto t = a.find("two_way"); t != a.end()) {
    if (!t->is_boolean()) {
      return Fail(line("two_way"), what + ".two_way", "must be true or false " + got(*t));
    }
    two_way = t->get<bool>();
  }
  arcs_.push_back(arc);
  if (two_way) arcs_.push_back(Arc{arc.to, arc.from, arc.travel_s});
  return ReadArcExtras(a, i, two_way);
}

Status NetworkJsonReader::ReadArcExtras(const json& a, size_t i, bool two_way) {
  const std::string what = "arcs[" + std::to_string(i) + "]";
  auto line = [&](std::string_view field) { return Line(List::kArcs, i, field); };
  double length = std::nan("");
  if (const auto l = a.find("length_m"); l != a.end()) {
    if (!l->is_number() || !std::isfinite(l->get<double>()) || l->get<double>() < 0 ||
        l->get<double>() > limits::kMaxCoordinate) {
      return Fail(line("length_m"), what + ".length_m", "must be a number >= 0 " + got(*l));
    }
    length = l->get<double>();
    any_length_ = true;
  }
  std::vector<ShapePoint> via;
  if (const auto v = a.find("via"); v != a.end()) {
    const auto bad = [&] {
      return Fail(line("via"), what + ".via", "must be an array of [x, y] points " + got(*v));
    };
    if (!v->is_array()) return bad();
    for (const json& p : *v) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) return bad();
      const double x = p[0].get<double>(), y = p[1].get<double>();
      if (std::fabs(x) > limits::kMaxCoordinate || std::fabs(y) > limits::kMaxCoordinate) {
        return OverLimit(line("via"), what + ".via",
                         "a point is too large (limit " + limit_text(limits::kMaxCoordinate) + ")");
      }
      via.push_back({x, y});
    }
    any_via_ = any_via_ || !via.empty();
  }
  lengths_.push_back(length);
  if (two_way) {
    lengths_.push_back(length);
    via_.push_back(via);
    std::reverse(via.begin(), via.end());
  }
  via_.push_back(std::move(via));  // the reverse arc's shape, reversed, right after it
  return Status::Ok();
}

Status NetworkJsonReader::ReadNetworkExtras(const json& doc) {
  if (any_via_) extras_.arc_via = std::move(via_);
  if (any_length_) {
    for (size_t a = 0; a < lengths_.size(); ++a) {
      if (std::isnan(lengths_[a])) {
        return Fail(TopLine("arcs"), "arcs",
                    "length_m: every arc needs one when any has one (arc " + std::to_string(a) +
                        " has none)");
      }
    }
    extras_.arc_length_m = std::move(lengths_);
  }
  if (const auto nt = doc.find("no_through"); nt != doc.end()) {
    if (!nt->is_array())
      return Fail(TopLine("no_through"), "no_through", "must be an array " + got(*nt));
    extras_.no_through.assign(nodes_.size(), 0);
    for (size_t k = 0; k < nt->size(); ++k) {
      const json& v = (*nt)[k];
      if (!v.is_number_unsigned() || v.get<uint64_t>() >= nodes_.size()) {
        return Fail(TopLine("no_through"), "no_through[" + std::to_string(k) + "]",
                    "must be a node index (" + std::to_string(nodes_.size()) + " nodes) " + got(v));
      }
      extras_.no_through[v.get<size_t>()] = 1;
    }
  }
  if (const auto p = doc.find("projection"); p != doc.end()) {
    const auto from = p->is_object() ? p->find("from") : p->end();
    const auto to = p->is_object() ? p->find("to") : p->end();
    if (!p->is_object() || from == p->end() || to == p->end() || !from->is_string() ||
        !to->is_string()) {
      return Fail(TopLine("projection"), "projection",
                  "must be {\"from\": crs, \"to\": crs} " + got(*p));
    }
    extras_.projection = {from->get<std::string>(), to->get<std::string>()};
  }
  return Status::Ok();
}

// ---------------------------------------------------------------------------------------
// The writer

Status check_utf8(const Network& g, const std::string& path) {
  if (!is_utf8(g.name())) {
    return Status::InvalidArgument("cannot write " + path + ": network name is not UTF-8");
  }
  for (const Node& v : g.nodes()) {
    if (!is_utf8(v.id)) {
      return Status::InvalidArgument("cannot write " + path + ": node id " + quote_value(v.id) +
                                     " is not UTF-8, which JSON cannot hold");
    }
  }
  return Status::Ok();
}

std::string network_json_text(const Network& g) {
  const nlohmann::ordered_json j = network_to_json(g);
  std::string out = std::string("{\"format\":\"") + kFormat +
                    "\",\"version\":" + std::to_string(kVersion) +
                    ",\"name\":" + json_text(j.at("name")) + ",\n\"nodes\":[";
  const char* sep = "\n";
  for (const auto& v : j.at("nodes")) {
    out += sep + json_text(v);
    sep = ",\n";
  }
  out += "\n],\n\"arcs\":[";
  sep = "\n";
  for (const auto& a : j.at("arcs")) {
    out += sep + json_text(a);
    sep = ",\n";
  }
  out += "\n]";
  for (const char* key : {"no_through", "projection"}) {
    if (j.contains(key)) out += std::string(",\n\"") + key + "\":" + json_text(j.at(key));
  }
  out += "}\n";
  return out;
}

}  // namespace

Status parse_network_json(std::string_view text, const std::string& name, Network* out) {
  text = network_text::strip_bom(text);
  if (read_network_json_direct(text, network_text::stem(name), out)) return Status::Ok();
  return parse_network_json_general(text, name, out);
}

Status parse_network_json_general(std::string_view text, const std::string& name, Network* out) {
  text = network_text::strip_bom(text);
  json doc;
  if (Status s = parse_text(text, name, &doc); !s.ok()) return s;
  const JsonLayout layout = LayoutScanner(text).Scan();
  return NetworkJsonReader(name, layout).Read(doc, out);
}

Status read_network_json(const json& value, const std::string& path,
                         const std::string& default_name, Network* out) {
  return NetworkJsonReader(path, default_name).Read(value, out);
}

Status load_network_json(const std::string& path, Network* out) {
  std::string text;
  if (Status s = network_text::read_network_file(path, &text); !s.ok()) return s;
  return parse_network_json(text, path, out);
}

Status save_network_json(const Network& g, const std::string& path) {
  if (Status s = network_text::check_for_save(g, path); !s.ok()) return s;
  if (Status s = check_utf8(g, path); !s.ok()) return s;
  return write_file(path, network_json_text(g));
}

nlohmann::ordered_json network_to_json(const Network& g) {
  using ojson = nlohmann::ordered_json;
  ojson nodes = ojson::array();
  for (const Node& v : g.nodes()) nodes.push_back({{"id", v.id}, {"x", v.x}, {"y", v.y}});
  ojson arcs = ojson::array();
  const bool lengths = !g.extras().arc_length_m.empty();
  for (int i = 0; i < g.arc_count(); ++i) {
    const Arc& a = g.arcs()[static_cast<size_t>(i)];
    ojson arc = {{"from", a.from}, {"to", a.to}, {"travel_s", a.travel_s}};
    if (lengths) arc["length_m"] = g.extras().arc_length_m[static_cast<size_t>(i)];
    const std::span<const ShapePoint> via = g.arc_via(i);
    if (!via.empty()) {
      ojson points = ojson::array();
      for (const ShapePoint& p : via) points.push_back(ojson::array({p.x, p.y}));
      arc["via"] = std::move(points);
    }
    arcs.push_back(std::move(arc));
  }
  ojson out = {{"name", g.name()}, {"nodes", std::move(nodes)}, {"arcs", std::move(arcs)}};
  // Written only when there is something to say, so a network without them reads as before.
  if (g.has_no_through()) {
    ojson list = ojson::array();
    for (int v = 0; v < g.node_count(); ++v) {
      if (g.no_through(v)) list.push_back(v);
    }
    out["no_through"] = std::move(list);
  }
  if (!g.projection().empty()) {
    out["projection"] = {{"from", g.projection().from}, {"to", g.projection().to}};
  }
  return out;
}

}  // namespace loopscope
