// Internal header: not installed, not part of the API (docs/packaging.md, "Public and internal headers").
// How far the robot's footprint stays from the obstacles: the smoother's obstacle term and the trajectory's
// minimum-clearance metric. Obstacles are the map's occupied cells (closed squares) and the map border, as for
// FootprintChecker.
#pragma once

#include <limits>
#include <vector>

#include "quadsteer/world/collision.hpp"

namespace quadsteer::trajectory {

/// The cheapest lower bound on footprint_clearance, one distance-field look-up: the centre's clearance less the
/// circumscribed radius (negative near obstacles).
double centre_clearance_bound(const FootprintChecker& footprint, const Pose& pose);

/// A cheap lower bound on footprint_clearance: the footprint covered by discs along its length, each disc's
/// clearance from the distance field minus its radius (0 when that is negative).
double clearance_lower_bound(const FootprintChecker& footprint, const Pose& pose);

/// A lower bound on footprint_clearance only as tight as telling it from `enough` needs: centre_clearance_bound when
/// that exceeds `enough`, otherwise the better of it and clearance_lower_bound.
double clearance_bound_above(const FootprintChecker& footprint, const Pose& pose, double enough);

/// The exact distance [m] from the footprint rectangle at `pose` to the nearest occupied cell's square or to the
/// map border; 0 when it touches or overlaps one — or `at_most` when the clearance is larger than that. Searches the
/// cells within min(at_most, the distance field's bound on the nearest one) of the footprint.
double footprint_clearance(const FootprintChecker& footprint, const Pose& pose,
                           double at_most = std::numeric_limits<double>::infinity());

/// A pose at a time.
struct TimedPose {
  Pose pose;
  double t = 0.0;
};

/// The smallest footprint_clearance over `poses` and the time of the first pose that attains it (the earliest of equal
/// ones). The poses are taken in increasing order of centre_clearance_bound until it reaches the best so far, each
/// computed exactly unless clearance_lower_bound already rules it out. +inf for no poses.
struct ClosestApproach {
  double clearance = std::numeric_limits<double>::infinity();
  double t = 0.0;
};
ClosestApproach closest_approach(const FootprintChecker& footprint, const std::vector<TimedPose>& poses);

}  // namespace quadsteer::trajectory
