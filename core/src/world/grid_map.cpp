// Conservative rasterization of exact obstacles onto the occupancy grid (rule in world/grid_map.hpp and
// docs/collision.md). Each shape is drawn row by row or column by column from its exact geometry, so the
// cost is proportional to the cells it covers, not to the map.
#include "quadsteer/world/grid_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace quadsteer {

namespace {

/// A run of cell indices along one axis; empty when first > last.
struct Span {
  int first = 0;
  int last = -1;
};

/// ⌊t⌋ clamped to [-1, n] (also for huge and non-finite t).
int floor_clamped(double t, int n) {
  if (!(t >= -1.0)) return -1;
  if (t >= static_cast<double>(n)) return n;
  return static_cast<int>(std::floor(t));
}

/// One axis of the grid: n cells of size res from `origin`, cell c between lines c and c+1.
struct Axis {
  double origin;
  double res;
  int n;

  double line(int i) const { return origin + i * res; }

  /// The cells whose closed interval [line(c), line(c+1)] meets the closed interval [lo, hi], clipped to
  /// the grid. Exact with respect to line(): the division only gives a first guess.
  Span touching(double lo, double hi) const {
    if (!(lo <= hi)) return {};
    int first = floor_clamped((lo - origin) / res, n);
    while (first > -1 && line(first) >= lo) --first;
    while (first < n && line(first + 1) < lo) ++first;
    int last = floor_clamped((hi - origin) / res, n);
    while (last < n && line(last + 1) <= hi) ++last;
    while (last > -1 && line(last) > hi) --last;
    return {std::max(first, 0), std::min(last, n - 1)};
  }

  /// The cells whose centre lies in [lo, hi] (rounding at the ends is harmless: see fill_polygon_interior).
  Span centres_within(double lo, double hi) const {
    const int first = floor_clamped(std::ceil((lo - origin) / res - 0.5), n);
    const int last = floor_clamped(std::floor((hi - origin) / res - 0.5), n);
    return {std::max(first, 0), std::min(last, n - 1)};
  }
};

/// Draws obstacles into a row-major occupancy buffer.
class Rasterizer {
 public:
  Rasterizer(const Axis& x, const Axis& y, double margin, std::vector<std::uint8_t>& cells)
      : x_(x), y_(y), margin_(margin), cells_(cells) {}

  void draw(const Obstacle& obstacle) {
    std::visit([this](const auto& shape) { draw_shape(shape); }, obstacle);
  }

 private:
  void fill_row(int row, Span cols) {
    if (cols.first > cols.last) return;
    auto* begin = cells_.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(x_.n);
    std::fill(begin + cols.first, begin + cols.last + 1, std::uint8_t{1});
  }

  /// Exact: the cells in both spans are exactly those touching the closed rectangle.
  void draw_shape(const RectObstacle& r) {
    if (!(r.w >= 0.0 && r.h >= 0.0)) return;
    const Span cols = x_.touching(r.x, r.x + r.w);
    const Span rows = y_.touching(r.y, r.y + r.h);
    for (int row = rows.first; row <= rows.last; ++row) fill_row(row, cols);
  }

  /// Per row band, the grown circle's x-extent over that band (it is convex, so this is exact for the
  /// grown circle and a superset for the true one).
  void draw_shape(const CircleObstacle& c) {
    if (!(c.r >= 0.0)) return;
    const double grown = c.r + margin_;
    const Span rows = y_.touching(c.y - grown, c.y + grown);
    for (int row = rows.first; row <= rows.last; ++row) {
      const double dy = std::max({y_.line(row) - c.y, 0.0, c.y - y_.line(row + 1)});
      if (dy > grown) continue;
      const double half = std::sqrt(grown * grown - dy * dy);
      fill_row(row, x_.touching(c.x - half, c.x + half));
    }
  }

  /// Boundary cells from the edges, interior cells from the even-odd rule. A cell meeting the polygon but
  /// no edge lies wholly inside it, so its centre is inside: the two sets together are exact.
  void draw_shape(const PolygonObstacle& p) {
    const std::size_t n = p.points.size();
    if (n == 0) return;
    if (n == 1) draw_segment(p.points[0], p.points[0]);
    const std::size_t edges = n >= 3 ? n : n - 1;
    for (std::size_t i = 0; i < edges; ++i) draw_segment(p.points[i], p.points[(i + 1) % n]);
    if (n >= 3) fill_polygon_interior(p.points);
  }

  /// The cells meeting the segment grown by the margin, column strip by column strip.
  void draw_segment(const Vec2& a, const Vec2& b) {
    const double x_lo = std::min(a.x(), b.x()), x_hi = std::max(a.x(), b.x());
    const double y_lo = std::min(a.y(), b.y()), y_hi = std::max(a.y(), b.y());
    const bool vertical = !(x_hi > x_lo);
    const double slope = vertical ? 0.0 : (b.y() - a.y()) / (b.x() - a.x());
    const Span cols = x_.touching(x_lo - margin_, x_hi + margin_);
    for (int col = cols.first; col <= cols.last; ++col) {
      double lo = y_lo, hi = y_hi;
      if (!vertical) {
        const double left = std::clamp(x_.line(col) - margin_, x_lo, x_hi);
        const double right = std::clamp(x_.line(col + 1) + margin_, x_lo, x_hi);
        const double y_left = std::clamp(a.y() + (left - a.x()) * slope, y_lo, y_hi);
        const double y_right = std::clamp(a.y() + (right - a.x()) * slope, y_lo, y_hi);
        lo = std::min(y_left, y_right);
        hi = std::max(y_left, y_right);
      }
      const Span rows = y_.touching(lo - margin_, hi + margin_);
      for (int row = rows.first; row <= rows.last; ++row) fill_row(row, {col, col});
    }
  }

  /// Cells whose centre is inside by the even-odd rule along the row's centre line. A centre misjudged by
  /// rounding lies on an edge, and that cell has already been drawn by draw_segment.
  void fill_polygon_interior(const std::vector<Vec2>& poly) {
    double y_min = poly[0].y(), y_max = poly[0].y();
    for (const Vec2& v : poly) {
      y_min = std::min(y_min, v.y());
      y_max = std::max(y_max, v.y());
    }
    const Span rows = y_.touching(y_min, y_max);
    std::vector<double> crossings;
    for (int row = rows.first; row <= rows.last; ++row) {
      const double yc = y_.origin + (row + 0.5) * y_.res;
      crossings.clear();
      for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Vec2& a = poly[i];
        const Vec2& b = poly[j];
        if ((a.y() > yc) != (b.y() > yc))
          crossings.push_back(a.x() + (yc - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        fill_row(row, x_.centres_within(crossings[k], crossings[k + 1]));
      }
    }
  }

  Axis x_;
  Axis y_;
  double margin_;
  std::vector<std::uint8_t>& cells_;
};

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("GridMap: " + what);
}

bool is_finite(const Obstacle& obstacle) {
  const AlignedBox b = bounding_box(obstacle);
  const auto* poly = std::get_if<PolygonObstacle>(&obstacle);
  if (poly && poly->points.empty()) return true;
  return std::isfinite(b.x_min) && std::isfinite(b.y_min) && std::isfinite(b.x_max) && std::isfinite(b.y_max);
}

/// ⌈extent/res⌉, a quotient within 1e-9 of an integer counting as that integer (saturating far beyond
/// any accepted size).
long long cell_count(double extent, double res) {
  const double q = extent / res;
  if (!(q < 1e15)) return 1'000'000'000'000'000LL;
  return static_cast<long long>(std::ceil(q - 1e-9));
}

}  // namespace

CellIndex GridMap::cell_of(double x, double y) const {
  return {floor_clamped((x - spec_.origin.x()) / spec_.resolution, cols_),
          floor_clamped((y - spec_.origin.y()) / spec_.resolution, rows_)};
}

GridMap GridMap::build(const MapSpec& spec, const Deadline& deadline) {
  require(std::isfinite(spec.resolution) && spec.resolution > 0.0, "resolution must be finite and > 0");
  require(std::isfinite(spec.width) && spec.width > 0.0, "width must be finite and > 0");
  require(std::isfinite(spec.height) && spec.height > 0.0, "height must be finite and > 0");
  require(std::isfinite(spec.origin.x()) && std::isfinite(spec.origin.y()), "origin must be finite");
  const long long cols = std::max(1LL, cell_count(spec.width, spec.resolution));
  const long long rows = std::max(1LL, cell_count(spec.height, spec.resolution));
  require(cols <= kMaxCells / rows,
          "grid of " + std::to_string(cols) + " x " + std::to_string(rows) + " cells is too large");
  require(spec.raster_cols >= 0 && spec.raster_rows >= 0 &&
              spec.raster.size() ==
                  static_cast<std::size_t>(spec.raster_cols) * static_cast<std::size_t>(spec.raster_rows),
          "raster must hold raster_cols x raster_rows cells");
  for (const Obstacle& o : spec.obstacles) require(is_finite(o), "obstacle coordinates must be finite");

  GridMap map;
  map.spec_ = spec;
  map.cols_ = static_cast<int>(cols);
  map.rows_ = static_cast<int>(rows);
  const double scale =
      std::max({std::abs(spec.origin.x()), std::abs(spec.origin.y()), std::abs(spec.origin.x() + spec.width),
                std::abs(spec.origin.y() + spec.height)});
  map.contact_margin_ = 1e-9 * std::max(1.0, scale / 1000.0);
  assign_within(map.cells_, static_cast<std::size_t>(cols * rows), std::uint8_t{0}, deadline, "building the map");

  const int copy_cols = std::min(map.cols_, spec.raster_cols);
  const int copy_rows = std::min(map.rows_, spec.raster_rows);
  for (int r = 0; r < copy_rows; ++r) {
    deadline.enforce("building the map");
    for (int c = 0; c < copy_cols; ++c) {
      map.cells_[map.index(c, r)] =
          spec.raster[static_cast<std::size_t>(r) * spec.raster_cols + c] != 0 ? 1 : 0;
    }
  }

  const Axis x_axis{spec.origin.x(), spec.resolution, map.cols_};
  const Axis y_axis{spec.origin.y(), spec.resolution, map.rows_};
  Rasterizer rasterizer(x_axis, y_axis, map.contact_margin_, map.cells_);
  for (const Obstacle& o : spec.obstacles) {
    deadline.enforce("building the map");
    rasterizer.draw(o);
  }
  return map;
}

}  // namespace quadsteer
