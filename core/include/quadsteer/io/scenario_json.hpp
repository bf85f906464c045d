// Scenario files (format: docs/scenario-format.md). JSON in, validated, with every problem reported as
// `file: json.path: message`; Scenario out as JSON (export); planner overrides for the CLI and the JS API.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "quadsteer/io/errors.hpp"
#include "quadsteer/plan/planner.hpp"  // PlanRequest, which read_plan_request returns
#include "quadsteer/plan/scenario.hpp"

namespace quadsteer::io {

/// A parsed scenario and the warnings (suspicious values; an unknown key is an error) found on the way.
struct ScenarioLoad {
  Scenario scenario;
  std::vector<InputIssue> warnings;
};

/// Parses scenario JSON. `file_label` names the file in messages (and gives the default name, its stem);
/// `base_dir` is the folder that "map.image" is relative to. Throws InputError carrying every error found.
ScenarioLoad parse_scenario(std::string_view json_text, const std::string& file_label, const std::string& base_dir);

/// Reads `path` and parses it (label = path, base_dir = its folder). Unreadable files throw InputError too.
ScenarioLoad load_scenario_file(const std::string& path);

struct ValidationReport {
  bool ok = false;  ///< no errors (warnings allowed)
  std::vector<InputIssue> errors;
  std::vector<InputIssue> warnings;
};

/// As parse_scenario, but reports instead of throwing. Never throws.
ValidationReport validate_scenario(std::string_view json_text, const std::string& file_label,
                                   const std::string& base_dir);
ValidationReport validate_scenario_file(const std::string& path);

/// Applies a JSON object of planner keys (the same keys, units and rules as a scenario's "planner") on top of
/// `cfg`. Issues name `label` as the file and `path_prefix` + key as the path (e.g. prefix "" → "modes[1]").
/// Warnings (the retired keys) are appended to `warnings`. Throws InputError, an unknown key included, and leaves
/// `cfg` unchanged on any error.
/// Afterwards call check_scenario: the start and goal modes must still be enabled.
void apply_planner_overrides(PlannerConfig& cfg, const nlohmann::json& overrides, const std::string& label,
                             std::vector<InputIssue>& warnings, const std::string& path_prefix = "");

/// The checks that relate one part of a scenario to another: start and goal inside the map, start.mode and
/// goal.mode among planner.modes, planner.xy_resolution not finer than the cell limit over the map.
/// parse_scenario runs them; call again after changing a parsed scenario. Empty when consistent.
std::vector<InputIssue> scenario_consistency_issues(const Scenario& scenario, const std::string& label);
/// Throws InputError with scenario_consistency_issues, if there are any.
void check_scenario(const Scenario& scenario, const std::string& label);

/// The request `scenario` describes (plan_request), with its start and/or goal replaced by the "start" and "goal"
/// members of the JSON object `sections`, where it has them (other members are not read). Each has the shape and
/// rules of a scenario's section and replaces that section whole: read by the same code, with the same messages,
/// the file `label` and the section's path ("goal.x"); a start without "mode" starts in ackermann, a goal without
/// "theta" (or with null) accepts any heading, and one without "mode" or "tolerance" has none. start.mode and
/// goal.mode must be enabled in scenario.planner.modes. Unlike parse_scenario, it does not check that the
/// positions lie inside the map, which HybridAStar::plan expects (the JS API's Planner answers out_of_map).
/// Warnings (unknown keys, a theta beyond 2π) are appended to `warnings`. Throws InputError carrying every error
/// found. record_trace is false.
PlanRequest read_plan_request(const Scenario& scenario, const nlohmann::json& sections, const std::string& label,
                              std::vector<InputIssue>& warnings);

/// Scenario → JSON that parse_scenario reads back to an equal Scenario. Every robot and planner field is
/// written (angles in degrees, as in the files). A raster map (e.g. from a ROS image) is embedded inline as
/// "map.raster" (run-length encoded) with "map.origin"; the image reference itself is not kept.
nlohmann::json scenario_to_json(const Scenario& scenario);
nlohmann::json robot_to_json(const RobotParams& robot);
nlohmann::json planner_to_json(const PlannerConfig& planner);
/// The "trajectory" section of a scenario, with every option.
nlohmann::json trajectory_options_to_json(const trajectory::TrajectoryOptions& options);

}  // namespace quadsteer::io
