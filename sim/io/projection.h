#pragma once
// Geographic coordinates to metres (docs/model.md, "Network"). A network file that says its
// coordinates are in a geographic CRS (OSMnx's default: crs = epsg:4326, x = longitude,
// y = latitude, degrees) is projected on load to the UTM zone of its centre, so that the
// rest of the program works in metres: UTM is conformal (shapes and angles kept), its scale
// is within 0.1% of true across a zone, far wider than any city, and its EPSG code (326zz
// north, 327zz south) names it for anyone to reproduce. A projected CRS in metres is kept as
// it is; one in other units (US feet, say) is brought to that UTM zone too.
//
// PROJ (libproj) does the maths. It is opened with dlopen the first time a projection is
// needed, so commands that read networks in metres never load it and its dozens of
// libraries (docs/architecture.md, "Start-up").

#include <string>
#include <vector>

#include "sim/base/status.h"
#include "sim/network.h"

namespace loopscope {

// What project_network did: the crs as given and the one the coordinates are in now (equal
// when they were in metres already).
struct ProjectionResult {
  NetworkProjection projection;
  bool changed = false;
};

// Projects every node's x, y and every shape point from `crs` ("epsg:4326", "EPSG:32632", a
// PROJ string or WKT) to metres. Errors (the caller adds file and line): an unknown crs
// ("crs: unknown coordinate reference system 'foo' (PROJ: ...)", kCorrupt), one that is not
// geographic or projected, a point PROJ cannot project, PROJ missing (kIo).
Status project_network(const std::string& crs, std::vector<Node>* nodes,
                       std::vector<std::vector<ShapePoint>>* via, ProjectionResult* out);

// The UTM zone's EPSG code for a longitude and latitude, in degrees: "EPSG:32632".
std::string utm_crs_for(double lon, double lat);

}  // namespace loopscope
