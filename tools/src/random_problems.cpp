// Random planning problems. Every problem is made in three steps from its own Random:
//   1. a layout: the map with its obstacles, plus samplers for goal and start poses that know where the
//      interesting places are (an empty parking slot, the corridor's ends, a maze cell far away);
//   2. poses by rejection sampling against the occupancy grid of the robot grown by kPoseClearance, with a
//      bounded number of attempts, preferring a start far from the goal;
//   3. if no poses fit, a new layout from the same stream (a few times), and as a last resort the obstacles
//      around the chosen poses are removed.
// The kinds are designed around the default robot (1.0 m × 0.62 m, Ackermann turning radius ≈ 0.59 m);
// slots, lanes, corridor widths and maze cells grow in proportion for a bigger robot.
//
// Cross-platform determinism: all randomness comes from Random (mt19937_64 and exact conversions), the
// layouts use only +, −, ×, ÷ and √ (correctly rounded everywhere; directions come from a table of square
// roots, never from libm's sin/cos or hypot), and the build disables FMA contraction. Only the footprint
// checks use libm's sin/cos (the grid check, and the exact one of clear_around_poses through the rectangle's
// corners): a last-bit difference there could flip a verdict on a pose within rounding of touching an
// obstacle (rare, but the problem would differ from then on).
#include "quadsteer/tools/random_problems.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "quadsteer/world/world.hpp"

namespace quadsteer {

// ---- Random ---------------------------------------------------------------------------------------------

Random::Random(std::uint64_t seed) : engine_(seed) {}

std::uint64_t Random::next() { return engine_(); }

double Random::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Random::uniform(double lo, double hi) {
  const double x = lo + (hi - lo) * uniform();
  // lo + (hi − lo)·u can round up to hi when u is within an ulp of 1.
  return (x < hi || !(lo < hi)) ? x : std::nextafter(hi, lo);
}

int Random::integer(int lo, int hi) {
  if (hi <= lo) return lo;
  const std::uint64_t range = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;  // ≤ 2³²
  // 2⁶⁴ mod range: the raw values below it are the incomplete last batch of `range` values; skipping them
  // leaves a multiple of `range` values, which x mod range maps uniformly.
  const std::uint64_t reject_below = (0 - range) % range;
  std::uint64_t x = next();
  while (x < reject_below) x = next();
  return static_cast<int>(static_cast<std::int64_t>(lo) + static_cast<std::int64_t>(x % range));
}

bool Random::chance(double p) { return uniform() < p; }

// ---- kinds and seeds ------------------------------------------------------------------------------------

std::string_view kind_name(ProblemKind kind) {
  switch (kind) {
    case ProblemKind::parking: return "parking";
    case ProblemKind::field: return "field";
    case ProblemKind::corridor: return "corridor";
    case ProblemKind::maze: return "maze";
  }
  return "parking";
}

ProblemKind problem_kind(int index) {
  constexpr std::array<ProblemKind, 4> kCycle{ProblemKind::parking, ProblemKind::field, ProblemKind::corridor,
                                              ProblemKind::maze};
  return kCycle[static_cast<std::size_t>(((index % 4) + 4) % 4)];
}

namespace {

/// Vigna's splitmix64 finalizer: a bijection that spreads every input bit over the whole output.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t problem_seed(std::uint64_t seed, int index) {
  return splitmix64(splitmix64(seed) + static_cast<std::uint64_t>(static_cast<std::int64_t>(index)));
}

namespace {

// ---- shared pieces --------------------------------------------------------------------------------------

constexpr double kResolution = 0.05;
constexpr int kSideMin = 100, kSideMax = 400;  // map sides in decimetres: 10–40 m
constexpr int kPoseAttempts = 2000;            // pose samples per layout
constexpr int kStartsPerGoal = 100;            // start samples tried against one goal
constexpr int kLayoutAttempts = 4;             // layouts tried before clearing obstacles

/// The robot's body and the factor (≥ 1) by which the layouts' sizes grow for a robot bigger than the default.
struct Sizing {
  RobotParams robot;
  bool checkable = true;  ///< the body is a usable rectangle (else poses cannot be checked)
  double length = 1.0;    ///< body length [m] (the default when the robot's is unusable)
  double width = 0.62;
  double scale = 1.0;

  double circumradius() const { return 0.5 * std::sqrt(length * length + width * width); }
};

Sizing sizing_for(const RobotParams& robot) {
  Sizing s;
  s.robot = robot;
  s.checkable = std::isfinite(robot.length) && std::isfinite(robot.width) && robot.length > 0.0 && robot.width > 0.0 &&
                robot.length <= 100.0 && robot.width <= 100.0;
  if (s.checkable) {
    s.length = robot.length;
    s.width = robot.width;
    s.scale = std::min(10.0, std::max({1.0, robot.length / 1.0, robot.width / 0.62}));
  }
  return s;
}

double diagonal(double x, double y) { return portable::hypot(x, y); }

/// A map side: 10.0 … 40.0 m in steps of 0.1 m (k/10 is the nearest double to the decimal).
double random_side(Random& rng) { return rng.integer(kSideMin, kSideMax) / 10.0; }

MapSpec empty_map(double width, double height) {
  MapSpec map;
  map.width = width;
  map.height = height;
  map.resolution = kResolution;
  return map;
}

std::string fixed(double value, int decimals = 1) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string size_text(const MapSpec& map) { return fixed(map.width) + " × " + fixed(map.height) + " m"; }

/// A closed interval [lo, hi].
struct Interval {
  double lo = 0.0, hi = 0.0;
  double size() const { return hi - lo; }
  double mid() const { return 0.5 * (lo + hi); }
};

/// Uniform heading in [−π, π).
double random_heading(Random& rng) { return rng.uniform(-kPi, kPi); }

/// Picks k of n indices (a partial Fisher–Yates shuffle with our Random).
std::vector<int> random_subset(Random& rng, int n, int k) {
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  for (int i = 0; i < k && i < n; ++i)
    std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(rng.integer(i, n - 1))]);
  order.resize(static_cast<std::size_t>(std::min(k, n)));
  return order;
}

/// A layout: the map, how it was made, and where to put the goal and the start.
struct Layout {
  MapSpec map;
  std::string description;
  std::function<Pose(Random&)> sample_goal;
  std::function<Pose(Random&, const Pose& goal)> sample_start;
  /// Stop looking for a farther start once start and goal are this far apart [m] (0: take the first).
  double preferred_separation = 0.0;
};

// ---- parking --------------------------------------------------------------------------------------------
// A lot with a border wall. Rows of perpendicular slots face driving lanes that run along the map's longer
// side; back-to-back rows share a kerb median; an aisle at one or both ends joins the lanes; optionally a
// kerbside row of parallel slots along one wall. Parked cars fill 40–90 % of the slots. The goal is an empty
// slot (either way round) or now and then a parallel one; the start is in a lane or in another empty slot.

/// The lot's own frame: u along the rows (the map's longer side), v across them. On a map taller than wide
/// the frame is the transpose (x ↔ y), which maps axis-aligned boxes to axis-aligned boxes exactly.
struct LotFrame {
  bool transposed = false;

  RectObstacle box(const Interval& u, const Interval& v) const {
    return transposed ? RectObstacle{v.lo, u.lo, v.size(), u.size()} : RectObstacle{u.lo, v.lo, u.size(), v.size()};
  }
  /// A heading θ in the lot frame points along (cos θ, sin θ) in (u, v), i.e. at π/2 − θ in (x, y) when transposed.
  Pose pose(double u, double v, double theta) const {
    return transposed ? Pose{v, u, normalize_angle(kPi / 2 - theta)} : Pose{u, v, normalize_angle(theta)};
  }
};

struct Slot {
  Interval u, v;
  int lane_side = +1;     ///< +1: its lane lies toward +v (the slot opens upward), −1: toward −v
  bool parallel = false;  ///< a kerbside slot, entered along u
  bool taken = false;
};

/// The bands of the lot from its bottom wall up.
enum class Band { lane, row_up, row_down, parallel_up, parallel_down, gap };

struct ParkingLot {
  double length = 0.0, depth = 0.0;  // extent along u and v
  double wall = 0.2;
  double lane_width = 0.0, slot_width = 0.0, slot_depth = 0.0, parallel_length = 0.0, parallel_depth = 0.0;
  double divider = 0.0;          // kerb divider thickness between slots; 0: painted lines only (no obstacle)
  double divider_length = 0.0;   // from the back of the slot toward the lane
  Interval rows_u;               // where the slot rows run; the aisles lie beyond
  std::vector<Interval> lanes;   // v-bands that run the lot's full length
  std::vector<Interval> aisles;  // u-bands that run the lot's full depth
  std::vector<Slot> slots;
  std::vector<std::pair<Interval, Interval>> fixtures;  // walls, kerbs, medians, cars: (u, v) boxes
  bool verge = false;                                   // a planted strip between the aisles
};

/// Stacks rows and lanes from the bottom wall up: [kerbside or row] lane, then (row row lane)… while a closing
/// row still fits, then a last row. Left-over depth becomes a lane with a kerbside row along the top wall, or
/// widens the lanes (up to their maximum) and leaves a perimeter road or, if narrower than a lane, a planted
/// verge along the top wall.
std::vector<std::pair<Band, double>> stack_bands(Random& rng, const ParkingLot& lot, int kerbside_row, double lane_min,
                                                 double lane_max) {
  std::vector<std::pair<Band, double>> bands;
  double room = lot.depth - 2.0 * lot.wall;
  const double sd = lot.slot_depth, lw = lot.lane_width, pd = lot.parallel_depth;
  auto add = [&](Band band, double height) {
    if (height > room) return false;
    bands.push_back({band, height});
    room -= height;
    return true;
  };
  if (kerbside_row < 0 ? !add(Band::parallel_up, pd) : !add(Band::row_up, sd)) return bands;
  if (!add(Band::lane, lw)) return bands;
  while (room >= 3.0 * sd + lw) {
    add(Band::row_down, sd);
    add(Band::row_up, sd);
    add(Band::lane, lw);
  }
  add(Band::row_down, sd);
  if (kerbside_row > 0 && room >= lw + pd) {
    const double lane = std::min(room - pd, lane_max);
    add(Band::gap, room - pd - lane);
    add(Band::lane, lane);
    add(Band::parallel_down, pd);
    return bands;
  }
  // Widen every lane by the same amount; what is left along the top wall is a road if it is wide enough.
  int lanes = 0;
  for (const auto& band : bands) lanes += band.first == Band::lane;
  const double extra = lanes > 0 ? std::min(room / lanes, std::max(0.0, lane_max - lw)) * rng.uniform(0.5, 1.0) : 0.0;
  for (auto& band : bands)
    if (band.first == Band::lane) band.second += extra;
  room -= lanes * extra;
  if (room >= lane_min) add(Band::lane, std::min(room, lane_max));  // a perimeter road
  add(Band::gap, room);                                             // and a verge
  return bands;
}

/// One row of slots across rows_u, its kerb dividers (if any) reaching from the back toward the lane.
void add_slot_row(ParkingLot& lot, const Interval& v, int lane_side, bool parallel) {
  const double pitch = parallel ? lot.parallel_length : lot.slot_width;
  const int count = static_cast<int>(std::floor(lot.rows_u.size() / pitch));
  const double first = lot.rows_u.lo + 0.5 * (lot.rows_u.size() - count * pitch);
  for (int k = 0; k < count; ++k)
    lot.slots.push_back({{first + k * pitch, first + (k + 1) * pitch}, v, lane_side, parallel});
  if (parallel || lot.divider <= 0.0 || count == 0) return;
  const Interval reach =
      lane_side > 0 ? Interval{v.lo, v.lo + lot.divider_length} : Interval{v.hi - lot.divider_length, v.hi};
  for (int k = 0; k <= count; ++k) {
    const double u = first + k * pitch;
    lot.fixtures.push_back({{u - lot.divider / 2, u + lot.divider / 2}, reach});
  }
}

/// Lays the bands out, recording lanes, slots, medians between back-to-back rows and the border wall.
void build_lot(ParkingLot& lot, const std::vector<std::pair<Band, double>>& bands) {
  double v = lot.wall;
  Band previous = Band::gap;
  for (const auto& [band, height] : bands) {
    const Interval span{v, v + height};
    switch (band) {
      case Band::lane: lot.lanes.push_back(span); break;
      case Band::row_up: add_slot_row(lot, span, +1, false); break;
      case Band::row_down: add_slot_row(lot, span, -1, false); break;
      case Band::parallel_up: add_slot_row(lot, span, +1, true); break;
      case Band::parallel_down: add_slot_row(lot, span, -1, true); break;
      case Band::gap:  // a planted verge between the aisles, unless too thin to bother
        if (height < 0.5) break;
        lot.verge = true;
        lot.fixtures.push_back({lot.rows_u, span});
        break;
    }
    if (previous == Band::row_down && band == Band::row_up && lot.divider > 0.0)  // the median kerb
      lot.fixtures.push_back({lot.rows_u, {v - lot.divider / 2, v + lot.divider / 2}});
    previous = band;
    v += height;
  }
  const double L = lot.length, D = lot.depth, t = lot.wall;
  lot.fixtures.push_back({{0, L}, {0, t}});
  lot.fixtures.push_back({{0, L}, {D - t, D}});
  lot.fixtures.push_back({{0, t}, {t, D - t}});
  lot.fixtures.push_back({{L - t, L}, {t, D - t}});
}

/// Parks cars (boxes about the robot's size, a little off-centre) in a random 40–90 % of the slots, always
/// leaving at least one slot empty.
void park_cars(Random& rng, ParkingLot& lot, const Sizing& sz) {
  const int n = static_cast<int>(lot.slots.size());
  if (n == 0) return;
  const int taken = std::min(n - 1, static_cast<int>(std::lround(rng.uniform(0.4, 0.9) * n)));
  for (int i : random_subset(rng, n, taken)) {
    Slot& slot = lot.slots[static_cast<std::size_t>(i)];
    slot.taken = true;
    const double car_length = sz.length * rng.uniform(0.95, 1.2), car_width = sz.width * rng.uniform(0.95, 1.15);
    const Interval inside{slot.u.lo + lot.divider / 2, slot.u.hi - lot.divider / 2};
    const double along_u = slot.parallel ? car_length : car_width;
    const double along_v = slot.parallel ? car_width : car_length;
    const double cu = inside.mid() + rng.uniform(-0.3, 0.3) * std::max(0.0, inside.size() - along_u);
    const double cv = slot.v.mid() + rng.uniform(-0.35, 0.35) * std::max(0.0, slot.v.size() - along_v);
    lot.fixtures.push_back({{cu - along_u / 2, cu + along_u / 2}, {cv - along_v / 2, cv + along_v / 2}});
  }
}

/// The robot parked in a slot: centred (give or take 5 cm), facing the lane or the back (either along u for
/// a parallel slot).
Pose slot_pose(Random& rng, const LotFrame& frame, const Slot& slot) {
  const double u = slot.u.mid() + rng.uniform(-0.05, 0.05), v = slot.v.mid() + rng.uniform(-0.05, 0.05);
  const double toward_lane = slot.parallel ? 0.0 : (slot.lane_side > 0 ? kPi / 2 : -kPi / 2);
  const double heading = toward_lane + (rng.chance(0.5) ? 0.0 : kPi) + rng.uniform(-0.03, 0.03);
  return frame.pose(u, v, heading);
}

/// The robot driving along a lane or an aisle, either way, near its middle.
Pose lane_pose(Random& rng, const LotFrame& frame, const ParkingLot& lot, const Sizing& sz) {
  const int lanes = static_cast<int>(lot.lanes.size()), total = lanes + static_cast<int>(lot.aisles.size());
  if (total == 0) return frame.pose(lot.length / 2, lot.depth / 2, 0.0);
  const int pick = rng.integer(0, total - 1);
  const bool along_u = pick < lanes;
  const Interval across =
      along_u ? lot.lanes[static_cast<std::size_t>(pick)] : lot.aisles[static_cast<std::size_t>(pick - lanes)];
  const double extent = along_u ? lot.length : lot.depth;
  const double margin = lot.wall + sz.length / 2 + 0.3;
  const double along = rng.uniform(margin, std::max(margin, extent - margin));
  const double wiggle = std::max(0.0, (across.size() - sz.width) / 2 - 0.15);
  const double centre = across.mid() + rng.uniform(-0.5, 0.5) * wiggle;
  const double heading = (rng.chance(0.5) ? 0.0 : kPi) + rng.uniform(-0.15, 0.15);
  return along_u ? frame.pose(along, centre, heading) : frame.pose(centre, along, heading + kPi / 2);
}

/// "2.6" or "2.6–3.1": the lanes' widths [m].
std::string lane_widths(const ParkingLot& lot) {
  if (lot.lanes.empty()) return "0";
  double narrowest = std::numeric_limits<double>::infinity(), widest = 0.0;
  for (const Interval& lane : lot.lanes) {
    narrowest = std::min(narrowest, lane.size());
    widest = std::max(widest, lane.size());
  }
  return fixed(narrowest) == fixed(widest) ? fixed(widest) : fixed(narrowest) + "–" + fixed(widest);
}

/// The lot's sizes, bands, slots and cars, in its own frame (length ≥ depth).
ParkingLot random_lot(Random& rng, double length, double depth, const Sizing& sz) {
  const double s = sz.scale;
  ParkingLot lot;
  lot.length = length;
  lot.depth = depth;
  // Bigger lots get wider lanes and deeper slots on average, as real ones do.
  const double roomy = (depth - 10.0) / 30.0;  // 0 … 1
  lot.lane_width = s * rng.uniform(2.2, 2.2 + 1.3 * (0.4 + 0.6 * roomy));
  lot.slot_width = s * rng.uniform(1.2, 1.6);
  lot.slot_depth = s * rng.uniform(1.6, 1.6 + 0.6 * (0.5 + 0.5 * roomy));
  lot.parallel_length = s * rng.uniform(1.6, 2.2);
  lot.parallel_depth = s * rng.uniform(0.9, 1.2);
  if (rng.chance(0.6)) {
    lot.divider = 0.08;
    lot.divider_length = lot.slot_depth * rng.uniform(0.4, 0.9);
  }
  const bool right_aisle = rng.chance(0.7);
  lot.aisles.push_back({lot.wall, lot.wall + lot.lane_width});
  if (right_aisle) lot.aisles.push_back({length - lot.wall - lot.lane_width, length - lot.wall});
  lot.rows_u = {lot.wall + lot.lane_width, length - lot.wall - (right_aisle ? lot.lane_width : 0.0)};
  const int kerbside = rng.chance(0.4) ? (rng.chance(0.5) ? -1 : +1) : 0;  // bottom, top or none
  build_lot(lot, stack_bands(rng, lot, kerbside, s * 2.2, s * 3.5));
  park_cars(rng, lot, sz);
  return lot;
}

std::string describe_lot(const ParkingLot& lot, const MapSpec& map) {
  int rows = 0, parallel = 0, taken = 0;
  for (std::size_t i = 0; i < lot.slots.size(); ++i) {
    const Slot& slot = lot.slots[i];
    if (!slot.parallel && (i == 0 || slot.v.lo != lot.slots[i - 1].v.lo)) ++rows;
    parallel += slot.parallel;
    taken += slot.taken;
  }
  std::string text = "Parking lot, " + size_text(map) + ", border wall " + fixed(lot.wall) +
                     " m: " + std::to_string(rows) + " row(s) of perpendicular slots " + fixed(lot.slot_width, 2) +
                     " × " + fixed(lot.slot_depth, 2) + " m (" +
                     (lot.divider > 0.0 ? "kerb dividers" : "painted lines") + ") on " +
                     std::to_string(lot.lanes.size()) + " lane(s) " + lane_widths(lot) + " m wide, aisles " +
                     fixed(lot.lane_width) + " m wide at " + (lot.aisles.size() == 2 ? "both ends" : "one end");
  if (parallel > 0)
    text += ", a kerbside row of " + std::to_string(parallel) + " parallel slots " + fixed(lot.parallel_length, 2) +
            " × " + fixed(lot.parallel_depth, 2) + " m";
  text += "; " + std::to_string(taken) + " of " + std::to_string(lot.slots.size()) + " slots taken by parked cars";
  if (lot.verge) text += ", a planted verge";
  return text +
         ". Goal: an empty slot, facing the lane or the back (sometimes a parallel slot); start: in a lane or "
         "aisle, or in another empty slot.";
}

template <class T>
const T& pick(Random& rng, const std::vector<T>& items) {
  return items[static_cast<std::size_t>(rng.integer(0, static_cast<int>(items.size()) - 1))];
}

Layout parking_layout(Random& rng, const Sizing& sz) {
  const double width = random_side(rng), height = random_side(rng);
  const LotFrame frame{height > width};
  const ParkingLot lot = random_lot(rng, std::max(width, height), std::min(width, height), sz);

  Layout layout;
  layout.map = empty_map(width, height);
  for (const auto& [u, v] : lot.fixtures) layout.map.obstacles.push_back(frame.box(u, v));
  layout.description = describe_lot(lot, layout.map);

  std::vector<Slot> perpendicular, parallel;
  for (const Slot& slot : lot.slots)
    if (!slot.taken) (slot.parallel ? parallel : perpendicular).push_back(slot);
  layout.sample_goal = [frame, lot, perpendicular, parallel, sz](Random& r) {
    if (!parallel.empty() && (perpendicular.empty() || r.chance(0.25))) return slot_pose(r, frame, pick(r, parallel));
    if (!perpendicular.empty()) return slot_pose(r, frame, pick(r, perpendicular));
    return lane_pose(r, frame, lot, sz);
  };
  std::vector<Slot> empty = perpendicular;
  empty.insert(empty.end(), parallel.begin(), parallel.end());
  layout.sample_start = [frame, lot, empty, sz](Random& r, const Pose&) {
    // The goal's own slot is too close to be chosen (kMinProblemSeparation), so any empty slot will do.
    if (empty.size() >= 2 && r.chance(0.25)) return slot_pose(r, frame, pick(r, empty));
    return lane_pose(r, frame, lot, sz);
  };
  layout.preferred_separation = 0.3 * diagonal(width, height);
  return layout;
}

// ---- field ----------------------------------------------------------------------------------------------
// Random axis-aligned rectangles (sides 0.3–3 m) and circles (radius 0.2–1.5 m), each wholly inside the
// map, until their density reaches a random target of 3–22 %. Density here is the obstacles' total area over
// the map's area with overlaps counted as often as they occur (so the covered fraction can be a little
// lower); no obstacle is added that would push it past 22 %. Start and goal anywhere, any heading, far apart.

constexpr double kFieldDensityMin = 0.03, kFieldDensityMax = 0.22;

Layout field_layout(Random& rng, const Sizing& sz) {
  const double width = random_side(rng), height = random_side(rng);
  const double map_area = width * height;
  const double target = rng.uniform(kFieldDensityMin, kFieldDensityMax);
  Layout layout;
  layout.map = empty_map(width, height);
  double area = 0.0;
  int rects = 0, circles = 0;
  for (int tries = 0; area < target * map_area && tries < 20000; ++tries) {
    if (rng.chance(0.5)) {
      const double w = rng.uniform(0.3, 3.0), h = rng.uniform(0.3, 3.0);
      const RectObstacle r{rng.uniform(0.0, width - w), rng.uniform(0.0, height - h), w, h};
      if (area + w * h > kFieldDensityMax * map_area) continue;
      layout.map.obstacles.push_back(r);
      area += w * h;
      ++rects;
    } else {
      const double radius = rng.uniform(0.2, 1.5);
      const CircleObstacle c{rng.uniform(radius, width - radius), rng.uniform(radius, height - radius), radius};
      if (area + kPi * radius * radius > kFieldDensityMax * map_area) continue;
      layout.map.obstacles.push_back(c);
      area += kPi * radius * radius;
      ++circles;
    }
  }
  layout.description = "Obstacle field, " + size_text(layout.map) + ": " + std::to_string(rects) +
                       " rectangles (sides 0.3–3 m) and " + std::to_string(circles) +
                       " circles (radius 0.2–1.5 m) placed uniformly until their total area (overlaps counted "
                       "twice) reached " +
                       fixed(100.0 * area / map_area) + " % of the map (target " + fixed(100.0 * target) +
                       " %). Start and goal at random free poses with random headings, "
                       "preferably at least 40 % of the map diagonal apart.";
  const double margin = sz.circumradius() + kPoseClearance;
  auto anywhere = [width, height, margin](Random& r) {
    return Pose{r.uniform(margin, std::max(margin, width - margin)),
                r.uniform(margin, std::max(margin, height - margin)), random_heading(r)};
  };
  layout.sample_goal = anywhere;
  layout.sample_start = [anywhere](Random& r, const Pose&) { return anywhere(r); };
  layout.preferred_separation = 0.4 * diagonal(width, height);
  return layout;
}

// ---- corridor -------------------------------------------------------------------------------------------
// A winding corridor: a centre line of 3–8 straight legs with right-angle or oblique turns (30°–120°, in 15°
// steps), 1.2–3 m wide, from one map border to another. Everything else is blocked by exactly two polygons,
// the regions left and right of the corridor, each bounded by one side of the corridor (offset lines meeting
// at mitred joints) and the map border. The first and last legs meet the border at right angles, so the
// border closes the corridor's ends. Start near one end, goal near the other.

constexpr double kCorridorWall = 0.4;  // the thinnest wall between two legs [m]
constexpr int kDirections = 24;        // directions in 15° steps

/// Unit vector at k·15°, from square roots only, so every platform computes the same bits (libm's sin and
/// cos need not); quarter turns are exact swaps and negations.
Vec2 direction(int k) {
  k = ((k % kDirections) + kDirections) % kDirections;
  const double r6 = std::sqrt(6.0), r2 = std::sqrt(2.0);
  const double c15 = (r6 + r2) / 4, s15 = (r6 - r2) / 4, c30 = std::sqrt(3.0) / 2, c45 = std::sqrt(0.5);
  const std::array<Vec2, 6> quadrant{Vec2{1.0, 0.0}, Vec2{c15, s15}, Vec2{c30, 0.5},
                                     Vec2{c45, c45}, Vec2{0.5, c30}, Vec2{s15, c15}};
  Vec2 d = quadrant[static_cast<std::size_t>(k % 6)];
  for (int q = 0; q < k / 6; ++q) d = Vec2{-d.y(), d.x()};
  return d;
}

double direction_angle(int k) { return normalize_angle(k * (kPi / 12)); }

/// The turn from direction a to b, in 15° steps, in −12 … 11.
int turn_between(int a, int b) { return ((b - a) % kDirections + kDirections + 12) % kDirections - 12; }

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_squared = ab.squaredNorm();
  const double t = length_squared > 0.0 ? std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Distance between segments ab and cd (0 when they cross).
double segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d), point_segment_distance(c, a, b),
                   point_segment_distance(d, a, b)});
}

/// No two edges of the closed polygon that are not neighbours come within `gap` of each other.
bool is_simple(const std::vector<Vec2>& polygon, double gap) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segment_distance(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n]) < gap) return false;
    }
  return true;
}

/// Smallest distance between two open polylines.
double polyline_distance(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    for (std::size_t j = 0; j + 1 < q.size(); ++j)
      best = std::min(best, segment_distance(p[i], p[i + 1], q[j], q[j + 1]));
  return best;
}

struct Corridor {
  std::vector<Vec2> points;     ///< centre line; the first and last points lie on the map border
  std::vector<int> directions;  ///< per leg, in 15° steps
  double width = 0.0;
};

/// One side of the corridor: the centre line offset by side·width/2 (side +1 left, −1 right), legs meeting at
/// the mitre points where neighbouring offset lines cross.
std::vector<Vec2> side_chain(const Corridor& c, double side) {
  const double h = side * c.width / 2;
  auto normal = [&](std::size_t leg) { return direction(c.directions[leg] + 6); };  // left normal
  std::vector<Vec2> chain{c.points.front() + h * normal(0)};
  for (std::size_t k = 1; k + 1 < c.points.size(); ++k) {
    const Vec2 a = normal(k - 1), b = normal(k);
    chain.push_back(c.points[k] + h * (a + b) / (1.0 + a.dot(b)));  // on both offset lines: m·a = m·b = 1
  }
  chain.push_back(c.points.back() + h * normal(c.directions.size() - 1));
  return chain;
}

/// The map border's corners met walking counter-clockwise from `from` to `to` (both on the border).
std::vector<Vec2> border_corners_ccw(const Vec2& from, const Vec2& to, double width, double height) {
  const double perimeter = 2 * (width + height);
  auto position = [&](const Vec2& p) {  // arc length from (0, 0), counter-clockwise
    if (p.y() == 0.0 && p.x() < width) return p.x();
    if (p.x() == width && p.y() < height) return width + p.y();
    if (p.y() == height && p.x() > 0.0) return width + height + (width - p.x());
    return 2 * width + height + (height - p.y());
  };
  const std::array<Vec2, 4> corners{Vec2{width, 0.0}, Vec2{width, height}, Vec2{0.0, height}, Vec2{0.0, 0.0}};
  const std::array<double, 4> at{width, width + height, 2 * width + height, perimeter};
  const double start = position(from);
  double end = position(to);
  if (end <= start) end += perimeter;
  std::vector<Vec2> out;
  for (int lap = 0; lap < 2; ++lap)
    for (std::size_t i = 0; i < 4; ++i) {
      const double s = at[i] + lap * perimeter;
      if (s > start && s < end) out.push_back(corners[i]);
    }
  return out;
}

/// The two blocked regions, or nothing when the geometry is not clean (a side crossing itself, or the two
/// sides coming closer than a wall anywhere).
std::optional<std::array<PolygonObstacle, 2>> corridor_walls(const Corridor& c, double width, double height) {
  const std::vector<Vec2> left = side_chain(c, +1.0), right = side_chain(c, -1.0);
  if (polyline_distance(left, right) < std::min(kCorridorWall, c.width) - 1e-9) return std::nullopt;
  // Walking a side in the corridor's direction with the region on the left, the border, walked
  // counter-clockwise, closes it: the left side forwards, the right side backwards.
  PolygonObstacle left_region{left};
  for (const Vec2& p : border_corners_ccw(left.back(), left.front(), width, height)) left_region.points.push_back(p);
  PolygonObstacle right_region{std::vector<Vec2>(right.rbegin(), right.rend())};
  for (const Vec2& p : border_corners_ccw(right.front(), right.back(), width, height)) right_region.points.push_back(p);
  if (!is_simple(left_region.points, 1e-6) || !is_simple(right_region.points, 1e-6)) return std::nullopt;
  return std::array<PolygonObstacle, 2>{left_region, right_region};
}

/// A point on a random side of the border, at least `margin` from the corners, and the inward direction.
std::pair<Vec2, int> random_entry(Random& rng, double width, double height, double margin) {
  const double along_x = rng.uniform(margin, width - margin), along_y = rng.uniform(margin, height - margin);
  switch (rng.integer(0, 3)) {
    case 0: return {{along_x, 0.0}, 6};      // bottom, heading +y
    case 1: return {{width, along_y}, 12};   // right, heading −x
    case 2: return {{along_x, height}, 18};  // top, heading −y
    default: return {{0.0, along_y}, 0};     // left, heading +x
  }
}

/// Where the ray from p along the axis direction `axis` (0, 6, 12 or 18) meets the border.
Vec2 exit_point(const Vec2& p, int axis, double width, double height) {
  switch (axis) {
    case 0: return {width, p.y()};
    case 6: return {p.x(), height};
    case 12: return {0.0, p.y()};
    default: return {p.x(), 0.0};
  }
}

/// Right angles half the time, otherwise 30°–120°, to either side.
int random_turn(Random& rng) {
  const int magnitude = rng.chance(0.5) ? 6 : rng.integer(2, 8);
  return rng.chance(0.5) ? magnitude : -magnitude;
}

/// A random walk of `legs` legs, or nothing if it ran into the border or itself. Joints stay `width + wall`
/// inside the border (a 120° turn's outer mitre reaches `width` from its joint); the centre lines of legs that
/// are not neighbours stay `width + wall` apart; legs are long enough for the inner mitres at both ends
/// (≤ 0.87·width each), and the first and last also for the start and goal.
std::optional<Corridor> try_corridor(Random& rng, double width, double height, double corridor_width, int legs,
                                     const Sizing& sz) {
  const double margin = corridor_width + kCorridorWall;
  if (width < 3 * margin || height < 3 * margin) return std::nullopt;
  const double min_leg = 2.0 * corridor_width + 0.5, min_end_leg = min_leg + sz.length;
  const double max_leg = 0.7 * std::max(width, height);
  auto inside = [&](const Vec2& p) {
    return p.x() >= margin && p.x() <= width - margin && p.y() >= margin && p.y() <= height - margin;
  };
  auto clear_of_earlier_legs = [&](const std::vector<Vec2>& pts, const Vec2& a, const Vec2& b) {
    for (std::size_t k = 0; k + 2 < pts.size(); ++k)  // every leg but the last, which the new one continues
      if (segment_distance(pts[k], pts[k + 1], a, b) < margin) return false;
    return true;
  };
  const auto [entry, inward] = random_entry(rng, width, height, margin);
  Corridor c;
  c.width = corridor_width;
  c.points.push_back(entry);
  for (int leg = 0; leg + 1 < legs; ++leg) {
    bool placed = false;
    for (int attempt = 0; attempt < 30 && !placed; ++attempt) {
      const int dir = leg == 0 ? inward : c.directions.back() + random_turn(rng);
      const double length = rng.uniform(leg == 0 ? min_end_leg : min_leg, std::max(min_end_leg, max_leg));
      const Vec2 end = c.points.back() + length * direction(dir);
      if (!inside(end) || !clear_of_earlier_legs(c.points, c.points.back(), end)) continue;
      c.points.push_back(end);
      c.directions.push_back(((dir % kDirections) + kDirections) % kDirections);
      placed = true;
    }
    if (!placed) return std::nullopt;
  }
  // The last leg runs straight to the border along an axis.
  std::array<int, 4> axes{0, 6, 12, 18};
  for (int i = 3; i > 0; --i)
    std::swap(axes[static_cast<std::size_t>(i)], axes[static_cast<std::size_t>(rng.integer(0, i))]);
  for (int axis : axes) {
    const int turn = std::abs(turn_between(c.directions.back(), axis));
    if (turn < 2 || turn > 8) continue;
    const Vec2 end = exit_point(c.points.back(), axis, width, height);
    if ((end - c.points.back()).norm() < min_end_leg) continue;
    if ((end - entry).norm() < kMinProblemSeparation + 2 * sz.length) continue;
    if (!clear_of_earlier_legs(c.points, c.points.back(), end)) continue;
    c.points.push_back(end);
    c.directions.push_back(axis);
    return c;
  }
  return std::nullopt;
}

/// A Z-shaped corridor that fits every map of 10 m or more: the fallback when random walks keep failing.
Corridor fallback_corridor(double width, double height, const Sizing& sz) {
  Corridor c;
  c.width = std::min(1.2 * sz.scale, std::min(width, height) / 5);
  c.points = {{0.0, height / 4}, {width / 2, height / 4}, {width / 2, 3 * height / 4}, {width, 3 * height / 4}};
  c.directions = {0, 6, 0};
  return c;
}

/// A pose on the corridor's centre line (give or take a little sideways), `from_end` metres in from the
/// point `end` of the leg with direction `dir` (pointing away from `end`); heading along the leg either way,
/// or any heading where the corridor is wide enough to turn.
Pose corridor_pose(Random& rng, const Vec2& end, int dir, double corridor_width, const Sizing& sz) {
  const double from_end = sz.length / 2 + kPoseClearance + rng.uniform(0.2, 1.5);
  const double wiggle = std::max(0.0, (corridor_width - sz.width) / 2 - 0.1);
  const Vec2 p = end + from_end * direction(dir) + rng.uniform(-0.5, 0.5) * wiggle * direction(dir + 6);
  const bool can_turn = corridor_width > 2 * sz.circumradius() + 0.2;
  const double heading = can_turn && rng.chance(0.2)
                             ? random_heading(rng)
                             : direction_angle(dir) + (rng.chance(0.5) ? 0.0 : kPi) + rng.uniform(-0.05, 0.05);
  return {p.x(), p.y(), normalize_angle(heading)};
}

Layout corridor_layout(Random& rng, const Sizing& sz) {
  const double width = random_side(rng), height = random_side(rng);
  const double s = sz.scale;
  const double corridor_width = rng.uniform(1.2 * s, std::max(1.2 * s, std::min(3.0 * s, std::min(width, height) / 5)));
  const int legs = rng.integer(3, 8);
  std::optional<Corridor> corridor;
  std::optional<std::array<PolygonObstacle, 2>> walls;
  for (int attempt = 0; attempt < 90 && !walls; ++attempt) {
    // Fewer legs the longer it takes: long walks on small maps rarely close.
    corridor = try_corridor(rng, width, height, corridor_width, std::max(3, legs - attempt / 15), sz);
    if (corridor) walls = corridor_walls(*corridor, width, height);
  }
  bool fallback = false;
  if (!walls) {
    corridor = fallback_corridor(width, height, sz);
    walls = corridor_walls(*corridor, width, height);
    fallback = true;
  }
  Layout layout;
  layout.map = empty_map(width, height);
  if (walls)
    for (const PolygonObstacle& p : *walls) layout.map.obstacles.push_back(p);
  const Corridor c = *corridor;
  int right_angles = 0;
  for (std::size_t k = 1; k < c.directions.size(); ++k)
    right_angles += std::abs(turn_between(c.directions[k - 1], c.directions[k])) == 6;
  const int turns = static_cast<int>(c.directions.size()) - 1;
  layout.description = "Winding corridor, " + size_text(layout.map) + ": " + std::to_string(c.directions.size()) +
                       " legs, " + fixed(c.width, 2) + " m wide, " + std::to_string(right_angles) +
                       " right-angle and " + std::to_string(turns - right_angles) +
                       " oblique turn(s), from border to border" + (fallback ? " (the fallback Z shape)" : "") +
                       "; everything else blocked by two polygons (the regions left and right of it). Start near "
                       "one end, goal near the other, heading along the corridor either way (or any heading "
                       "where it is wide enough to turn).";
  const int first = c.directions.front(), last = c.directions.back();
  layout.sample_start = [c, first, sz](Random& r, const Pose&) {
    return corridor_pose(r, c.points.front(), first, c.width, sz);
  };
  layout.sample_goal = [c, last, sz](Random& r) { return corridor_pose(r, c.points.back(), last + 12, c.width, sz); };
  return layout;
}

// ---- maze -----------------------------------------------------------------------------------------------
// A grid maze, 2–3.5 m cells and 0.1–0.3 m walls, carved by randomized depth-first search (the recursive
// backtracker, iteratively), so every cell is reachable; then up to one interior wall per eight cells removed
// for loops.
// Walls are rectangles, collinear neighbours merged. Start and goal in cells far apart along the maze.

struct Maze {
  int nx = 0, ny = 0;
  std::vector<char> open_east, open_north;  // the passage from cell (i, j) to (i+1, j) / (i, j+1)

  int cell(int i, int j) const { return j * nx + i; }
  /// Whether the passage from cell (i, j) one step along (di, dj) is open (the border never is).
  bool open(int i, int j, int di, int dj) const {
    const int ti = i + di, tj = j + dj;
    if (ti < 0 || tj < 0 || ti >= nx || tj >= ny) return false;
    if (di != 0) return open_east[static_cast<std::size_t>(cell(std::min(i, ti), j))] != 0;
    return open_north[static_cast<std::size_t>(cell(i, std::min(j, tj)))] != 0;
  }
  void set_open(int i, int j, int di, int dj) {
    if (di != 0)
      open_east[static_cast<std::size_t>(cell(std::min(i, i + di), j))] = 1;
    else
      open_north[static_cast<std::size_t>(cell(i, std::min(j, j + dj)))] = 1;
  }
  /// Steps from `from` to every cell through open passages (breadth-first).
  std::vector<int> distances_from(int from) const {
    std::vector<int> distance(static_cast<std::size_t>(nx * ny), -1);
    std::vector<int> queue{from};
    distance[static_cast<std::size_t>(from)] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int c = queue[head], i = c % nx, j = c / nx;
      for (const auto& [di, dj] : kSteps) {
        if (!open(i, j, di, dj)) continue;
        const int next = cell(i + di, j + dj);
        if (distance[static_cast<std::size_t>(next)] >= 0) continue;
        distance[static_cast<std::size_t>(next)] = distance[static_cast<std::size_t>(c)] + 1;
        queue.push_back(next);
      }
    }
    return distance;
  }
  static constexpr std::array<std::pair<int, int>, 4> kSteps{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
};

Maze carve_maze(Random& rng, int nx, int ny) {
  Maze m;
  m.nx = nx;
  m.ny = ny;
  m.open_east.assign(static_cast<std::size_t>(nx * ny), 0);
  m.open_north.assign(static_cast<std::size_t>(nx * ny), 0);
  std::vector<char> visited(static_cast<std::size_t>(nx * ny), 0);
  std::vector<int> stack{rng.integer(0, nx * ny - 1)};
  visited[static_cast<std::size_t>(stack.back())] = 1;
  while (!stack.empty()) {
    const int c = stack.back(), i = c % nx, j = c / nx;
    std::array<std::pair<int, int>, 4> unvisited{};
    int count = 0;
    for (const auto& [di, dj] : Maze::kSteps) {
      const int ti = i + di, tj = j + dj;
      if (ti >= 0 && tj >= 0 && ti < nx && tj < ny && !visited[static_cast<std::size_t>(m.cell(ti, tj))])
        unvisited[static_cast<std::size_t>(count++)] = {di, dj};
    }
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const auto [di, dj] = unvisited[static_cast<std::size_t>(rng.integer(0, count - 1))];
    m.set_open(i, j, di, dj);
    visited[static_cast<std::size_t>(m.cell(i + di, j + dj))] = 1;
    stack.push_back(m.cell(i + di, j + dj));
  }
  return m;
}

/// Knocks out up to `count` interior walls (so the maze has loops); returns how many were removed.
int add_loops(Random& rng, Maze& m, int count) {
  int removed = 0;
  for (int attempt = 0; attempt < 20 * count && removed < count; ++attempt) {
    const int i = rng.integer(0, m.nx - 1), j = rng.integer(0, m.ny - 1);
    const auto [di, dj] = Maze::kSteps[static_cast<std::size_t>(rng.integer(0, 1))];  // east or north
    if (i + di >= m.nx || j + dj >= m.ny || m.open(i, j, di, dj)) continue;
    m.set_open(i, j, di, dj);
    ++removed;
  }
  return removed;
}

/// The walls as rectangles, [k·cell, k·cell + thickness] across each grid line, runs along a line merged.
std::vector<Obstacle> maze_walls(const Maze& m, double cell, double thickness) {
  std::vector<Obstacle> walls;
  for (int j = 0; j <= m.ny; ++j)  // horizontal grid lines, the wall below cell row j
    for (int i = 0; i < m.nx;) {
      auto wall = [&](int k) { return j == 0 || j == m.ny || !m.open(k, j - 1, 0, 1); };
      if (!wall(i)) {
        ++i;
        continue;
      }
      int last = i;
      while (last + 1 < m.nx && wall(last + 1)) ++last;
      walls.push_back(RectObstacle{i * cell, j * cell, (last + 1 - i) * cell + thickness, thickness});
      i = last + 1;
    }
  for (int i = 0; i <= m.nx; ++i)  // vertical grid lines, the wall left of cell column i
    for (int j = 0; j < m.ny;) {
      auto wall = [&](int k) { return i == 0 || i == m.nx || !m.open(i - 1, k, 1, 0); };
      if (!wall(j)) {
        ++j;
        continue;
      }
      int last = j;
      while (last + 1 < m.ny && wall(last + 1)) ++last;
      walls.push_back(RectObstacle{i * cell, j * cell, thickness, (last + 1 - j) * cell + thickness});
      j = last + 1;
    }
  return walls;
}

/// Cells along one side so that the map (cells·size + one wall) is 10–40 m.
int maze_cells(Random& rng, double cell, double thickness) {
  int lo = static_cast<int>(std::ceil((10.0 - thickness) / cell)),
      hi = static_cast<int>(std::floor((40.0 - thickness) / cell));
  while (lo * cell + thickness < 10.0) ++lo;
  while (hi > 1 && hi * cell + thickness > 40.0) --hi;
  return rng.integer(std::max(1, lo), std::max(1, hi));
}

Layout maze_layout(Random& rng, const Sizing& sz) {
  const double cell = std::min(13.0, sz.scale * rng.uniform(2.0, 3.5)), thickness = rng.uniform(0.1, 0.3);
  const int nx = maze_cells(rng, cell, thickness), ny = maze_cells(rng, cell, thickness);
  Maze maze = carve_maze(rng, nx, ny);
  const int loops = add_loops(rng, maze, rng.integer(0, std::max(1, nx * ny / 8)));
  Layout layout;
  layout.map = empty_map(nx * cell + thickness, ny * cell + thickness);
  layout.map.obstacles = maze_walls(maze, cell, thickness);
  layout.description = "Maze, " + size_text(layout.map) + ": " + std::to_string(nx) + " × " + std::to_string(ny) +
                       " cells of " + fixed(cell, 2) + " m, walls " + fixed(thickness, 2) +
                       " m thick, carved by randomized depth-first search, " + std::to_string(loops) +
                       " extra opening(s) for loops. Start and goal at cell centres, the start at least 60 % of "
                       "the longest path from the goal's cell away; headings quarter turns (give or take 0.1 rad) "
                       "or random.";
  // A pose near a cell's centre: inside the cell's free square the robot fits at any heading.
  const double free_side = cell - thickness;
  const double jitter = std::max(0.0, (free_side - 2 * sz.circumradius()) / 2 - kPoseClearance) * 0.5;
  auto cell_pose = [=](Random& r, int c) {
    const double x = (c % nx) * cell + thickness + free_side / 2 + r.uniform(-jitter, jitter);
    const double y = (c / nx) * cell + thickness + free_side / 2 + r.uniform(-jitter, jitter);
    const double heading = r.chance(0.7) ? r.integer(0, 3) * (kPi / 2) + r.uniform(-0.1, 0.1) : random_heading(r);
    return Pose{x, y, normalize_angle(heading)};
  };
  layout.sample_goal = [=](Random& r) { return cell_pose(r, r.integer(0, nx * ny - 1)); };
  layout.sample_start = [=](Random& r, const Pose& goal) {
    const int gi = std::clamp(static_cast<int>(std::floor(goal.x / cell)), 0, nx - 1);
    const int gj = std::clamp(static_cast<int>(std::floor(goal.y / cell)), 0, ny - 1);
    const std::vector<int> distance = maze.distances_from(maze.cell(gi, gj));
    const int farthest = *std::max_element(distance.begin(), distance.end());
    std::vector<int> far;
    for (int k = 0; k < nx * ny; ++k)
      if (distance[static_cast<std::size_t>(k)] >= std::max(1.0, 0.6 * farthest)) far.push_back(k);
    if (far.empty()) return cell_pose(r, r.integer(0, nx * ny - 1));
    return cell_pose(r, pick(r, far));
  };
  return layout;
}

// ---- checking poses -------------------------------------------------------------------------------------

/// Judges poses on one layout's map: free for the robot grown by kPoseClearance (on the occupancy grid, with
/// the FootprintChecker of a World built once per layout), and whether two centres can be joined at all.
class PoseChecker {
 public:
  PoseChecker(const MapSpec& map, const Sizing& sz) {
    if (!sz.checkable) return;  // nothing can be checked for an unusable body; every pose passes
    RobotParams grown = sz.robot;
    grown.length += 2 * kPoseClearance;
    grown.width += 2 * kPoseClearance;
    world_ = std::make_unique<World>(map, grown);
    label_components(sz.width / 2);
  }

  bool free(const Pose& p) const {
    return !world_ || (world_->footprint().inside_map(p) && world_->footprint().is_free(p));
  }

  /// Whether the two centres' cells lie in one 8-connected region of cells where the robot's centre can be.
  bool connected(const Pose& a, const Pose& b) const {
    if (!world_) return true;
    const int la = label_at(a), lb = label_at(b);
    return la >= 0 && la == lb;
  }

 private:
  int label_at(const Pose& p) const {
    const CellIndex c = world_->map().cell_of(p.x, p.y);
    if (!world_->map().in_grid(c.col, c.row)) return -1;
    return label_[static_cast<std::size_t>(c.row) * static_cast<std::size_t>(world_->map().cols()) +
                  static_cast<std::size_t>(c.col)];
  }

  /// A free footprint contains the disc of radius half_width about its centre p, so every occupied cell
  /// centre q is farther than half_width from p, and more than half_width − res·√2/2 from the centre of p's
  /// cell. Cells meeting that bound are "passable"; a path's centre moves through neighbouring passable cells,
  /// so start and goal in different regions cannot be joined. (The converse need not hold.)
  void label_components(double half_width) {
    const DistanceField& field = world_->footprint().distance_field();
    const int cols = field.cols(), rows = field.rows();
    const double bound = (half_width - field.resolution() * std::sqrt(0.5)) / field.resolution();
    const double bound_squared = bound > 0.0 ? bound * bound : 0.0;
    const std::vector<std::int32_t>& squared = field.squared_cells();
    label_.assign(squared.size(), -1);
    auto passable = [&](std::size_t k) { return squared[k] > bound_squared; };
    std::vector<int> stack;
    int next_label = 0;
    for (std::size_t seed = 0; seed < squared.size(); ++seed) {
      if (label_[seed] >= 0 || !passable(seed)) continue;
      label_[seed] = next_label;
      stack.assign(1, static_cast<int>(seed));
      while (!stack.empty()) {
        const int k = stack.back();
        stack.pop_back();
        const int col = k % cols, row = k / cols;
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc) {
            const int c = col + dc, r = row + dr;
            if (c < 0 || r < 0 || c >= cols || r >= rows) continue;
            const std::size_t n =
                static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c);
            if (label_[n] >= 0 || !passable(n)) continue;
            label_[n] = next_label;
            stack.push_back(static_cast<int>(n));
          }
      }
      ++next_label;
    }
  }

  std::unique_ptr<World> world_;
  std::vector<int> label_;
};

double distance(const Pose& a, const Pose& b) { return diagonal(a.x - b.x, a.y - b.y); }

struct PosePair {
  Pose start, goal;
};

/// Rejection sampling with at most kPoseAttempts samples: a free goal, then starts that are free, connected
/// to it and at least kMinProblemSeparation away, keeping the farthest and stopping early at the layout's
/// preferred separation. A goal that yields no start within kStartsPerGoal samples is replaced.
std::optional<PosePair> pick_poses(const Layout& layout, const PoseChecker& checker, Random& rng) {
  std::optional<PosePair> best;
  double best_distance = -1.0;
  int attempts = 0;
  while (attempts < kPoseAttempts) {
    std::optional<Pose> goal;
    while (!goal && attempts < kPoseAttempts) {
      ++attempts;
      const Pose candidate = layout.sample_goal(rng);
      if (checker.free(candidate)) goal = candidate;
    }
    if (!goal) break;
    for (int k = 0; k < kStartsPerGoal && attempts < kPoseAttempts; ++k) {
      ++attempts;
      const Pose start = layout.sample_start(rng, *goal);
      const double d = distance(start, *goal);
      if (d < kMinProblemSeparation || d <= best_distance || !checker.free(start) || !checker.connected(start, *goal))
        continue;
      best = PosePair{start, *goal};
      best_distance = d;
      if (d >= layout.preferred_separation) return best;
    }
    if (best) return best;  // a good enough pair for this goal; more goals would only cost time
  }
  return best;
}

/// Whether the rectangle lies inside the map rectangle.
bool inside_map(const MapSpec& map, const OrientedRect& rect) {
  for (const Vec2& c : rect.corners())
    if (c.x() < map.origin.x() || c.y() < map.origin.y() || c.x() > map.origin.x() + map.width ||
        c.y() > map.origin.y() + map.height)
      return false;
  return true;
}

/// The last resort: poses from the samplers (or, if those leave the map or come too close, both ends of the
/// map's middle line along its longer side), and every obstacle within reach of them removed. The reach is
/// the clearance plus two cells, so the grid, which marks every cell an obstacle touches, is clear too.
PosePair clear_around_poses(Layout& layout, Random& rng, const Sizing& sz) {
  PosePair p;
  p.goal = layout.sample_goal(rng);
  p.start = layout.sample_start(rng, p.goal);
  const double reach = kPoseClearance + 2 * kResolution;
  auto grown = [&](const Pose& q) {
    return OrientedRect{{q.x, q.y}, q.theta, sz.length / 2 + reach, sz.width / 2 + reach};
  };
  if (!inside_map(layout.map, grown(p.start)) || !inside_map(layout.map, grown(p.goal)) ||
      distance(p.start, p.goal) < kMinProblemSeparation) {
    const double w = layout.map.width, h = layout.map.height, end = sz.length / 2 + reach + kResolution;
    p.start = w >= h ? Pose{end, h / 2, 0.0} : Pose{w / 2, end, kPi / 2};
    p.goal = w >= h ? Pose{w - end, h / 2, 0.0} : Pose{w / 2, h - end, kPi / 2};
  }
  std::vector<Obstacle>& obstacles = layout.map.obstacles;
  obstacles.erase(
      std::remove_if(obstacles.begin(), obstacles.end(),
                     [&](const Obstacle& o) { return intersects(grown(p.start), o) || intersects(grown(p.goal), o); }),
      obstacles.end());
  return p;
}

Layout make_layout(ProblemKind kind, Random& rng, const Sizing& sz) {
  switch (kind) {
    case ProblemKind::parking: return parking_layout(rng, sz);
    case ProblemKind::field: return field_layout(rng, sz);
    case ProblemKind::corridor: return corridor_layout(rng, sz);
    case ProblemKind::maze: return maze_layout(rng, sz);
  }
  return field_layout(rng, sz);
}

}  // namespace

Scenario random_problem(std::uint64_t seed, int index, const RobotParams& robot, const PlannerConfig& planner) {
  const ProblemKind kind = problem_kind(index);
  const Sizing sz = sizing_for(robot);
  Random rng(problem_seed(seed, index));

  Layout layout;
  std::optional<PosePair> poses;
  int layouts = 0;
  while (!poses && layouts < kLayoutAttempts) {
    layout = make_layout(kind, rng, sz);
    ++layouts;
    const PoseChecker checker(layout.map, sz);
    poses = pick_poses(layout, checker, rng);
  }
  std::string note;
  if (layouts > 1) note = " (layout attempt " + std::to_string(layouts) + ")";
  if (!poses) {
    poses = clear_around_poses(layout, rng, sz);
    note += " (no free start and goal found: obstacles around them removed)";
  }

  Scenario s;
  s.name = "sweep-" + std::to_string(seed) + "-" + std::to_string(index) + "-" + std::string(kind_name(kind));
  s.description = layout.description + note + " Problem " + std::to_string(index) + " of the random sweep with seed " +
                  std::to_string(seed) + " (quadsteer::random_problem).";
  s.map = std::move(layout.map);
  s.start = poses->start;
  s.goal = poses->goal;
  s.robot = robot;
  s.planner = planner;
  const bool ackermann_enabled =
      std::find(planner.modes.begin(), planner.modes.end(), Mode::ackermann) != planner.modes.end();
  s.start_mode = ackermann_enabled || planner.modes.empty() ? Mode::ackermann : planner.modes.front();
  s.goal_mode = std::nullopt;
  return s;
}

}  // namespace quadsteer
