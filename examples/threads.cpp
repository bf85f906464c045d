// docs/cpp-api.md, "Threads": one World and one HybridAStar shared by several threads, each calling plan() (and
// trajectory::make_trajectory) for its share of the requests. The results must equal the sequential ones exactly,
// bit for bit: plan() is const, keeps its per-plan state in the call, and the core has no global mutable state.
// Run once under ThreadSanitizer (docs/cpp-api.md says how). Times are printed, never checked. A failed check exits
// 1 with a message.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "quadsteer/plan/planner.hpp"
#include "quadsteer/trajectory/trajectory.hpp"

#include "check.hpp"

using namespace quadsteer;

namespace {

using example::check;

using example::ms_since;

/// A 24 m × 24 m field of posts: a lattice of circles, every other row shifted, some left out.
MapSpec post_field() {
  MapSpec map;
  map.width = 24.0;
  map.height = 24.0;
  map.resolution = 0.05;
  for (int row = 1; row < 6; ++row)
    for (int col = 1; col < 6; ++col)
      if ((row * 7 + col * 3) % 5 != 0)
        map.obstacles.push_back(CircleObstacle{4.0 * col + (row % 2 ? 1.0 : -1.0), 4.0 * row, 0.7});
  return map;
}

/// Corner to corner and across, in both directions, with different headings.
std::vector<PlanRequest> requests() {
  const std::vector<Pose> spots{{2.0, 2.0, 0.0}, {22.0, 2.0, kPi / 2}, {22.0, 22.0, kPi}, {2.0, 22.0, -kPi / 2},
                                {12.0, 2.0, 0.0}, {12.0, 22.0, 0.0}};
  std::vector<PlanRequest> out;
  for (std::size_t a = 0; a < spots.size(); ++a)
    for (std::size_t b = 0; b < spots.size(); ++b)
      if (a != b && (a + b) % 2 == 1) {
        PlanRequest r;
        r.start = spots[a];
        r.goal.pose = spots[b];
        out.push_back(r);
      }
  return out;
}

bool same_pose(const Pose& a, const Pose& b) { return a.x == b.x && a.y == b.y && a.theta == b.theta; }

/// Equal in every number the caller reads, compared with == (no tolerance).
void check_identical(const PlanResult& a, const PlanResult& b, const std::string& what) {
  check(a.success == b.success && a.reason == b.reason && a.source == b.source, what + ": outcome");
  check(a.expansions == b.expansions && a.search.expansions == b.search.expansions &&
            a.search.stopped_by == b.search.stopped_by && a.search.converged == b.search.converged &&
            a.search.best_cost == b.search.best_cost && a.search.lower_bound == b.search.lower_bound &&
            a.first_cost == b.first_cost && a.first_expansions == b.first_expansions,
        what + ": search report");
  check(a.single_mode.has_value() == b.single_mode.has_value() &&
            (!a.single_mode || (a.single_mode->expansions == b.single_mode->expansions &&
                                a.single_mode->best_cost == b.single_mode->best_cost)),
        what + ": single-mode search report");
  const PathMetrics &ma = a.path.metrics, &mb = b.path.metrics;
  check(ma.length == mb.length && ma.cost == mb.cost && ma.switches == mb.switches && ma.reversals == mb.reversals,
        what + ": metrics");
  check(a.path.segments.size() == b.path.segments.size() && a.path.waypoints.size() == b.path.waypoints.size(),
        what + ": path size");
  for (std::size_t i = 0; i < a.path.waypoints.size(); ++i) {
    const Waypoint &wa = a.path.waypoints[i], &wb = b.path.waypoints[i];
    bool wheels = true;
    for (int k = 0; k < 4; ++k)
      wheels = wheels && wa.wheels[k].angle == wb.wheels[k].angle && wa.wheels[k].speed == wb.wheels[k].speed;
    check(same_pose(wa.pose, wb.pose) && wa.mode == wb.mode && wa.steer == wb.steer && wa.s == wb.s && wheels,
          what + ": waypoint " + std::to_string(i));
  }
}

void check_identical(const trajectory::Trajectory& a, const trajectory::Trajectory& b, const std::string& what) {
  check(a.samples.size() == b.samples.size() && a.metrics.execution_time == b.metrics.execution_time,
        what + ": trajectory size and time");
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    check(a.samples[i].t == b.samples[i].t && same_pose(a.samples[i].pose, b.samples[i].pose) &&
              a.samples[i].speed == b.samples[i].speed && a.samples[i].wheels[0].angle == b.samples[i].wheels[0].angle,
          what + ": trajectory sample " + std::to_string(i));
}

}  // namespace

int main() {
  std::cout << std::fixed << std::setprecision(1);
  const std::vector<PlanRequest> requests = ::requests();
  const trajectory::TrajectoryOptions options;

  // [snippet:threads-world]
  const World world(post_field(), RobotParams{});
  const HybridAStar planner(world, PlannerConfig{});  // shared, read-only: plan() is const
  // [end-snippet]

  // The requests one after the other, on the same planner (this also warms the memory allocator and caches, so
  // that the threaded run below is not charged for first touches).
  const Clock::time_point t0 = Clock::now();
  std::vector<PlanResult> sequential;
  std::vector<trajectory::Trajectory> sequential_drives;
  for (const PlanRequest& request : requests) {
    sequential.push_back(planner.plan(request));
    sequential_drives.push_back(sequential.back().success
                                    ? trajectory::make_trajectory(sequential.back().path, world, options)
                                    : trajectory::Trajectory{});
  }
  const double sequential_ms = ms_since(t0);

  // Twice: fresh threads first pay for their memory (each gets its own malloc arena, whose pages are touched for the
  // first time), as a long-running pool of workers would once; the second round shows the steady state.
  double threaded_ms[2] = {0.0, 0.0};
  std::size_t threads_used = 0;
  int switches = 0;
  for (int round = 0; round < 2; ++round) {
    const Clock::time_point threaded_start = Clock::now();
    // [snippet:threads]
    std::vector<PlanResult> results(requests.size());
    std::vector<trajectory::Trajectory> drives(requests.size());
    const unsigned thread_count = 4;
    std::vector<std::thread> workers;
    for (unsigned t = 0; t < thread_count; ++t)
      workers.emplace_back([&, t] {
        for (std::size_t i = t; i < requests.size(); i += thread_count) {  // each thread writes its own slots
          results[i] = planner.plan(requests[i]);
          if (results[i].success) drives[i] = trajectory::make_trajectory(results[i].path, world, options);
        }
      });
    for (std::thread& worker : workers) worker.join();
    // [end-snippet]
    threaded_ms[round] = ms_since(threaded_start);

    switches = 0;
    for (std::size_t i = 0; i < requests.size(); ++i) {
      const std::string what = "round " + std::to_string(round) + ", request " + std::to_string(i);
      // Only the time limit makes a result depend on the machine; a plan it stopped cannot be compared.
      check(sequential[i].stopped_by() != StopCause::time && results[i].stopped_by() != StopCause::time,
            what + ": stopped by the time limit (a very slow machine or sanitizer?)");
      check(sequential[i].success, what + " plans");
      check_identical(results[i], sequential[i], what);
      check_identical(drives[i], sequential_drives[i], what);
      switches += results[i].path.metrics.switches;
    }
    threads_used = workers.size();
  }
  std::cout << requests.size() << " plans (" << switches << " mode switches in all), identical on " << threads_used
            << " threads and on one: " << threads_used << " threads " << threaded_ms[0] << " ms, again "
            << threaded_ms[1] << " ms; one after the other " << sequential_ms << " ms ("
            << std::thread::hardware_concurrency() << " hardware threads here)\n";
  return 0;
}
