#include "sim/io/osm_roads.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <vector>

namespace loopscope {

namespace {

// Whether `value` contains any of `words` (OSMnx's filters are unanchored regexes of
// alternatives, which is this).
bool matches_any(const char* value, std::initializer_list<std::string_view> words) {
  if (value == nullptr) return false;
  const std::string_view v(value);
  for (std::string_view w : words) {
    if (v.find(w) != std::string_view::npos) return true;
  }
  return false;
}

bool is_any(const char* value, std::initializer_list<std::string_view> words) {
  if (value == nullptr) return false;
  for (std::string_view w : words) {
    if (w == value) return true;
  }
  return false;
}

struct HighwaySpeed {
  std::string_view highway;
  double kph;
};

// Typical free-flow speeds of each road class where no maxspeed is tagged (km/h): urban
// limits for the small roads, rural ones for the large, links a little slower.
constexpr std::array<HighwaySpeed, 18> kDefaultSpeeds = {{
    {"motorway", 110},
    {"motorway_link", 60},
    {"trunk", 90},
    {"trunk_link", 50},
    {"primary", 65},
    {"primary_link", 45},
    {"secondary", 55},
    {"secondary_link", 40},
    {"tertiary", 45},
    {"tertiary_link", 35},
    {"unclassified", 40},
    {"residential", 30},
    {"living_street", 10},
    {"service", 20},
    {"road", 40},
    {"track", 15},
    {"busway", 40},
    {"escape", 20},
}};
constexpr double kUnknownHighwaySpeed = 40.0;

struct NationalSpeed {
  std::string_view suffix;  // after "XX:"
  double kph;
};
// maxspeed=XX:zone values (wiki.openstreetmap.org "Default speed limits"): the common ones;
// a country whose value differs is in kCountrySpeeds.
constexpr std::array<NationalSpeed, 7> kZoneSpeeds = {{
    {"urban", 50},
    {"rural", 90},
    {"motorway", 120},
    {"trunk", 100},
    {"living_street", 10},
    {"walk", 7},
    {"zone30", 30},
}};
struct CountrySpeed {
  std::string_view value;
  double kph;
};
constexpr std::array<CountrySpeed, 9> kCountrySpeeds = {{
    {"DE:rural", 100},
    {"DE:motorway", 130},
    {"AT:rural", 100},
    {"AT:motorway", 130},
    {"FR:rural", 80},
    {"FR:motorway", 130},
    {"GB:nsl_single", 96.56},
    {"GB:nsl_dual", 112.65},
    {"GB:motorway", 112.65},
}};

std::optional<double> single_maxspeed(std::string_view v) {
  while (!v.empty() && v.front() == ' ') v.remove_prefix(1);
  while (!v.empty() && v.back() == ' ') v.remove_suffix(1);
  if (v.empty()) return std::nullopt;
  if (v == "none") return 130.0;
  for (const CountrySpeed& c : kCountrySpeeds) {
    if (v == c.value) return c.kph;
  }
  if (const size_t colon = v.find(':'); colon != std::string_view::npos) {
    const std::string_view zone = v.substr(colon + 1);
    for (const NationalSpeed& z : kZoneSpeeds) {
      if (zone == z.suffix) return z.kph;
    }
    return std::nullopt;
  }
  double number = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), number);
  if (ec != std::errc() || !std::isfinite(number) || !(number > 0)) return std::nullopt;
  std::string_view unit(end, static_cast<size_t>(v.data() + v.size() - end));
  while (!unit.empty() && unit.front() == ' ') unit.remove_prefix(1);
  if (unit.empty() || unit == "km/h" || unit == "kmh" || unit == "kph") return number;
  if (unit == "mph") return number * 1.609344;
  return std::nullopt;  // knots and the like
}

}  // namespace

const char* osm_way_filter_name(OsmWayFilter filter) {
  switch (filter) {
    case OsmWayFilter::kDrive:
      return "drive";
    case OsmWayFilter::kDriveService:
      return "drive_service";
    case OsmWayFilter::kDrivePrivate:
      return "drive_private";
    case OsmWayFilter::kEveryWay:
      return "every_way";
  }
  return "?";
}

Status parse_osm_way_filter(const std::string& name, OsmWayFilter* out) {
  for (OsmWayFilter f : {OsmWayFilter::kDrive, OsmWayFilter::kDriveService,
                         OsmWayFilter::kDrivePrivate, OsmWayFilter::kEveryWay}) {
    if (name == osm_way_filter_name(f)) {
      *out = f;
      return Status::Ok();
    }
  }
  return Status::InvalidArgument("way filter: '" + name +
                                 "' is not one of drive, drive_service, drive_private, every_way");
}

bool is_road(const OsmTags& tags, OsmWayFilter filter) {
  if (filter == OsmWayFilter::kEveryWay) return true;
  const char* highway = tags.get("highway");
  if (highway == nullptr) return false;
  if (matches_any(tags.get("area"), {"yes"})) return false;
  const bool private_too = filter == OsmWayFilter::kDrivePrivate;
  if (!private_too && matches_any(tags.get("access"), {"private"})) return false;
  if (matches_any(highway, {"abandoned", "bridleway", "bus_guideway", "construction", "corridor",
                            "cycleway", "elevator", "escalator", "footway", "path", "pedestrian",
                            "planned", "platform", "proposed", "raceway", "steps"})) {
    return false;
  }
  if (!private_too && matches_any(highway, {"track"})) return false;
  if (filter == OsmWayFilter::kDrive && matches_any(highway, {"service"})) return false;
  if (matches_any(tags.get("motor_vehicle"), {"no"}) || matches_any(tags.get("motorcar"), {"no"})) {
    return false;
  }
  if (private_too) return true;
  const std::initializer_list<std::string_view> no_service =
      filter == OsmWayFilter::kDrive
          ? std::initializer_list<std::string_view>{"alley",   "driveway",      "emergency_access",
                                                    "parking", "parking_aisle", "private"}
          : std::initializer_list<std::string_view>{"emergency_access", "parking", "parking_aisle",
                                                    "private"};
  return !matches_any(tags.get("service"), no_service);
}

OsmDirection way_direction(const OsmTags& tags, OsmWayFilter filter) {
  const char* oneway = tags.get("oneway");
  if (filter == OsmWayFilter::kEveryWay) {  // OSMnx 1.2.3's _is_path_one_way, exactly
    if (is_any(oneway, {"yes", "true", "1", "-1", "reverse", "T", "F"})) {
      return is_any(oneway, {"-1", "reverse", "T"}) ? OsmDirection::kBackward
                                                    : OsmDirection::kForward;
    }
    return is_any(tags.get("junction"), {"roundabout"}) ? OsmDirection::kForward
                                                        : OsmDirection::kBoth;
  }
  if (is_any(oneway, {"yes", "true", "1"})) return OsmDirection::kForward;
  if (is_any(oneway, {"-1", "reverse"})) return OsmDirection::kBackward;
  if (is_any(oneway, {"no", "false", "0"})) return OsmDirection::kBoth;
  if (is_any(tags.get("junction"), {"roundabout", "circular"})) return OsmDirection::kForward;
  if (is_any(tags.get("highway"), {"motorway"})) return OsmDirection::kForward;
  return OsmDirection::kBoth;
}

std::optional<double> parse_maxspeed(std::string_view value) {
  double sum = 0;
  int count = 0;
  while (true) {
    const size_t semi = value.find(';');
    const std::optional<double> v = single_maxspeed(value.substr(0, semi));
    if (!v) return std::nullopt;
    sum += *v;
    ++count;
    if (semi == std::string_view::npos) break;
    value.remove_prefix(semi + 1);
  }
  return sum / count;
}

double default_speed_kph(std::string_view highway) {
  for (const HighwaySpeed& h : kDefaultSpeeds) {
    if (highway == h.highway) return h.kph;
  }
  return kUnknownHighwaySpeed;
}

double way_speed_kph(const OsmTags& tags) {
  if (const char* maxspeed = tags.get("maxspeed")) {
    if (const std::optional<double> v = parse_maxspeed(maxspeed)) return *v;
  }
  const char* highway = tags.get("highway");
  return default_speed_kph(highway ? highway : "");
}

}  // namespace loopscope
