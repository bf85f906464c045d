// Scenario files: examples parse, round trips keep every field, and every kind of bad input is reported at
// its JSON path (docs/scenario-format.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <functional>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadsteer/io/scenario_json.hpp"

namespace quadsteer::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kRoot = QUADSTEER_SOURCE_DIR;
const std::string kData = kRoot + "/tests/data";

bool has_issue(const std::vector<InputIssue>& issues, const std::string& path, const std::string& message_part) {
  for (const InputIssue& i : issues) {
    if (i.path == path && i.message.find(message_part) != std::string::npos) return true;
  }
  return false;
}

std::string all(const std::vector<InputIssue>& issues) {
  std::string out;
  for (const InputIssue& i : issues) out += "\n  " + i.to_string();
  return out;
}

// --- io/errors.hpp ----------------------------------------------------------------------------------

TEST(InputIssue, ToStringLeavesOutEmptyParts) {
  EXPECT_EQ((InputIssue{"a.json", "map.resolution", "must be > 0"}).to_string(), "a.json: map.resolution: must be > 0");
  EXPECT_EQ((InputIssue{"", "map.resolution", "must be > 0"}).to_string(), "map.resolution: must be > 0");
  EXPECT_EQ((InputIssue{"a.json", "", "cannot read file"}).to_string(), "a.json: cannot read file");
  EXPECT_EQ((InputIssue{"", "", "bad"}).to_string(), "bad");
}

TEST(InputError, WhatJoinsEveryIssueOnItsOwnLine) {
  const InputError e({{"a.json", "x", "one"}, {"a.json", "y[2]", "two"}});
  EXPECT_STREQ(e.what(), "a.json: x: one\na.json: y[2]: two");
  EXPECT_EQ(e.issues().size(), 2u);
}

// --- example scenarios ------------------------------------------------------------------------------

bool inside(const Obstacle& o, const Vec2& p) {
  if (const auto* r = std::get_if<RectObstacle>(&o)) {
    return p.x() >= r->x && p.x() <= r->x + r->w && p.y() >= r->y && p.y() <= r->y + r->h;
  }
  if (const auto* c = std::get_if<CircleObstacle>(&o)) return (p - Vec2(c->x, c->y)).norm() <= c->r;
  const auto& pts = std::get<PolygonObstacle>(o).points;  // even-odd ray casting
  bool in = false;
  for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    if ((pts[i].y() > p.y()) != (pts[j].y() > p.y()) &&
        p.x() < (pts[j].x() - pts[i].x()) * (p.y() - pts[i].y()) / (pts[j].y() - pts[i].y()) + pts[i].x()) {
      in = !in;
    }
  }
  return in;
}

/// Samples the body rectangle every 2 cm: inside the map, off every obstacle and every occupied cell.
::testing::AssertionResult footprint_free(const Scenario& s, const Pose& pose) {
  const MapSpec& m = s.map;
  const double hl = s.robot.length / 2, hw = s.robot.width / 2;
  for (double u = -hl; u <= hl + 1e-9; u += 0.02) {
    for (double v = -hw; v <= hw + 1e-9; v += 0.02) {
      const Pose w = to_world(pose, {u, v, 0.0});
      const Vec2 p = w.position();
      if (p.x() < m.origin.x() || p.y() < m.origin.y() || p.x() > m.origin.x() + m.width ||
          p.y() > m.origin.y() + m.height) {
        return ::testing::AssertionFailure() << "(" << p.x() << ", " << p.y() << ") is outside the map";
      }
      for (std::size_t i = 0; i < m.obstacles.size(); ++i) {
        if (inside(m.obstacles[i], p)) {
          return ::testing::AssertionFailure() << "(" << p.x() << ", " << p.y() << ") is in obstacle " << i;
        }
      }
      if (!m.raster.empty()) {
        const int c = std::min(static_cast<int>((p.x() - m.origin.x()) / m.resolution), m.raster_cols - 1);
        const int r = std::min(static_cast<int>((p.y() - m.origin.y()) / m.resolution), m.raster_rows - 1);
        if (m.raster[static_cast<std::size_t>(r) * m.raster_cols + c]) {
          return ::testing::AssertionFailure() << "(" << p.x() << ", " << p.y() << ") is on an occupied cell";
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

std::vector<std::string> example_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(kRoot + "/scenarios")) {
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ExampleScenarios, EveryOneParsesWithoutWarningsAndHasFreeStartAndGoal) {
  const std::vector<std::string> files = example_files();
  ASSERT_GE(files.size(), 3u);
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    ScenarioLoad load;
    ASSERT_NO_THROW(load = load_scenario_file(file));
    EXPECT_TRUE(load.warnings.empty()) << all(load.warnings);
    const Scenario& s = load.scenario;
    EXPECT_EQ(s.name, fs::path(file).stem().string());
    EXPECT_FALSE(s.description.empty());
    EXPECT_LE(s.map.width, 20.0);
    EXPECT_LE(s.map.height, 20.0);
    EXPECT_GE(s.planner.modes.size(), 2u);
    EXPECT_TRUE(footprint_free(s, s.start)) << "start";
    EXPECT_TRUE(footprint_free(s, s.goal)) << "goal";
  }
}

TEST(ExampleScenarios, RosMapExampleLoadsItsImageAndOrigin) {
  const ScenarioLoad load = load_scenario_file(kRoot + "/scenarios/demo-rosmap.json");
  const MapSpec& m = load.scenario.map;
  EXPECT_EQ(m.raster_cols, 240);
  EXPECT_EQ(m.raster_rows, 180);
  EXPECT_DOUBLE_EQ(m.width, 12.0);
  EXPECT_DOUBLE_EQ(m.height, 9.0);
  EXPECT_DOUBLE_EQ(m.origin.x(), -1.0);
  EXPECT_DOUBLE_EQ(m.origin.y(), -0.5);
  EXPECT_EQ(m.obstacles.size(), 1u);
  // Outside the building the image is map_saver's unknown grey: occupied. The lower-left cell is there.
  EXPECT_EQ(m.raster[0], 1);
}

TEST(ExampleScenarios, TheExamplesInTheFormatReferenceParse) {
  std::ifstream in(kRoot + "/docs/scenario-format.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> blocks;
  for (std::size_t at = doc.find("```json\n"); at != std::string::npos; at = doc.find("```json\n", at)) {
    at += 8;
    const std::size_t end = doc.find("```", at);
    blocks.push_back(doc.substr(at, end - at));
  }
  ASSERT_GE(blocks.size(), 2u);
  // The complete example spells out every robot and planner default.
  const ScenarioLoad full = parse_scenario(blocks[0], "env1-s1.json", "");
  EXPECT_TRUE(full.warnings.empty()) << all(full.warnings);
  EXPECT_EQ(robot_to_json(full.scenario.robot), robot_to_json(RobotParams{}));
  EXPECT_EQ(planner_to_json(full.scenario.planner), planner_to_json(PlannerConfig{}));
  EXPECT_EQ(full.scenario.map.obstacles.size(), 3u);
  const ScenarioLoad minimal = parse_scenario(blocks[1], "min.json", "");
  EXPECT_TRUE(minimal.warnings.empty()) << all(minimal.warnings);
  // Every other complete scenario among the examples (the rest are fragments) parses too, without a warning.
  int complete = 0;
  for (std::size_t i = 2; i < blocks.size(); ++i) {
    const json j = json::parse(blocks[i], nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("map") || !j.contains("start") || !j.contains("goal")) continue;
    EXPECT_TRUE(parse_scenario(blocks[i], "example.json", "").warnings.empty()) << blocks[i];
    ++complete;
  }
  EXPECT_GE(complete, 1);
}

// --- defaults and units -----------------------------------------------------------------------------

const char* kMinimal = R"({"map": {"width": 10, "height": 5},
  "start": {"x": 1, "y": 1, "theta": 0}, "goal": {"x": 9, "y": 4, "theta": 3.14}})";

TEST(ScenarioDefaults, OptionalSectionsTakeTheStructDefaults) {
  const ScenarioLoad load = parse_scenario(kMinimal, "some/dir/my-case.json", "");
  const Scenario& s = load.scenario;
  EXPECT_TRUE(load.warnings.empty());
  EXPECT_EQ(s.name, "my-case");
  EXPECT_EQ(s.description, "");
  EXPECT_DOUBLE_EQ(s.map.resolution, 0.05);
  EXPECT_DOUBLE_EQ(s.map.origin.x(), 0.0);
  EXPECT_TRUE(s.map.obstacles.empty());
  EXPECT_TRUE(s.map.raster.empty());
  EXPECT_EQ(s.start_mode, Mode::ackermann);
  EXPECT_FALSE(s.goal_mode.has_value());
  EXPECT_EQ(json(scenario_to_json(s)["robot"]), robot_to_json(RobotParams{}));
  EXPECT_EQ(json(scenario_to_json(s)["planner"]), planner_to_json(PlannerConfig{}));
  EXPECT_EQ(parse_scenario(kMinimal, "", "").scenario.name, "scenario");
}

TEST(ScenarioUnits, AnglesAreDegreesInJsonAndRadiansInTheStructs) {
  json j = json::parse(kMinimal);
  j["robot"] = {{"max_steer_deg", 45}, {"max_steer_rate_deg", 180}};
  j["planner"] = {{"spin_step_deg", 90}};
  j["goal"]["tolerance"] = {{"theta_deg", 45}};
  const Scenario s = parse_scenario(j.dump(), "", "").scenario;
  EXPECT_DOUBLE_EQ(s.robot.max_steer, kPi / 4);
  EXPECT_DOUBLE_EQ(s.robot.max_steer_rate, kPi);
  EXPECT_DOUBLE_EQ(s.planner.spin_step, kPi / 2);
  EXPECT_DOUBLE_EQ(s.goal_tolerance.heading, kPi / 4);
  // Table I's 30° is written back as 30, not 29.999999999999996.
  EXPECT_EQ(robot_to_json(RobotParams{})["max_steer_deg"].dump(), "30.0");
  EXPECT_EQ(robot_to_json(RobotParams{})["max_steer_rate_deg"].get<double>(), 360.0);
}

TEST(ScenarioGoal, ExactByDefault) {
  const Scenario s = parse_scenario(kMinimal, "", "").scenario;
  EXPECT_EQ(s.goal_tolerance.xy, 0.0);
  EXPECT_EQ(s.goal_tolerance.heading, 0.0);
  EXPECT_FALSE(s.goal_tolerance.any_heading);
}

TEST(ScenarioGoal, AnAbsentOrNullThetaAcceptsAnyHeading) {
  for (const bool null_theta : {false, true}) {
    json j = json::parse(kMinimal);
    if (null_theta) j["goal"]["theta"] = nullptr;
    else j["goal"].erase("theta");
    const ScenarioLoad load = parse_scenario(j.dump(), "", "");
    EXPECT_TRUE(load.scenario.goal_tolerance.any_heading);
    EXPECT_TRUE(load.warnings.empty()) << all(load.warnings);
    // Written back as null, and read back the same.
    const json back = scenario_to_json(load.scenario);
    EXPECT_TRUE(back["goal"]["theta"].is_null());
    EXPECT_TRUE(parse_scenario(back.dump(), "", "").scenario.goal_tolerance.any_heading);
  }
}

TEST(ScenarioGoal, ToleranceGivesARegionInMetresAndDegrees) {
  json j = json::parse(kMinimal);
  j["goal"]["tolerance"] = {{"xy", 1.0}, {"theta_deg", 15}};
  const Scenario s = parse_scenario(j.dump(), "", "").scenario;
  EXPECT_EQ(s.goal_tolerance.xy, 1.0);
  EXPECT_DOUBLE_EQ(s.goal_tolerance.heading, deg_to_rad(15));
  EXPECT_FALSE(s.goal_tolerance.any_heading);
  EXPECT_EQ(scenario_to_json(s)["goal"]["tolerance"], json({{"xy", 1.0}, {"theta_deg", 15.0}}));
  // A heading tolerance on a goal without a heading means nothing: a warning says so.
  j["goal"]["theta"] = nullptr;
  const ScenarioLoad any = parse_scenario(j.dump(), "", "");
  EXPECT_TRUE(any.scenario.goal_tolerance.any_heading);
  EXPECT_TRUE(has_issue(any.warnings, "goal.tolerance.theta_deg", "ignored: the goal has no theta")) << all(any.warnings);
  j["goal"]["tolerance"] = {{"xy", 0.5}, {"heading", 3}};
  EXPECT_TRUE(has_issue(validate_scenario(j.dump(), "", "").errors, "goal.tolerance.heading", "unknown key"));
}

TEST(ScenarioGoal, TheRetiredParallelToleranceWarnsAndSaysWhatReplacedIt) {
  json j = json::parse(kMinimal);
  j["planner"] = {{"parallel_heading_tolerance_deg", 1.0}};
  const ScenarioLoad load = parse_scenario(j.dump(), "", "");
  EXPECT_TRUE(has_issue(load.warnings, "planner.parallel_heading_tolerance_deg", "goal.tolerance.theta_deg"))
      << all(load.warnings);
  EXPECT_EQ(load.warnings.size(), 1u);
  EXPECT_FALSE(planner_to_json(load.scenario.planner).contains("parallel_heading_tolerance_deg"));
}

TEST(ScenarioUnits, IntegralFloatsAreAcceptedForIntegers) {
  json j = json::parse(kMinimal);
  j["planner"] = {{"theta_bins", 36.0}};
  EXPECT_EQ(parse_scenario(j.dump(), "", "").scenario.planner.theta_bins, 36);
}

// --- round trip -------------------------------------------------------------------------------------

Scenario everything_set() {
  Scenario s;
  s.name = "round-trip";
  s.description = "every field away from its default";
  s.map.width = 12.5;
  s.map.height = 7.25;
  s.map.resolution = 0.25;
  s.map.origin = Vec2(-1.5, 0.5);
  s.map.obstacles = {RectObstacle{1.0, 2.0, 0.5, 0.75}, CircleObstacle{3.0, 4.0, 0.3},
                     PolygonObstacle{{Vec2(5, 1), Vec2(7, 1), Vec2(7, 3), Vec2(6, 2), Vec2(5, 3)}}};
  s.map.raster_cols = 50;
  s.map.raster_rows = 29;
  for (int i = 0; i < 50 * 29; ++i) s.map.raster.push_back(static_cast<std::uint8_t>((i * 7919 % 13) < 4));
  s.start = {1.1, 2.2, -0.3};
  s.start_mode = Mode::lateral;
  s.goal = {3.3, 4.4, 2.9};
  s.goal_mode = Mode::parallel;
  s.goal_tolerance = {0.35, deg_to_rad(12.5), false};
  RobotParams& r = s.robot;
  r.length = 1.2;
  r.width = 0.7;
  r.wheelbase = 0.8;
  r.track = 0.6;
  r.max_steer = deg_to_rad(25.5);
  r.max_steer_rate = deg_to_rad(200.0);
  r.v_ref = 0.8;
  r.dt = 0.25;
  r.t_switch = 0.7;
  r.a_max = 1.5;
  PlannerConfig& p = s.planner;
  p.modes = {Mode::parallel, Mode::spin, Mode::lateral};
  p.mode_selection = ModeSelection::all;
  p.heuristic = HeuristicKind::admissible;
  p.objective = Objective::time;
  p.weights = {2.5, 1.5, 0.5, 3.0};
  p.xy_resolution = 0.15;
  p.theta_bins = 90;
  p.steer_samples = 7;
  p.parallel_directions = 24;
  p.single_mode_search = false;
  p.connection_curves = 2;
  p.improvement_ratio = 0.25;
  p.improvement_min_expansions = 77;
  p.max_gap = 0.125;
  p.refine = false;
  p.refine_reach = 3.5;
  p.spin_step = deg_to_rad(7.5);
  p.analytic_expansion_distance = 4.0;
  p.analytic_expansion_ratio = 2.5;
  p.heuristic_weight = 1.25;
  p.max_expansions = 1234;
  p.time_limit_ms = 777.5;
  p.trace_limit = 55;
  trajectory::TrajectoryOptions& t = s.trajectory;
  t.enabled = false;
  t.smooth = false;
  t.v_max = 0.6;
  t.sample_period = 0.02;
  t.smoothing.smoothing_length = 0.4;
  t.smoothing.knot_spacing = 0.08;
  t.smoothing.free_clearance = 0.3;
  return s;
}

void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.map.width, b.map.width);
  EXPECT_EQ(a.map.height, b.map.height);
  EXPECT_EQ(a.map.resolution, b.map.resolution);
  EXPECT_EQ(a.map.origin, b.map.origin);
  ASSERT_EQ(a.map.obstacles.size(), b.map.obstacles.size());
  for (std::size_t i = 0; i < a.map.obstacles.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_EQ(a.map.obstacles[i].index(), b.map.obstacles[i].index());
    if (const auto* r = std::get_if<RectObstacle>(&a.map.obstacles[i])) {
      const auto& q = std::get<RectObstacle>(b.map.obstacles[i]);
      EXPECT_EQ(std::tie(r->x, r->y, r->w, r->h), std::tie(q.x, q.y, q.w, q.h));
    } else if (const auto* c = std::get_if<CircleObstacle>(&a.map.obstacles[i])) {
      const auto& q = std::get<CircleObstacle>(b.map.obstacles[i]);
      EXPECT_EQ(std::tie(c->x, c->y, c->r), std::tie(q.x, q.y, q.r));
    } else {
      EXPECT_EQ(std::get<PolygonObstacle>(a.map.obstacles[i]).points, std::get<PolygonObstacle>(b.map.obstacles[i]).points);
    }
  }
  EXPECT_EQ(a.map.raster_cols, b.map.raster_cols);
  EXPECT_EQ(a.map.raster_rows, b.map.raster_rows);
  EXPECT_EQ(a.map.raster, b.map.raster);
  EXPECT_EQ(std::tie(a.start.x, a.start.y, a.start.theta), std::tie(b.start.x, b.start.y, b.start.theta));
  EXPECT_EQ(a.start_mode, b.start_mode);
  EXPECT_EQ(std::tie(a.goal.x, a.goal.y, a.goal.theta), std::tie(b.goal.x, b.goal.y, b.goal.theta));
  EXPECT_EQ(a.goal_mode, b.goal_mode);
  EXPECT_EQ(std::tie(a.goal_tolerance.xy, a.goal_tolerance.heading, a.goal_tolerance.any_heading),
            std::tie(b.goal_tolerance.xy, b.goal_tolerance.heading, b.goal_tolerance.any_heading));
  const RobotParams &r = a.robot, &q = b.robot;
  EXPECT_EQ(std::tie(r.length, r.width, r.wheelbase, r.track, r.v_ref, r.dt, r.t_switch, r.a_max),
            std::tie(q.length, q.width, q.wheelbase, q.track, q.v_ref, q.dt, q.t_switch, q.a_max));
  EXPECT_EQ(r.max_steer, q.max_steer);
  EXPECT_EQ(r.max_steer_rate, q.max_steer_rate);
  const PlannerConfig &p = a.planner, &o = b.planner;
  EXPECT_EQ(p.modes, o.modes);
  EXPECT_EQ(p.mode_selection, o.mode_selection);
  EXPECT_EQ(p.heuristic, o.heuristic);
  EXPECT_EQ(p.objective, o.objective);
  EXPECT_EQ(std::tie(p.weights.reverse, p.weights.steer, p.weights.steer_change, p.weights.direction_change),
            std::tie(o.weights.reverse, o.weights.steer, o.weights.steer_change, o.weights.direction_change));
  EXPECT_EQ(p.xy_resolution, o.xy_resolution);
  EXPECT_EQ(std::tie(p.theta_bins, p.steer_samples, p.parallel_directions, p.max_expansions, p.trace_limit),
            std::tie(o.theta_bins, o.steer_samples, o.parallel_directions, o.max_expansions, o.trace_limit));
  EXPECT_EQ(std::tie(p.single_mode_search, p.connection_curves, p.improvement_min_expansions),
            std::tie(o.single_mode_search, o.connection_curves, o.improvement_min_expansions));
  EXPECT_EQ(p.improvement_ratio, o.improvement_ratio);
  EXPECT_EQ(std::tie(p.max_gap, p.refine, p.refine_reach), std::tie(o.max_gap, o.refine, o.refine_reach));
  EXPECT_EQ(p.spin_step, o.spin_step);
  EXPECT_EQ(p.analytic_expansion_distance, o.analytic_expansion_distance);
  EXPECT_EQ(p.analytic_expansion_ratio, o.analytic_expansion_ratio);
  EXPECT_EQ(p.heuristic_weight, o.heuristic_weight);
  EXPECT_EQ(p.time_limit_ms, o.time_limit_ms);
  const trajectory::TrajectoryOptions &t = a.trajectory, &u = b.trajectory;
  EXPECT_EQ(std::tie(t.enabled, t.smooth, t.v_max, t.sample_period), std::tie(u.enabled, u.smooth, u.v_max, u.sample_period));
  EXPECT_EQ(std::tie(t.smoothing.smoothing_length, t.smoothing.knot_spacing, t.smoothing.free_clearance),
            std::tie(u.smoothing.smoothing_length, u.smoothing.knot_spacing, u.smoothing.free_clearance));
}

TEST(ScenarioRoundTrip, ScenarioToJsonAndBackPreservesEveryField) {
  const Scenario original = everything_set();
  const json j = scenario_to_json(original);
  const ScenarioLoad back = parse_scenario(j.dump(2), "rt.json", "");
  EXPECT_TRUE(back.warnings.empty()) << all(back.warnings);
  expect_same(original, back.scenario);
  EXPECT_EQ(scenario_to_json(back.scenario), j);
}

TEST(ScenarioRoundTrip, EveryExampleSurvivesARoundTrip) {
  for (const std::string& file : example_files()) {
    SCOPED_TRACE(file);
    const Scenario s = load_scenario_file(file).scenario;
    // The export is self-contained (a ROS map's raster is embedded), so it parses from anywhere.
    const ScenarioLoad back = parse_scenario(scenario_to_json(s).dump(), "exported.json", "/nonexistent");
    EXPECT_TRUE(back.warnings.empty()) << all(back.warnings);
    expect_same(s, back.scenario);
  }
}

// --- bad input --------------------------------------------------------------------------------------

const json& base_document() {
  static const json base = json::parse(R"({
    "name": "base",
    "map": {"width": 20.0, "height": 20.0, "resolution": 0.05,
            "obstacles": [{"type": "rect", "x": 2, "y": 0, "w": 0.2, "h": 18},
                          {"type": "polygon", "points": [[10, 10], [11, 10], [10, 11]]},
                          {"type": "circle", "x": 5, "y": 5, "r": 0.5}]},
    "start": {"x": 1.0, "y": 1.0, "theta": 0.0, "mode": "ackermann"},
    "goal": {"x": 18.0, "y": 18.0, "theta": 1.5708},
    "robot": {"length": 1.0, "width": 0.62, "max_steer_deg": 30},
    "planner": {"modes": ["ackermann", "lateral", "parallel"]}
  })");
  return base;
}

std::string patched(const std::function<void(json&)>& patch) {
  json j = base_document();
  patch(j);
  return j.dump(2);
}

/// The base document with values set to raw JSON text (for what a json value cannot hold, such as 1e999):
/// `patch` sets each such value to the string "@RAW<i>@", which is then replaced by raw[i].
std::string raw(const std::function<void(json&)>& patch, const std::vector<std::string>& raw_texts) {
  std::string text = patched(patch);
  for (std::size_t i = 0; i < raw_texts.size(); ++i) {
    const std::string marker = "\"@RAW" + std::to_string(i) + "@\"";
    const std::size_t at = text.find(marker);
    EXPECT_NE(at, std::string::npos) << marker;
    if (at != std::string::npos) text.replace(at, marker.size(), raw_texts[i]);
  }
  return text;
}

// The tiny ROS map in tests/data spans x -1..1, y 2..3.5: move start and goal into it.
void into_tiny_map(json& j) {
  j["start"] = {{"x", -0.5}, {"y", 2.5}, {"theta", 0}};
  j["goal"] = {{"x", 0.5}, {"y", 3.0}, {"theta", 0}};
}

struct BadCase {
  const char* what;
  std::string text;
  std::string path;
  std::string message_part;
  std::string file = "scenarios/case.json";
};

std::vector<BadCase> bad_cases() {
  return {
      {"missing field", patched([](json& j) { j["map"].erase("width"); }), "map.width", "missing (required)"},
      {"missing section", patched([](json& j) { j.erase("start"); }), "start", "missing (required)"},
      {"missing start theta", patched([](json& j) { j["start"].erase("theta"); }), "start.theta", "missing (required)"},
      {"wrong type", patched([](json& j) { j["map"]["width"] = "20 m"; }), "map.width",
       "must be a number, got the string \"20 m\""},
      {"boolean is not a number", patched([](json& j) { j["start"]["x"] = true; }), "start.x",
       "must be a number, got a boolean"},
      {"section of the wrong type", patched([](json& j) { j["map"] = json::array(); }), "map",
       "must be an object, got an array"},
      {"1e999 is not finite", raw([](json& j) { j["map"]["resolution"] = "@RAW0@"; }, {"1e999"}), "map.resolution",
       "must be a finite number, got a number too large for a double (1e999)"},
      {"-1e999 in an array", raw([](json& j) { j["map"]["obstacles"][1]["points"][0][0] = "@RAW0@"; }, {"-1e999"}),
       "map.obstacles[1].points[0][0]",
       "finite number"},
      {"negative resolution", patched([](json& j) { j["map"]["resolution"] = -0.05; }), "map.resolution",
       "must be ≥ 0.001 and ≤ 100, got -0.05"},
      {"zero height", patched([](json& j) { j["map"]["height"] = 0; }), "map.height", "must be ≥ 0.001"},
      {"polygon with 2 points", patched([](json& j) { j["map"]["obstacles"][1]["points"].erase(2); }),
       "map.obstacles[1].points", "at least 3 points, got 2"},
      {"mistyped point", patched([](json& j) { j["map"]["obstacles"][1]["points"][1] = {"a", 1}; }),
       "map.obstacles[1].points[1][0]", "must be a number"},
      {"point with 3 values", patched([](json& j) { j["map"]["obstacles"][1]["points"][2] = {1, 2, 3}; }),
       "map.obstacles[1].points[2]", "must be a point [x, y], got an array of 3 values"},
      {"circle r = 0", patched([](json& j) { j["map"]["obstacles"][2]["r"] = 0; }), "map.obstacles[2].r",
       "must be > 0"},
      {"rect w < 0", patched([](json& j) { j["map"]["obstacles"][0]["w"] = -1; }), "map.obstacles[0].w",
       "must be > 0"},
      {"unknown obstacle type", patched([](json& j) { j["map"]["obstacles"][0]["type"] = "triangle"; }),
       "map.obstacles[0].type", "unknown obstacle type \"triangle\""},
      {"obstacle without type", patched([](json& j) { j["map"]["obstacles"][2].erase("type"); }),
       "map.obstacles[2].type", "missing"},
      {"obstacles not an array", patched([](json& j) { j["map"]["obstacles"] = json::object(); }), "map.obstacles",
       "must be an array of obstacles"},
      {"4001 x 4000 cells",
       patched([](json& j) {
         j["map"]["width"] = 200.05;
         j["map"]["height"] = 200.0;
       }),
       "map", "4001 × 4000 cells"},
      {"start outside the map", patched([](json& j) { j["start"]["x"] = 25.0; }), "start.x",
       "25 is outside the map (x from 0 to 20)"},
      {"goal outside the map", patched([](json& j) { j["goal"]["y"] = -0.5; }), "goal.y", "outside the map"},
      {"unknown mode in planner.modes", patched([](json& j) { j["planner"]["modes"][1] = "sideways"; }),
       "planner.modes[1]", "unknown mode \"sideways\" (expected one of ackermann, lateral, parallel, spin)"},
      {"unknown start mode", patched([](json& j) { j["start"]["mode"] = "crab"; }), "start.mode",
       "unknown mode \"crab\""},
      {"goal.mode not enabled", patched([](json& j) { j["goal"]["mode"] = "spin"; }), "goal.mode",
       "\"spin\" is not enabled in planner.modes (ackermann, lateral, parallel)"},
      {"default start mode not enabled",
       patched([](json& j) {
         j["start"].erase("mode");
         j["planner"]["modes"] = json::array({"lateral"});
       }),
       "start.mode", "ackermann is the default when start.mode is not given"},
      {"mode listed twice", patched([](json& j) { j["planner"]["modes"] = json::array({"lateral", "lateral"}); }),
       "planner.modes[1]", "\"lateral\" is listed more than once"},
      {"empty modes", patched([](json& j) { j["planner"]["modes"] = json::array(); }), "planner.modes",
       "at least one mode"},
      {"theta_bins too small", patched([](json& j) { j["planner"]["theta_bins"] = 4; }), "planner.theta_bins",
       "an integer from 8 to 3600, got 4"},
      {"theta_bins not integral", patched([](json& j) { j["planner"]["theta_bins"] = 72.5; }),
       "planner.theta_bins", "must be an integer from 8 to 3600, got the number 72.5"},
      {"steer_samples 0", patched([](json& j) { j["planner"]["steer_samples"] = 0; }), "planner.steer_samples",
       "from 1 to 101"},
      {"max_expansions beyond int", patched([](json& j) { j["planner"]["max_expansions"] = 10000000000LL; }),
       "planner.max_expansions", "must be an integer from 1 to 10000000, got 10000000000"},
      {"bad mode_selection", patched([](json& j) { j["planner"]["mode_selection"] = "some"; }),
       "planner.mode_selection", "must be \"all\" or \"heuristic\""},
      {"bad objective", patched([](json& j) { j["planner"]["objective"] = "fastest"; }), "planner.objective",
       "must be \"cost\" or \"time\", got \"fastest\""},
      {"objective not a string", patched([](json& j) { j["planner"]["objective"] = true; }), "planner.objective",
       "must be a string"},
      {"heuristic not a string", patched([](json& j) { j["planner"]["heuristic"] = 3; }), "planner.heuristic",
       "must be a string, got the number 3"},
      {"negative penalty", patched([](json& j) { j["planner"]["reverse_penalty"] = -1; }),
       "planner.reverse_penalty", "must be ≥ 0"},
      {"time limit 0", patched([](json& j) { j["planner"]["time_limit_ms"] = 0; }), "planner.time_limit_ms",
       "must be ≥ 1 and ≤ 10000000, got 0"},
      {"spin step over 90", patched([](json& j) { j["planner"]["spin_step_deg"] = 91; }), "planner.spin_step_deg",
       "must be ≥ 0.5 and ≤ 90, got 91"},
      {"goal heading tolerance over 180", patched([](json& j) { j["goal"]["tolerance"] = {{"theta_deg", 181}}; }),
       "goal.tolerance.theta_deg", "must be ≥ 0 and ≤ 180"},
      {"negative goal position tolerance", patched([](json& j) { j["goal"]["tolerance"] = {{"xy", -0.1}}; }),
       "goal.tolerance.xy", "must be ≥ 0"},
      {"goal tolerance not an object", patched([](json& j) { j["goal"]["tolerance"] = 1.0; }), "goal.tolerance",
       "must be an object"},
      {"goal theta as text", patched([](json& j) { j["goal"]["theta"] = "north"; }), "goal.theta",
       "must be a number"},
      {"seed flag not a boolean", patched([](json& j) { j["planner"]["single_mode_search"] = 1; }),
       "planner.single_mode_search", "must be true or false"},
      {"five connection curves", patched([](json& j) { j["planner"]["connection_curves"] = 5; }),
       "planner.connection_curves", "must be an integer from 1 to 4"},
      {"negative improvement ratio", patched([](json& j) { j["planner"]["improvement_ratio"] = -1; }),
       "planner.improvement_ratio", "must be ≥ 0"},
      {"unknown heuristic", patched([](json& j) { j["planner"]["heuristic"] = "greedy"; }), "planner.heuristic",
       "must be \"paper\", \"cost\" or \"admissible\""},
      {"xy_resolution too fine for the map",
       patched([](json& j) {
         j["map"]["width"] = 40.0;
         j["planner"]["xy_resolution"] = 0.005;
       }),
       "planner.xy_resolution", "8000 × 4000 search cells"},
      {"xy_resolution below its range", patched([](json& j) { j["planner"]["xy_resolution"] = 0.001; }),
       "planner.xy_resolution", "must be ≥ 0.005 and ≤ 100, got 0.001"},
      {"max steer 90", patched([](json& j) { j["robot"]["max_steer_deg"] = 90; }), "robot.max_steer_deg",
       "must be ≥ 1 and ≤ 85, got 90"},
      {"negative t_switch", patched([](json& j) { j["robot"]["t_switch"] = -0.1; }), "robot.t_switch",
       "must be ≥ 0"},
      {"robot value as text", patched([](json& j) { j["robot"]["length"] = "1m"; }), "robot.length",
       "must be a number"},
      {"empty name", patched([](json& j) { j["name"] = ""; }), "name", "must not be empty"},
      {"description not text", patched([](json& j) { j["description"] = 5; }), "description", "must be a string"},
      {"duplicate key", raw([](json& j) { j["map"]["height"] = "@RAW0@"; }, {"20.0, \"height\": 20.0"}), "map.height",
       "key given more than once"},
      {"malformed JSON: trailing comma", "{\n  \"name\": \"x\",\n  \"map\": {\"width\": 20,}\n}", "",
       "invalid JSON at line 3, column 23: syntax error while parsing object key"},
      {"malformed JSON: truncated", base_document().dump(2).substr(0, 40), "", "invalid JSON at line"},
      {"not an object", "[1, 2]", "", "a scenario must be a JSON object, got an array"},
      {"raster runs do not add up",
       patched([](json& j) { j["map"]["raster"] = {{"cols", 400}, {"rows", 400}, {"runs", {1000, 5}}}; }),
       "map.raster.runs", "the runs cover 1005 cells; cols × rows = 160000"},
      {"raster size does not match", patched([](json& j) { j["map"]["raster"] = {{"cols", 40}, {"rows", 400}, {"runs", {160000}}}; }),
       "map.raster.cols", "must equal width / resolution = 400"},
      {"unreadable map image", patched([](json& j) { j["map"] = {{"image", "maps/no-such.yaml"}}; }), "map.image",
       "cannot read \"scenarios/maps/no-such.yaml\": No such file or directory"},
      {"image points at the PGM", patched([](json& j) { j["map"] = {{"image", "tiny.pgm"}}; }), "map.image",
       "is a PGM image; give the map_server YAML file"},
      {"width given with an image",
       patched([](json& j) {
         j["map"] = {{"image", "tiny.yaml"}, {"width", 20}};
         into_tiny_map(j);
       }),
       "map.width", "given by the map image"},
      {"rotated ROS origin", patched([](json& j) { j["map"] = {{"image", "rotated.yaml"}}; }), "origin",
       "rotated maps are not supported", "scenarios/rotated.yaml"},
      {"image file of a ROS map missing", patched([](json& j) { j["map"] = {{"image", "missing-image.yaml"}}; }),
       "image", "cannot read image", "scenarios/missing-image.yaml"},
      {"trajectory of the wrong type", patched([](json& j) { j["trajectory"] = true; }), "trajectory",
       "must be an object, got a boolean"},
      {"trajectory.smooth not a boolean", patched([](json& j) { j["trajectory"] = {{"smooth", 1}}; }),
       "trajectory.smooth", "must be true or false"},
      {"trajectory.v_max out of range", patched([](json& j) { j["trajectory"] = {{"v_max", 100}}; }),
       "trajectory.v_max", "must be"},
      {"trajectory.sample_period zero", patched([](json& j) { j["trajectory"] = {{"sample_period", 0}}; }),
       "trajectory.sample_period", "must be"},
      {"trajectory.knot_spacing too large", patched([](json& j) { j["trajectory"] = {{"knot_spacing", 5}}; }),
       "trajectory.knot_spacing", "must be"},
  };
}

TEST(ScenarioErrors, EachBadInputIsReportedOnceAtItsPath) {
  const std::vector<BadCase> cases = bad_cases();
  ASSERT_GE(cases.size(), 25u);
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    const ValidationReport report = validate_scenario(c.text, "scenarios/case.json", kData);
    EXPECT_FALSE(report.ok);
    ASSERT_EQ(report.errors.size(), 1u) << all(report.errors);
    const InputIssue& e = report.errors[0];
    EXPECT_EQ(e.file, c.file);
    EXPECT_EQ(e.path, c.path);
    EXPECT_NE(e.message.find(c.message_part), std::string::npos) << e.to_string();
    // parse_scenario throws the same issue.
    try {
      parse_scenario(c.text, "scenarios/case.json", kData);
      ADD_FAILURE() << "parse_scenario did not throw";
    } catch (const InputError& thrown) {
      ASSERT_EQ(thrown.issues().size(), 1u);
      EXPECT_EQ(thrown.issues()[0].to_string(), e.to_string());
    }
  }
}

TEST(ScenarioErrors, TheBaseDocumentOfTheTableIsValid) {
  const ValidationReport report = validate_scenario(base_document().dump(), "scenarios/case.json", kData);
  EXPECT_TRUE(report.ok) << all(report.errors);
  EXPECT_TRUE(report.warnings.empty()) << all(report.warnings);
}

TEST(ScenarioErrors, EveryErrorInADocumentIsReportedInOnePass) {
  const std::string text = patched([](json& j) {
    j["map"]["resolution"] = -1;
    j["map"]["obstacles"][2]["r"] = 0;
    j["start"]["theta"] = "north";
    j["robot"]["dt"] = 0;
    j["planner"]["theta_bins"] = 3;
    j["planner"]["modes"][0] = "hover";
  });
  const ValidationReport report = validate_scenario(text, "x.json", "");
  ASSERT_EQ(report.errors.size(), 6u) << all(report.errors);
  EXPECT_EQ(report.errors[0].to_string(), "x.json: map.resolution: must be ≥ 0.001 and ≤ 100, got -1");
  EXPECT_EQ(report.errors[1].path, "map.obstacles[2].r");
  EXPECT_EQ(report.errors[2].path, "start.theta");
  EXPECT_EQ(report.errors[3].path, "robot.dt");
  EXPECT_EQ(report.errors[4].path, "planner.modes[0]");
  EXPECT_EQ(report.errors[5].path, "planner.theta_bins");
  try {
    parse_scenario(text, "x.json", "");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().size(), 6u);
    EXPECT_EQ(std::string(e.what()).substr(0, std::string(e.what()).find('\n')),
              "x.json: map.resolution: must be ≥ 0.001 and ≤ 100, got -1");
  }
}

TEST(ScenarioErrors, EveryNumberTooLargeForADoubleIsReportedAtItsPath) {
  const std::string text = raw(
      [](json& j) {
        j["map"]["width"] = "@RAW0@";
        j["robot"]["max_steer_deg"] = "@RAW1@";
        j["planner"]["modes"][1] = "@RAW2@";
      },
      {"1e999", "-2e400", "1e99999"});
  const ValidationReport report = validate_scenario(text, "x.json", "");
  EXPECT_TRUE(has_issue(report.errors, "map.width", "got a number too large for a double (1e999)")) << all(report.errors);
  EXPECT_TRUE(has_issue(report.errors, "robot.max_steer_deg", "(-2e400)")) << all(report.errors);
  EXPECT_TRUE(has_issue(report.errors, "planner.modes[1]", "must be a string, got a number too large")) << all(report.errors);
  EXPECT_EQ(report.errors.size(), 3u) << all(report.errors);
}

TEST(ScenarioErrors, ValidateNeverThrowsOnGarbage) {
  const std::vector<std::string> inputs = {"", "   ", "\xff\xfe\x00", std::string(100000, '['), "null", "\"text\"",
                                           "{\"map\": 1e999}", "{\"a\": \"\xc3\x28\"}", std::string("{\"x\":") + '\0'};
  for (const std::string& in : inputs) {
    ValidationReport report;
    EXPECT_NO_THROW(report = validate_scenario(in, "g.json", ""));
    EXPECT_FALSE(report.ok);
    EXPECT_FALSE(report.errors.empty());
  }
}

TEST(ScenarioErrors, UnreadableScenarioFileIsAnInputError) {
  try {
    load_scenario_file(kData + "/no-such-scenario.json");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].file, kData + "/no-such-scenario.json");
    EXPECT_EQ(e.issues()[0].message, "cannot read file: No such file or directory");
  }
  const ValidationReport report = validate_scenario_file(kData);
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_EQ(report.errors[0].message, "cannot read file: is a directory");
}

// --- warnings ---------------------------------------------------------------------------------------

TEST(ScenarioErrors, UnknownKeysAtEveryLevelAreRefusedWithTheirPathAndASuggestion) {
  const std::string text = patched([](json& j) {
    j["version"] = 2;
    j["map"]["colour"] = "grey";
    j["map"]["obstacles"][1]["label"] = "shelf";
    j["start"]["heading"] = 0;
    j["goal"]["z"] = 0;
    j["robot"]["max_steer"] = 0.5;
    j["planner"]["stepsize"] = 0.2;
    j["planner"]["theta_bin"] = 72;
    j["planner"]["my key"] = 1;
    j["planner"]["time_limit"] = 100;
  });
  const ValidationReport report = validate_scenario(text, "scenarios/x.json", "");
  EXPECT_FALSE(report.ok);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"version", "unknown key"},
      {"map.colour", "unknown key"},
      {"map.obstacles[1].label", "unknown key"},
      {"start.heading", "unknown key"},
      {"goal.z", "unknown key"},
      {"robot.max_steer", "angles are given in degrees: did you mean \"max_steer_deg\"?"},
      {"planner.stepsize", "unknown key"},
      {"planner.theta_bin", "did you mean \"theta_bins\"?"},
      {"planner[\"my key\"]", "unknown key"},
      {"planner.time_limit", "did you mean \"time_limit_ms\"?"},
  };
  for (const auto& [path, part] : expected) EXPECT_TRUE(has_issue(report.errors, path, part)) << path << all(report.errors);
  EXPECT_EQ(report.errors.size(), expected.size()) << all(report.errors);
  EXPECT_TRUE(report.warnings.empty()) << all(report.warnings);
  bool found = false;
  for (const InputIssue& e : report.errors) found = found || e.to_string() == "scenarios/x.json: planner.stepsize: unknown key";
  EXPECT_TRUE(found);
  // parse_scenario refuses the same, every one of them.
  try {
    parse_scenario(text, "scenarios/x.json", "");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().size(), expected.size());
  }
}

TEST(ScenarioWarnings, SuspiciousButValidValuesWarn) {
  const std::string text = patched([](json& j) {
    j["start"]["theta"] = 90;                // degrees by mistake
    j["planner"]["steer_samples"] = 4;       // no straight driving
    j["robot"]["wheelbase"] = 1.2;           // wheels outside the body
    j["map"]["obstacles"][2]["x"] = 50;      // off the map
    j["map"]["obstacles"][1]["points"] = {{10, 10}, {11, 11}, {11, 10}, {10, 11}};  // a bow tie
  });
  const ValidationReport report = validate_scenario(text, "x.json", "");
  EXPECT_TRUE(report.ok) << all(report.errors);
  EXPECT_TRUE(has_issue(report.warnings, "start.theta", "theta is in radians")) << all(report.warnings);
  EXPECT_TRUE(has_issue(report.warnings, "planner.steer_samples", "leaves out driving straight"));
  EXPECT_TRUE(has_issue(report.warnings, "robot.wheelbase", "the wheels lie outside the collision footprint"));
  EXPECT_TRUE(has_issue(report.warnings, "map.obstacles[2]", "lies entirely outside the map"));
  EXPECT_TRUE(has_issue(report.warnings, "map.obstacles[1].points", "edges 0 and 2 touch or cross"));
  EXPECT_EQ(report.warnings.size(), 5u) << all(report.warnings);
}

TEST(ScenarioWarnings, NonConvexPolygonsAreFine) {
  const std::string text = patched([](json& j) {
    j["map"]["obstacles"][1]["points"] = {{10, 10}, {14, 10}, {14, 14}, {12, 11}, {10, 14}};
  });
  const ValidationReport report = validate_scenario(text, "x.json", "");
  EXPECT_TRUE(report.ok);
  EXPECT_TRUE(report.warnings.empty()) << all(report.warnings);
}

// --- overrides --------------------------------------------------------------------------------------

TEST(PlannerOverrides, ApplyTheSameKeysAndUnits) {
  PlannerConfig cfg;
  std::vector<InputIssue> warnings;
  apply_planner_overrides(cfg, json{{"modes", json::array({"ackermann"})}, {"heuristic", "admissible"}, {"spin_step_deg", 10}},
                          "--planner", warnings);
  EXPECT_EQ(cfg.modes, std::vector<Mode>{Mode::ackermann});
  EXPECT_EQ(cfg.heuristic, HeuristicKind::admissible);
  EXPECT_DOUBLE_EQ(cfg.spin_step, deg_to_rad(10.0));
  EXPECT_EQ(cfg.theta_bins, PlannerConfig{}.theta_bins);
  EXPECT_TRUE(warnings.empty());

  try {
    apply_planner_overrides(cfg, json{{"stepsize", 1}}, "overrides", warnings, "planner");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].to_string(), "overrides: planner.stepsize: unknown key");
  }
}

TEST(PlannerOverrides, BadOverridesThrowAndLeaveTheConfigUnchanged) {
  PlannerConfig cfg;
  std::vector<InputIssue> warnings;
  try {
    apply_planner_overrides(cfg, json{{"modes", json::array({"lateral", "warp"})}, {"theta_bins", 2}, {"xy_resolution", NAN}},
                            "--modes", warnings);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 3u) << e.what();
    EXPECT_TRUE(has_issue(e.issues(), "modes[1]", "unknown mode \"warp\""));
    EXPECT_TRUE(has_issue(e.issues(), "theta_bins", "from 8 to 3600"));
    EXPECT_TRUE(has_issue(e.issues(), "xy_resolution", "must be a finite number"));
  }
  EXPECT_EQ(cfg.modes, PlannerConfig{}.modes);
  EXPECT_THROW(apply_planner_overrides(cfg, json::array(), "--planner", warnings), InputError);
}

TEST(PlannerOverrides, CheckScenarioCatchesEndpointModesThatAreNoLongerEnabled) {
  Scenario s = parse_scenario(patched([](json& j) { j["goal"]["mode"] = "parallel"; }), "x.json", "").scenario;
  EXPECT_TRUE(scenario_consistency_issues(s, "x.json").empty());
  std::vector<InputIssue> warnings;
  apply_planner_overrides(s.planner, json{{"modes", json::array({"lateral"})}}, "--modes", warnings);
  try {
    check_scenario(s, "x.json");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 2u) << e.what();
    EXPECT_EQ(e.issues()[0].to_string(), "x.json: start.mode: \"ackermann\" is not enabled in planner.modes (lateral)");
    EXPECT_EQ(e.issues()[1].to_string(), "x.json: goal.mode: \"parallel\" is not enabled in planner.modes (lateral)");
  }
}

}  // namespace
}  // namespace quadsteer::io

namespace quadsteer::io {
namespace {

// The JS API's Planner reads a request's start and goal with the scenario reader's own code (read_plan_request).
TEST(PlanRequestSections, ReplaceTheScenariosStartAndGoalWholeWithTheReadersRulesAndMessages) {
  const Scenario s = parse_scenario(R"({"map": {"width": 10, "height": 5},
      "start": {"x": 1, "y": 1, "theta": 0, "mode": "lateral"},
      "goal": {"x": 9, "y": 4, "theta": 3.14, "mode": "parallel", "tolerance": {"xy": 0.3}}})",
                                    "s.json", "").scenario;
  std::vector<InputIssue> warnings;
  const PlanRequest same = read_plan_request(s, json::object(), "request", warnings);
  EXPECT_EQ(same.start_mode, Mode::lateral);
  EXPECT_DOUBLE_EQ(same.goal.pose.theta, 3.14);
  EXPECT_DOUBLE_EQ(same.goal.tolerance.xy, 0.3);
  EXPECT_TRUE(warnings.empty());

  // A goal replaces the section whole: no mode and no tolerance unless it gives them; no theta: any heading. A
  // position outside the map is the planner's out_of_map, not an error here; unknown keys are refused as in a file.
  const PlanRequest moved = read_plan_request(
      s, json::parse(R"({"start": {"x": -3, "y": 2, "theta": 1}, "goal": {"x": 5, "y": 2}})"), "request", warnings);
  EXPECT_EQ(moved.start_mode, Mode::ackermann);
  EXPECT_DOUBLE_EQ(moved.start.x, -3.0);
  EXPECT_TRUE(moved.goal.tolerance.any_heading);
  EXPECT_FALSE(moved.goal.mode.has_value());
  EXPECT_EQ(moved.goal.tolerance.xy, 0.0);
  EXPECT_TRUE(warnings.empty()) << all(warnings);
  try {
    read_plan_request(s, json::parse(R"({"goal": {"x": 5, "y": 2, "thetta": 1}})"), "request", warnings);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u) << all(e.issues());
    EXPECT_EQ(e.issues()[0].to_string(), "request: goal.thetta: unknown key; did you mean \"theta\"?");
  }

  try {
    read_plan_request(s, json::parse(R"({"start": {"x": "1", "y": 1, "theta": 0, "mode": "spin"}, "goal": 3})"),
                      "request", warnings);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string text = all(e.issues());
    EXPECT_TRUE(has_issue(e.issues(), "start.x", "must be a number, got the string \"1\"")) << text;
    EXPECT_TRUE(has_issue(e.issues(), "start.mode", "spin")) << text;  // not among the enabled modes
    EXPECT_TRUE(has_issue(e.issues(), "goal", "must be an object")) << text;
    for (const InputIssue& issue : e.issues()) EXPECT_EQ(issue.file, "request") << text;
  }
}

}  // namespace
}  // namespace quadsteer::io
