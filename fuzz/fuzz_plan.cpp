// libFuzzer target 2: parse, then plan whatever the reader accepts, on a small budget, and check every success
// against what it claims without trusting the planner's own check: the path starts at the start, ends in the
// goal region, every waypoint is finite, keeps the robot rectangle inside the map and off every obstacle's exact
// shape, and consecutive waypoints are no farther apart than the waypoint spacing allows.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/obstacle.hpp"
#include "quadsteer/planner.hpp"

namespace {

using namespace quadsteer;

[[noreturn]] void violated(const char* what, const Scenario& s) {
  std::fprintf(stderr, "invariant violated on a successful plan of '%s': %s\n", s.name.c_str(), what);
  std::abort();
}

bool finite(const Pose& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

void check_success(const Scenario& s, const PlanResult& r) {
  const std::vector<Waypoint>& w = r.path.waypoints;
  if (w.empty()) violated("no waypoints", s);
  const Pose& first = w.front().pose;
  if (std::hypot(first.x - s.start.x, first.y - s.start.y) > 1e-9 ||
      std::abs(angle_difference(first.theta, s.start.theta)) > 1e-9)
    violated("the path does not start at the start", s);
  const Pose& last = w.back().pose;
  if (std::hypot(last.x - s.goal.x, last.y - s.goal.y) > s.goal_tolerance.xy + 1e-6)
    violated("the path ends outside the goal's position tolerance", s);
  if (!s.goal_tolerance.any_heading &&
      std::abs(angle_difference(last.theta, s.goal.theta)) > s.goal_tolerance.heading + 1e-6)
    violated("the path ends outside the goal's heading tolerance", s);
  if (s.goal_mode && w.back().mode != *s.goal_mode) violated("the path ends in another mode than goal.mode", s);
  const double x0 = s.map.origin.x(), y0 = s.map.origin.y();
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!finite(w[i].pose)) violated("a waypoint is not finite", s);
    const OrientedRect rect{{w[i].pose.x, w[i].pose.y}, w[i].pose.theta, s.robot.length / 2, s.robot.width / 2};
    for (const Vec2& c : rect.corners())
      if (c.x() < x0 || c.x() > x0 + s.map.width || c.y() < y0 || c.y() > y0 + s.map.height)
        violated("a waypoint's footprint leaves the map", s);
    for (const Obstacle& o : s.map.obstacles)
      if (intersects(rect, o)) violated("a waypoint's footprint hits an obstacle", s);
    // Waypoints are at most 5 cm of travel apart (docs/result-format.md); a spin moves no centre.
    if (i > 0 && std::hypot(w[i].pose.x - w[i - 1].pose.x, w[i].pose.y - w[i - 1].pose.y) > 0.05 + 1e-6)
      violated("consecutive waypoints jump", s);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  io::ScenarioLoad load;
  try {
    load = io::parse_scenario(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json", "/nonexistent");
  } catch (const InputError&) {
    return 0;
  }
  Scenario& s = load.scenario;
  // Small problems and budgets, so that the fuzzer tries many: a large map's set-up alone takes 100s of ms.
  if (s.map.width / s.map.resolution * (s.map.height / s.map.resolution) > 250000.0) return 0;
  s.planner.max_expansions = std::min(s.planner.max_expansions, 2000);
  s.planner.time_limit_ms = std::min(s.planner.time_limit_ms, 500.0);
  s.planner.trace_limit = std::min(s.planner.trace_limit, 100);
  const PlanResult r = plan_scenario(s);
  if (r.success) check_success(s, r);
  if (!r.success && r.reason == FailureReason::invalid_path) {
    std::fprintf(stderr, "the planner's own check refused its path: %s\n", r.message.c_str());
    std::abort();
  }
  return 0;
}
