#include "sim/io/osm_import.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numeric>
#include <unordered_map>
#include <utility>
#include <vector>

#include <osmium/handler.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/osm/node.hpp>
#include <osmium/osm/way.hpp>
#include <osmium/visitor.hpp>

#include "sim/components.h"
#include "sim/io/network_text.h"
#include "sim/io/projection.h"

namespace loopscope {

namespace {

// ---------------------------------------------------------------------------------------
// Step 1: the file's nodes and road ways.

struct RoadWay {
  int64_t id = 0;
  std::vector<int64_t> nodes;  // in the direction of travel when one-way
  bool one_way = false;
  double speed_kph = 0;
};

struct OsmData {
  std::unordered_map<int64_t, std::pair<double, double>> location;  // id -> lon, lat
  std::vector<RoadWay> ways;
};

class WayTags : public OsmTags {
 public:
  explicit WayTags(const osmium::TagList& tags) : tags_(tags) {}
  const char* get(const char* key) const override { return tags_.get_value_by_key(key); }

 private:
  const osmium::TagList& tags_;
};

class Collector : public osmium::handler::Handler {
 public:
  Collector(OsmWayFilter filter, OsmData* data, OsmImportReport* report)
      : filter_(filter), data_(data), report_(report) {}

  void node(const osmium::Node& n) {
    ++report_->osm_nodes;
    if (n.location().valid()) data_->location[n.id()] = {n.location().lon(), n.location().lat()};
  }

  void way(const osmium::Way& w) {
    ++report_->osm_ways;
    const WayTags tags(w.tags());
    if (!is_road(tags, filter_)) return;
    ++report_->road_ways;
    RoadWay road;
    road.id = w.id();
    for (const osmium::NodeRef& ref : w.nodes()) {
      if (road.nodes.empty() || road.nodes.back() != ref.ref()) road.nodes.push_back(ref.ref());
    }
    const OsmDirection direction = way_direction(tags, filter_);
    road.one_way = direction != OsmDirection::kBoth;
    if (direction == OsmDirection::kBackward) std::reverse(road.nodes.begin(), road.nodes.end());
    road.speed_kph = way_speed_kph(tags);
    data_->ways.push_back(std::move(road));
  }

 private:
  OsmWayFilter filter_;
  OsmData* data_;
  OsmImportReport* report_;
};

Status read_osm(const std::string& path, OsmWayFilter filter, OsmData* data,
                OsmImportReport* report) {
  try {
    osmium::io::Reader reader{path, osmium::osm_entity_bits::node | osmium::osm_entity_bits::way};
    Collector collector(filter, data, report);
    osmium::apply(reader, collector);
    reader.close();
  } catch (const std::system_error& e) {
    return Status::IoError("cannot read " + path + ": " + e.code().message());
  } catch (const std::exception& e) {
    return Status::Corrupt(path + ": not a complete OSM file (" + e.what() + ")");
  }
  return Status::Ok();
}

// ---------------------------------------------------------------------------------------
// Step 2: the directed multigraph of road segments and its component.

struct Segment {
  int u = 0, v = 0;
  double speed_kph = 0;
  int way = 0;  // index into OsmData::ways
};

struct RawGraph {
  std::vector<int64_t> osm_id;  // by node index, ascending
  std::vector<double> x, y;     // lon, lat; metres after step 3
  std::vector<Segment> segments;
};

RawGraph build_raw_graph(const OsmData& data, OsmImportReport* report) {
  RawGraph g;
  for (const RoadWay& w : data.ways) {
    for (int64_t id : w.nodes) {
      if (data.location.count(id)) g.osm_id.push_back(id);
    }
  }
  std::sort(g.osm_id.begin(), g.osm_id.end());
  g.osm_id.erase(std::unique(g.osm_id.begin(), g.osm_id.end()), g.osm_id.end());
  std::unordered_map<int64_t, int> index;
  index.reserve(g.osm_id.size());
  for (size_t i = 0; i < g.osm_id.size(); ++i) {
    index[g.osm_id[i]] = static_cast<int>(i);
    const auto& [lon, lat] = data.location.at(g.osm_id[i]);
    g.x.push_back(lon);
    g.y.push_back(lat);
  }
  for (size_t k = 0; k < data.ways.size(); ++k) {
    const RoadWay& w = data.ways[k];
    int previous = -1;
    for (int64_t id : w.nodes) {
      const auto it = index.find(id);
      if (it == index.end()) {  // not in the file: the way is cut there
        ++report->missing_refs;
        previous = -1;
        continue;
      }
      if (previous >= 0) {
        g.segments.push_back({previous, it->second, w.speed_kph, static_cast<int>(k)});
        if (!w.one_way)
          g.segments.push_back({it->second, previous, w.speed_kph, static_cast<int>(k)});
      }
      previous = it->second;
    }
  }
  return g;
}

// The component kept: a flag per node.
std::vector<char> kept_nodes(const RawGraph& g, OsmComponent component, OsmImportReport* report) {
  const int n = static_cast<int>(g.osm_id.size());
  std::vector<char> keep(static_cast<size_t>(n), 1);
  if (component == OsmComponent::kAll || n == 0) return keep;
  std::vector<Node> nodes(static_cast<size_t>(n));
  std::vector<Arc> arcs;
  for (const Segment& s : g.segments) {
    arcs.push_back({s.u, s.v, 1.0});
    if (component == OsmComponent::kLargestWeak) arcs.push_back({s.v, s.u, 1.0});
  }
  for (int i = 0; i < n; ++i) nodes[static_cast<size_t>(i)].id = std::to_string(i);
  const Components c =
      strongly_connected_components(Network("raw", std::move(nodes), std::move(arcs)));
  report->components = c.count();
  for (int i = 0; i < n; ++i) keep[static_cast<size_t>(i)] = c.of_node[i] == c.largest;
  return keep;
}

// ---------------------------------------------------------------------------------------
// Step 4: OSMnx's simplification.

class Simplifier {
 public:
  Simplifier(const RawGraph& g, const std::vector<char>& keep) : g_(g), keep_(keep) {
    const size_t n = g.osm_id.size();
    out_.resize(n);
    in_.resize(n);
    for (size_t k = 0; k < g.segments.size(); ++k) {
      const Segment& s = g.segments[k];
      if (!keep[s.u] || !keep[s.v]) continue;
      out_[s.u].push_back(static_cast<int>(k));
      in_[s.v].push_back(static_cast<int>(k));
    }
  }

  struct Chain {
    std::vector<int> nodes;  // endpoint, interstitial..., endpoint
    std::vector<int> segments;
  };

  // The kept nodes and the chains between them (each direct segment a chain of two nodes).
  void Run(std::vector<char>* is_kept, std::vector<Chain>* chains);

 private:
  std::vector<int> Successors(int v) const;  // distinct, in segment order
  bool IsEndpoint(int v) const;
  std::vector<int> BuildPath(int endpoint, int successor, const std::vector<char>& endpoints) const;
  int FirstSegment(int u, int v) const;

  const RawGraph& g_;
  const std::vector<char>& keep_;
  std::vector<std::vector<int>> out_, in_;  // segment indices by tail, by head
};

std::vector<int> Simplifier::Successors(int v) const {
  std::vector<int> s;
  for (int k : out_[v]) {
    const int w = g_.segments[k].v;
    if (std::find(s.begin(), s.end(), w) == s.end()) s.push_back(w);
  }
  return s;
}

// OSMnx's _is_endpoint(strict=True).
bool Simplifier::IsEndpoint(int v) const {
  std::vector<int> neighbours = Successors(v);
  for (int k : in_[v]) {
    const int u = g_.segments[k].u;
    if (std::find(neighbours.begin(), neighbours.end(), u) == neighbours.end())
      neighbours.push_back(u);
  }
  if (std::find(neighbours.begin(), neighbours.end(), v) != neighbours.end()) return true;
  if (out_[v].empty() || in_[v].empty()) return true;
  const size_t degree = out_[v].size() + in_[v].size();
  return !(neighbours.size() == 2 && (degree == 2 || degree == 4));
}

int Simplifier::FirstSegment(int u, int v) const {
  for (int k : out_[u]) {
    if (g_.segments[k].v == v) return k;
  }
  return -1;
}

// OSMnx's _build_path: from an endpoint through its successor to the next endpoint.
std::vector<int> Simplifier::BuildPath(int endpoint, int successor,
                                       const std::vector<char>& endpoints) const {
  std::vector<int> path{endpoint, successor};
  const auto in_path = [&](int v) { return std::find(path.begin(), path.end(), v) != path.end(); };
  for (int next : Successors(successor)) {
    if (in_path(next)) continue;
    path.push_back(next);
    while (!endpoints[next]) {
      std::vector<int> candidates;
      for (int w : Successors(next)) {
        if (!in_path(w)) candidates.push_back(w);
      }
      if (candidates.size() == 1) {
        next = candidates[0];
        path.push_back(next);
      } else if (candidates.empty()) {
        const std::vector<int> back = Successors(next);
        if (std::find(back.begin(), back.end(), endpoint) != back.end()) path.push_back(endpoint);
        return path;
      } else {
        return path;  // OSMnx raises here; a valid chain never branches
      }
    }
    return path;
  }
  return path;
}

void Simplifier::Run(std::vector<char>* is_kept, std::vector<Chain>* chains) {
  const int n = static_cast<int>(g_.osm_id.size());
  std::vector<char> endpoints(static_cast<size_t>(n), 0);
  for (int v = 0; v < n; ++v) endpoints[v] = keep_[v] && IsEndpoint(v);
  std::vector<char> interstitial(static_cast<size_t>(n), 0);
  for (int e = 0; e < n; ++e) {
    if (!endpoints[e]) continue;
    for (int succ : Successors(e)) {
      if (endpoints[succ]) continue;
      Chain chain;
      chain.nodes = BuildPath(e, succ, endpoints);
      for (size_t i = 0; i + 1 < chain.nodes.size(); ++i) {
        chain.segments.push_back(FirstSegment(chain.nodes[i], chain.nodes[i + 1]));
      }
      for (size_t i = 1; i + 1 < chain.nodes.size(); ++i) interstitial[chain.nodes[i]] = 1;
      chains->push_back(std::move(chain));
    }
  }
  // Segments between two nodes that stay are arcs as they are.
  for (size_t k = 0; k < g_.segments.size(); ++k) {
    const Segment& s = g_.segments[k];
    if (keep_[s.u] && keep_[s.v] && !interstitial[s.u] && !interstitial[s.v]) {
      chains->push_back({{s.u, s.v}, {static_cast<int>(k)}});
    }
  }
  is_kept->assign(static_cast<size_t>(n), 0);
  for (int v = 0; v < n; ++v) (*is_kept)[v] = keep_[v] && !interstitial[v];
  // A node that is neither an endpoint nor on a chain from one lies on a ring with no
  // endpoint at all: OSMnx's remove_rings drops those.
  for (int v = 0; v < n; ++v) {
    if ((*is_kept)[v] && !endpoints[v]) (*is_kept)[v] = 0;
  }
}

// ---------------------------------------------------------------------------------------
// Steps 3 and 5: metres, then the network.

double segment_length(const RawGraph& g, int u, int v) {
  return std::hypot(g.x[v] - g.x[u], g.y[v] - g.y[u]);
}

Network make_network(const std::string& name, const RawGraph& g, const std::vector<char>& kept,
                     std::vector<Simplifier::Chain> chains, const NetworkProjection& projection) {
  std::vector<int> index(g.osm_id.size(), -1);
  std::vector<Node> nodes;
  for (size_t v = 0; v < g.osm_id.size(); ++v) {
    if (!kept[v]) continue;
    index[v] = static_cast<int>(nodes.size());
    nodes.push_back({std::to_string(g.osm_id[v]), g.x[v], g.y[v]});
  }
  std::vector<Simplifier::Chain> usable;
  for (Simplifier::Chain& c : chains) {
    if (index[c.nodes.front()] >= 0 && index[c.nodes.back()] >= 0) usable.push_back(std::move(c));
  }
  const auto key = [&](const Simplifier::Chain& c) {
    return std::make_tuple(index[c.nodes.front()], index[c.nodes.back()],
                           g.segments[c.segments.front()].way, c.nodes.size(), c.nodes);
  };
  std::sort(
      usable.begin(), usable.end(),
      [&](const Simplifier::Chain& a, const Simplifier::Chain& b) { return key(a) < key(b); });
  std::vector<Arc> arcs;
  NetworkExtras extras;
  for (const Simplifier::Chain& c : usable) {
    double seconds = 0;
    for (size_t i = 0; i < c.segments.size(); ++i) {
      const double metres = segment_length(g, c.nodes[i], c.nodes[i + 1]);
      seconds += metres / (g.segments[c.segments[i]].speed_kph / 3.6);
    }
    arcs.push_back({index[c.nodes.front()], index[c.nodes.back()],
                    seconds > 0 ? seconds : kMinImportArcSeconds});
    std::vector<ShapePoint> via;
    for (size_t i = 1; i + 1 < c.nodes.size(); ++i)
      via.push_back({g.x[c.nodes[i]], g.y[c.nodes[i]]});
    extras.arc_via.push_back(std::move(via));
  }
  extras.projection = projection;
  return Network(name, std::move(nodes), std::move(arcs), std::move(extras));
}

Status project_raw(RawGraph* g, NetworkProjection* projection) {
  std::vector<Node> points(g->osm_id.size());
  for (size_t v = 0; v < points.size(); ++v) points[v] = {"", g->x[v], g->y[v]};
  ProjectionResult result;
  if (Status s = project_network("EPSG:4326", &points, nullptr, &result); !s.ok()) return s;
  for (size_t v = 0; v < points.size(); ++v) {
    g->x[v] = points[v].x;
    g->y[v] = points[v].y;
  }
  *projection = result.projection;
  return Status::Ok();
}

std::string network_name(const std::string& path) {
  std::string name = network_text::stem(path);  // "city.osm.pbf" -> "city.osm"
  for (const char* suffix : {".osm", ".osm.pbf"}) {
    const std::string s(suffix);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      name.resize(name.size() - s.size());
    }
  }
  return name;
}

}  // namespace

Status import_osm(const std::string& path, const OsmImportOptions& options, Network* out,
                  OsmImportReport* report) {
  OsmImportReport local;
  OsmImportReport& r = report ? *report : local;
  r = {};
  OsmData data;
  if (Status s = read_osm(path, options.filter, &data, &r); !s.ok()) return s;
  RawGraph g = build_raw_graph(data, &r);
  r.raw_nodes = static_cast<int>(g.osm_id.size());
  r.raw_arcs = static_cast<int>(g.segments.size());
  if (g.osm_id.empty()) {
    return Status::Corrupt(path + ": no roads (" + std::to_string(r.road_ways) + " of " +
                           std::to_string(r.osm_ways) + " ways taken by the " +
                           osm_way_filter_name(options.filter) + " filter, none with two nodes)");
  }
  const std::vector<char> keep = kept_nodes(g, options.component, &r);
  r.kept_nodes = static_cast<int>(std::count(keep.begin(), keep.end(), 1));
  for (const Segment& s : g.segments) r.kept_arcs += keep[s.u] && keep[s.v];
  NetworkProjection projection;
  if (Status s = project_raw(&g, &projection); !s.ok()) return s.prefixed(path + ": ");
  Simplifier simplifier(g, keep);
  std::vector<char> kept;
  std::vector<Simplifier::Chain> chains;
  simplifier.Run(&kept, &chains);
  Network network = make_network(network_name(path), g, kept, std::move(chains), projection);
  if (network.node_count() == 0) return Status::Corrupt(path + ": no road intersections left");
  if (Status s = check_network(network.nodes(), network.arcs(), path); !s.ok()) return s;
  *out = std::move(network);
  return Status::Ok();
}

}  // namespace loopscope
