#include "sim/io/network_json_direct.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sim/base/input_limits.h"
#include "sim/io/network_text.h"

namespace loopscope {
namespace {

constexpr std::string_view kFormat = "loopscope-network";

// JSON tokens, read the way nlohmann reads them (RFC 8259, strictly). Every reader returns
// false on anything it does not take; the caller then gives up on the whole text.
class Cursor {
 public:
  explicit Cursor(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}

  void Space() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
  }
  bool At(char c) {
    Space();
    return p_ < end_ && *p_ == c;
  }
  bool Take(char c) {
    if (!At(c)) return false;
    ++p_;
    return true;
  }
  bool AtEnd() {
    Space();
    return p_ == end_;
  }

  // A string without escapes or control characters, valid UTF-8 (as nlohmann requires).
  bool String(std::string_view* out) {
    if (!Take('"')) return false;
    const char* start = p_;
    bool ascii = true;
    while (p_ < end_ && *p_ != '"') {
      const unsigned char c = static_cast<unsigned char>(*p_);
      if (c < 0x20 || c == '\\') return false;
      ascii = ascii && c < 0x80;
      ++p_;
    }
    if (p_ == end_) return false;
    *out = std::string_view(start, static_cast<size_t>(p_ - start));
    ++p_;
    return ascii || network_text::is_utf8(*out);
  }

  // A number token by JSON's grammar: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
  bool NumberToken(std::string_view* token, bool* integer) {
    Space();
    const char* start = p_;
    if (p_ < end_ && *p_ == '-') ++p_;
    if (p_ == end_ || !Digit(*p_)) return false;
    if (*p_ == '0') {
      ++p_;
    } else {
      while (p_ < end_ && Digit(*p_)) ++p_;
    }
    *integer = true;
    if (p_ < end_ && *p_ == '.') {
      ++p_;
      if (p_ == end_ || !Digit(*p_)) return false;
      while (p_ < end_ && Digit(*p_)) ++p_;
      *integer = false;
    }
    if (p_ < end_ && (*p_ == 'e' || *p_ == 'E')) {
      ++p_;
      if (p_ < end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (p_ == end_ || !Digit(*p_)) return false;
      while (p_ < end_ && Digit(*p_)) ++p_;
      *integer = false;
    }
    *token = std::string_view(start, static_cast<size_t>(p_ - start));
    return true;
  }

  // Any number as the double nlohmann's get<double>() gives: an integer token converted
  // from its exact value, a float correctly rounded; overflow and underflow are left to the
  // general reader.
  bool Number(double* out) {
    std::string_view token;
    bool integer = false;
    if (!NumberToken(&token, &integer)) return false;
    if (integer) {
      if (token.size() > 18) return false;  // within int64 whatever the sign
      int64_t v = 0;
      if (std::from_chars(token.data(), token.data() + token.size(), v).ec != std::errc()) {
        return false;
      }
      *out = static_cast<double>(v);
      return true;
    }
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), *out);
    return ec == std::errc() && ptr == token.data() + token.size();
  }

  // A non-negative integer token (nlohmann's unsigned number) below `bound`.
  bool Index(int64_t bound, int* out) {
    std::string_view token;
    bool integer = false;
    if (!NumberToken(&token, &integer) || !integer || token[0] == '-' || token.size() > 18) {
      return false;
    }
    int64_t v = 0;
    std::from_chars(token.data(), token.data() + token.size(), v);
    if (v >= bound) return false;
    *out = static_cast<int>(v);
    return true;
  }

  bool Bool(bool* out) {
    Space();
    const std::string_view rest(p_, static_cast<size_t>(end_ - p_));
    if (rest.starts_with("true")) {
      *out = true;
      p_ += 4;
    } else if (rest.starts_with("false")) {
      *out = false;
      p_ += 5;
    } else {
      return false;
    }
    return p_ == end_ || !Letter(*p_);
  }

  // "key": of an object's member.
  bool Key(std::string_view* key) { return String(key) && Take(':'); }

 private:
  static bool Digit(char c) { return c >= '0' && c <= '9'; }
  static bool Letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

  const char* p_;
  const char* end_;
};

// Calls `member(key)` for each member of an object; `member` refuses a key it does not take
// (or takes twice) by returning false.
template <typename Member>
bool Members(Cursor& in, Member&& member) {
  if (!in.Take('{')) return false;
  if (in.Take('}')) return true;
  do {
    std::string_view key;
    if (!in.Key(&key) || !member(key)) return false;
  } while (in.Take(','));
  return in.Take('}');
}

// Calls `element()` for each element of an array.
template <typename Element>
bool Elements(Cursor& in, Element&& element) {
  if (!in.Take('[')) return false;
  if (in.Take(']')) return true;
  do {
    if (!element()) return false;
  } while (in.Take(','));
  return in.Take(']');
}

// Marks `bit` in `seen`; false when it was there already (a repeated member).
bool First(unsigned* seen, unsigned bit) {
  if (*seen & bit) return false;
  *seen |= bit;
  return true;
}

class DirectReader {
 public:
  explicit DirectReader(std::string_view text) : in_(text) {}

  bool Read(std::string name, Network* out);

 private:
  bool Top(std::string_view key);
  bool ReadNode();
  bool ReadArc();
  bool Endpoint(int* out);
  bool ReadVia(std::vector<ShapePoint>* via);
  bool ReadNoThrough();
  bool ReadProjection();
  bool Finish();

  Cursor in_;
  unsigned seen_ = 0;
  std::string name_;
  bool has_name_ = false;
  std::vector<Node> nodes_;
  std::vector<Arc> arcs_;
  std::vector<double> lengths_;  // one per arc; NaN where none was given
  std::vector<std::vector<ShapePoint>> via_;
  bool any_length_ = false, any_via_ = false;
  std::unordered_map<std::string_view, int> index_of_id_;  // made at the first id endpoint
  NetworkExtras extras_;
};

bool DirectReader::Read(std::string name, Network* out) {
  if (!Members(in_, [&](std::string_view key) { return Top(key); }) || !in_.AtEnd()) return false;
  if (!(seen_ & 8) || !(seen_ & 16) || !Finish()) return false;
  if (!check_network(nodes_, arcs_).ok()) return false;
  if (!check_network_extras(extras_, nodes_.size(), arcs_.size()).ok()) return false;
  *out = Network(has_name_ ? std::move(name_) : std::move(name), std::move(nodes_),
                 std::move(arcs_), std::move(extras_));
  return true;
}

bool DirectReader::Top(std::string_view key) {
  std::string_view text;
  if (key == "format") return First(&seen_, 1) && in_.String(&text) && text == kFormat;
  if (key == "version") {
    int version = 0;
    return First(&seen_, 2) && in_.Index(2, &version) && version == 1;
  }
  if (key == "name") {
    if (!First(&seen_, 4) || !in_.String(&text)) return false;
    name_ = std::string(text);
    has_name_ = true;
    return true;
  }
  if (key == "nodes") {
    return First(&seen_, 8) && Elements(in_, [&] { return ReadNode(); }) && !nodes_.empty();
  }
  if (key == "arcs") {  // after the nodes, which it may name
    return (seen_ & 8) && First(&seen_, 16) && Elements(in_, [&] { return ReadArc(); });
  }
  if (key == "no_through") return (seen_ & 8) && First(&seen_, 32) && ReadNoThrough();
  if (key == "projection") return First(&seen_, 64) && ReadProjection();
  return false;
}

bool DirectReader::ReadNode() {
  if (nodes_.size() >= static_cast<size_t>(limits::kMaxNodes)) return false;
  Node node;
  unsigned seen = 0;
  const bool ok = Members(in_, [&](std::string_view key) {
    std::string_view id;
    if (key == "id") {
      if (!First(&seen, 1) || !in_.String(&id) || id.empty()) return false;
      node.id = std::string(id);
      return true;
    }
    if (key == "x") return First(&seen, 2) && in_.Number(&node.x);
    if (key == "y") return First(&seen, 4) && in_.Number(&node.y);
    return false;
  });
  if (!ok || seen != 7) return false;
  if (std::fabs(node.x) > limits::kMaxCoordinate || std::fabs(node.y) > limits::kMaxCoordinate) {
    return false;
  }
  nodes_.push_back(std::move(node));
  return true;
}

bool DirectReader::Endpoint(int* out) {
  if (!in_.At('"')) return in_.Index(static_cast<int64_t>(nodes_.size()), out);
  std::string_view id;
  if (!in_.String(&id)) return false;
  if (index_of_id_.empty()) {
    index_of_id_.reserve(nodes_.size());
    for (size_t i = 0; i < nodes_.size(); ++i) {
      index_of_id_.emplace(nodes_[i].id, static_cast<int>(i));
    }
  }
  const auto it = index_of_id_.find(id);
  if (it == index_of_id_.end()) return false;
  *out = it->second;
  return true;
}

bool DirectReader::ReadArc() {
  if (static_cast<int64_t>(arcs_.size()) >= limits::kMaxArcs) return false;
  Arc arc;
  bool two_way = false;
  double length = std::nan("");
  std::vector<ShapePoint> via;
  unsigned seen = 0;
  const bool ok = Members(in_, [&](std::string_view key) {
    if (key == "from") return First(&seen, 1) && Endpoint(&arc.from);
    if (key == "to") return First(&seen, 2) && Endpoint(&arc.to);
    if (key == "travel_s") return First(&seen, 4) && in_.Number(&arc.travel_s);
    if (key == "two_way") return First(&seen, 8) && in_.Bool(&two_way);
    if (key == "length_m") return First(&seen, 16) && in_.Number(&length);
    if (key == "via") return First(&seen, 32) && ReadVia(&via);
    return false;
  });
  if (!ok || (seen & 7) != 7) return false;
  if (!std::isfinite(arc.travel_s) || !(arc.travel_s > 0) || arc.travel_s > limits::kMaxSeconds) {
    return false;
  }
  if (seen & 16) {
    if (!std::isfinite(length) || length < 0 || length > limits::kMaxCoordinate) return false;
    any_length_ = true;
  }
  any_via_ = any_via_ || !via.empty();
  arcs_.push_back(arc);
  lengths_.push_back(length);
  if (two_way) {  // the reverse arc right after, its shape reversed
    arcs_.push_back(Arc{arc.to, arc.from, arc.travel_s});
    lengths_.push_back(length);
    via_.push_back(via);
    std::reverse(via.begin(), via.end());
  }
  via_.push_back(std::move(via));
  return true;
}

bool DirectReader::ReadVia(std::vector<ShapePoint>* via) {
  return Elements(in_, [&] {
    ShapePoint p;
    if (!in_.Take('[') || !in_.Number(&p.x) || !in_.Take(',') || !in_.Number(&p.y) ||
        !in_.Take(']')) {
      return false;
    }
    if (std::fabs(p.x) > limits::kMaxCoordinate || std::fabs(p.y) > limits::kMaxCoordinate) {
      return false;
    }
    via->push_back(p);
    return true;
  });
}

bool DirectReader::ReadNoThrough() {
  extras_.no_through.assign(nodes_.size(), 0);
  return Elements(in_, [&] {
    int v = 0;
    if (!in_.Index(static_cast<int64_t>(nodes_.size()), &v)) return false;
    extras_.no_through[static_cast<size_t>(v)] = 1;
    return true;
  });
}

bool DirectReader::ReadProjection() {
  std::string_view from, to;
  unsigned seen = 0;
  const bool ok = Members(in_, [&](std::string_view key) {
    if (key == "from") return First(&seen, 1) && in_.String(&from);
    if (key == "to") return First(&seen, 2) && in_.String(&to);
    return false;
  });
  if (!ok || seen != 3) return false;
  extras_.projection = {std::string(from), std::string(to)};
  return true;
}

// The arcs' optional lists, as the general reader keeps them.
bool DirectReader::Finish() {
  if (any_via_) extras_.arc_via = std::move(via_);
  if (any_length_) {
    for (double length : lengths_) {
      if (std::isnan(length)) return false;
    }
    extras_.arc_length_m = std::move(lengths_);
  }
  return true;
}

}  // namespace

bool read_network_json_direct(std::string_view text, const std::string& default_name,
                              Network* out) {
  return DirectReader(text).Read(default_name, out);
}

}  // namespace loopscope
