// FootprintChecker: distance-field quick tests, then an exact sweep of the rotated rectangle column by
// column. In each grid column the rectangle's cross-section is one interval of y (the rectangle is convex),
// read off its lower and upper boundary chains; the rows of that interval are tested against the column's
// occupancy bits. Bounds and proofs: docs/collision.md.
#include "quadsteer/world/collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "quadsteer/common/branchless.hpp"

namespace quadsteer {

namespace {

/// Which corner (index into the counter-clockwise corners) is the rightmost: a quarter turn of the heading
/// moves every extreme one corner on. Total over (cos, sin) ≠ (0, 0).
int rightmost_corner(double c, double s) {
  if (c > 0.0 && s >= 0.0) return 0;
  if (c <= 0.0 && s > 0.0) return 3;
  if (c < 0.0 && s <= 0.0) return 2;
  return 1;
}

std::int32_t clamp_to_int32(double v) {
  if (!(v < 2.0e9)) return std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(std::max(v, 0.0));
}

}  // namespace

/// The grown rectangle as a convex polygon: its leftmost, bottom, rightmost and top corners (consecutive
/// counter-clockwise) and the slopes of the lower chain (left→bottom→right) and the upper chain
/// (left→top→right). A zero-width edge (heading on an axis) has slope 0 and is never interpolated.
struct FootprintChecker::SweepShape {
  Vec2 left, bottom, right, top;
  double slope_left_bottom, slope_bottom_right, slope_left_top, slope_top_right;

  SweepShape(const Pose& pose, double half_length, double half_width)
      : SweepShape(OrientedPose::of(pose), half_length, half_width) {}
  /// With the heading's cosine and sine already at hand.
  SweepShape(const OrientedPose& oriented, double half_length, double half_width) {
    const Pose& pose = oriented.pose;
    const double c = oriented.cos_theta, s = oriented.sin_theta;
    const Vec2 centre{pose.x, pose.y};
    const Vec2 along{c * half_length, s * half_length};
    const Vec2 across{-s * half_width, c * half_width};
    const Vec2 front = centre + along, rear = centre - along;
    const std::array<Vec2, 4> p{front - across, front + across, rear + across, rear - across};
    const int r = rightmost_corner(c, s);
    right = p[r];
    top = p[(r + 1) % 4];
    left = p[(r + 2) % 4];
    bottom = p[(r + 3) % 4];
    slope_left_bottom = slope(left, bottom);
    slope_bottom_right = slope(bottom, right);
    slope_left_top = slope(left, top);
    slope_top_right = slope(top, right);
  }

  static double slope(const Vec2& a, const Vec2& b) {
    return b.x() > a.x() ? (b.y() - a.y()) / (b.x() - a.x()) : 0.0;
  }

  /// Lowest / highest y of the rectangle on the vertical line at x, for left.x ≤ x ≤ right.x.
  double lower(double x) const {
    if (x > bottom.x()) return bottom.y() + (x - bottom.x()) * slope_bottom_right;
    return bottom.x() > left.x() ? left.y() + (x - left.x()) * slope_left_bottom : bottom.y();
  }
  double upper(double x) const {
    if (x > top.x()) return top.y() + (x - top.x()) * slope_top_right;
    return top.x() > left.x() ? left.y() + (x - left.x()) * slope_left_top : top.y();
  }
};

FootprintChecker::FootprintChecker(const GridMap& map, double length, double width, const Deadline& deadline)
    : map_(&map),
      field_(map, deadline),
      half_length_(0.5 * length),
      half_width_(0.5 * width),
      margin_(map.contact_margin()),
      x0_(map.origin().x()),
      y0_(map.origin().y()),
      x1_(map.origin().x() + map.width()),
      y1_(map.origin().y() + map.height()),
      resolution_(map.resolution()),
      inverse_resolution_(1.0 / map.resolution()),
      cols_(map.cols()),
      rows_(map.rows()) {
  if (!(std::isfinite(length) && std::isfinite(width) && length > 0.0 && width > 0.0)) {
    throw std::invalid_argument("FootprintChecker: length and width must be finite and > 0");
  }
  // Radius of the grown rectangle's circumscribed circle: the quick accept and the border test use it.
  grown_circumscribed_ = portable::hypot(half_length_ + margin_, half_width_ + margin_);
  disc_count_ = saturating_int(std::ceil(half_length_ / half_width_) + 1.0, 1, 1 << 20);
  disc_radius_ = portable::hypot((half_length_ + margin_) / disc_count_, half_width_ + margin_);

  // Accept when D − res·√2/2 (occupied square's extent) − res·√2/2 (point to its cell centre) > R, i.e.
  // √d² > R/res + √2; the 1e-9 absorbs rounding of this threshold.
  const double accept = grown_circumscribed_ / resolution_ + std::sqrt(2.0) + 1e-9;
  accept_squared_ = clamp_to_int32(std::floor(accept * accept) + 1.0);
  // Reject when an occupied cell centre lies strictly inside the inscribed disc: D + res·√2/2 < r_in.
  // d² = 0 (the centre's own cell occupied) always rejects.
  const double reject = inscribed_radius() / resolution_ - std::sqrt(0.5) - 1e-9;
  reject_squared_ = reject > 0.0 ? clamp_to_int32(std::ceil(reject * reject) - 1.0) : 0;

  build_quick_answers(deadline);
  build_column_bits(deadline);
}

void FootprintChecker::build_quick_answers(const Deadline& deadline) {
  const std::vector<std::int32_t>& squared = field_.squared_cells();
  assign_within(quick_answers_, (squared.size() + 31) / 32, std::uint64_t{0}, deadline, "building the collision checker");
  for (std::size_t i = 0; i < squared.size(); ++i) {
    if ((i & 0xFFFF) == 0) deadline.enforce("building the collision checker");
    const QuickAnswer answer = squared[i] >= accept_squared_   ? QuickAnswer::free_if_inside_map
                               : squared[i] <= reject_squared_ ? QuickAnswer::collision
                                                               : QuickAnswer::exact_test;
    quick_answers_[i / 32] |= static_cast<std::uint64_t>(answer) << (2 * (i % 32));
  }
}

void FootprintChecker::build_column_bits(const Deadline& deadline) {
  words_per_column_ = (rows_ + 63) / 64;
  // Bits past the last row are set: occupied, like everything outside the grid.
  assign_within(column_bits_, static_cast<std::size_t>(cols_) * words_per_column_, std::uint64_t{0}, deadline,
                "building the collision checker");
  for (int col = 0; col < cols_; ++col) {
    std::uint64_t* bits = column_bits_.data() + static_cast<std::size_t>(col) * words_per_column_;
    for (int row = rows_; row < words_per_column_ * 64; ++row)
      bits[row / 64] |= std::uint64_t{1} << (row % 64);
  }
  for (int row = 0; row < rows_; ++row) {
    deadline.enforce("building the collision checker");
    const std::uint8_t* occupied = map_->cells().data() + static_cast<std::size_t>(row) * cols_;
    const std::uint64_t bit = std::uint64_t{1} << (row % 64);
    for (int col = 0; col < cols_; ++col) {
      if (occupied[col]) column_bits_[static_cast<std::size_t>(col) * words_per_column_ + row / 64] |= bit;
    }
  }
}

OrientedRect FootprintChecker::footprint(const Pose& pose) const {
  return {Vec2{pose.x, pose.y}, pose.theta, half_length_, half_width_};
}

std::optional<bool> FootprintChecker::quick_verdict(const Pose& pose) const {
  // The rectangle contains its centre, so the centre must be strictly inside the map (also rejects NaN).
  if (!(pose.x > x0_ && pose.x < x1_ && pose.y > y0_ && pose.y < y1_ && std::isfinite(pose.theta)))
    return false;
  const int col = std::min(static_cast<int>((pose.x - x0_) * inverse_resolution_), cols_ - 1);
  const int row = std::min(static_cast<int>((pose.y - y0_) * inverse_resolution_), rows_ - 1);
  const QuickAnswer quick = quick_answer(col, row);
  if (quick == QuickAnswer::collision) return false;
  if (quick == QuickAnswer::free_if_inside_map) {
    const double to_border =
        min_of(min_of(pose.x - x0_, x1_ - pose.x), min_of(pose.y - y0_, y1_ - pose.y));
    if (to_border > grown_circumscribed_) return true;
  }
  return std::nullopt;
}

bool FootprintChecker::is_free(const Pose& pose) const {
  if (const std::optional<bool> verdict = quick_verdict(pose)) return *verdict;
  // Only the remaining tests need the heading's cosine and sine (trigonometry is a large share of the
  // search's time, more so in WebAssembly).
  return is_free_near_walls(OrientedPose::of(pose));
}

bool FootprintChecker::is_free(const OrientedPose& pose) const {
  if (const std::optional<bool> verdict = quick_verdict(pose.pose)) return *verdict;
  return is_free_near_walls(pose);
}

bool FootprintChecker::is_free_near_walls(const OrientedPose& pose) const {
  return disc_cover_free(pose, 0.0) || exact_is_free(pose);
}

bool FootprintChecker::disc_cover_free(const OrientedPose& oriented, double extra_clearance) const {
  // Free poses near walls are the search's common case: a few distance-field lookups settle most of them
  // before the exact column sweep. clearance() is a lower bound on the distance to every occupied square
  // and to the map border, so a disc with more clearance than its radius is free.
  const Pose& pose = oriented.pose;
  const double c = oriented.cos_theta, s = oriented.sin_theta;
  const double piece = 2.0 * (half_length_ + margin_) / disc_count_;
  for (int k = 0; k < disc_count_; ++k) {
    const double along = -(half_length_ + margin_) + piece * (k + 0.5);
    if (!(field_.clearance(pose.x + along * c, pose.y + along * s) > disc_radius_ + extra_clearance)) return false;
  }
  return true;
}

FootprintChecker::QuickAnswer FootprintChecker::quick_answer(int col, int row) const {
  const std::size_t i =
      static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(col);
  return static_cast<QuickAnswer>((quick_answers_[i / 32] >> (2 * (i % 32))) & 3u);
}

bool FootprintChecker::inside_map(const Pose& pose) const {
  const SweepShape shape(pose, half_length_ + margin_, half_width_ + margin_);
  return shape.left.x() > x0_ && shape.right.x() < x1_ && shape.bottom.y() > y0_ && shape.top.y() < y1_;
}

double FootprintChecker::clearance_lower_bound(const OrientedPose& oriented) const {
  const Pose& pose = oriented.pose;
  if (!std::isfinite(pose.theta)) return 0.0;
  const double c = oriented.cos_theta, s = oriented.sin_theta;
  const double piece = 2.0 * (half_length_ + margin_) / disc_count_;
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < disc_count_; ++k) {
    const double along = -(half_length_ + margin_) + piece * (k + 0.5);
    least = min_of(least, field_.clearance(pose.x + along * c, pose.y + along * s) - disc_radius_);
  }
  return max_of(0.0, least);
}

bool FootprintChecker::exact_is_free(const OrientedPose& pose) const {
  const SweepShape shape(pose, half_length_ + margin_, half_width_ + margin_);
  const double x_min = shape.left.x(), x_max = shape.right.x();
  if (!(x_min > x0_ && x_max < x1_ && shape.bottom.y() > y0_ && shape.top.y() < y1_)) return false;
  const int col_lo = static_cast<int>((x_min - x0_) * inverse_resolution_);
  const int col_hi = static_cast<int>((x_max - x0_) * inverse_resolution_);
  if (col_hi >= cols_) return false;  // into the grid's outside (only by rounding at the map edge)

  // Walk the grid lines left to right; each line's chain values serve the columns on both sides.
  double xa = x_min, lower_a = shape.lower(xa), upper_a = shape.upper(xa);
  for (int col = col_lo; col <= col_hi; ++col) {
    const double xb = col == col_hi ? x_max : min_of(max_of(x0_ + (col + 1) * resolution_, x_min), x_max);
    const double lower_b = shape.lower(xb), upper_b = shape.upper(xb);
    // Within [xa, xb] the lower chain is convex and the upper concave: the extremes are at the ends or at
    // the bottom/top corner.
    const bool has_bottom = shape.bottom.x() >= xa && shape.bottom.x() <= xb;
    const bool has_top = shape.top.x() >= xa && shape.top.x() <= xb;
    const double y_lo = has_bottom ? shape.bottom.y() : min_of(lower_a, lower_b);
    const double y_hi = has_top ? shape.top.y() : max_of(upper_a, upper_b);
    if (column_blocked(col, y_lo, y_hi)) return false;
    xa = xb;
    lower_a = lower_b;
    upper_a = upper_b;
  }
  return true;
}

namespace {

/// The corners of the footprint at `pose` with half extents hl, hw, counter-clockwise.
void grown_corners(const OrientedPose& pose, double hl, double hw, Vec2* out) {
  const double c = pose.cos_theta, s = pose.sin_theta;
  const Vec2 centre{pose.pose.x, pose.pose.y}, along{c * hl, s * hl}, across{-s * hw, c * hw};
  out[0] = centre + along - across;
  out[1] = centre + along + across;
  out[2] = centre - along + across;
  out[3] = centre - along - across;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Andrew's monotone chain on n ≤ 8 points: the hull counter-clockwise from the leftmost (lowest) point into
/// `hull`; returns its vertex count.
int convex_hull(Vec2* points, int n, Vec2* hull) {
  std::sort(points, points + n, [](const Vec2& a, const Vec2& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  int k = 0;
  for (int i = 0; i < n; ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  return k - 1;  // the first point is repeated at the end
}

}  // namespace

bool FootprintChecker::hull_is_free(const OrientedPose& a, const OrientedPose& b, double grow) const {
  const double hl = half_length_ + margin_ + grow, hw = half_width_ + margin_ + grow;
  Vec2 points[8], hull[9];
  grown_corners(a, hl, hw, points);
  grown_corners(b, hl, hw, points + 4);
  for (const Vec2& p : points)
    if (!(std::isfinite(p.x()) && std::isfinite(p.y()))) return false;
  const int count = convex_hull(points, 8, hull);
  return convex_polygon_is_free(hull, count);
}

bool FootprintChecker::convex_polygon_is_free(const Vec2* v, int count) const {
  // v[0] is the leftmost vertex; the lower chain runs counter-clockwise from it to the rightmost vertex, the upper
  // chain clockwise. In each column strip the polygon's cross-section is one y-interval (it is convex), whose ends
  // are vertices inside the strip or the chains at the strip's sides.
  int right = 0;
  double y_min = v[0].y(), y_max = v[0].y();
  for (int i = 1; i < count; ++i) {
    if (v[i].x() > v[right].x()) right = i;
    y_min = min_of(y_min, v[i].y());
    y_max = max_of(y_max, v[i].y());
  }
  const double x_min = v[0].x(), x_max = v[right].x();
  if (!(x_min > x0_ && x_max < x1_ && y_min > y0_ && y_max < y1_)) return false;
  const int col_lo = static_cast<int>((x_min - x0_) * inverse_resolution_);
  const int col_hi = static_cast<int>((x_max - x0_) * inverse_resolution_);
  if (col_hi >= cols_) return false;
  // Chain cursors: lower walks 0 → right, upper walks 0 → count … → right (backwards).
  auto at = [&](int i) -> const Vec2& { return v[(i % count + count) % count]; };
  auto interpolate = [](const Vec2& p, const Vec2& q, double x) {
    return q.x() > p.x() ? p.y() + (x - p.x()) * (q.y() - p.y()) / (q.x() - p.x()) : min_of(p.y(), q.y());
  };
  auto interpolate_up = [](const Vec2& p, const Vec2& q, double x) {
    return q.x() > p.x() ? p.y() + (x - p.x()) * (q.y() - p.y()) / (q.x() - p.x()) : max_of(p.y(), q.y());
  };
  int lo = 0, up = 0;  // edges (lo, lo + 1) of the lower chain and (up, up − 1) of the upper one contain x
  auto lower_at = [&](double x) {
    while (lo < right && at(lo + 1).x() < x) ++lo;
    return lo < right ? interpolate(at(lo), at(lo + 1), x) : at(right).y();
  };
  auto upper_at = [&](double x) {
    while (up > right - count && at(up - 1).x() < x) --up;
    return up > right - count ? interpolate_up(at(up), at(up - 1), x) : at(right).y();
  };
  int lower_vertex = 1, upper_vertex = count - 1;  // the next chain vertices not yet passed
  double xa = x_min, lower_a = lower_at(xa), upper_a = upper_at(xa);
  for (int col = col_lo; col <= col_hi; ++col) {
    const double xb = col == col_hi ? x_max : min_of(max_of(x0_ + (col + 1) * resolution_, x_min), x_max);
    const double lower_b = lower_at(xb), upper_b = upper_at(xb);
    double y_lo = min_of(lower_a, lower_b), y_hi = max_of(upper_a, upper_b);
    for (; lower_vertex <= right && v[lower_vertex].x() <= xb; ++lower_vertex) y_lo = min_of(y_lo, v[lower_vertex].y());
    for (; upper_vertex >= right && upper_vertex > 0 && v[upper_vertex].x() <= xb; --upper_vertex)
      y_hi = max_of(y_hi, v[upper_vertex].y());
    if (column_blocked(col, y_lo, y_hi)) return false;
    xa = xb;
    lower_a = lower_b;
    upper_a = upper_b;
  }
  return true;
}

bool FootprintChecker::column_blocked(int col, double y_lo, double y_hi) const {
  const int row_lo = static_cast<int>((y_lo - y0_) * inverse_resolution_);  // y_lo > y0: truncation is ⌊⌋
  const int row_hi = static_cast<int>((y_hi - y0_) * inverse_resolution_);
  if (row_hi >= rows_) return true;
  return any_occupied_in_column(col, row_lo, row_hi);
}

bool FootprintChecker::any_occupied_in_column(int col, int row_lo, int row_hi) const {
  const std::uint64_t* bits = column_bits_.data() + static_cast<std::size_t>(col) * words_per_column_;
  const int first = row_lo / 64, last = row_hi / 64;
  const std::uint64_t from_lo = ~std::uint64_t{0} << (row_lo % 64);
  const std::uint64_t to_hi = ~std::uint64_t{0} >> (63 - row_hi % 64);
  if (first == last) return (bits[first] & from_lo & to_hi) != 0;
  if (bits[first] & from_lo) return true;
  for (int w = first + 1; w < last; ++w) {
    if (bits[w]) return true;
  }
  return (bits[last] & to_hi) != 0;
}

}  // namespace quadsteer
