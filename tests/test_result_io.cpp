// Result output: JSON (docs/result-format.md), CSV, and the SVG figures, on a path built by hand.
#include <gtest/gtest.h>

#include <limits>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadsteer/io/path_csv.hpp"
#include "quadsteer/io/result_json.hpp"
#include "quadsteer/io/svg.hpp"
#include "quadsteer/tracking/tracker.hpp"
#include "quadsteer/world/world.hpp"

using namespace quadsteer;
using nlohmann::json;

namespace {

const Robot kRobot{};
const CostModel kCost{CostWeights{}, kRobot};

/// ackermann forward arc → switch to lateral → lateral reverse → switch to parallel → parallel straight.
Path sample_path() {
  const Pose start{1.0, 1.5, 0.1};
  std::vector<PathElement> e;
  const MotionPiece arc = MotionPiece::steered(kRobot, Mode::ackermann, start, 1, deg_to_rad(20.0), 1.3);
  e.push_back(arc);
  e.push_back(ModeSwitch{arc.end(), Mode::ackermann, Mode::lateral});
  const MotionPiece side = MotionPiece::steered(kRobot, Mode::lateral, arc.end(), -1, deg_to_rad(-10.0), 0.7);
  e.push_back(side);
  e.push_back(ModeSwitch{side.end(), Mode::lateral, Mode::parallel});
  e.push_back(MotionPiece::parallel(side.end(), deg_to_rad(45.0), 0.0, 0.9));
  return make_path(start, Mode::ackermann, std::move(e), kRobot, kCost);
}

PlanResult sample_result() {
  PlanResult r;
  r.success = true;
  r.path = sample_path();
  r.expansions = 123;
  r.time_ms = 4.56789;
  return r;
}

Scenario sample_scenario() {
  Scenario s;
  s.name = "hand & made <test>";
  s.map.width = 6.0;
  s.map.height = 4.0;
  s.map.resolution = 0.1;
  s.map.obstacles = {RectObstacle{4.0, 0.0, 0.5, 1.5}, CircleObstacle{3.0, 3.2, 0.3},
                     PolygonObstacle{{{0.2, 3.0}, {1.0, 3.3}, {0.5, 3.8}}}};
  s.map.raster_cols = 4;
  s.map.raster_rows = 3;
  s.map.raster = {1, 1, 0, 1,  //
                  1, 1, 0, 0,  //
                  0, 0, 0, 1};
  s.start = {1.0, 1.5, 0.1};
  s.goal = s.start;
  s.planner.modes = {Mode::ackermann, Mode::lateral, Mode::parallel};
  return s;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(text);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// A minimal XML well-formedness check: tags balance and nest, attributes are quoted, text has no raw '<'
/// or unescaped '&'. Returns "" when well-formed, otherwise what is wrong.
std::string xml_problem(const std::string& x) {
  std::vector<std::string> open;
  std::size_t i = 0;
  if (x.compare(0, 5, "<?xml") == 0) i = x.find("?>") + 2;
  bool root_seen = false;
  while (i < x.size()) {
    if (x[i] != '<') {
      if (x[i] == '&') {
        const std::size_t semi = x.find(';', i);
        const std::string ent = x.substr(i, semi == std::string::npos ? 8 : semi - i + 1);
        if (ent != "&amp;" && ent != "&lt;" && ent != "&gt;" && ent != "&quot;" && ent != "&apos;")
          return "bad entity " + ent;
      }
      if (open.empty() && !std::isspace(static_cast<unsigned char>(x[i]))) return "text outside the root";
      ++i;
      continue;
    }
    const std::size_t end = x.find('>', i);
    if (end == std::string::npos) return "unterminated tag";
    std::string tag = x.substr(i + 1, end - i - 1);
    if (tag.find('<') != std::string::npos) return "'<' inside a tag";
    if (count(tag, "\"") % 2 != 0) return "unbalanced quotes in <" + tag + ">";
    if (!tag.empty() && tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return "mismatched </" + tag.substr(1) + ">";
      open.pop_back();
    } else {
      const bool self_closing = !tag.empty() && tag.back() == '/';
      const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
      if (name.empty()) return "empty tag name";
      if (open.empty() && root_seen) return "second root element <" + name + ">";
      root_seen = true;
      if (!self_closing) open.push_back(name);
    }
    i = end + 1;
  }
  if (!open.empty()) return "unclosed <" + open.back() + ">";
  return root_seen ? "" : "no root element";
}

}  // namespace

// ---- JSON ------------------------------------------------------------------------------------------

TEST(ResultJson, HasTheDocumentedTopLevelKeys) {
  const json j = io::plan_result_to_json(sample_result(), sample_scenario(), "multi-modal");
  for (const char* key : {"format_version", "success", "reason", "scenario", "label", "modes", "metrics", "segments",
                          "waypoints"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("trace"));  // only when the result carries one
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["reason"], "none");
  EXPECT_EQ(j["scenario"], "hand & made <test>");
  EXPECT_EQ(j["label"], "multi-modal");
  EXPECT_EQ(j["modes"], json({"ackermann", "lateral", "parallel"}));
  for (const char* key : {"length", "cost", "switches", "reversals", "expansions", "time_ms"})
    EXPECT_TRUE(j["metrics"].contains(key)) << key;
}

TEST(ResultJson, MetricsAreThePathsMetrics) {
  const PlanResult r = sample_result();
  const json m = io::plan_result_to_json(r, sample_scenario())["metrics"];
  EXPECT_EQ(m["length"].get<double>(), r.path.metrics.length);
  EXPECT_EQ(m["cost"].get<double>(), r.path.metrics.cost);
  EXPECT_EQ(m["switches"], 2);
  EXPECT_EQ(m["reversals"], 0);
  EXPECT_EQ(m["expansions"], 123);
  EXPECT_EQ(m["time_ms"].get<double>(), 4.56789);
}

TEST(ResultJson, CostTermsSumToTheCostOverallAndPerSegment) {
  const PlanResult r = sample_result();
  const json j = io::plan_result_to_json(r, sample_scenario());
  auto total = [](const json& t) {
    return t["length"].get<double>() + t["reverse"].get<double>() + t["steer"].get<double>() +
           t["steer_change"].get<double>() + t["direction_change"].get<double>() + t["switch"].get<double>();
  };
  const json& terms = j["metrics"]["cost_terms"];
  EXPECT_EQ(total(terms), j["metrics"]["cost"].get<double>());  // added in the documented order: exactly
  EXPECT_DOUBLE_EQ(terms["length"].get<double>(), 1.3 + 0.7 + 0.9);
  EXPECT_DOUBLE_EQ(terms["switch"].get<double>(), 2.0);  // two switches after moving, 1.0 each
  EXPECT_EQ(terms["reverse"].get<double>(), 0.0);        // lateral "reverse" pays no C_reverse
  // C_steer·|φ| per Δs: 20° over 1.3 m of Ackermann and 10° over 0.7 m of lateral.
  EXPECT_NEAR(terms["steer"].get<double>(), deg_to_rad(20.0) * 1.3 / 0.2 + deg_to_rad(10.0) * 0.7 / 0.2, 1e-12);
  double per_segment = 0.0;
  for (const json& seg : j["segments"]) {
    EXPECT_EQ(total(seg["cost_terms"]), seg["cost"].get<double>());
    per_segment += seg["cost"].get<double>();
  }
  EXPECT_NEAR(per_segment, j["metrics"]["cost"].get<double>(), 1e-12);
  EXPECT_EQ(j["segments"][0]["cost_terms"]["switch"].get<double>(), 0.0);  // a switch belongs to the segment it begins
  EXPECT_EQ(j["segments"][1]["cost_terms"]["switch"].get<double>(), 1.0);
}

TEST(ResultJson, TheSearchesExplainHowThePathWasFound) {
  PlanResult r = sample_result();
  r.source = PathSource::single_mode;
  r.first_cost = 12.5;
  r.first_expansions = 40;
  SearchReport single;
  single.modes = {Mode::ackermann};
  single.expansions = 80;
  single.found = true;
  single.first_expansions = 40;
  single.first_cost = 12.5;
  single.best_cost = 11.0;
  single.stopped_by = StopCause::improvement;
  single.lower_bound = 7.5;
  r.single_mode = single;
  r.search.modes = {Mode::ackermann, Mode::lateral};
  r.search.expansions = 43;
  r.search.converged = true;
  r.search.lower_bound = std::numeric_limits<double>::infinity();
  const json j = io::plan_result_to_json(r, sample_scenario());
  EXPECT_EQ(j["metrics"]["produced_by"], "single_mode");
  EXPECT_EQ(j["metrics"]["first_solution"], json({{"cost", 12.5}, {"expansions", 40}}));
  EXPECT_EQ(j["metrics"]["stopped_by"], "improvement");  // the main search ended by itself; the other did not
  EXPECT_EQ(j["searches"]["single_mode"]["modes"], json({"ackermann"}));
  EXPECT_EQ(j["searches"]["single_mode"]["best_cost"], 11.0);
  EXPECT_EQ(j["searches"]["single_mode"]["lower_bound"], 7.5);
  EXPECT_EQ(j["searches"]["main"]["found"], false);
  EXPECT_FALSE(j["searches"]["main"].contains("first_solution"));
  EXPECT_TRUE(j["searches"]["main"]["lower_bound"].is_null());  // nothing left to bound
  EXPECT_EQ(j["searches"]["main"]["converged"], true);
}

TEST(ResultJson, SegmentsListModeDirectionAndLength) {
  const json s = io::plan_result_to_json(sample_result(), sample_scenario())["segments"];
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0]["mode"], "ackermann");
  EXPECT_EQ(s[0]["direction"], 1);
  EXPECT_EQ(s[0]["length"].get<double>(), 1.3);
  EXPECT_EQ(s[1]["mode"], "lateral");
  EXPECT_EQ(s[1]["direction"], -1);
  EXPECT_EQ(s[1]["length"].get<double>(), 0.7);
  EXPECT_EQ(s[2]["mode"], "parallel");
}

TEST(ResultJson, OneEntryPerWaypointWithFourWheels) {
  const PlanResult r = sample_result();
  const json w = io::plan_result_to_json(r, sample_scenario())["waypoints"];
  ASSERT_EQ(w.size(), r.path.waypoints.size());
  for (const json& p : w) {
    for (const char* key : {"x", "y", "theta", "mode", "direction", "steer", "s", "wheels"})
      ASSERT_TRUE(p.contains(key)) << key;
    ASSERT_EQ(p["wheels"].size(), 4u);
    for (const json& wheel : p["wheels"]) {
      EXPECT_TRUE(wheel["angle"].is_number());
      EXPECT_TRUE(wheel["speed"].is_number());
    }
  }
  EXPECT_EQ(w.front()["s"].get<double>(), 0.0);
  EXPECT_EQ(w.back()["s"].get<double>(), r.path.metrics.length);
}

TEST(ResultJson, ASwitchIsTwoWaypointsWithTheSamePoseAndDifferentModes) {
  const json w = io::plan_result_to_json(sample_result(), sample_scenario())["waypoints"];
  std::vector<std::pair<std::string, std::string>> switches;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    if (w[i]["mode"] == w[i + 1]["mode"]) continue;
    EXPECT_EQ(w[i]["x"], w[i + 1]["x"]);
    EXPECT_EQ(w[i]["y"], w[i + 1]["y"]);
    EXPECT_EQ(w[i]["theta"], w[i + 1]["theta"]);
    EXPECT_EQ(w[i]["s"], w[i + 1]["s"]);
    switches.emplace_back(w[i]["mode"], w[i + 1]["mode"]);
  }
  const std::vector<std::pair<std::string, std::string>> expected{{"ackermann", "lateral"}, {"lateral", "parallel"}};
  EXPECT_EQ(switches, expected);
}

TEST(ResultJson, NumbersRoundTripExactlyThroughText) {
  const PlanResult r = sample_result();
  for (const int indent : {-1, 2}) {
    const json j = json::parse(io::plan_result_to_string(r, sample_scenario(), "", indent));
    const json& w = j["waypoints"];
    ASSERT_EQ(w.size(), r.path.waypoints.size());
    for (std::size_t i = 0; i < w.size(); ++i) {
      const Waypoint& e = r.path.waypoints[i];
      ASSERT_EQ(w[i]["x"].get<double>(), e.pose.x);
      ASSERT_EQ(w[i]["y"].get<double>(), e.pose.y);
      ASSERT_EQ(w[i]["theta"].get<double>(), e.pose.theta);
      ASSERT_EQ(w[i]["steer"].get<double>(), e.steer);
      ASSERT_EQ(w[i]["s"].get<double>(), e.s);
      for (int k = 0; k < 4; ++k) {
        ASSERT_EQ(w[i]["wheels"][k]["angle"].get<double>(), e.wheels[k].angle);
        ASSERT_EQ(w[i]["wheels"][k]["speed"].get<double>(), e.wheels[k].speed);
      }
    }
    EXPECT_EQ(j["metrics"]["cost"].get<double>(), r.path.metrics.cost);
  }
}

TEST(ResultJson, FailureHasReasonAndEmptyPath) {
  PlanResult r;
  r.reason = FailureReason::goal_in_collision;
  const json j = io::plan_result_to_json(r, sample_scenario());
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["reason"], "goal_in_collision");
  EXPECT_TRUE(j["waypoints"].empty());
  EXPECT_TRUE(j["segments"].empty());
  EXPECT_FALSE(j.contains("label"));
}

TEST(ResultJson, TraceIsWrittenWhenPresent) {
  PlanResult r = sample_result();
  r.trace = {{{1, 2, 0.5}, Mode::ackermann, -1}, {{1.2, 2, 0.5}, Mode::lateral, 0}};
  const json t = io::plan_result_to_json(r, sample_scenario())["trace"];
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[1]["mode"], "lateral");
  EXPECT_EQ(t[1]["parent"], 0);
  EXPECT_EQ(t[0]["parent"], -1);
  EXPECT_EQ(t[0]["theta"].get<double>(), 0.5);
}

TEST(ResultJson, GeneratedNodesAndConnectionsAreWrittenWithTheTrace) {
  PlanResult r = sample_result();
  r.trace = {{{1, 2, 0.5}, Mode::ackermann, -1}};
  r.trace_generated = {{{1, 2, 0.5}, Mode::ackermann, -1, 0, 1}, {{1.2, 2, 0.5}, Mode::lateral, 0, -1, -1}};
  r.trace_connections = {{0, Mode::lateral, "L+S+", 7.25, {{1, 2, 0.5}, {1.1, 2, 0.5}}}};
  const json j = io::plan_result_to_json(r, sample_scenario());
  const json& g = j["trace_generated"];
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0], (json{{"x", 1.0}, {"y", 2.0}, {"theta", 0.5}, {"mode", "ackermann"}, {"by", -1}, {"expanded", 0}, {"left", 1}}));
  EXPECT_EQ(g[1]["mode"], "lateral");
  EXPECT_EQ(g[1]["left"], -1);
  const json& c = j["trace_connections"];
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0]["expansion"], 0);
  EXPECT_EQ(c[0]["mode"], "lateral");
  EXPECT_EQ(c[0]["word"], "L+S+");
  EXPECT_EQ(c[0]["cost"].get<double>(), 7.25);
  EXPECT_EQ(c[0]["points"][1], (json{{"x", 1.1}, {"y", 2.0}, {"theta", 0.5}}));
  r.trace.clear();  // without a trace, none of the three
  const json none = io::plan_result_to_json(r, sample_scenario());
  EXPECT_FALSE(none.contains("trace_generated") || none.contains("trace_connections"));
}

// ---- CSV -------------------------------------------------------------------------------------------

TEST(PathCsv, HeaderThenOneRowPerWaypoint) {
  const Path p = sample_path();
  const std::vector<std::string> lines = split(io::path_to_csv(p), '\n');
  ASSERT_EQ(lines.size(), p.waypoints.size() + 1);
  EXPECT_EQ(lines[0],
            "s,x,y,theta,mode,direction,steer,fl_angle,fl_speed,fr_angle,fr_speed,rl_angle,rl_speed,rr_angle,rr_speed");
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(split(lines[i], ',').size(), 15u) << lines[i];
}

TEST(PathCsv, ValuesParseBackToTheSameDoubles) {
  const Path p = sample_path();
  const std::vector<std::string> lines = split(io::path_to_csv(p), '\n');
  for (std::size_t i = 0; i < p.waypoints.size(); ++i) {
    const std::vector<std::string> f = split(lines[i + 1], ',');
    const Waypoint& w = p.waypoints[i];
    auto d = [&](int k) { return std::strtod(f[k].c_str(), nullptr); };
    ASSERT_EQ(d(0), w.s);
    ASSERT_EQ(d(1), w.pose.x);
    ASSERT_EQ(d(2), w.pose.y);
    ASSERT_EQ(d(3), w.pose.theta);
    ASSERT_EQ(f[4], mode_name(w.mode));
    ASSERT_EQ(std::stoi(f[5]), w.direction);
    ASSERT_EQ(d(6), w.steer);
    for (int k = 0; k < 4; ++k) {
      ASSERT_EQ(d(7 + 2 * k), w.wheels[k].angle);
      ASSERT_EQ(d(8 + 2 * k), w.wheels[k].speed);
    }
  }
}

TEST(PathCsv, ExactNumberIsShortestThatRoundTrips) {
  EXPECT_EQ(io::exact_number(0.1), "0.1");
  EXPECT_EQ(io::exact_number(-2.5), "-2.5");
  EXPECT_EQ(io::exact_number(-0.0), "0");  // a CSV cell never reads "-0"
  EXPECT_EQ(io::exact_number(0.0), "0");
  EXPECT_EQ(io::exact_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(std::strtod(io::exact_number(kPi).c_str(), nullptr), kPi);
}

// ---- SVG -------------------------------------------------------------------------------------------

TEST(PlanSvg, IsWellFormedXml) {
  const PlanResult r = sample_result();
  const std::string svg = io::plan_svg(sample_scenario(), r, &r);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("hand &amp; made &lt;test&gt;"), std::string::npos);  // the title, escaped
}

TEST(PlanSvg, OnePathElementPerModeRun) {
  const PlanResult r = sample_result();
  const std::string svg = io::plan_svg(sample_scenario(), r, nullptr);
  EXPECT_EQ(count(svg, "class=\"run "), 3u);
  EXPECT_EQ(count(svg, "class=\"run mode-ackermann\""), 1u);
  EXPECT_EQ(count(svg, "class=\"run mode-lateral\""), 1u);
  EXPECT_EQ(count(svg, "class=\"run mode-parallel\""), 1u);
  EXPECT_EQ(count(svg, "class=\"switch\""), 2u);
  EXPECT_EQ(count(svg, "class=\"baseline\""), 0u);
  EXPECT_NE(svg.find("#d62728"), std::string::npos);  // lateral's colour
}

TEST(PlanSvg, MarksEachReversal) {
  const Pose start{1.0, 2.0, 0.0};
  const MotionPiece ahead = MotionPiece::steered(kRobot, Mode::ackermann, start, 1, 0.0, 1.0);
  const MotionPiece back = MotionPiece::steered(kRobot, Mode::ackermann, ahead.end(), -1, deg_to_rad(25.0), 0.8);
  PlanResult r;
  r.success = true;
  r.path = make_path(start, Mode::ackermann, {ahead, back}, kRobot, kCost);
  ASSERT_EQ(r.path.metrics.reversals, 1);
  const std::string svg = io::plan_svg(sample_scenario(), r, nullptr);
  EXPECT_EQ(count(svg, "class=\"cusp\""), 1u);
  EXPECT_EQ(count(svg, "class=\"run "), 1u);  // one mode run, whatever the direction
  EXPECT_EQ(io::plan_result_to_json(r, sample_scenario())["metrics"]["reversals"], 1);
}

TEST(PlanSvg, DrawsEveryObstacleAndMergesRasterCells) {
  const PlanResult r = sample_result();
  const std::string svg = io::plan_svg(sample_scenario(), r, &r);
  EXPECT_EQ(count(svg, "class=\"obstacle\""), 3u);
  EXPECT_EQ(count(svg, "class=\"raster\""), 1u);
  // Raster rows (bottom up): 1101 / 1100 / 0001 → rectangles [0,2)×rows 0–1, [3,4)×row 0, [3,4)×row 2.
  const std::size_t at = svg.find("class=\"raster\"");
  const std::string d = svg.substr(at, svg.find("/>", at) - at);
  EXPECT_EQ(count(d, "z"), 3u);
  EXPECT_EQ(count(svg, "class=\"baseline\""), 1u);
}

TEST(PlanSvg, FailedPlanStillDrawsTheMapWithTheReason) {
  PlanResult failed;
  failed.reason = FailureReason::no_path;
  const std::string svg = io::plan_svg(sample_scenario(), failed, &failed);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "class=\"run "), 0u);
  EXPECT_NE(svg.find("no path (no_path)"), std::string::npos);
}

TEST(PlanSvg, DrawsATrackedRunOverTheTrajectoryWithItsErrors) {
  Scenario s = sample_scenario();
  s.map.raster.clear();  // the hand-made raster is not the map's grid
  s.map.raster_cols = s.map.raster_rows = 0;
  const World world(s.map, s.robot);
  PlanResult r = sample_result();
  r.trajectory = trajectory::make_trajectory(r.path, world, s.trajectory);
  tracking::TrackingResult run = tracking::track(*r.trajectory, world, tracking::TrackingOptions{});
  ASSERT_FALSE(run.samples.empty());
  io::PlanFigureOptions options;
  options.tracking = &run;
  std::string svg = io::plan_svg(s, r, nullptr, options);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "class=\"tracked\""), 1u);
  EXPECT_EQ(count(svg, "class=\"error-plot\""), 1u);
  EXPECT_EQ(count(svg, "class=\"lateral-error\""), 1u);
  EXPECT_EQ(count(svg, "class=\"longitudinal-error\""), 1u);
  EXPECT_NE(svg.find(">Tracked (seed 1, noise default): "), std::string::npos);
  EXPECT_NE(svg.find(">tracked robot (seed 1, noise default)<"), std::string::npos);  // the legend
  // Without a baseline the run takes the baseline's header lines.
  EXPECT_EQ(svg.find("Hybrid A* (ackermann only)"), std::string::npos);
  EXPECT_EQ(svg.find("Execution time, Hybrid A*"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"tracked-collision\""), run.metrics.collision ? 1u : 0u);
  // A collision is marked where it happened, and in the legend.
  run.metrics.collision = true;
  run.metrics.collision_time = run.samples[run.samples.size() / 2].t;
  run.metrics.success = false;
  svg = io::plan_svg(s, r, nullptr, options);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "class=\"tracked-collision\""), 1u);
  EXPECT_NE(svg.find(">collision<"), std::string::npos);
  EXPECT_NE(svg.find("failed, collided at "), std::string::npos);
  // With a baseline the header keeps it; without a trajectory there is nothing to draw the run on.
  svg = io::plan_svg(s, r, &r, options);
  EXPECT_NE(svg.find("Hybrid A* (ackermann only)"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"tracked\""), 1u);
  r.trajectory.reset();
  svg = io::plan_svg(s, r, nullptr, options);
  EXPECT_EQ(count(svg, "class=\"tracked\""), 0u);
  EXPECT_EQ(count(svg, "class=\"error-plot\""), 0u);
}

TEST(CurvesSvg, OnePanelPerCurveWithItsPieces) {
  const ModalConnector connector(kRobot, CostWeights{});
  const Pose from{0, 0, 0}, to{2.0, 1.0, 0.0};
  std::vector<ModalCurve> curves;
  for (const Mode m : {Mode::ackermann, Mode::lateral, Mode::parallel, Mode::spin})
    curves.push_back(connector.connect(m, from, to));
  const std::string svg = io::curves_svg(curves, from, to, kRobot);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "<clipPath id=\"panel-clip-"), 4u);
  std::size_t pieces = 0;
  for (const ModalCurve& c : curves) pieces += c.exists ? c.pieces.size() : 0;
  EXPECT_EQ(count(svg, "class=\"piece "), pieces);
  EXPECT_NE(svg.find("no curve"), std::string::npos);  // spin cannot move the centre

  io::CurveFigureOptions overlay;
  overlay.overlay = true;
  const std::string one = io::curves_svg(curves, from, to, kRobot, overlay);
  EXPECT_EQ(xml_problem(one), "");
  EXPECT_EQ(count(one, "<clipPath id=\"panel-clip-"), 1u);
  EXPECT_EQ(count(one, "class=\"piece "), pieces);
}
