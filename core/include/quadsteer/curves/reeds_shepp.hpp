// Reeds–Shepp curves: the shortest paths of a car that can go forwards and backwards with a minimum turning radius.
// Mathematics: J. A. Reeds & L. A. Shepp, "Optimal paths for a car that goes both forwards and backwards",
// Pacific J. Math. 145(2), 1990, §8 formulas 8.1–8.11; S. M. LaValle, Planning Algorithms (2006), §15.3.2.
// Families, symmetries, tolerances, sampling convention and the measured speed: docs/reeds-shepp.md.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "quadsteer/kinematics/geometry.hpp"

namespace quadsteer::rs {

enum class Steer : std::int8_t { left, straight, right };

/// Signed curvature of a segment: +1/R for left, −1/R for right, 0 for straight.
inline double curvature(Steer steer, double radius) {
  return steer == Steer::left ? 1.0 / radius : steer == Steer::right ? -1.0 / radius : 0.0;
}

/// One piece of a path: an arc of the minimum turning radius or a straight line.
struct Segment {
  Steer steer = Steer::straight;
  double length = 0.0;  ///< signed arc length [m]; negative = driven in reverse
};

/// A Reeds–Shepp path: at most five segments, a plain value without heap storage.
struct Path {
  std::array<Segment, 5> segments{};
  int count = 0;        ///< segments in use
  double length = 0.0;  ///< Σ|segment length| [m]

  /// Letter and direction per segment, e.g. "L+S+R-"; "" for the empty (zero-length) path.
  std::string word() const;
};

/// Reeds & Shepp's 48 words: CSC 8, CCC 12, CCCC 8, CCSC 16, CCSCC 4.
inline constexpr int kWordCount = 48;

/// A price for paths: a rate per metre by segment kind and direction, plus a price per junction for the change
/// of steer (in units where left is +1, straight 0, right −1) and of direction. The planner's cost model
/// (kinematics/cost.hpp) is of this form for arcs of the minimum radius and straight lines, so the cheapest word under it
/// is the cheapest Reeds–Shepp curve the planner can connect with — often not the shortest one.
struct Pricing {
  double straight_forward = 1.0, straight_reverse = 1.0;  ///< per metre
  double arc_forward = 1.0, arc_reverse = 1.0;            ///< per metre
  double steer_change = 0.0;                              ///< per unit of |Δsteer| at a junction
  double direction_change = 0.0;                          ///< per cusp
  /// The motion arriving at the start, priced at the first junction; none when the robot is at rest there.
  bool has_previous = false;
  double previous_steer = 0.0;  ///< in the units above: any value in [−1, 1]
  int previous_direction = 1;
};

/// A path with its price.
struct PricedPath {
  Path path;
  double cost = 0.0;
};

/// The most paths cheapest() returns.
inline constexpr int kMaxCheapest = 4;

class ReedsShepp {
 public:
  /// `turning_radius` > 0 and finite [m]; throws std::invalid_argument otherwise.
  explicit ReedsShepp(double turning_radius);

  double radius() const { return radius_; }

  /// The optimum over all 48 words. Segments shorter than 1e-12·R are dropped and neighbours with the same
  /// steer and direction merged, so identical poses give the empty path; `length` is the exact optimum.
  Path shortest(const Pose& from, const Pose& to) const;

  /// shortest(from, to).length (bit for bit), without building the path.
  double distance(const Pose& from, const Pose& to) const;

  /// The `count` (1 … kMaxCheapest) cheapest distinct paths under `pricing`, cheapest first, written to `out`;
  /// returns how many there are (fewer when fewer distinct paths exist). Same search as shortest(): every
  /// formula's exact solution is a candidate.
  int cheapest(const Pose& from, const Pose& to, const Pricing& pricing, PricedPath* out, int count) const;

  /// The price of cheapest()'s first path, without building it.
  double cheapest_cost(const Pose& from, const Pose& to, const Pricing& pricing) const;

  /// For tests and teaching: for every word whose sign pattern the goal admits, that word's path, at most one
  /// per word (the shorter when two formulas give the same word). Built directly from each symmetric image of
  /// the goal, not through the shortcuts shortest() takes, so the two can be checked against each other.
  std::vector<Path> all_candidates(const Pose& from, const Pose& to) const;

 private:
  double radius_;
};

/// A point on a path. `direction` (+1 forward, −1 reverse) and `curvature` (+1/R left, −1/R right, 0 straight)
/// describe the motion LEAVING the sample, so the piece from sample i to sample i+1 is the arc of samples[i];
/// the last sample, which has nothing after it, carries the motion ARRIVING at it. Along a piece the heading
/// changes by curvature·direction·Δs.
struct Sample {
  Pose pose;
  int direction = 1;
  double curvature = 0.0;
  double s = 0.0;  ///< arc length travelled from the start [m]
};

/// The pose after travelling arc length s along `path` from `from`; s is clamped to [0, Σ|segment length|].
/// Each segment is integrated in closed form from the end of the previous one.
Pose interpolate(const Pose& from, const Path& path, double radius, double s);

/// Samples at s = k·step (k = 1, 2, …) and at every segment boundary, so cusps and curvature changes are exact:
/// the first sample is `from`, the last the path's end pose; the empty path gives the single sample `from`.
/// A grid point within 1e-9·step of a boundary is left out (the boundary stands for it). step ≤ 0 or
/// non-finite gives the boundaries only.
std::vector<Sample> sample(const Pose& from, const Path& path, double radius, double step);

}  // namespace quadsteer::rs
