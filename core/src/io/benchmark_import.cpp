// Benchmark scenes → Scenario (benchmark_import.hpp; the rules and every choice: docs/benchmarks.md).
#include "quadsteer/io/benchmark_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/io/input_file.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer::io {
namespace {

namespace fs = std::filesystem;

// ---- Vehicles ----------------------------------------------------------------------------------------------

/// TPCAP's car (the organiser's viewers): wheelbase 2.8 m, front overhang 0.96 m, rear overhang 0.929 m, width
/// 1.942 m; steering |δ| ≤ 0.7 rad as in the organiser's CommonParking rules for the same car.
constexpr double kTpcapWheelbase = 2.8, kTpcapFrontOverhang = 0.96, kTpcapRearOverhang = 0.929;
constexpr double kTpcapWidth = 1.942, kTpcapMaxSteer = 0.7;
constexpr double kTpcapLength = kTpcapRearOverhang + kTpcapWheelbase + kTpcapFrontOverhang;  // 4.689 m
/// From the rear-axle midpoint (TPCAP's reference point) forward to the body's centre (ours): 1.4155 m.
constexpr double kTpcapRearAxleToCentre = kTpcapLength / 2.0 - kTpcapRearOverhang;

/// The Clearpath Jackal of BARN: 0.508 × 0.430 m (the BARN data's SOURCE.md).
constexpr double kJackalLength = 0.508, kJackalWidth = 0.430;

/// BARN's fixed query (the challenge's run.py): start (−2.25, 3) facing +y, goal 10 m ahead, reached within 1 m.
constexpr double kBarnStartX = -2.25, kBarnStartY = 3.0, kBarnStartYaw = 1.57;
constexpr double kBarnGoalX = -2.25, kBarnGoalY = 13.0, kBarnGoalTolerance = 1.0;

/// MovingAI cell sizes [m] for the maps of docs/benchmarks.md: the narrowest passage each map is about (1-cell doors,
/// 16- and 4-cell corridors, 1–11-cell streets) made wider than our robot's 0.62 m.
const std::map<std::string, double>& movingai_cell_sizes() {
  static const std::map<std::string, double> sizes{{"Berlin_0_256.map", 1.0}, {"32room_000.map", 0.8},
                                                   {"maze512-16-0.map", 0.1}, {"room-32-32-4.map", 0.8},
                                                   {"maze-32-32-4.map", 0.4}};
  return sizes;
}

/// A benchmark vehicle of the given body, with our 4WIS modes: wheelbase and track in Table I's proportion to the
/// body (0.68 of its length, 0.52/0.62 of its width), the other parameters Table I's.
RobotParams vehicle_like_table_one(double length, double width) {
  const RobotParams table_one;
  RobotParams r;
  r.length = length;
  r.width = width;
  r.wheelbase = length * table_one.wheelbase / table_one.length;
  r.track = width * table_one.track / table_one.width;
  return r;
}

RobotParams tpcap_car() {
  RobotParams r = vehicle_like_table_one(kTpcapLength, kTpcapWidth);
  r.wheelbase = kTpcapWheelbase;
  r.max_steer = kTpcapMaxSteer;
  return r;
}

// ---- Common scene building -----------------------------------------------------------------------------------

std::string read_file(const std::string& path, const std::string& what) {
  std::string why;
  std::optional<std::string> text = read_input_file(path, kMaxScenarioBytes, why);
  if (!text) throw InputError({{path, "", "cannot read " + what + ": " + why}});
  const std::string nul = nul_byte_problem(*text);
  if (!nul.empty()) throw InputError({{path, "", nul}});
  return std::move(*text);
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

double floor_to_mm(double v) { return std::max(0.001, std::floor(v * 1000.0 + 1e-9) / 1000.0); }
double ceil_to_mm(double v) { return std::ceil(v * 1000.0 - 1e-9) / 1000.0; }

struct Box {
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min;
  double x_max = -std::numeric_limits<double>::infinity(), y_max = x_max;
  void add(const Vec2& p) {
    x_min = std::min(x_min, p.x());
    y_min = std::min(y_min, p.y());
    x_max = std::max(x_max, p.x());
    y_max = std::max(y_max, p.y());
  }
  void add(const AlignedBox& b) {
    add(Vec2(b.x_min, b.y_min));
    add(Vec2(b.x_max, b.y_max));
  }
  void add_footprint(const Pose& pose, const RobotParams& robot) {
    const OrientedRect rect{pose.position(), pose.theta, robot.length / 2.0, robot.width / 2.0};
    for (const Vec2& c : rect.corners()) add(c);
  }
};

/// The occupancy raster's cell: 1/25 of the robot's width (twice as fine, relative to the robot, as our own
/// scenarios' 0.05 m), so rasterizing the exact shapes (which only ever adds cells) narrows a gap by at most
/// 2·√2/25 ≈ 11 % of the robot's width. Finer costs time: the footprint is checked so that no point moves more
/// than a cell between checks, over more cells each (docs/benchmarks.md: 1/50 made TPCAP's median 1.5× slower).
double raster_cell_for(const RobotParams& robot) { return floor_to_mm(robot.width / 25.0); }

/// The raster cell the options ask for, or raster_cell_for(robot).
double raster_cell(const ImportOptions& options, const RobotParams& robot, const std::string& label) {
  if (!options.raster) return raster_cell_for(robot);
  if (!(*options.raster >= 0.001 && *options.raster <= 100))
    throw InputError({{label, "raster", "must be from 0.001 to 100 m, got " + number_text(*options.raster)}});
  return *options.raster;
}

/// A map over `box` with cells of `cell` (coarser if the box would need more than the cells per side allowed).
void set_map_extent(MapSpec& map, const Box& box, double cell) {
  const double extent = std::max(box.x_max - box.x_min, box.y_max - box.y_min);
  map.resolution = std::max(cell, ceil_to_mm(extent / limits::kMaxCellsPerSide));
  map.origin = Vec2(box.x_min, box.y_min);
  map.width = box.x_max - box.x_min;
  map.height = box.y_max - box.y_min;
}

/// A benchmark vehicle k times as long as our Table I robot is searched at k times the spatial steps of our
/// defaults — closed-set cells (planner.xy_resolution), the step length v_ref·dt (through dt) and the analytic
/// expansion distance — so that the search is the same relative to the vehicle as Table I/II make it for ours (a
/// 4.7 m car on 0.1 m cells and 0.2 m steps searches a parking lot as finely as our robot would search one 4.7
/// times as large). Angular steps, cost weights and dynamics stay Table I/II's.
void scale_search_to_vehicle(Scenario& s) {
  const RobotParams table_one;
  const PlannerConfig defaults;
  const double k = s.robot.length / table_one.length;
  s.planner.xy_resolution = std::max(0.005, std::round(defaults.xy_resolution * k * 1000.0) / 1000.0);
  s.robot.dt = table_one.dt * k;
  s.planner.analytic_expansion_distance = defaults.analytic_expansion_distance * k;
}

/// planner.xy_resolution stays the default unless the map is too large for it (at most kMaxCellsPerSide closed-set
/// cells along a side); then it is the smallest millimetre value that fits, with a warning.
void fit_closed_set_cells(Scenario& s, const std::string& label, std::vector<InputIssue>& warnings) {
  const double extent = std::max(s.map.width, s.map.height);
  const double wanted = s.planner.xy_resolution;
  if (extent / wanted <= limits::kMaxCellsPerSide) return;
  s.planner.xy_resolution = ceil_to_mm(extent / limits::kMaxCellsPerSide);
  warnings.push_back({label, "planner.xy_resolution",
                      "set to " + number_text(s.planner.xy_resolution) + " m: the map is " + number_text(extent) +
                          " m across, more than " + std::to_string(limits::kMaxCellsPerSide) + " cells of " + number_text(wanted) + " m"});
  if (s.planner.xy_resolution > s.robot.v_ref * s.robot.dt)
    throw InputError({{label, "", "the scene is " + number_text(extent) +
                                      " m across: too large for the search step of this robot; use a smaller scale"}});
}

/// Shifts by which a scene's coordinates are expressed: (x0, y0) when any coordinate exceeds 10⁴ m in magnitude
/// (TPCAP cases 13–15 sit near 10⁹ m, where a float loses metres and a grid origin its precision), else none.
Vec2 far_scene_shift(const PolygonCase& c) {
  double largest = std::max({std::fabs(c.start.x), std::fabs(c.start.y), std::fabs(c.goal.x), std::fabs(c.goal.y)});
  for (const auto& polygon : c.polygons)
    for (const Vec2& p : polygon) largest = std::max({largest, std::fabs(p.x()), std::fabs(p.y())});
  return largest > 1e4 ? Vec2(c.start.x, c.start.y) : Vec2(0.0, 0.0);
}

/// The robot and scale for a set, checking that the options fit together.
struct RobotChoice {
  ImportRobot robot;
  RobotParams params;
  double scale;
};

RobotChoice choose_robot(BenchmarkSet set, const ImportOptions& options, const RobotParams& benchmark_vehicle,
                         double default_quadsteer_scale, const std::string& label) {
  RobotChoice choice;
  choice.robot = options.robot.value_or(default_import_robot(set));
  if (choice.robot == ImportRobot::benchmark) {
    if (options.scale && *options.scale != 1.0)
      throw InputError({{label, "scale", "--scale applies to --robot quadsteer; the benchmark's own vehicle plans in "
                                         "the scene as it is (scale 1)"}});
    choice.params = benchmark_vehicle;
    choice.scale = 1.0;
  } else {
    choice.params = RobotParams{};
    choice.scale = options.scale.value_or(default_quadsteer_scale);
  }
  if (!(choice.scale >= 1e-3 && choice.scale <= 1e3))
    throw InputError({{label, "scale", "must be from 0.001 to 1000, got " + number_text(choice.scale)}});
  return choice;
}

void refuse_index(const ImportOptions& options, const std::string& label) {
  if (options.index)
    throw InputError({{label, "index", "--index applies to MovingAI's .scen files; this file holds one scenario"}});
}

std::string robot_text(const RobotChoice& c) {
  return c.robot == ImportRobot::benchmark
             ? "its own vehicle (" + number_text(c.params.length) + " × " + number_text(c.params.width) +
                   " m; the search's spatial steps scaled by its length, " + number_text(c.params.length) + ")"
             : "our Table I robot, the scene scaled by " + number_text(c.scale);
}

/// The map over the obstacles and both footprints, one body length beyond them on every side (room to manoeuvre
/// around the outermost obstacles; the map's border is a wall).
void bound_polygon_scene(Scenario& s, double cell) {
  Box box;
  for (const Obstacle& o : s.map.obstacles) box.add(bounding_box(o));
  box.add_footprint(s.start, s.robot);
  box.add_footprint(s.goal, s.robot);
  const double margin = s.robot.length;
  box.x_min -= margin;
  box.y_min -= margin;
  box.x_max += margin;
  box.y_max += margin;
  set_map_extent(s.map, box, cell);
}

/// The scene of a polygon case: every point p becomes scale·(p − shift); poses move from the benchmark's reference
/// point to the body centre by `to_centre` (body frame, already scaled); headings wrapped to (−π, π].
ImportedScenario polygon_scene(const PolygonCase& c, const RobotChoice& choice, const Vec2& to_centre,
                               const Vec2& shift, const ImportOptions& options, const std::string& label) {
  ImportedScenario out;
  out.robot = choice.robot;
  out.scale = choice.scale;
  out.shift = shift;
  Scenario& s = out.scenario;
  s.robot = choice.params;
  auto place = [&](const Vec2& p) -> Vec2 { return choice.scale * (p - shift); };
  auto centre_pose = [&](const Pose& p) {
    const Vec2 at = place(p.position());
    const double ct = portable::cos(p.theta), st = portable::sin(p.theta);
    return Pose{at.x() + ct * to_centre.x() - st * to_centre.y(), at.y() + st * to_centre.x() + ct * to_centre.y(),
                normalize_angle(p.theta)};
  };
  s.start = centre_pose(c.start);
  s.goal = centre_pose(c.goal);
  for (const auto& polygon : c.polygons) {
    PolygonObstacle o;
    for (const Vec2& p : polygon) o.points.push_back(place(p));
    s.map.obstacles.emplace_back(std::move(o));
  }
  bound_polygon_scene(s, raster_cell(options, s.robot, label));
  if (choice.robot == ImportRobot::benchmark) scale_search_to_vehicle(s);
  return out;
}

/// Where query `index` of a .scen file is (after its "version" line).
std::string line_of(int index) { return "line " + std::to_string(index + 2); }

std::string stem(const std::string& path) { return fs::path(path).stem().string(); }

// ---- Sets ------------------------------------------------------------------------------------------------------

ImportedScenario import_tpcap(const std::string& path, const ImportOptions& options) {
  refuse_index(options, path);
  const PolygonCase c = parse_polygon_case(read_file(path, "the TPCAP case"), path);
  const RobotChoice choice =
      choose_robot(BenchmarkSet::tpcap, options, tpcap_car(), RobotParams{}.width / kTpcapWidth, path);
  const Vec2 shift = far_scene_shift(c);
  ImportedScenario out = polygon_scene(c, choice, Vec2(choice.scale * kTpcapRearAxleToCentre, 0.0), shift, options, path);
  Scenario& s = out.scenario;
  s.name = "tpcap-" + stem(path);
  s.description = "TPCAP parking " + stem(path) + " (Li et al., IEEE TIV 2023) with " + robot_text(choice) +
                  "; poses moved from the rear axle to the body centre" +
                  (shift.norm() > 0 ? "; coordinates shifted by (" + number_text(-shift.x()) + ", " +
                                          number_text(-shift.y()) + ") m"
                                    : std::string()) +
                  ".";
  fit_closed_set_cells(s, path, out.warnings);
  return out;
}

ImportedScenario import_benchmr(const std::string& path, const ImportOptions& options) {
  refuse_index(options, path);
  const PolygonCase c = parse_polygon_case(read_file(path, "the Bench-MR scenario"), path);
  const bool warehouse = stem(path).rfind("warehouse", 0) == 0;
  const std::string outline_file =
      (fs::path(path).parent_path() / (warehouse ? "robot_warehouse_robot.csv" : "robot_car.csv")).string();
  Box outline;
  for (const Vec2& p : parse_outline_csv(read_file(outline_file, "the Bench-MR robot outline"), outline_file))
    outline.add(p);
  const double length = outline.x_max - outline.x_min, width = outline.y_max - outline.y_min;
  const RobotChoice choice = choose_robot(BenchmarkSet::benchmr, options, vehicle_like_table_one(length, width),
                                          RobotParams{}.width / width, path);
  // Bench-MR's poses are its outline's vertex centroid; the centre of our rectangle is the outline's box centre.
  const Vec2 to_centre = choice.scale * Vec2((outline.x_min + outline.x_max) / 2, (outline.y_min + outline.y_max) / 2);
  ImportedScenario out = polygon_scene(c, choice, to_centre, far_scene_shift(c), options, path);
  Scenario& s = out.scenario;
  s.name = "benchmr-" + stem(path);
  s.description = "Bench-MR " + stem(path) + " (Heiden et al., RA-L 2021) with " + robot_text(choice) +
                  (choice.robot == ImportRobot::benchmark ? ", the rectangle around its rounded outline" : "") + ".";
  fit_closed_set_cells(s, path, out.warnings);
  return out;
}

ImportedScenario import_barn(const std::string& path, const ImportOptions& options) {
  refuse_index(options, path);
  const std::vector<CircleObstacle> cylinders = parse_barn_cylinders(read_file(path, "the BARN world"), path);
  const RobotChoice choice =
      choose_robot(BenchmarkSet::barn, options, vehicle_like_table_one(kJackalLength, kJackalWidth), 1.0, path);
  const double k = choice.scale;
  ImportedScenario out;
  out.robot = choice.robot;
  out.scale = k;
  Scenario& s = out.scenario;
  s.robot = choice.params;
  if (choice.robot == ImportRobot::benchmark) scale_search_to_vehicle(s);
  Box box;
  for (const CircleObstacle& c : cylinders) {
    const CircleObstacle scaled{k * c.x, k * c.y, k * c.r};
    s.map.obstacles.emplace_back(scaled);
    box.add(bounding_box(s.map.obstacles.back()));
  }
  s.start = {k * kBarnStartX, k * kBarnStartY, kBarnStartYaw};
  s.goal = {k * kBarnGoalX, k * kBarnGoalY, 0.0};
  s.goal_tolerance.any_heading = true;
  s.goal_tolerance.xy = k * kBarnGoalTolerance;
  // The goal lies beyond the cylinder grid's top edge, in open ground: the map reaches past the goal region by a
  // body length. Sideways the cylinder walls bound it.
  box.y_max = std::max(box.y_max, s.goal.y + s.goal_tolerance.xy + s.robot.length);
  set_map_extent(s.map, box, raster_cell(options, s.robot, path));
  const std::string world = stem(path).substr(0, stem(path).rfind("_cylinders"));
  s.name = "barn-" + world;
  s.description = "BARN " + world + " (Perille et al., SSRR 2020) with " + robot_text(choice) +
                  "; goal: within " + number_text(s.goal_tolerance.xy) + " m, any heading.";
  fit_closed_set_cells(s, path, out.warnings);
  return out;
}

/// The first heading, of the first step's and then the other seven grid directions nearest to it, at which the
/// footprint at `at` is free; the first step's when none is (the planner then reports start_in_collision).
double free_start_heading(const FootprintChecker& footprint, const Vec2& at, double first_step, bool& found) {
  found = true;
  for (int k = 0; k < 8; ++k) {
    const int turn = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);  // 0, +1, −1, +2, −2, …: nearest first, counter-clockwise
    const double theta = normalize_angle(first_step + turn * kPi / 4.0);
    if (footprint.is_free({at.x(), at.y(), theta})) return theta;
  }
  found = false;
  return first_step;
}

ImportedScenario import_movingai(const std::string& path, const ImportOptions& options) {
  const std::vector<GridQuery> queries = parse_movingai_scen(read_file(path, "the MovingAI scenario file"), path);
  const int index = options.index.value_or(0);
  if (index < 0 || static_cast<std::size_t>(index) >= queries.size())
    throw InputError({{path, "index", "must be from 0 to " + std::to_string(queries.size() - 1) + ", got " +
                                          std::to_string(index)}});
  const GridQuery& q = queries[index];
  const std::string map_name = fs::path(q.map).filename().string();
  const std::string map_file = (fs::path(path).parent_path() / map_name).string();
  const CharGrid grid = parse_movingai_map(read_file(map_file, "the MovingAI map"), map_file);
  if (grid.width != q.map_width || grid.height != q.map_height)
    throw InputError({{path, line_of(index), "the query is for a " + std::to_string(q.map_width) + " × " +
                                                 std::to_string(q.map_height) + " map; " + map_name + " is " +
                                                 std::to_string(grid.width) + " × " + std::to_string(grid.height)}});
  if (options.raster)
    throw InputError({{path, "raster", "a MovingAI grid is its own raster: set its cell size with --scale"}});
  if (options.robot == ImportRobot::benchmark)
    throw InputError({{path, "robot", "MovingAI's queries are for a point agent: there is no benchmark vehicle; use "
                                      "--robot quadsteer with --scale (metres per cell)"}});
  const auto known = movingai_cell_sizes().find(map_name);
  if (!options.scale && known == movingai_cell_sizes().end())
    throw InputError({{path, "scale", "no cell size is known for " + map_name + ": give --scale (metres per cell)"}});
  const double cell = options.scale ? *options.scale : known->second;
  if (!(cell >= 1e-3 && cell <= 100))
    throw InputError({{path, "scale", "metres per cell must be from 0.001 to 100, got " + number_text(cell)}});

  ImportedScenario out;
  out.robot = ImportRobot::quadsteer;
  out.scale = cell;
  Scenario& s = out.scenario;
  s.map.resolution = cell;
  s.map.width = grid.width * cell;
  s.map.height = grid.height * cell;
  s.map.raster_cols = grid.width;
  s.map.raster_rows = grid.height;
  s.map.raster.resize(grid.blocked.size());
  for (int r = 0; r < grid.height; ++r)  // our row 0 is the bottom, the file's is the top
    for (int c = 0; c < grid.width; ++c)
      s.map.raster[static_cast<std::size_t>(grid.height - 1 - r) * grid.width + c] = grid.is_blocked(c, r);
  auto centre = [&](int col, int row) { return Vec2((col + 0.5) * cell, (grid.height - row - 0.5) * cell); };
  const Vec2 start = centre(q.start_x, q.start_y), goal = centre(q.goal_x, q.goal_y);
  const World world(s.map, s.robot);
  bool found = false;
  const double heading = free_start_heading(world.footprint(), start, movingai_first_step_heading(grid, q), found);
  if (!found)
    out.warnings.push_back({path, line_of(index), "the start footprint collides at all 8 grid headings at " +
                                                      number_text(cell) + " m per cell"});
  s.start = {start.x(), start.y(), heading};
  s.goal = {goal.x(), goal.y(), 0.0};
  s.goal_tolerance.any_heading = true;
  const std::string map_stem = fs::path(map_name).stem().string();
  s.name = "movingai-" + map_stem + "-" + std::to_string(index);
  s.description = "MovingAI " + map_stem + " query " + std::to_string(index) + " (bucket " + std::to_string(q.bucket) +
                  ", octile length " + number_text(q.optimal_length) + " cells = " +
                  number_text(q.optimal_length * cell) + " m; Sturtevant 2012) at " + number_text(cell) +
                  " m per cell with our Table I robot; start heading along the first step of an optimal grid path, "
                  "goal any heading.";
  fit_closed_set_cells(s, path, out.warnings);
  return out;
}

}  // namespace

std::string_view benchmark_set_name(BenchmarkSet set) {
  switch (set) {
    case BenchmarkSet::tpcap: return "tpcap";
    case BenchmarkSet::benchmr: return "benchmr";
    case BenchmarkSet::barn: return "barn";
    case BenchmarkSet::movingai: return "movingai";
  }
  return "?";
}

std::optional<BenchmarkSet> benchmark_set_from_name(std::string_view name) {
  for (const BenchmarkSet set : {BenchmarkSet::tpcap, BenchmarkSet::benchmr, BenchmarkSet::barn, BenchmarkSet::movingai})
    if (benchmark_set_name(set) == name) return set;
  return std::nullopt;
}

std::string_view import_robot_name(ImportRobot robot) {
  return robot == ImportRobot::benchmark ? "benchmark" : "quadsteer";
}

std::optional<ImportRobot> import_robot_from_name(std::string_view name) {
  if (name == "benchmark") return ImportRobot::benchmark;
  if (name == "quadsteer") return ImportRobot::quadsteer;
  return std::nullopt;
}

ImportRobot default_import_robot(BenchmarkSet set) {
  return set == BenchmarkSet::tpcap ? ImportRobot::benchmark : ImportRobot::quadsteer;
}

ImportedScenario import_benchmark(BenchmarkSet set, const std::string& path, const ImportOptions& options) {
  switch (set) {
    case BenchmarkSet::tpcap: return import_tpcap(path, options);
    case BenchmarkSet::benchmr: return import_benchmr(path, options);
    case BenchmarkSet::barn: return import_barn(path, options);
    case BenchmarkSet::movingai: return import_movingai(path, options);
  }
  throw std::logic_error("unknown benchmark set");
}

std::vector<BenchmarkCase> benchmark_cases(BenchmarkSet set, const std::string& dir, int queries_per_map) {
  static const std::map<BenchmarkSet, std::regex> patterns{
      {BenchmarkSet::tpcap, std::regex(R"(Case(\d+)\.csv)")},
      {BenchmarkSet::benchmr, std::regex(R"(((?:parking\d+|warehouse)_\d+)\.csv)")},
      {BenchmarkSet::barn, std::regex(R"(world_(\d+)_cylinders\.csv)")},
      {BenchmarkSet::movingai, std::regex(R"((.+)\.scen)")}};
  std::error_code ec;
  std::vector<std::pair<std::string, std::string>> found;  // sort key, file name
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (!entry.is_regular_file() || !std::regex_match(name, m, patterns.at(set))) continue;
    std::string key = m[1].str();
    if (set == BenchmarkSet::tpcap || set == BenchmarkSet::barn) key = std::string(12 - std::min<std::size_t>(12, key.size()), '0') + key;
    found.emplace_back(key, name);
  }
  if (ec) throw InputError({{dir, "", "cannot list the folder: " + ec.message()}});
  std::sort(found.begin(), found.end());
  std::vector<BenchmarkCase> cases;
  for (const auto& [key, name] : found) {
    const std::string file = (fs::path(dir) / name).string();
    if (set != BenchmarkSet::movingai) {
      cases.push_back({file, std::nullopt, stem(name).substr(0, stem(name).rfind("_cylinders"))});
      continue;
    }
    const std::size_t count = parse_movingai_scen(read_file(file, "the MovingAI scenario file"), file).size();
    const std::string map_stem = stem(stem(name));  // "Berlin_0_256.map.scen" → "Berlin_0_256"
    for (int i = 0; i < queries_per_map && static_cast<std::size_t>(i) < count; ++i)
      cases.push_back({file, i, map_stem + " #" + std::to_string(i)});
  }
  if (cases.empty())
    throw InputError({{dir, "", "holds no " + std::string(benchmark_set_name(set)) + " files"}});
  return cases;
}

}  // namespace quadsteer::io
