#include "cli/network_command.h"

#include <algorithm>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/assets.h"
#include "cli/command_line.h"
#include "cli/exit_code.h"
#include "cli/seed_option.h"
#include "sim/base/json_text.h"
#include "sim/boundary_trips.h"
#include "sim/components.h"
#include "sim/io/graphml.h"
#include "sim/io/grid_generator.h"
#include "sim/io/network_files.h"
#include "sim/io/network_generator.h"
#include "sim/io/network_json.h"
#include "sim/io/osm_import.h"
#include "sim/scenario.h"

namespace loopscope {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool is_osm_path(const std::string& path) {
  return ends_with(path, ".osm") || ends_with(path, ".osm.pbf") || ends_with(path, ".osm.bz2") ||
         ends_with(path, ".pbf");
}

Status save_network(const Network& g, const std::string& path) {
  if (ends_with(path, ".json")) return save_network_json(g, path);
  if (ends_with(path, ".graphml")) return save_graphml(g, path);
  return Status::InvalidArgument("-o " + path + ": the output must end in .graphml or .json");
}

}  // namespace

NetworkCommand add_network_command(CLI::App& app, NetworkCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand("network", "Make, describe or import road networks");
  cmd->require_subcommand(1);
  NetworkCommand out;
  out.generate = cmd->add_subcommand(
      "generate",
      "Write the seeded default network (assets/networks/paper86.graphml is seed 86161), or a "
      "city-sized grid (--grid)");
  out.generate->add_option("--seed", o->seed, "Generator seed")->check(seed_validator());
  out.generate->add_option("--grid", o->grid,
                           "WxH: a jittered W x H street grid with arterials (e.g. 320x320, "
                           "about 100,000 nodes)");
  out.generate->add_option("-o,--output", o->output, "Output file (.graphml or .json)")->required();
  out.info = cmd->add_subcommand(
      "info", "Counts, components and free-flow west-east trip times of a network");
  out.info->add_option("file", o->input, "Network file (default: the shipped network)");
  out.info->add_flag("--json", o->json, "Machine-readable output");
  out.info->add_option("--threads", o->threads, "Searches in parallel (default 2)")
      ->check(number_range(1, 256));
  add_network_load_flags(out.info, &o->load);
  out.import = cmd->add_subcommand(
      "import",
      "Bring an OpenStreetMap file (.osm, .osm.bz2, .osm.pbf) or any network file "
      "into a .graphml or .json network");
  out.import->add_option("file", o->input, "Input file")->required();
  out.import->add_option("-o,--output", o->output, "Output file (.graphml or .json)")->required();
  out.import
      ->add_option("--ways", o->ways,
                   "OSM: which ways are roads: drive (default), drive_service, "
                   "drive_private, every_way (docs/model.md)")
      ->check(CLI::IsMember({"drive", "drive_service", "drive_private", "every_way"}));
  out.import->add_flag("--keep-all", o->keep_all,
                       "OSM: keep every component, not only the largest strongly connected one");
  out.import->add_flag("--weak", o->weak,
                       "OSM: keep the largest weakly connected component (as OSMnx does)");
  add_network_load_flags(out.import, &o->load);
  return out;
}

int network_generate_command(const NetworkCommandOptions& o) {
  Network g;
  if (!o.grid.empty()) {
    GridGeneratorOptions grid;
    grid.seed = o.seed;
    if (!parse_grid_size(o.grid, &grid.columns, &grid.rows)) {
      return report_failure(
          "network generate",
          Status::InvalidArgument("--grid " + o.grid + ": expected WxH, e.g. 320x320"));
    }
    if (Status s = check_grid_options(grid); !s.ok()) return report_failure("network generate", s);
    g = generate_grid_network(grid);
  } else {
    NetworkGeneratorOptions options;
    options.seed = o.seed;
    g = generate_network(options);
  }
  const bool json = ends_with(o.output, ".json");
  const Status s = json ? save_network_json(g, o.output) : save_graphml(g, o.output);
  if (!s.ok()) return report_failure("network generate", s);
  return 0;
}

int network_info_command(const NetworkCommandOptions& o) {
  const std::string path = o.input.empty() ? default_network_path() : o.input;
  NetworkLoadOptions load;
  if (Status s = network_load_options(o.load, &load); !s.ok())
    return report_failure("network info", s);
  Network g;
  if (Status s = load_network(path, &g, load); !s.ok()) return report_failure("network info", s);
  const std::vector<int> west = west_nodes(g), east = east_nodes(g);
  const BoundaryTrips trips = boundary_trips(g, west, east, o.threads);
  const Components components = strongly_connected_components(g);
  const int largest = components.largest >= 0 ? components.sizes[components.largest] : 0;
  const int two_way_segments = g.two_way_segment_count();
  nlohmann::ordered_json j;
  j["path"] = path;
  j["name"] = g.name();
  j["nodes"] = g.node_count();
  j["arcs"] = g.arc_count();
  j["two_way_segments"] = two_way_segments;
  j["strongly_connected"] = components.count() == 1;
  j["components"] = {{"count", components.count()}, {"largest", largest}};
  if (!g.projection().empty())
    j["projection"] = {{"from", g.projection().from}, {"to", g.projection().to}};
  j["west_nodes"] = west.size();
  j["east_nodes"] = east.size();
  j["left_right_pairs"] = trips.pairs;
  j["left_right_unreachable_pairs"] = trips.unreachable;
  j["left_right_free_flow_s"] = {
      {"min", trips.min_s}, {"mean", trips.mean_s}, {"max", trips.max_s}};
  if (o.json) {
    std::cout << json_text(j, 2) << "\n";
    return 0;
  }
  std::cout << "network " << g.name() << " (" << path << ")\n"
            << "  nodes " << g.node_count() << ", arcs " << g.arc_count() << ", two-way segments "
            << two_way_segments << "\n"
            << "  strongly connected: " << (components.count() == 1 ? "yes" : "no") << "\n";
  if (components.count() != 1) {
    std::cout << "  components " << components.count() << ", the largest " << largest
              << " nodes (trips are drawn inside it)\n";
  }
  if (const NetworkProjection& p = g.projection(); p.from == p.to && !p.empty()) {
    // A projected crs in metres is taken as it is: nothing was projected.
    std::cout << "  coordinates in metres of " << p.to << ", as the file gives them\n";
  } else if (!p.empty()) {
    std::cout << "  projected from " << p.from << " to " << p.to << "\n";
  }
  std::cout << "  west boundary " << west.size() << " nodes, east boundary " << east.size()
            << " nodes\n"
            << "  left-right free-flow trip: min " << trips.min_s << " s, mean " << trips.mean_s
            << " s, max " << trips.max_s << " s over " << trips.pairs << " pairs\n";
  if (trips.unreachable > 0) {
    std::cout << "  unreachable west-east pairs: " << trips.unreachable << "\n";
  }
  return 0;
}

int network_import_command(const NetworkCommandOptions& o) {
  if (!ends_with(o.output, ".json") && !ends_with(o.output, ".graphml")) {
    return report_failure("network import", Status::InvalidArgument("-o " + o.output +
                                                                    ": the output must end in "
                                                                    ".graphml or .json"));
  }
  Network g;
  if (is_osm_path(o.input)) {
    OsmImportOptions options;
    if (Status s = parse_osm_way_filter(o.ways, &options.filter); !s.ok()) {
      return report_failure("network import", s.prefixed("--ways: "));
    }
    options.component = o.keep_all ? OsmComponent::kAll
                        : o.weak   ? OsmComponent::kLargestWeak
                                   : OsmComponent::kLargestStrong;
    OsmImportReport report;
    if (Status s = import_osm(o.input, options, &g, &report); !s.ok()) {
      return report_failure("network import", s);
    }
    std::cout << "imported " << o.input << ": " << report.road_ways << " of " << report.osm_ways
              << " ways (" << osm_way_filter_name(options.filter) << "), " << g.node_count()
              << " nodes, " << g.arc_count() << " arcs, projected to " << g.projection().to << "\n";
  } else {
    NetworkLoadOptions load;
    if (Status s = network_load_options(o.load, &load); !s.ok()) {
      return report_failure("network import", s);
    }
    if (Status s = load_network(o.input, &g, load); !s.ok())
      return report_failure("network import", s);
  }
  if (Status s = save_network(g, o.output); !s.ok()) return report_failure("network import", s);
  return 0;
}

}  // namespace loopscope
