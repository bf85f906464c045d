// Internal header, installed because a public header includes it: not part of the stable API (docs/packaging.md).
// Smoothing of one drive segment in its own mode, with its end poses fixed: the front-end's piecewise-constant
// steer sequence becomes a continuous curvature profile. Two stages:
//  1. The centre's points, every knot_spacing metres, minimise a smoothness term (squared second differences,
//     weight (smoothing_length/h)⁴) plus a deviation term from the collision-free raw path whose weight grows as
//     the raw footprint's clearance shrinks (the obstacle term, from the distance field) — a sparse linear
//     least-squares problem solved with Eigen (after Dolgov et al. 2010 and Nav2's smoother). The end points are
//     fixed, and in ackermann and lateral so are the end tangents.
//  2. Their turning angles give curvature at the knots (clamped to the mode's κ_max); a weighted minimum-norm
//     Gauss–Newton correction of that profile makes the exact curve end at the segment's end pose (in parallel
//     the start course is free and the heading never changes).
// The result is checked against the exact footprint geometry; a smoothed form that collides is solved again with the
// raw path pinned around the collision (×100 deviation weight within a footprint length), up to three times, then
// with shorter smoothing lengths; one that still collides, exceeds κ_max or does not close on the end pose is not
// returned, and the segment keeps its raw form.
#pragma once

#include <optional>
#include <string_view>

#include "quadsteer/trajectory/drive_segment.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer::trajectory {

struct SmoothingOptions {
  double knot_spacing = 0.1;       ///< h: points of the smoother and knots of the smoothed curve [m]
  double smoothing_length = 0.25;  ///< ℓ: waves shorter than about 2π·ℓ are flattened [m]
  /// Where the raw footprint keeps at least this clearance the path may move freely (deviation weight 1); closer to
  /// obstacles the weight grows as (free_clearance / clearance)² [m].
  double free_clearance = 0.5;
};

/// What smoothing did to a segment.
enum class SmoothingStatus {
  smoothed,         ///< the segment drives its smoothed form
  partly_smoothed,  ///< its stretches are smoothed, around raw pieces that every smoothed form collided with (the
                    ///< robot stops at their ends)
  not_needed,       ///< no wheel angle jumps in the raw form (one arc, a spin, …): it is already smooth
  disabled,         ///< smoothing was turned off
  collision,        ///< every smoothed form tried collided: the raw form is kept
  not_closed,       ///< the curvature profile could not be made to end on the end pose within κ_max: raw kept
  slower,           ///< the smoothed trajectory would take longer than the raw one: raw kept
};

std::string_view smoothing_status_name(SmoothingStatus status);

/// Whether the raw form of `segment` has a wheel angle jump anywhere inside (a steer step, or in parallel a change
/// of travel direction): the only thing smoothing improves for the time profile.
bool has_steer_steps(const DriveSegment& segment, const Robot& robot);

/// The smoothed form of a translating segment, or nullopt with `status` saying why not (collision, not_closed).
/// The smoothed form starts at exactly segment.start_pose and ends within 1e-9 m and 1e-9 rad of its end pose.
std::optional<DriveSegment> smooth_segment(const DriveSegment& segment, const World& world,
                                           const SmoothingOptions& options, SmoothingStatus& status);

/// Whether the footprint is free along a translating segment: at poses every ≤ 0.05 m and ≤ 0.05 rad of heading change
/// (the spacing of the planner's own path check), and between two of them, unless both keep more clearance than half
/// the distance any footprint point moves between them (then every pose between is free), every 1 cm and 0.01 rad.
bool segment_is_free(const DriveSegment& segment, const World& world);
/// Where along the segment (arc length) segment_is_free first finds a collision, or nullopt.
std::optional<double> first_collision(const DriveSegment& segment, const World& world);

}  // namespace quadsteer::trajectory
