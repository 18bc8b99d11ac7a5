#include "replay/event_line.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/base/input_limits.h"
#include "sim/base/json_text.h"
#include "sim/io/trace_format.h"

namespace loopscope {

namespace {

namespace key = trace_key;

// The fields docs/trace.md gives event lines. Other keys are allowed and ignored.
enum Key : uint8_t {
  kType,
  kT,
  kVehicle,
  kNode,
  kFrom,
  kTo,
  kArriveS,
  kSender,
  kAt,
  kReason,
  kExcluded,
  kRoute,
  kPenalized,
  kKeyCount,
  kOtherKey = kKeyCount,
};

constexpr std::string_view kKeyNames[kKeyCount] = {
    key::kType,     key::kT,       key::kVehicle,  key::kNode, key::kFrom,
    key::kTo,       key::kArriveS, key::kSender,   key::kAt,   key::kReason,
    key::kExcluded, key::kRoute,   key::kPenalized};

Key key_of(std::string_view k) {
  for (int i = 0; i < kKeyCount; ++i) {
    if (k == kKeyNames[i]) return static_cast<Key>(i);
  }
  return kOtherKey;
}

enum class Kind : uint8_t { kAbsent, kNumber, kString, kNull, kBool, kIntArray, kOther };

struct Value {
  Kind kind = Kind::kAbsent;
  bool integral = false;      // a number written without fraction or exponent
  bool int_overflow = false;  // ... too large for 64 bits
  long long integer = 0;
  double number = 0.0;
  std::string_view text;  // the token as written (strings: their content)
  int bad_element = -1;   // arrays: the first element that is no integer (fallback only)
};

// Made afresh for every line, so kept cheap: the fallback's strings are only allocated
// when it runs.
struct Fields {
  Value v[kKeyCount];
  std::vector<int> scratch;              // integer arrays under other keys
  std::unique_ptr<std::string[]> owned;  // fallback: storage behind each Value's text
};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The hand-written scanner for flat objects: string, number, true/false/null and integer
// array values. Returns false on anything else, and the caller asks nlohmann instead.
class FastScanner {
 public:
  FastScanner(std::string_view text, EventLineBuffers* buffers, Fields* fields)
      : p_(text.data()), end_(text.data() + text.size()), buffers_(buffers), fields_(fields) {}

  bool scan() {
    ws();
    if (p_ == end_ || *p_ != '{') return false;
    ++p_;
    ws();
    if (p_ < end_ && *p_ == '}') {
      ++p_;
      return at_end();
    }
    for (;;) {
      std::string_view key;
      if (p_ == end_ || *p_ != '"' || !string(&key)) return false;
      ws();
      if (p_ == end_ || *p_ != ':') return false;
      ++p_;
      ws();
      const Key k = key_of(key);
      if (!value(k)) return false;
      ws();
      if (p_ == end_) return false;
      if (*p_ == ',') {
        ++p_;
        ws();
        continue;
      }
      if (*p_ != '}') return false;
      ++p_;
      return at_end();
    }
  }

 private:
  void ws() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n')) ++p_;
  }
  bool at_end() {
    ws();
    return p_ == end_;
  }
  bool string(std::string_view* out) {
    const char* start = ++p_;
    while (p_ < end_) {
      const char c = *p_;
      if (c == '"') {
        *out = std::string_view(start, static_cast<size_t>(p_ - start));
        ++p_;
        return true;
      }
      if (c == '\\' || static_cast<unsigned char>(c) < 0x20) return false;
      ++p_;
    }
    return false;
  }
  bool literal(std::string_view word) {
    if (static_cast<size_t>(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word) {
      return false;
    }
    p_ += word.size();
    return true;
  }
  // JSON's number grammar, exactly (nlohmann refuses what it refuses).
  bool number(Value* v) {
    const char* start = p_;
    if (p_ < end_ && *p_ == '-') ++p_;
    if (p_ == end_) return false;
    if (*p_ == '0') {
      ++p_;
    } else if (is_digit(*p_)) {
      while (p_ < end_ && is_digit(*p_)) ++p_;
    } else {
      return false;
    }
    bool integral = true;
    if (p_ < end_ && *p_ == '.') {
      integral = false;
      ++p_;
      if (p_ == end_ || !is_digit(*p_)) return false;
      while (p_ < end_ && is_digit(*p_)) ++p_;
    }
    if (p_ < end_ && (*p_ == 'e' || *p_ == 'E')) {
      integral = false;
      ++p_;
      if (p_ < end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (p_ == end_ || !is_digit(*p_)) return false;
      while (p_ < end_ && is_digit(*p_)) ++p_;
    }
    v->kind = Kind::kNumber;
    v->integral = integral;
    v->int_overflow = false;
    v->text = std::string_view(start, static_cast<size_t>(p_ - start));
    if (integral) {
      // Indices and counts: a digit loop is quicker than from_chars and exact up to 18
      // digits; longer ones take from_chars, which also reports overflow.
      const char* d = start + (*start == '-');
      if (p_ - d <= 18) {
        long long x = 0;
        for (; d < p_; ++d) x = x * 10 + (*d - '0');
        v->integer = *start == '-' ? -x : x;
        v->number = static_cast<double>(v->integer);
        return true;
      }
      auto r = std::from_chars(start, p_, v->integer);
      if (r.ec == std::errc()) {
        v->number = static_cast<double>(v->integer);
        return true;
      }
      v->int_overflow = true;
    }
    auto r = std::from_chars(start, p_, v->number);
    return r.ec == std::errc();  // out of double range: let nlohmann decide
  }
  bool int_array(std::vector<int>* out) {
    out->clear();
    ++p_;
    ws();
    if (p_ < end_ && *p_ == ']') {
      ++p_;
      return true;
    }
    for (;;) {
      Value e;
      if (!number(&e) || !e.integral || e.int_overflow ||
          e.integer < std::numeric_limits<int>::min() ||
          e.integer > std::numeric_limits<int>::max()) {
        return false;
      }
      out->push_back(static_cast<int>(e.integer));
      ws();
      if (p_ == end_) return false;
      if (*p_ == ',') {
        ++p_;
        ws();
        continue;
      }
      if (*p_ != ']') return false;
      ++p_;
      return true;
    }
  }
  bool value(Key k) {
    Value scratch_value;
    Value& v = k == kOtherKey ? scratch_value : fields_->v[k];
    if (p_ == end_) return false;
    switch (*p_) {
      case '"':
        v.kind = Kind::kString;
        return string(&v.text);
      case 'n':
        v.kind = Kind::kNull;
        v.text = "null";
        return literal("null");
      case 't':
        v.kind = Kind::kBool;
        v.text = "true";
        return literal("true");
      case 'f':
        v.kind = Kind::kBool;
        v.text = "false";
        return literal("false");
      case '[': {
        v.kind = Kind::kIntArray;
        v.bad_element = -1;
        std::vector<int>* target = k == kRoute       ? &buffers_->route
                                   : k == kExcluded  ? &buffers_->excluded
                                   : k == kPenalized ? &buffers_->penalized
                                                     : &fields_->scratch;
        return int_array(target);
      }
      default:
        return number(&v);
    }
  }

  const char* p_;
  const char* end_;
  EventLineBuffers* buffers_;
  Fields* fields_;
};

// The fallback: nlohmann parses the line, and its values are put in the same slots.
Status fallback(std::string_view text, EventLineBuffers* buffers, Fields* fields) {
  using json = nlohmann::json;
  for (Value& v : fields->v) v = Value{};
  fields->owned = std::make_unique<std::string[]>(kKeyCount);
  // json_text() below recurses: refuse a line nested deeper than any event before parsing it.
  if (limits::json_too_deep_line(text) > 0) {
    return Status::LimitExceeded("JSON nesting deeper than " +
                                 std::to_string(limits::kMaxJsonDepth) + " (limit " +
                                 std::to_string(limits::kMaxJsonDepth) + ")");
  }
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    return Status::Corrupt(std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) return Status::Corrupt("an event line must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const Key k = key_of(it.key());
    if (k == kOtherKey) continue;
    const json& x = it.value();
    Value& v = fields->v[k];
    std::string& owned = fields->owned[k];
    owned = json_text(x);
    v.text = owned;
    if (x.is_number()) {
      v.kind = Kind::kNumber;
      v.integral = x.is_number_integer();
      v.number = x.get<double>();
      if (x.is_number_unsigned()) {
        v.int_overflow = x.get<uint64_t>() > uint64_t{std::numeric_limits<long long>::max()};
        v.integer = v.int_overflow ? 0 : static_cast<long long>(x.get<uint64_t>());
      } else if (v.integral) {
        v.integer = x.get<long long>();
      }
    } else if (x.is_string()) {
      v.kind = Kind::kString;
      owned = x.get<std::string>();
      v.text = owned;
    } else if (x.is_null()) {
      v.kind = Kind::kNull;
    } else if (x.is_boolean()) {
      v.kind = Kind::kBool;
    } else if (x.is_array()) {
      v.kind = Kind::kIntArray;
      std::vector<int>* target = k == kRoute       ? &buffers->route
                                 : k == kExcluded  ? &buffers->excluded
                                 : k == kPenalized ? &buffers->penalized
                                                   : &fields->scratch;
      target->clear();
      for (size_t e = 0; e < x.size(); ++e) {
        const json& el = x[e];
        if (!el.is_number_integer() ||
            (el.is_number_unsigned() && el.get<uint64_t>() > 0x7fffffffu) ||
            el.get<long long>() < std::numeric_limits<int>::min() ||
            el.get<long long>() > std::numeric_limits<int>::max()) {
          v.bad_element = static_cast<int>(e);
          owned = json_text(el);
          v.text = owned;
          break;
        }
        target->push_back(el.get<int>());
      }
    } else {
      v.kind = Kind::kOther;
    }
  }
  return Status::Ok();
}

std::string shown(const Value& v) {
  switch (v.kind) {
    case Kind::kString:
      return "\"" + std::string(v.text) + "\"";
    case Kind::kIntArray:
      return "an array";
    case Kind::kOther:
      return v.text.size() > 40 ? std::string(v.text.substr(0, 37)) + "..." : std::string(v.text);
    default:
      return std::string(v.text);
  }
}

// Typed field access with docs/trace.md's names in every message.
class Extractor {
 public:
  Extractor(const char* type, const Fields& f, const EventLineLimits& limits)
      : type_(type), f_(f), limits_(limits) {}

  std::string name(Key k) const { return std::string(type_) + "." + std::string(kKeyNames[k]); }
  bool present(Key k) const { return f_.v[k].kind != Kind::kAbsent; }
  Status error(Key k, const std::string& what) const {
    return Status::Corrupt(name(k) + ": " + what);
  }

  Status integer(Key k, int* out) const {
    const Value& v = f_.v[k];
    if (v.kind == Kind::kAbsent) return error(k, "missing");
    if (v.kind != Kind::kNumber || !v.integral)
      return error(k, "expected an integer, got " + shown(v));
    if (v.int_overflow || v.integer < std::numeric_limits<int>::min() ||
        v.integer > std::numeric_limits<int>::max()) {
      return error(k, std::string(v.text) + " is out of range");
    }
    *out = static_cast<int>(v.integer);
    return Status::Ok();
  }
  Status node(Key k, int* out) const {
    if (Status s = integer(k, out); !s.ok()) return s;
    if (*out < 0 || *out >= limits_.node_count) {
      return error(k, "node " + std::to_string(*out) + " out of range (" +
                          std::to_string(limits_.node_count) + " nodes)");
    }
    return Status::Ok();
  }
  Status vehicle(Key k, int* out) const {
    if (Status s = integer(k, out); !s.ok()) return s;
    if (*out < 0 || *out >= limits_.vehicle_count) {
      return error(k, "vehicle " + std::to_string(*out) + " out of range (" +
                          std::to_string(limits_.vehicle_count) + " vehicles)");
    }
    return Status::Ok();
  }
  Status number(Key k, double* out) const {
    const Value& v = f_.v[k];
    if (v.kind == Kind::kAbsent) return error(k, "missing");
    if (v.kind != Kind::kNumber) return error(k, "expected a number, got " + shown(v));
    if (!std::isfinite(v.number)) return error(k, std::string(v.text) + " is not finite");
    *out = v.number;
    return Status::Ok();
  }
  Status time(Key k, double* out) const {
    if (Status s = number(k, out); !s.ok()) return s;
    if (*out < 0) return error(k, std::string(f_.v[k].text) + " is negative");
    return Status::Ok();
  }
  // A node list; `null_ok`: null is allowed and sets *is_null.
  Status nodes(Key k, const std::vector<int>& list, bool null_ok, bool* is_null) const {
    const Value& v = f_.v[k];
    if (v.kind == Kind::kAbsent) return error(k, "missing");
    if (is_null) *is_null = false;
    if (v.kind == Kind::kNull && null_ok) {
      *is_null = true;
      return Status::Ok();
    }
    if (v.kind != Kind::kIntArray) {
      return error(k, std::string("expected an array of node indices") +
                          (null_ok ? " or null" : "") + ", got " + shown(v));
    }
    if (v.bad_element >= 0) {
      return Status::Corrupt(name(k) + "[" + std::to_string(v.bad_element) +
                             "]: expected a node index (an integer), got " + std::string(v.text));
    }
    for (size_t e = 0; e < list.size(); ++e) {
      if (list[e] < 0 || list[e] >= limits_.node_count) {
        return Status::Corrupt(name(k) + "[" + std::to_string(e) + "]: node " +
                               std::to_string(list[e]) + " out of range (" +
                               std::to_string(limits_.node_count) + " nodes)");
      }
    }
    return Status::Ok();
  }
  // One of `names` (the trace's names of an enum, in its order): *out is its position.
  template <size_t N>
  Status choice(Key k, const std::array<const char*, N>& names, int* out) const {
    const Value& v = f_.v[k];
    if (v.kind == Kind::kAbsent) return error(k, "missing");
    if (v.kind == Kind::kString) {
      for (size_t index = 0; index < N; ++index) {
        if (v.text == names[index]) {
          *out = static_cast<int>(index);
          return Status::Ok();
        }
      }
    }
    std::string allowed;
    for (const char* n : names) allowed += (allowed.empty() ? "" : ", ") + std::string(n);
    return error(k, shown(v) + " is not one of " + allowed);
  }

 private:
  const char* type_;
  const Fields& f_;
  const EventLineLimits& limits_;
};

// The fields each event type has besides type, t and vehicle (docs/trace.md's table).

Status read_movement(const Extractor& x, Event* e) {  // move, backtrack
  Status s;
  if (!(s = x.node(kFrom, &e->from)).ok() || !(s = x.node(kTo, &e->to)).ok() ||
      !(s = x.time(kArriveS, &e->arrive_s)).ok()) {
    return s;
  }
  if (e->arrive_s < e->t) return x.error(kArriveS, "is before t");
  return Status::Ok();
}

Status read_depart(const Extractor& x, EventLineBuffers* buffers, Event* e) {
  Status s;
  if (!(s = x.node(kNode, &e->node)).ok() ||
      !(s = x.nodes(kRoute, buffers->route, false, nullptr)).ok()) {
    return s;
  }
  if (buffers->route.empty()) return x.error(kRoute, "is empty");
  e->route = buffers->route;
  return Status::Ok();
}

Status read_receive(const Extractor& x, Event* e) {
  Status s;
  if (!(s = x.node(kNode, &e->node)).ok()) return s;
  return x.vehicle(kSender, &e->sender);
}

Status read_reroute(const Extractor& x, EventLineBuffers* buffers, Event* e) {
  int reason = 0;
  bool no_route = false;
  Status s;
  if (!(s = x.node(kAt, &e->node)).ok() ||
      !(s = x.choice(kReason, kRerouteReasonNames, &reason)).ok() ||
      !(s = x.nodes(kExcluded, buffers->excluded, false, nullptr)).ok() ||
      !(s = x.nodes(kRoute, buffers->route, true, &no_route)).ok()) {
    return s;
  }
  e->reroute_reason = static_cast<RerouteReason>(reason);
  e->excluded = buffers->excluded;
  buffers->penalized.clear();
  if (x.present(kPenalized)) {  // optional: nodes that cost instead of being excluded
    if (!(s = x.nodes(kPenalized, buffers->penalized, false, nullptr)).ok()) return s;
  }
  e->penalized = buffers->penalized;
  e->route_found = !no_route;
  if (no_route) {
    buffers->route.clear();
  } else if (buffers->route.empty()) {
    return x.error(kRoute, "is empty (null means no route was found)");
  }
  e->route = buffers->route;
  return Status::Ok();
}

Status read_unblocked(const Extractor& x, Event* e) {
  int reason = 0;
  Status s;
  if (!(s = x.node(kNode, &e->node)).ok() ||
      !(s = x.choice(kReason, kUnblockReasonNames, &reason)).ok()) {
    return s;
  }
  e->unblock_reason = static_cast<UnblockReason>(reason);
  return Status::Ok();
}

// forget, lost, reject, relay: the node, and the sender and reason where they have one.
template <typename Reason, size_t N>
Status read_reasoned(const Extractor& x, bool has_sender, const std::array<const char*, N>& names,
                     Reason* reason, Event* e) {
  Status s;
  if (!(s = x.node(kNode, &e->node)).ok()) return s;
  if (has_sender && !(s = x.vehicle(kSender, &e->sender)).ok()) return s;
  int k = 0;
  if (!(s = x.choice(kReason, names, &k)).ok()) return s;
  *reason = static_cast<Reason>(k);
  return Status::Ok();
}

Status read_message_fields(const Extractor& x, Event* e) {
  switch (e->type) {
    case EventType::kForget:
      return read_reasoned(x, false, kForgetReasonNames, &e->forget_reason, e);
    case EventType::kLost:
      return read_reasoned(x, true, kLostReasonNames, &e->lost_reason, e);
    case EventType::kReject:
      return read_reasoned(x, true, kRejectReasonNames, &e->reject_reason, e);
    case EventType::kRelay: {
      Status s;
      if (!(s = x.node(kNode, &e->node)).ok()) return s;
      return x.vehicle(kSender, &e->sender);
    }
    default:
      return x.node(kNode, &e->node);
  }
}

Status read_type_fields(const Extractor& x, EventLineBuffers* buffers, Event* e) {
  switch (e->type) {
    case EventType::kMove:
    case EventType::kBacktrack:
      return read_movement(x, e);
    case EventType::kDepart:
      return read_depart(x, buffers, e);
    case EventType::kReceive:
      return read_receive(x, e);
    case EventType::kReroute:
      return read_reroute(x, buffers, e);
    case EventType::kUnblocked:
      return read_unblocked(x, e);
    case EventType::kArrive:
    case EventType::kBlocked:
    case EventType::kBroadcast:
    case EventType::kFinish:
    case EventType::kObstacleOn:
    case EventType::kObstacleOff:
      return x.node(kNode, &e->node);
    case EventType::kForget:
    case EventType::kLost:
    case EventType::kReject:
    case EventType::kRelay:
    case EventType::kFalseReport:
    case EventType::kRefute:
      return read_message_fields(x, e);
  }
  return Status::Ok();
}

// The line type a "type" that names no event stands for.
LineType other_line_type(std::string_view type) {
  if (type == kSummaryLineType) return LineType::kSummary;
  if (type == kHeaderLineType) return LineType::kHeader;
  return LineType::kUnknownEvent;
}

Status build(const Fields& f, const EventLineLimits& limits, EventLineBuffers* buffers, Event* e,
             LineType* line_type) {
  const Value& type = f.v[kType];
  if (type.kind == Kind::kAbsent) return Status::Corrupt("type: missing");
  if (type.kind != Kind::kString) {
    return Status::Corrupt("type: expected a string, got " + shown(type));
  }
  const std::optional<EventType> event_type = event_type_named(type.text);
  if (!event_type) {
    buffers->type.assign(type.text);
    *line_type = other_line_type(type.text);
    return Status::Ok();
  }
  *line_type = LineType::kEvent;
  const Extractor x(event_type_name(*event_type), f, limits);
  *e = Event{};
  e->type = *event_type;
  if (Status s = x.time(kT, &e->t); !s.ok()) return s;
  const bool has_vehicle = e->type != EventType::kObstacleOn && e->type != EventType::kObstacleOff;
  if (has_vehicle) {
    if (Status s = x.vehicle(kVehicle, &e->vehicle); !s.ok()) return s;
  }
  return read_type_fields(x, buffers, e);
}

}  // namespace

Status parse_event_line(std::string_view text, const EventLineLimits& limits,
                        EventLineBuffers* buffers, Event* out, LineType* line_type) {
  Fields fields;
  FastScanner scanner(text, buffers, &fields);
  if (!scanner.scan()) {
    // The summary (and a stray header) hold nested objects the scanner leaves to
    // nlohmann; their readers parse them anyway, so once "type" says which, stop here.
    const Value& type = fields.v[kType];
    if (type.kind == Kind::kString && other_line_type(type.text) != LineType::kUnknownEvent) {
      buffers->type.assign(type.text);
      *line_type = other_line_type(type.text);
      return Status::Ok();
    }
    if (Status s = fallback(text, buffers, &fields); !s.ok()) return s;
  }
  return build(fields, limits, buffers, out, line_type);
}

}  // namespace loopscope
