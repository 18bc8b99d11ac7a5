#include "cli/network_command.h"

#include <algorithm>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/assets.h"
#include "cli/exit_code.h"
#include "cli/seed_option.h"
#include "sim/base/json_text.h"
#include "sim/io/graphml.h"
#include "sim/io/network_files.h"
#include "sim/io/network_generator.h"
#include "sim/io/network_json.h"
#include "sim/router.h"
#include "sim/scenario.h"

namespace loopscope {

NetworkCommand add_network_command(CLI::App& app, NetworkCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand("network", "Make or describe road networks");
  cmd->require_subcommand(1);
  NetworkCommand out;
  out.generate = cmd->add_subcommand(
      "generate",
      "Write the seeded default network (assets/networks/paper86.graphml is seed 86161)");
  out.generate->add_option("--seed", o->seed, "Generator seed")->check(seed_validator());
  out.generate->add_option("-o,--output", o->output, "Output file (.graphml or .json)")->required();
  out.info =
      cmd->add_subcommand("info", "Counts, connectivity and free-flow trip times of a network");
  out.info->add_option("file", o->input, "Network file (default: the shipped network)");
  out.info->add_flag("--json", o->json, "Machine-readable output");
  return out;
}

int network_generate_command(const NetworkCommandOptions& o) {
  NetworkGeneratorOptions options;
  options.seed = o.seed;
  const Network g = generate_network(options);
  const bool json = o.output.size() >= 5 && o.output.substr(o.output.size() - 5) == ".json";
  const Status s = json ? save_network_json(g, o.output) : save_graphml(g, o.output);
  if (!s.ok()) return report_failure("network generate", s);
  return 0;
}

int network_info_command(const NetworkCommandOptions& o) {
  const std::string path = o.input.empty() ? default_network_path() : o.input;
  Network g;
  if (Status s = load_network(path, &g); !s.ok()) return report_failure("network info", s);
  const std::vector<int> west = west_nodes(g), east = east_nodes(g);
  Router router(g);
  std::vector<int> path_nodes;
  double sum = 0, lo = 0, hi = 0;
  int pairs = 0;
  for (int s : west) {
    for (int d : east) {
      if (s == d || !router.shortest_path(s, d, {}, &path_nodes)) continue;
      const double t = router.last_distance();
      lo = pairs == 0 ? t : std::min(lo, t);
      hi = pairs == 0 ? t : std::max(hi, t);
      sum += t;
      ++pairs;
    }
  }
  nlohmann::ordered_json j;
  j["path"] = path;
  j["name"] = g.name();
  j["nodes"] = g.node_count();
  j["arcs"] = g.arc_count();
  j["two_way_segments"] = g.two_way_segment_count();
  j["strongly_connected"] = strongly_connected(g);
  j["west_nodes"] = west.size();
  j["east_nodes"] = east.size();
  j["left_right_pairs"] = pairs;
  j["left_right_free_flow_s"] = {{"min", lo}, {"mean", pairs ? sum / pairs : 0.0}, {"max", hi}};
  if (o.json) {
    std::cout << json_text(j, 2) << "\n";
  } else {
    std::cout << "network " << g.name() << " (" << path << ")\n"
              << "  nodes " << g.node_count() << ", arcs " << g.arc_count() << ", two-way segments "
              << g.two_way_segment_count() << "\n"
              << "  strongly connected: " << (strongly_connected(g) ? "yes" : "no") << "\n"
              << "  west boundary " << west.size() << " nodes, east boundary " << east.size()
              << " nodes\n"
              << "  left-right free-flow trip: min " << lo << " s, mean "
              << (pairs ? sum / pairs : 0.0) << " s, max " << hi << " s over " << pairs
              << " pairs\n";
  }
  return 0;
}

}  // namespace loopscope
