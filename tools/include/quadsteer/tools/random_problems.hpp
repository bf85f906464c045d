// Deterministic random planning problems for sweeps and property tests: parking lots, obstacle fields,
// winding corridors and mazes, each one a plain Scenario that any build (native or WebAssembly) generates
// identically from (seed, index).
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

#include "quadsteer/plan/scenario.hpp"

namespace quadsteer {

enum class ProblemKind { parking, field, corridor, maze };

/// "parking", "field", "corridor", "maze".
std::string_view kind_name(ProblemKind kind);

/// A small deterministic random source: std::mt19937_64 (fully specified by the standard) with our own
/// conversions (std::uniform_*_distribution are implementation-defined and differ between libstdc++ and
/// libc++, which the WebAssembly build uses), so the same seed gives the same problems on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed);

  /// [0, 1) with 53 random bits: (next() >> 11) · 2⁻⁵³.
  double uniform();
  /// [lo, hi) for lo < hi (lo + (hi − lo)·uniform(), kept below hi should rounding reach it); lo when lo == hi.
  double uniform(double lo, double hi);
  /// Uniform over lo … hi inclusive, without modulo bias (raw values below 2⁶⁴ mod (hi − lo + 1) are
  /// rejected); lo when hi < lo.
  int integer(int lo, int hi);
  /// true with probability p: uniform() < p, so chance(0) is never and chance(1) always true.
  bool chance(double p);
  /// The engine's next raw 64-bit output.
  std::uint64_t next();

 private:
  std::mt19937_64 engine_;
};

/// Which kind problem `index` is: parking, field, corridor, maze for index % 4 = 0, 1, 2, 3.
ProblemKind problem_kind(int index);

/// The seed of problem `index`'s own Random: splitmix64(splitmix64(seed) + index), so problem k does not
/// depend on how many problems were generated before it.
std::uint64_t problem_seed(std::uint64_t seed, int index);

/// Start and goal centres are at least this far apart [m].
constexpr double kMinProblemSeparation = 3.0;
/// Start and goal footprints keep at least this clearance [m] from every obstacle and from the map border:
/// they are checked as the robot's rectangle grown by it on every side.
constexpr double kPoseClearance = 0.05;

/// Problem `index` of the sweep with `seed` (kinds and layouts: docs in random_problems.cpp). Its map is
/// 10–40 m on a side (resolution 0.05 m, origin (0, 0), rect / circle / polygon obstacles, no raster).
/// Start and goal are collision-free for `robot` with kPoseClearance to spare (checked on the occupancy
/// grid, World(map, robot grown by the clearance).footprint(): inside_map and is_free), at least
/// kMinProblemSeparation apart, and connected through cells where the robot's centre can be (a necessary
/// condition for a path, not a sufficient one). The name is "sweep-<seed>-<index>-<kind>"; the description
/// says how the layout was made. Planner settings are `planner`, the robot `robot`; start mode ackermann
/// (or the first of planner.modes when ackermann is not enabled), no goal mode, every other field at its
/// default. Bigger robots than the default get proportionally bigger slots, lanes, corridors and maze cells.
/// Deterministic, never throws for finite inputs and never loops forever: the layout is regenerated a few
/// times if no start and goal fit, and as a last resort obstacles around the chosen poses are removed.
Scenario random_problem(std::uint64_t seed, int index, const RobotParams& robot = {},
                        const PlannerConfig& planner = {});

}  // namespace quadsteer
