// Exact closed-set predicates between obstacles, grid-cell boxes and oriented rectangles.
// Rectangles and boxes are handled as convex quadrilaterals with the separating-axis theorem; circles by
// the distance from their centre; non-convex polygons by edge crossings plus one containment test.
#include "quadsteer/world/obstacle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadsteer {

namespace {

/// A convex quadrilateral with its two edge directions: a grid box or a rotated rectangle.
/// The axes come from the shape's orientation, not from its edges, so degenerate (zero-size)
/// rectangles still have both separating axes.
struct ConvexQuad {
  std::array<Vec2, 4> corners;  // counter-clockwise
  Vec2 axis_u;
  Vec2 axis_v;
};

ConvexQuad quad_of(const AlignedBox& b) {
  return {{Vec2{b.x_min, b.y_min}, Vec2{b.x_max, b.y_min}, Vec2{b.x_max, b.y_max}, Vec2{b.x_min, b.y_max}},
          Vec2{1.0, 0.0},
          Vec2{0.0, 1.0}};
}

ConvexQuad quad_of(const OrientedRect& r) {
  const double c = portable::cos(r.theta), s = portable::sin(r.theta);
  return {r.corners(), Vec2{c, s}, Vec2{-s, c}};
}

bool is_empty(const AlignedBox& b) { return !(b.x_min <= b.x_max && b.y_min <= b.y_max); }

struct Interval {
  double lo, hi;
};

template <std::size_t N>
Interval project(const std::array<Vec2, N>& points, const Vec2& axis) {
  Interval out{points[0].dot(axis), points[0].dot(axis)};
  for (std::size_t i = 1; i < N; ++i) {
    const double d = points[i].dot(axis);
    out.lo = std::min(out.lo, d);
    out.hi = std::max(out.hi, d);
  }
  return out;
}

/// Closed sets: intervals that share an end point overlap.
bool overlap(const Interval& a, const Interval& b) { return a.lo <= b.hi && b.lo <= a.hi; }

template <std::size_t N>
bool overlap_on(const Vec2& axis, const ConvexQuad& q, const std::array<Vec2, N>& points) {
  return overlap(project(q.corners, axis), project(points, axis));
}

bool quad_intersects_quad(const ConvexQuad& a, const ConvexQuad& b) {
  return overlap_on(a.axis_u, a, b.corners) && overlap_on(a.axis_v, a, b.corners) &&
         overlap_on(b.axis_u, a, b.corners) && overlap_on(b.axis_v, a, b.corners);
}

/// SAT with the quad's two axes and the segment's normal (enough because the quad's axes are its edge
/// normals and the segment's direction is covered by them or by the normal, for a convex pair in 2-D).
bool quad_intersects_segment(const ConvexQuad& q, const Vec2& a, const Vec2& b) {
  const std::array<Vec2, 2> seg{a, b};
  const Vec2 d = b - a;
  const Vec2 normal{-d.y(), d.x()};
  return overlap_on(q.axis_u, q, seg) && overlap_on(q.axis_v, q, seg) && overlap_on(normal, q, seg);
}

/// The quads are rectangles, so containment is containment of both axis projections (robust also for
/// rectangles of zero length or width).
bool quad_contains(const ConvexQuad& q, const Vec2& p) {
  const std::array<Vec2, 1> point{p};
  return overlap_on(q.axis_u, q, point) && overlap_on(q.axis_v, q, point);
}

double squared_distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).squaredNorm();
}

bool quad_intersects_circle(const ConvexQuad& q, const CircleObstacle& c) {
  if (!(c.r >= 0.0)) return false;
  const Vec2 centre{c.x, c.y};
  if (quad_contains(q, centre)) return true;
  const double r2 = c.r * c.r;
  for (int i = 0; i < 4; ++i) {
    if (squared_distance_to_segment(centre, q.corners[i], q.corners[(i + 1) % 4]) <= r2) return true;
  }
  return false;
}

/// Even-odd rule; points exactly on the boundary may go either way (callers test the boundary first).
bool inside_by_even_odd(const std::vector<Vec2>& poly, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

/// The polygon's edges: the closed ring for three or more points, the open polyline otherwise.
template <typename EdgeVisitor>
bool any_edge(const std::vector<Vec2>& poly, EdgeVisitor&& visit) {
  const std::size_t n = poly.size();
  if (n == 1) return visit(poly[0], poly[0]);
  const std::size_t edges = n >= 3 ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    if (visit(poly[i], poly[(i + 1) % n])) return true;
  }
  return false;
}

/// No edge meets the quad, so the quad is wholly inside or wholly outside: test one of its corners.
bool quad_intersects_polygon(const ConvexQuad& q, const PolygonObstacle& polygon) {
  const std::vector<Vec2>& poly = polygon.points;
  if (poly.empty()) return false;
  if (any_edge(poly, [&](const Vec2& a, const Vec2& b) { return quad_intersects_segment(q, a, b); }))
    return true;
  return poly.size() >= 3 && inside_by_even_odd(poly, q.corners[0]);
}

struct ContainsPoint {
  Vec2 p;
  bool operator()(const RectObstacle& r) const {
    return r.x <= p.x() && p.x() <= r.x + r.w && r.y <= p.y() && p.y() <= r.y + r.h;
  }
  bool operator()(const CircleObstacle& c) const {
    return c.r >= 0.0 && (p - Vec2{c.x, c.y}).squaredNorm() <= c.r * c.r;
  }
  bool operator()(const PolygonObstacle& polygon) const {
    const std::vector<Vec2>& poly = polygon.points;
    if (poly.empty()) return false;
    const bool on_boundary = any_edge(
        poly, [&](const Vec2& a, const Vec2& b) { return squared_distance_to_segment(p, a, b) == 0.0; });
    return on_boundary || (poly.size() >= 3 && inside_by_even_odd(poly, p));
  }
};

/// The obstacle against a convex quad (a cell box or a footprint).
struct IntersectsQuad {
  const ConvexQuad& q;
  bool operator()(const RectObstacle& r) const {
    const AlignedBox box{r.x, r.y, r.x + r.w, r.y + r.h};
    return !is_empty(box) && quad_intersects_quad(q, quad_of(box));
  }
  bool operator()(const CircleObstacle& c) const { return quad_intersects_circle(q, c); }
  bool operator()(const PolygonObstacle& p) const { return quad_intersects_polygon(q, p); }
};

struct BoundingBox {
  AlignedBox operator()(const RectObstacle& r) const { return {r.x, r.y, r.x + r.w, r.y + r.h}; }
  AlignedBox operator()(const CircleObstacle& c) const {
    return {c.x - c.r, c.y - c.r, c.x + c.r, c.y + c.r};
  }
  AlignedBox operator()(const PolygonObstacle& p) const {
    const double inf = std::numeric_limits<double>::infinity();
    AlignedBox b{inf, inf, -inf, -inf};
    for (const Vec2& v : p.points) {
      b.x_min = std::min(b.x_min, v.x());
      b.y_min = std::min(b.y_min, v.y());
      b.x_max = std::max(b.x_max, v.x());
      b.y_max = std::max(b.y_max, v.y());
    }
    return b;
  }
};

}  // namespace

std::array<Vec2, 4> OrientedRect::corners() const {
  const double c = portable::cos(theta), s = portable::sin(theta);
  const Vec2 along{c * half_length, s * half_length};
  const Vec2 across{-s * half_width, c * half_width};
  return {center + along - across, center + along + across, center - along + across, center - along - across};
}

AlignedBox bounding_box(const Obstacle& obstacle) { return std::visit(BoundingBox{}, obstacle); }

bool contains(const Obstacle& obstacle, const Vec2& point) {
  return std::visit(ContainsPoint{point}, obstacle);
}

bool touches(const Obstacle& obstacle, const AlignedBox& box) {
  if (is_empty(box)) return false;
  if (const auto* r = std::get_if<RectObstacle>(&obstacle)) {
    // Exact: only comparisons, no arithmetic beyond the obstacle's own x+w, y+h.
    return r->w >= 0.0 && r->h >= 0.0 && box.x_min <= r->x + r->w && r->x <= box.x_max &&
           box.y_min <= r->y + r->h && r->y <= box.y_max;
  }
  if (const auto* c = std::get_if<CircleObstacle>(&obstacle)) {
    if (!(c->r >= 0.0)) return false;
    const double dx = std::max({box.x_min - c->x, 0.0, c->x - box.x_max});
    const double dy = std::max({box.y_min - c->y, 0.0, c->y - box.y_max});
    return dx * dx + dy * dy <= c->r * c->r;
  }
  const ConvexQuad q = quad_of(box);
  return std::visit(IntersectsQuad{q}, obstacle);
}

bool intersects(const OrientedRect& rect, const Obstacle& obstacle) {
  const ConvexQuad q = quad_of(rect);
  return std::visit(IntersectsQuad{q}, obstacle);
}

bool intersects(const OrientedRect& rect, const AlignedBox& box) {
  return !is_empty(box) && quad_intersects_quad(quad_of(rect), quad_of(box));
}

}  // namespace quadsteer
