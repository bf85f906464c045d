// docs/cpp-api.md, "Scenario files and result JSON": the I/O edge (quadsteer::io). Load a scenario file, plan it
// one-shot, write the result JSON; parse a scenario from a string; the InputError that bad input throws, with the
// file and JSON path of every problem; and a scenario built in code saved as a file. Runs from the repository root
// (it reads scenarios/env2-s1.json). A failed check exits 1 with a message.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

// [snippet:io-includes]
#include "quadsteer/io/result_json.hpp"    // io::plan_result_to_json, io::plan_result_to_string
#include "quadsteer/io/scenario_json.hpp"  // io::load_scenario_file, io::parse_scenario, io::scenario_to_json
#include "quadsteer/plan/planner.hpp"           // plan_scenario, plan_request
// [end-snippet]

#include "check.hpp"

using namespace quadsteer;

namespace {

using example::check;

bool has_issue(const std::vector<InputIssue>& issues, const std::string& path, const std::string& text) {
  for (const InputIssue& issue : issues)
    if (issue.path == path && issue.message.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

int main() {
  if (!std::filesystem::exists("scenarios/env2-s1.json")) {  // run elsewhere, the snippet's load would throw
    std::cerr << "example_scenario_io: run it from the repository root: it reads scenarios/env2-s1.json\n";
    return 2;
  }
  std::cout << std::fixed << std::setprecision(2);
  // A fresh folder for the files this example writes (several builds may run it at once).
  const std::filesystem::path out_dir =
      std::filesystem::temp_directory_path() / ("quadsteer-scenario-io-" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(out_dir);

  // [snippet:load-and-plan]
  const io::ScenarioLoad load = io::load_scenario_file("scenarios/env2-s1.json");  // throws InputError
  for (const InputIssue& warning : load.warnings) std::cerr << "warning: " << warning.to_string() << '\n';
  const Scenario& scenario = load.scenario;

  const PlanResult result = plan_scenario(scenario);  // World + HybridAStar + plan + trajectory, one call
  std::cout << scenario.name << ": " << (result.success ? "success" : reason_name(result.reason)) << ", length "
            << result.path.metrics.length << " m, cost " << result.path.metrics.cost << ", drive "
            << (result.trajectory ? result.trajectory->metrics.execution_time : 0.0) << " s\n";

  std::ofstream(out_dir / "env2-s1.result.json") << io::plan_result_to_string(result, scenario, "multi-modal");
  // [end-snippet]

  check(load.warnings.empty(), "a shipped scenario loads without warnings");
  check(result.success && result.trajectory.has_value(), "env2-s1 plans, with its trajectory");

  // The result JSON says what the C++ result says (numbers round-trip exactly: docs/result-format.md).
  std::ifstream in(out_dir / "env2-s1.result.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  check(j.at("format_version") == io::kResultFormatVersion && j.at("success") == true, "format_version, success");
  check(j.at("scenario") == "env2-s1" && j.at("label") == "multi-modal", "scenario name and label");
  check(j.at("metrics").at("length").get<double>() == result.path.metrics.length &&
            j.at("metrics").at("cost").get<double>() == result.path.metrics.cost,
        "metrics.length and cost, exactly");
  check(j.at("waypoints").size() == result.path.waypoints.size() && j.at("segments").size() == result.path.segments.size(),
        "every waypoint and segment");
  check(j.at("metrics").at("switches") == result.path.metrics.switches, "metrics.switches");
  check(j.contains("trajectory") && j.at("trajectory").at("samples").size() == result.trajectory->samples.size(),
        "the trajectory");

  // plan_scenario is the same as building the World and HybridAStar yourself (only time_ms differs).
  // [snippet:scenario-by-hand]
  const World world(scenario.map, scenario.robot);
  const HybridAStar planner(world, scenario.planner);
  const PlanResult by_hand = planner.plan(plan_request(scenario));  // start, start mode, goal with its tolerance
  // [end-snippet]
  check(by_hand.path.metrics.cost == result.path.metrics.cost && by_hand.expansions == result.expansions,
        "plan_scenario and World + HybridAStar agree");

  // [snippet:parse-string]
  const std::string text = R"({
    "map": {"width": 10, "height": 5, "obstacles": [{"type": "circle", "x": 5, "y": 2.5, "r": 0.8}]},
    "start": {"x": 1, "y": 1, "theta": 0},
    "goal": {"x": 9, "y": 4, "theta": null, "tolerance": {"xy": 0.3}},
    "planner": {"modes": ["ackermann", "parallel"], "steer_samples": 4}
  })";
  const io::ScenarioLoad parsed = io::parse_scenario(text, "inline.json", ".");  // label for messages, base dir
  for (const InputIssue& warning : parsed.warnings) std::cout << "warning: " << warning.to_string() << '\n';
  // [end-snippet]
  check(parsed.scenario.planner.modes == std::vector<Mode>{Mode::ackermann, Mode::parallel}, "modes from the text");
  check(parsed.scenario.goal_tolerance.any_heading && parsed.scenario.goal_tolerance.xy == 0.3, "the goal region");
  check(parsed.scenario.name == "inline", "the default name is the label's stem");
  check(parsed.warnings.size() == 1 && has_issue(parsed.warnings, "planner.steer_samples", "leaves out driving straight"),
        "the suspicious value is a warning");
  check(plan_scenario(parsed.scenario).success, "the parsed scenario plans");

  // [snippet:input-error]
  try {
    io::parse_scenario(R"({"map": {"width": 10, "height": -5, "resolution": 0},
                           "start": {"x": 1, "y": 1, "theta": 0},
                           "goal": {"x": 9, "y": 4, "theta": 0, "mode": "sideways"}})",
                       "bad.json", ".");
  } catch (const InputError& e) {  // every problem found, not just the first
    for (const InputIssue& issue : e.issues())
      std::cout << "error: " << issue.file << " | " << issue.path << " | " << issue.message << '\n';
  }
  // [end-snippet]
  try {
    io::parse_scenario(R"({"map": {"width": 10, "height": -5, "resolution": 0},
                           "start": {"x": 1, "y": 1, "theta": 0},
                           "goal": {"x": 9, "y": 4, "theta": 0, "mode": "sideways"}})",
                       "bad.json", ".");
    check(false, "bad input must throw");
  } catch (const InputError& e) {
    check(e.issues().size() == 3, "three problems, all reported");
    check(has_issue(e.issues(), "map.height", "must be") && has_issue(e.issues(), "map.resolution", "must be") &&
              has_issue(e.issues(), "goal.mode", "unknown mode \"sideways\""),
          "each problem names its JSON path");
    check(e.issues()[0].file == "bad.json", "and the file");
    check(std::string(e.what()).find("bad.json: map.height: ") != std::string::npos, "what() is the lines joined");
  }
  // A file that cannot be read is an InputError too, on the file with an empty path.
  try {
    io::load_scenario_file("scenarios/no-such-file.json");
    check(false, "a missing file must throw");
  } catch (const InputError& e) {
    std::cout << e.what() << '\n';
    check(e.issues().size() == 1 && e.issues()[0].file == "scenarios/no-such-file.json" && e.issues()[0].path.empty(),
          "a missing file: one issue naming the file");
  }
  // validate_scenario reports the same without throwing.
  const io::ValidationReport report = io::validate_scenario(R"({"map": {"width": 10}})", "short.json", ".");
  check(!report.ok && has_issue(report.errors, "map.height", "missing") && has_issue(report.errors, "start", "missing"),
        "validate_scenario lists the errors");

  // [snippet:export]
  Scenario mine;  // a problem built in code (the defaults: Table I, Table II), saved for `quadsteer plan` or the web page
  mine.name = "from-code";
  mine.map.width = 12.0;
  mine.map.height = 6.0;
  mine.map.obstacles.push_back(RectObstacle{5.0, 0.0, 0.4, 3.5});
  mine.start = {1.5, 1.5, 0.0};
  mine.goal = {9.0, 1.5, 0.0};
  std::ofstream(out_dir / "from-code.json") << io::scenario_to_json(mine).dump(2) << '\n';
  // [end-snippet]
  const io::ScenarioLoad back = io::load_scenario_file((out_dir / "from-code.json").string());
  check(back.warnings.empty() && back.scenario.name == "from-code" && back.scenario.map.obstacles.size() == 1 &&
            back.scenario.goal.x == 9.0 && back.scenario.planner.modes == mine.planner.modes,
        "an exported scenario reads back");
  check(io::scenario_to_json(back.scenario) == io::scenario_to_json(mine), "and exports to the same JSON");
  std::filesystem::remove_all(out_dir);
  return 0;
}
