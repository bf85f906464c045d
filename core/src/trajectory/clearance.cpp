#include "quadsteer/trajectory/clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace quadsteer::trajectory {

namespace {

/// Distance from a point to the closed box [−a, a] × [−b, b] (0 inside).
double box_distance(double x, double y, double a, double b) {
  return portable::hypot(std::max(std::abs(x) - a, 0.0), std::max(std::abs(y) - b, 0.0));
}

}  // namespace

double centre_clearance_bound(const FootprintChecker& footprint, const Pose& pose) {
  return footprint.distance_field().clearance(pose.x, pose.y) - footprint.circumscribed_radius();
}

double clearance_lower_bound(const FootprintChecker& footprint, const Pose& pose) {
  const double length = footprint.length(), width = footprint.width();
  const int discs = std::max(1, saturating_int(std::ceil(2.0 * length / width)));
  const double piece = length / discs;
  const double radius = 0.5 * portable::hypot(piece, width);
  const double c = portable::cos(pose.theta), s = portable::sin(pose.theta);
  double bound = std::numeric_limits<double>::infinity();
  for (int i = 0; i < discs; ++i) {
    const double along = -0.5 * length + (i + 0.5) * piece;
    bound = std::min(bound, footprint.distance_field().clearance(pose.x + c * along, pose.y + s * along) - radius);
  }
  return std::max(0.0, bound);
}

double clearance_bound_above(const FootprintChecker& footprint, const Pose& pose, double enough) {
  const double quick = centre_clearance_bound(footprint, pose);
  return quick > enough ? quick : std::max(quick, clearance_lower_bound(footprint, pose));
}

double footprint_clearance(const FootprintChecker& footprint, const Pose& pose, double at_most) {
  const GridMap& map = footprint.map();
  const OrientedRect rect = footprint.footprint(pose);
  const std::array<Vec2, 4> corners = rect.corners();
  // The map border: the footprint must lie inside the map rectangle.
  const double x0 = map.origin().x(), y0 = map.origin().y(), x1 = x0 + map.width(), y1 = y0 + map.height();
  double best = at_most;
  for (const Vec2& p : corners) best = std::min({best, p.x() - x0, x1 - p.x(), p.y() - y0, y1 - p.y()});
  if (best <= 0) return 0.0;
  // The nearest occupied cell to the centre bounds the answer; a cell nearer to the footprint than that lies
  // within this bound plus the circumscribed radius of the centre.
  const double res = map.resolution();
  const int col = saturating_int(std::floor((pose.x - x0) / res)), row = saturating_int(std::floor((pose.y - y0) / res));
  const DistanceField& field = footprint.distance_field();
  const Vec2 cell_centre(x0 + (col + 0.5) * res, y0 + (row + 0.5) * res);
  const double nearest_cell = field.distance_at(col, row) + (pose.position() - cell_centre).norm() + res;
  const double reach = std::min(nearest_cell, best) + footprint.circumscribed_radius();
  const int c_lo = std::max(0, saturating_int(std::floor((pose.x - reach - x0) / res)));
  const int c_hi = std::min(map.cols() - 1, saturating_int(std::floor((pose.x + reach - x0) / res)));
  const int r_lo = std::max(0, saturating_int(std::floor((pose.y - reach - y0) / res)));
  const int r_hi = std::min(map.rows() - 1, saturating_int(std::floor((pose.y + reach - y0) / res)));
  // A cell whose centre lies at distance d from the rectangle is at least d − res·√2/2 from it: most cells of the
  // window are ruled out by that before the exact polygon distance.
  const double c = portable::cos(pose.theta), s = portable::sin(pose.theta);
  const double half_diagonal = res * std::sqrt(0.5);
  const std::uint8_t* cells = map.cells().data();
  for (int r = r_lo; r <= r_hi; ++r) {
    const std::uint8_t* row = cells + static_cast<std::size_t>(r) * static_cast<std::size_t>(map.cols());
    const double dy = y0 + (r + 0.5) * res - pose.y;
    for (int q = c_lo; q <= c_hi; ++q) {
      if (row[q] == 0) continue;
      const double dx = x0 + (q + 0.5) * res - pose.x;
      const double along = std::max(std::abs(c * dx + s * dy) - rect.half_length, 0.0);
      const double across = std::max(std::abs(-s * dx + c * dy) - rect.half_width, 0.0);
      const double reject = best + half_diagonal;
      if (along * along + across * across >= reject * reject) continue;
      const AlignedBox box{map.grid_line_x(q), map.grid_line_y(r), map.grid_line_x(q + 1), map.grid_line_y(r + 1)};
      if (intersects(rect, box)) return 0.0;
      // Two disjoint convex polygons are closest at a vertex of one of them: the square's corners against the
      // rectangle (in its frame), the rectangle's corners against the square.
      const double cx = 0.5 * (box.x_min + box.x_max), cy = 0.5 * (box.y_min + box.y_max), half = 0.5 * res;
      for (const Vec2& corner : corners) best = std::min(best, box_distance(corner.x() - cx, corner.y() - cy, half, half));
      for (const double ox : {box.x_min, box.x_max})
        for (const double oy : {box.y_min, box.y_max}) {
          const double ex = ox - pose.x, ey = oy - pose.y;
          best = std::min(best, box_distance(c * ex + s * ey, -s * ex + c * ey, rect.half_length, rect.half_width));
        }
    }
  }
  return best;
}

ClosestApproach closest_approach(const FootprintChecker& footprint, const std::vector<TimedPose>& poses) {
  struct Candidate {
    double bound;  // the centre's clearance less the circumscribed radius: looser than the disc cover's, one look-up
    const TimedPose* at;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(poses.size());
  for (const TimedPose& p : poses) candidates.push_back({centre_clearance_bound(footprint, p.pose), &p});
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.bound < b.bound || (a.bound == b.bound && a.at->t < b.at->t);
  });
  ClosestApproach best;
  for (const Candidate& c : candidates) {
    if (c.bound >= best.clearance) break;  // no pose left can come closer
    if (clearance_lower_bound(footprint, c.at->pose) >= best.clearance) continue;  // nor this one, by the tighter bound
    const double exact = footprint_clearance(footprint, c.at->pose, best.clearance);
    if (exact < best.clearance) best = {exact, c.at->t};
  }
  return best;
}

}  // namespace quadsteer::trajectory
