#include "quadsteer/tools/benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace quadsteer {

TimedPlans time_plans(const HybridAStar& planner, const PlanRequest& request, int repeat) {
  if (repeat < 1) throw std::invalid_argument("repeat: must be at least 1");
  planner.plan(request);  // warm-up, untimed
  TimedPlans out;
  out.times_ms.reserve(static_cast<std::size_t>(repeat));
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    PlanResult result = planner.plan(request);
    const auto t1 = std::chrono::steady_clock::now();
    out.times_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (i == 0) out.first = std::move(result);
  }
  return out;
}

TimedTrajectories time_trajectories(const Path& path, const World& world, const trajectory::TrajectoryOptions& options,
                                    int repeat) {
  if (repeat < 1) throw std::invalid_argument("repeat: must be at least 1");
  trajectory::make_trajectory(path, world, options);  // warm-up, untimed
  TimedTrajectories out;
  out.times_ms.reserve(static_cast<std::size_t>(repeat));
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    trajectory::Trajectory result = trajectory::make_trajectory(path, world, options);
    const auto t1 = std::chrono::steady_clock::now();
    out.times_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (i == 0) out.first = std::move(result);
  }
  return out;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace quadsteer
