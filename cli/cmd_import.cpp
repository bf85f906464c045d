// quadsteer import: one case of a public benchmark (TPCAP, Bench-MR, BARN, MovingAI) as a scenario file.
#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer::cli {

io::BenchmarkSet benchmark_set_argument(const std::string& name) {
  const std::optional<io::BenchmarkSet> set = io::benchmark_set_from_name(name);
  if (!set) throw UsageError("unknown benchmark set '" + name + "' (tpcap, benchmr, barn or movingai)");
  return *set;
}

io::ImportOptions import_options(const Args& args) {
  io::ImportOptions options;
  if (const auto robot = args.value("robot")) {
    options.robot = io::import_robot_from_name(*robot);
    if (!options.robot) throw UsageError("--robot: must be benchmark or quadsteer, got '" + *robot + "'");
  }
  options.scale = args.number("scale");
  options.index = args.integer("index");
  options.raster = args.number("raster");
  return options;
}

io::ImportedScenario checked_import(io::BenchmarkSet set, const std::string& file, const io::ImportOptions& options,
                                   bool report_warnings) {
  io::ImportedScenario imported = io::import_benchmark(set, file, options);
  // What the importer made must read back as a valid scenario: the file `import` writes is what `plan` reads.
  const std::string json = io::scenario_to_json(imported.scenario).dump();
  io::ScenarioLoad reread = io::parse_scenario(json, file + " (imported)", ".");
  if (report_warnings) {
    for (const InputIssue& w : imported.warnings) std::cerr << "warning: " << w.to_string() << "\n";
    for (const InputIssue& w : reread.warnings) std::cerr << "warning: " << w.to_string() << "\n";
  }
  imported.scenario = std::move(reread.scenario);
  return imported;
}

namespace {

int run_import(const Args& args) {
  const io::BenchmarkSet set = benchmark_set_argument(args.positional.at(0));
  const std::string& file = args.positional.at(1);
  const Scenario s = checked_import(set, file, import_options(args), true).scenario;
  const std::string text = io::scenario_to_json(s).dump(2) + "\n";
  if (const auto out = args.value("out")) {
    std::ofstream f(*out, std::ios::binary);
    if (!f || !(f << text) || !f.flush()) throw UsageError("--out: cannot write '" + *out + "'");
  } else {
    std::cout << text;
  }
  const World world(s.map, s.robot);
  const PlanRequest request = plan_request(s);
  const bool start_free = world.footprint().inside_map(s.start) && world.footprint().is_free(s.start);
  const GoalFootprint goal = goal_footprint(world.footprint(), request.goal);
  std::fprintf(stderr, "%s: %zu obstacles, map %.2f × %.2f m at %.3f m; start %s, goal %s\n", s.name.c_str(),
               s.map.obstacles.size(), s.map.width, s.map.height, s.map.resolution,
               start_free ? "free" : "IN COLLISION",
               goal == GoalFootprint::free ? "free" : (s.goal_tolerance.xy > 0 ? "centre blocked (a region)" : "IN COLLISION"));
  return kExitOk;
}

}  // namespace

Command import_command() {
  return {{"import",
           "quadsteer import tpcap|benchmr|barn|movingai FILE [--robot benchmark|quadsteer] [--scale S] [--index N] "
           "[--raster M] [--out F]",
           "Convert one case of a public benchmark into a scenario file (docs/benchmarks.md).\n"
           "FILE: a TPCAP CaseN.csv, a Bench-MR ENV_K.csv (robot_*.csv beside it), a BARN world_N_cylinders.csv,\n"
           "or a MovingAI .scen file (its .map beside it; --index picks the query). Poses move to the body\n"
           "centre, headings are wrapped, far-away coordinates shifted, the map bounded and padded as each set\n"
           "needs. The scenario goes to --out (default stdout); a line on stderr says whether the start and\n"
           "goal footprints are free. Exit 0, or 2 on bad input.",
           {{"robot", "benchmark|quadsteer",
             "the benchmark's own vehicle (scene unscaled) or our Table I robot (scene scaled); default: "
             "benchmark for tpcap, quadsteer for the others"},
            {"scale", "S",
             "scene scale for --robot quadsteer (MovingAI: metres per cell); default: the width ratio of our robot "
             "to the benchmark vehicle (tpcap, benchmr), 1 (barn), the map's cell size (movingai)"},
            {"index", "N", "MovingAI: the query of the .scen file, from 0 (default 0)"},
            {"raster", "M", "occupancy raster cell for the exact shapes [m] (default: the robot's width / 25)"},
            {"out", "FILE", "write the scenario here instead of stdout"}},
           2,
           2},
          run_import};
}

}  // namespace quadsteer::cli
