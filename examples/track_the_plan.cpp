// docs/cpp-api.md, "Drive the trajectory": a scenario planned with a clearance margin, its trajectory driven by the
// simulated robot under the default disturbances, the errors read back, and the same run again from the same seed.
// A failed check exits 1 with a message.
#include <cstdio>

#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/tracking/tracker.hpp"

#include "check.hpp"

using namespace quadsteer;
using example::check;

int main() {
  // [snippet:track]
  Scenario s = io::load_scenario_file("scenarios/env2-s3.json").scenario;
  s.planner.clearance = 0.03;  // keep 3 cm from every obstacle: room for the robot to stray
  const PlanResult plan = plan_scenario(s);
  if (!plan.success || !plan.trajectory) return 1;

  const World world(s.map, s.robot);  // the true footprint: a tracked collision is judged on it
  tracking::TrackingOptions options;  // 100 Hz, disturbances "default", seed 1
  const tracking::TrackingResult run = tracking::track(*plan.trajectory, world, options);
  const tracking::TrackingMetrics& m = run.metrics;
  std::printf("%s: mean lateral %.1f cm, mean longitudinal %.1f cm, goal error %.1f cm, %.2f s against %.2f s\n",
              m.success ? "tracked" : "failed", 100 * m.overall.mean_lateral, 100 * m.overall.mean_longitudinal,
              100 * m.goal_position_error, m.completion_time, m.planned_time);
  // [end-snippet]

  check(plan.clearance == 0.03, "the plan keeps the clearance it was asked for");
  check(plan.trajectory->metrics.min_clearance >= 0.03 - 1e-9, "and its trajectory does, on the true footprint");
  check(m.success && !m.collision && m.settled, "the robot drives the plan");
  check(m.overall.mean_lateral <= 0.03 && m.overall.mean_longitudinal <= 0.05, "within the paper's hardware errors");
  check(m.min_clearance > 0.0, "without touching anything");
  int steps = 0;
  for (const tracking::ErrorStats& e : m.per_mode) steps += e.steps;
  check(steps == m.overall.steps && steps > 0, "every control step belongs to one mode");
  check(!run.samples.empty() && run.samples.back().t == m.completion_time, "the samples end where the robot stops");
  const tracking::TrackingResult again = tracking::track(*plan.trajectory, world, options);
  check(again.samples.size() == run.samples.size() && again.samples.back().pose.x == run.samples.back().pose.x &&
            again.metrics.overall.mean_lateral == m.overall.mean_lateral,
        "the same seed gives the same run");
  return 0;
}
