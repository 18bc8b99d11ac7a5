#pragma once
// Which OpenStreetMap ways are roads for cars, which way they may be driven, and how fast:
// the tag rules of `loopscope network import` (sim/io/osm_import.h, docs/model.md "Network").
//
// Filters (the way's tags; a "matches" is OSMnx's unanchored regular expression, so
// "service" also matches "services"):
//  - drive (the default), OSMnx 1.2.3's "drive" network type: highway present; area not
//    "yes"; access not matching "private"; highway matching none of abandoned, bridleway,
//    bus_guideway, construction, corridor, cycleway, elevator, escalator, footway, path,
//    pedestrian, planned, platform, proposed, raceway, service, steps, track; motor_vehicle
//    and motorcar not matching "no"; service not matching alley, driveway, emergency_access,
//    parking, parking_aisle, private.
//  - drive_service: the same with service roads allowed (OSMnx's "drive_service").
//  - drive_private: every road a car can use, private ones, driveways and tracks included
//    (loopscope's own: no access, service or track rule).
//  - every_way: every way of the file, as OSMnx's graph_from_xml reads one (for comparing
//    with it; buildings and all).
//
// One way: oneway = yes, true, 1 (forward), -1, reverse (backward); junction = roundabout;
// highway = motorway unless oneway = no. The every_way filter follows OSMnx 1.2.3 exactly instead
// (oneway in yes, true, 1, -1, reverse, T, F; backward for -1, reverse, T; roundabouts; no
// motorway rule).
//
// Speed: maxspeed in km/h ("50", "50 km/h"), mph ("30 mph"), "none" (130), a national
// default ("DE:urban" and the like, table in osm_roads.cpp), several values ("50;30") their
// mean; anything else, or no maxspeed, the highway type's default (kDefaultSpeeds).

#include <optional>
#include <string>
#include <string_view>

#include "sim/base/status.h"

namespace loopscope {

enum class OsmWayFilter { kDrive, kDriveService, kDrivePrivate, kEveryWay };
const char* osm_way_filter_name(OsmWayFilter filter);
Status parse_osm_way_filter(const std::string& name, OsmWayFilter* out);

// A way's tags, looked up by key (nullptr when absent).
class OsmTags {
 public:
  virtual ~OsmTags() = default;
  virtual const char* get(const char* key) const = 0;
};

bool is_road(const OsmTags& tags, OsmWayFilter filter);

enum class OsmDirection { kBoth, kForward, kBackward };
OsmDirection way_direction(const OsmTags& tags, OsmWayFilter filter);

// km/h of a maxspeed value; nothing when it says no number loopscope knows.
std::optional<double> parse_maxspeed(std::string_view value);
// The default speed of a highway type, km/h (40 for a type not in the table).
double default_speed_kph(std::string_view highway);
// The way's speed: its maxspeed if it parses, else its highway type's default.
double way_speed_kph(const OsmTags& tags);

}  // namespace loopscope
