// The benchmark importers (io/benchmark_import.hpp, docs/benchmarks.md) on the real files in benchmarks/external/:
// poses, obstacle counts and vertex coordinates against the numbers as they stand in the source files (copied here
// by hand from the files, not from the importer), free start and goal footprints against the exact shapes, bad
// input named by file and place, and one TPCAP case and one BARN world planned end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "quadsteer/io/benchmark_import.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer::io {
namespace {

const std::string kData = std::string(QUADSTEER_SOURCE_DIR) + "/benchmarks/external";
constexpr double kPiValue = 3.14159265358979323846;

/// TPCAP's car: rear axle to body centre = 4.689 / 2 − 0.929.
constexpr double kRearToCentre = 1.4155;

std::string tpcap(int n) { return kData + "/tpcap/Case" + std::to_string(n) + ".csv"; }

ImportOptions options(std::optional<ImportRobot> robot, std::optional<double> scale = std::nullopt,
                      std::optional<int> index = std::nullopt) {
  ImportOptions o;
  o.robot = robot;
  o.scale = scale;
  o.index = index;
  return o;
}

ImportedScenario import(BenchmarkSet set, const std::string& file, ImportOptions options = {}) {
  return import_benchmark(set, file, options);
}

const PolygonObstacle& polygon(const Scenario& s, std::size_t i) {
  return std::get<PolygonObstacle>(s.map.obstacles.at(i));
}

double shoelace_area(const std::vector<Vec2>& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return std::fabs(twice) / 2;
}

/// The footprint at `pose` misses every obstacle's exact shape and lies inside the map rectangle.
void expect_free_exactly(const Scenario& s, const Pose& pose, const char* what) {
  const OrientedRect rect{pose.position(), pose.theta, s.robot.length / 2, s.robot.width / 2};
  for (std::size_t i = 0; i < s.map.obstacles.size(); ++i)
    EXPECT_FALSE(intersects(rect, s.map.obstacles[i])) << s.name << ": " << what << " touches obstacle " << i;
  for (const Vec2& c : rect.corners()) {
    EXPECT_GT(c.x(), s.map.origin.x()) << s.name << " " << what;
    EXPECT_GT(c.y(), s.map.origin.y()) << s.name << " " << what;
    EXPECT_LT(c.x(), s.map.origin.x() + s.map.width) << s.name << " " << what;
    EXPECT_LT(c.y(), s.map.origin.y() + s.map.height) << s.name << " " << what;
  }
  // And the planner's own (rasterized, conservative) check agrees.
  const World world(s.map, s.robot);
  EXPECT_TRUE(world.footprint().is_free(pose)) << s.name << ": " << what << " collides in the grid";
}

void expect_reference_to_centre(const Pose& centre, double x, double y, double theta, double offset) {
  EXPECT_NEAR(centre.x, x + offset * std::cos(theta), 1e-9);
  EXPECT_NEAR(centre.y, y + offset * std::sin(theta), 1e-9);
}

// ---- TPCAP ---------------------------------------------------------------------------------------------------

TEST(TpcapImport, Case1WithTheBenchmarkCarMovesThePosesFromTheRearAxleToTheCentre) {
  const ImportedScenario imported = import(BenchmarkSet::tpcap, tpcap(1));
  const Scenario& s = imported.scenario;
  EXPECT_EQ(imported.robot, ImportRobot::benchmark);
  EXPECT_DOUBLE_EQ(imported.scale, 1.0);
  EXPECT_NEAR(s.robot.length, 4.689, 1e-12);
  EXPECT_NEAR(s.robot.width, 1.942, 1e-12);
  EXPECT_NEAR(s.robot.wheelbase, 2.8, 1e-12);
  EXPECT_NEAR(s.robot.max_steer, 0.7, 1e-12);
  // Case1.csv: x0, y0, θ0 = -16.0199004975124, -13.5074626865672, 0.200398553825878; the goal -11.3930348258706,
  // -14.7512437810945, 0.379494743668899.
  expect_reference_to_centre(s.start, -16.0199004975124, -13.5074626865672, 0.200398553825878, kRearToCentre);
  expect_reference_to_centre(s.goal, -11.3930348258706, -14.7512437810945, 0.379494743668899, kRearToCentre);
  EXPECT_DOUBLE_EQ(s.start.theta, 0.200398553825878);
  EXPECT_DOUBLE_EQ(s.goal.theta, 0.379494743668899);
  EXPECT_FALSE(s.goal_tolerance.any_heading);
  ASSERT_EQ(s.map.obstacles.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(polygon(s, i).points.size(), 4u);
  EXPECT_DOUBLE_EQ(polygon(s, 0).points[0].x(), -27.4772772205217);
  EXPECT_DOUBLE_EQ(polygon(s, 0).points[0].y(), -20.1206970670547);
  EXPECT_DOUBLE_EQ(polygon(s, 2).points[3].x(), -25.9516158063976);  // the file's last two numbers
  EXPECT_DOUBLE_EQ(polygon(s, 2).points[3].y(), -23.6314156403333);
  // The search's spatial steps follow the car's size (4.689 × Table II's 0.1 m cells and 0.2 m steps).
  EXPECT_NEAR(s.planner.xy_resolution, 0.469, 1e-12);
  EXPECT_NEAR(s.robot.v_ref * s.robot.dt, 0.2 * 4.689, 1e-12);
  expect_free_exactly(s, s.start, "start");
  expect_free_exactly(s, s.goal, "goal");
}

TEST(TpcapImport, UnwrappedHeadingsAreWrappedIntoMinusPiToPi) {
  // Case10.csv stores θ0 = -3.97310641762305 (−227.6°) and θf = -6.11698657169903 (−350.5°).
  const Scenario s = import(BenchmarkSet::tpcap, tpcap(10)).scenario;
  EXPECT_NEAR(s.start.theta, -3.97310641762305 + 2 * kPiValue, 1e-12);
  EXPECT_NEAR(s.goal.theta, -6.11698657169903 + 2 * kPiValue, 1e-12);
  expect_reference_to_centre(s.start, 1.17953879144713, 5.65298514028592, -3.97310641762305, kRearToCentre);
  EXPECT_EQ(s.map.obstacles.size(), 5u);
}

TEST(TpcapImport, FarAwayCoordinatesAreShiftedToTheStartAndSliversKept) {
  // Case13.csv: the start's rear axle at (4484378811.24645, -354286007.239762); the first vertex at
  // (4484378817.02884, -354286017.040755); four quadrilaterals, one a 1 cm sliver of 0.0174 m² (areas computed
  // from the file's decimals exactly).
  const ImportedScenario imported = import(BenchmarkSet::tpcap, tpcap(13));
  const Scenario& s = imported.scenario;
  EXPECT_DOUBLE_EQ(imported.shift.x(), 4484378811.24645);
  EXPECT_DOUBLE_EQ(imported.shift.y(), -354286007.239762);
  expect_reference_to_centre(s.start, 0.0, 0.0, 1.45836919596471, kRearToCentre);
  expect_reference_to_centre(s.goal, 4484378813.93301 - 4484378811.24645, -354286000.622847 + 354286007.239762,
                             1.8153233187691, kRearToCentre);
  ASSERT_EQ(s.map.obstacles.size(), 4u);
  EXPECT_NEAR(polygon(s, 0).points[0].x(), 5.78239, 1e-5);
  EXPECT_NEAR(polygon(s, 0).points[0].y(), -9.800993, 1e-5);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(polygon(s, i).points.size(), 4u);
  EXPECT_NEAR(shoelace_area(polygon(s, 2).points), 0.01741294, 1e-4);  // the shifted doubles keep ~1e-6 m
  EXPECT_NEAR(shoelace_area(polygon(s, 0).points), 29.13000881855, 1e-4);
  EXPECT_LT(std::fabs(s.map.origin.x()), 100.0);  // the map sits near the world origin, not at 4.5e9
  expect_free_exactly(s, s.start, "start");
  expect_free_exactly(s, s.goal, "goal");
}

TEST(TpcapImport, NonConvexPolygonsKeepEveryVertexInOrder) {
  // Case20.csv: 16 polygons of 5, 5, 5, 4, 3, then eleven of 6 vertices; the first at (-14.2874251519541,
  // 14.3527590148673).
  const Scenario s = import(BenchmarkSet::tpcap, tpcap(20)).scenario;
  ASSERT_EQ(s.map.obstacles.size(), 16u);
  const std::vector<std::size_t> counts{5, 5, 5, 4, 3, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6};
  for (std::size_t i = 0; i < counts.size(); ++i) EXPECT_EQ(polygon(s, i).points.size(), counts[i]) << i;
  EXPECT_DOUBLE_EQ(polygon(s, 0).points[0].x(), -14.2874251519541);
  EXPECT_DOUBLE_EQ(polygon(s, 0).points[0].y(), 14.3527590148673);
  // The start footprint touches obstacle 7's convex hull but not the polygon itself (the data's SOURCE.md).
  expect_free_exactly(s, s.start, "start");
  expect_free_exactly(s, s.goal, "goal");
}

TEST(TpcapImport, EveryCaseHasFreeStartAndGoalFootprints) {
  for (int n = 1; n <= 20; ++n) {
    const Scenario s = import(BenchmarkSet::tpcap, tpcap(n)).scenario;
    expect_free_exactly(s, s.start, "start");
    expect_free_exactly(s, s.goal, "goal");
  }
}

TEST(TpcapImport, OurRobotScalesTheSceneToItsWidth) {
  const ImportedScenario imported = import(BenchmarkSet::tpcap, tpcap(1), options(ImportRobot::quadsteer));
  const Scenario& s = imported.scenario;
  const double k = 0.62 / 1.942;
  EXPECT_NEAR(imported.scale, k, 1e-12);
  EXPECT_NEAR(s.robot.length, 1.0, 1e-12);
  EXPECT_NEAR(s.planner.xy_resolution, 0.1, 1e-12);  // Table II: the search is ours, the scene scaled
  expect_reference_to_centre(s.start, k * -16.0199004975124, k * -13.5074626865672, 0.200398553825878,
                             k * kRearToCentre);
  EXPECT_NEAR(polygon(s, 0).points[0].x(), k * -27.4772772205217, 1e-12);
  expect_free_exactly(s, s.start, "start");
  expect_free_exactly(s, s.goal, "goal");
}

// ---- Bench-MR ------------------------------------------------------------------------------------------------

TEST(BenchMrImport, Parking1UsesTheCentroidPoseAndScalesToTheCarsWidth) {
  const ImportedScenario imported = import(BenchmarkSet::benchmr, kData + "/benchmr/parking1_0.csv");
  const Scenario& s = imported.scenario;
  // robot_car.csv spans y from -1.2171 to 1.2171 (and x symmetrically): our width over 2.4342.
  const double k = 0.62 / 2.4342;
  EXPECT_NEAR(imported.scale, k, 1e-12);
  // parking1_0.csv: start (0, -2.27, 0), goal (7.72, -7.72, -1.58); 13 polygons of 20, 8, 8, 8, then 20 each.
  EXPECT_NEAR(s.start.x, 0.0, 1e-12);
  EXPECT_NEAR(s.start.y, k * -2.27, 1e-12);
  EXPECT_NEAR(s.goal.x, k * 7.72, 1e-12);
  EXPECT_NEAR(s.goal.y, k * -7.72, 1e-12);
  EXPECT_NEAR(s.goal.theta, -1.58, 1e-12);
  ASSERT_EQ(s.map.obstacles.size(), 13u);
  EXPECT_EQ(polygon(s, 0).points.size(), 20u);
  EXPECT_EQ(polygon(s, 1).points.size(), 8u);
  EXPECT_NEAR(polygon(s, 0).points[0].x(), k * 1.57774, 1e-12);
  EXPECT_NEAR(polygon(s, 0).points[0].y(), k * -8.728903, 1e-12);
  expect_free_exactly(s, s.start, "start");
  expect_free_exactly(s, s.goal, "goal");
}

TEST(BenchMrImport, WarehouseUsesTheWarehouseRobotAndTheBenchmarkVehicleIsItsOutlinesBox) {
  const ImportedScenario ours = import(BenchmarkSet::benchmr, kData + "/benchmr/warehouse_0.csv");
  EXPECT_NEAR(ours.scale, 0.62 / (2 * 1.803484), 1e-12);
  EXPECT_EQ(ours.scenario.map.obstacles.size(), 88u);
  const ImportedScenario theirs =
      import(BenchmarkSet::benchmr, kData + "/benchmr/warehouse_0.csv", options(ImportRobot::benchmark));
  EXPECT_NEAR(theirs.scenario.robot.length, 2 * 1.889387, 1e-12);
  EXPECT_NEAR(theirs.scenario.robot.width, 2 * 1.803484, 1e-12);
  // warehouse_0.csv: start (-2.5, 4.55, -1.58), the first vertex (11.404823, -9.985486), unscaled.
  EXPECT_NEAR(theirs.scenario.start.x, -2.5, 1e-12);
  EXPECT_NEAR(theirs.scenario.start.y, 4.55, 1e-12);
  EXPECT_NEAR(polygon(theirs.scenario, 0).points[0].x(), 11.404823, 1e-12);
  for (const ImportedScenario* i : {&ours, &theirs}) {
    expect_free_exactly(i->scenario, i->scenario.start, "start");
    expect_free_exactly(i->scenario, i->scenario.goal, "goal");
  }
}

TEST(BenchMrImport, EveryScenarioHasFreeStartAndGoalFootprintsForOurRobot) {
  for (const BenchmarkCase& c : benchmark_cases(BenchmarkSet::benchmr, kData + "/benchmr")) {
    const Scenario s = import(BenchmarkSet::benchmr, c.file).scenario;
    expect_free_exactly(s, s.start, "start");
    expect_free_exactly(s, s.goal, "goal");
  }
}

// ---- BARN ----------------------------------------------------------------------------------------------------

TEST(BarnImport, World0HasItsCylindersAndTheChallengesQueryWithA1mGoal) {
  const ImportedScenario imported = import(BenchmarkSet::barn, kData + "/barn/world_0_cylinders.csv");
  const Scenario& s = imported.scenario;
  // world_0_cylinders.csv: 209 rows after the header, the first (-4.425, 0.075, r 0.075), the last (-0.075, 9.525).
  ASSERT_EQ(s.map.obstacles.size(), 209u);
  const auto& first = std::get<CircleObstacle>(s.map.obstacles.front());
  const auto& last = std::get<CircleObstacle>(s.map.obstacles.back());
  EXPECT_DOUBLE_EQ(first.x, -4.425);
  EXPECT_DOUBLE_EQ(first.y, 0.075);
  EXPECT_DOUBLE_EQ(first.r, 0.075);
  EXPECT_DOUBLE_EQ(last.x, -0.075);
  EXPECT_DOUBLE_EQ(last.y, 9.525);
  // scenarios.csv (from the challenge's run.py): start (-2.25, 3.0, 1.57), goal (-2.25, 13.0), tolerance 1.0.
  EXPECT_DOUBLE_EQ(s.start.x, -2.25);
  EXPECT_DOUBLE_EQ(s.start.y, 3.0);
  EXPECT_DOUBLE_EQ(s.start.theta, 1.57);
  EXPECT_DOUBLE_EQ(s.goal.x, -2.25);
  EXPECT_DOUBLE_EQ(s.goal.y, 13.0);
  EXPECT_TRUE(s.goal_tolerance.any_heading);
  EXPECT_DOUBLE_EQ(s.goal_tolerance.xy, 1.0);
  // The goal is 3.5 m beyond the cylinder grid: the map is padded past the whole goal region.
  EXPECT_GE(s.map.origin.y() + s.map.height, 14.0 + s.robot.length - 1e-9);
  EXPECT_NEAR(s.map.origin.x(), -4.5, 1e-12);
  EXPECT_NEAR(s.map.origin.x() + s.map.width, 0.0, 1e-12);
  expect_free_exactly(s, s.start, "start");
  expect_free_exactly(s, s.goal, "goal centre (heading 0)");
}

TEST(BarnImport, AScaleScalesCylindersPosesAndTheGoalRegion) {
  const Scenario s =
      import(BenchmarkSet::barn, kData + "/barn/world_15_cylinders.csv", options(ImportRobot::quadsteer, 2.0)).scenario;
  EXPECT_EQ(s.map.obstacles.size(), 197u);  // scenarios.csv: n_cylinders 197
  const auto& first = std::get<CircleObstacle>(s.map.obstacles.front());
  EXPECT_DOUBLE_EQ(first.r, 0.15);
  EXPECT_DOUBLE_EQ(s.start.x, -4.5);
  EXPECT_DOUBLE_EQ(s.start.y, 6.0);
  EXPECT_DOUBLE_EQ(s.goal.y, 26.0);
  EXPECT_DOUBLE_EQ(s.goal_tolerance.xy, 2.0);
}

// ---- MovingAI ------------------------------------------------------------------------------------------------

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(MovingAiImport, MapsParseWithTheirCellCountsAndCrlfLineEnds) {
  // The counts of the data's SOURCE.md: Berlin 48147 free of 65536 (CRLF file); 32room 240671 free ('T' blocked).
  const CharGrid berlin = parse_movingai_map(read(kData + "/movingai/Berlin_0_256.map"), "Berlin_0_256.map");
  EXPECT_EQ(berlin.width, 256);
  EXPECT_EQ(berlin.height, 256);
  EXPECT_EQ(std::count(berlin.blocked.begin(), berlin.blocked.end(), 0), 48147);
  const CharGrid rooms = parse_movingai_map(read(kData + "/movingai/32room_000.map"), "32room_000.map");
  EXPECT_EQ(std::count(rooms.blocked.begin(), rooms.blocked.end(), 0), 240671);
  const std::vector<GridQuery> q =
      parse_movingai_scen(read(kData + "/movingai/Berlin_0_256.map.scen"), "Berlin_0_256.map.scen");
  EXPECT_EQ(q.size(), 930u);
  // Line 2: bucket 0, 256 × 256, start (248, 165), goal (249, 164), length 2.
  EXPECT_EQ(q[0].start_x, 248);
  EXPECT_EQ(q[0].start_y, 165);
  EXPECT_EQ(q[0].goal_x, 249);
  EXPECT_EQ(q[0].goal_y, 164);
  EXPECT_DOUBLE_EQ(q[0].optimal_length, 2.0);
}

TEST(MovingAiImport, CellsBecomeARasterWithRowZeroAtTheBottomAndPosesAtCellCentres) {
  const std::string scen = kData + "/movingai/maze-32-32-4-random-1.scen";
  const ImportedScenario imported = import(BenchmarkSet::movingai, scen, options(std::nullopt, std::nullopt, 0));
  const Scenario& s = imported.scenario;
  // Line 2: start (28, 13), goal (27, 15) on the 32 × 32 map at 0.4 m per cell.
  EXPECT_DOUBLE_EQ(imported.scale, 0.4);
  EXPECT_EQ(s.map.raster_cols, 32);
  EXPECT_EQ(s.map.raster_rows, 32);
  EXPECT_NEAR(s.start.x, 28.5 * 0.4, 1e-12);
  EXPECT_NEAR(s.start.y, (32 - 13 - 0.5) * 0.4, 1e-12);
  EXPECT_NEAR(s.goal.x, 27.5 * 0.4, 1e-12);
  EXPECT_NEAR(s.goal.y, (32 - 15 - 0.5) * 0.4, 1e-12);
  EXPECT_TRUE(s.goal_tolerance.any_heading);
  // The map's first line is all '@', its second "@......." : file row 0 is our top raster row.
  const CharGrid grid = parse_movingai_map(read(kData + "/movingai/maze-32-32-4.map"), "maze-32-32-4.map");
  for (int c = 0; c < 32; ++c)
    for (int r = 0; r < 32; ++r)
      ASSERT_EQ(s.map.raster[static_cast<std::size_t>(31 - r) * 32 + c], grid.is_blocked(c, r)) << c << "," << r;
  EXPECT_TRUE(grid.is_blocked(3, 0));
  EXPECT_TRUE(grid.is_blocked(0, 1));
  EXPECT_FALSE(grid.is_blocked(1, 1));
  EXPECT_FALSE(s.map.raster[30 * 32 + 1]);  // file row 1 = our row 30
  EXPECT_TRUE(s.map.raster[31 * 32 + 1]);
}

TEST(MovingAiImport, TheStartHeadingFollowsTheFirstStepOfAnOptimalGridPath) {
  // A corridor going up from (1, 3) then right: the first optimal step from (1, 3) is north (+y up: π/2).
  const std::string map = "type octile\nheight 4\nwidth 4\nmap\n@...\n@.@@\n@.@@\n@.@@\n";
  const CharGrid grid = parse_movingai_map(map, "test.map");
  GridQuery q;
  q.map_width = q.map_height = 4;
  q.start_x = 1, q.start_y = 3, q.goal_x = 3, q.goal_y = 0;
  EXPECT_NEAR(movingai_first_step_heading(grid, q), kPiValue / 2, 1e-12);
  // From (3, 0) back down: the first step is west (no corner cutting past (2, 1)), heading π.
  std::swap(q.start_x, q.goal_x);
  std::swap(q.start_y, q.goal_y);
  EXPECT_NEAR(movingai_first_step_heading(grid, q), kPiValue, 1e-12);
}

TEST(MovingAiImport, RefusesTheBenchmarkRobotAndAnIndexOutOfRange) {
  const std::string scen = kData + "/movingai/maze-32-32-4-random-1.scen";
  EXPECT_THROW(import(BenchmarkSet::movingai, scen, options(ImportRobot::benchmark)), InputError);
  try {
    import(BenchmarkSet::movingai, scen, options(std::nullopt, std::nullopt, 395));  // 395 queries: 0 … 394
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().at(0).path, "index");
    EXPECT_NE(e.issues().at(0).message.find("394"), std::string::npos);
  }
}

// ---- Bad input -----------------------------------------------------------------------------------------------

InputIssue first_issue(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.issues().at(0);
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

TEST(BenchmarkFormats, BadVectorsAreNamedByEntry) {
  EXPECT_EQ(first_issue([] { parse_polygon_case("1,2,3,4,5,6,1,3,0,0,1,0,x,1", "c.csv"); }).path, "V[13]");
  EXPECT_EQ(first_issue([] { parse_polygon_case("1,2,3,4,5,6,1,2,0,0,1,0", "c.csv"); }).path, "V[8]");
  const InputIssue length = first_issue([] { parse_polygon_case("1,2,3,4,5,6,1,3,0,0,1,0,1", "c.csv"); });
  EXPECT_EQ(length.file, "c.csv");
  EXPECT_NE(length.message.find("13 numbers"), std::string::npos) << length.message;
  EXPECT_EQ(first_issue([] { parse_polygon_case("1,2,3", "c.csv"); }).path, "");
  EXPECT_EQ(first_issue([] { parse_polygon_case("1,2,3,4,5,6,1.5", "c.csv"); }).path, "V[7]");
  EXPECT_EQ(first_issue([] { parse_polygon_case("1,2,3,4,5,6,0,nan", "c.csv"); }).path, "V[8]");
  // A well-formed triangle.
  const PolygonCase ok = parse_polygon_case("1,2,3,4,5,6,1,3,0,0,1,0,1,1\r\n", "c.csv");
  EXPECT_EQ(ok.polygons.size(), 1u);
  EXPECT_DOUBLE_EQ(ok.polygons[0][2].y(), 1.0);
}

TEST(BenchmarkFormats, BadGridsAndCylindersAreNamedByLine) {
  EXPECT_EQ(first_issue([] { parse_movingai_map("type octile\nheight 2\nwidth 3\nmap\n...\n..\n", "m.map"); }).path,
            "line 6");
  EXPECT_EQ(first_issue([] { parse_movingai_map("type octile\nheight 0\nwidth 3\nmap\n", "m.map"); }).path, "line 2");
  EXPECT_EQ(first_issue([] { parse_movingai_scen("version 1\n0\tm.map\t3\t2\t5\t0\t0\t0\t1\n", "s.scen"); }).path,
            "line 2");
  EXPECT_EQ(first_issue([] { parse_barn_cylinders("x_m,y_m,radius_m\n1,2,0.1\n1,2,-1\n", "w.csv"); }).path, "line 3");
  EXPECT_EQ(first_issue([] { parse_barn_cylinders("x,y\n1,2,0.1\n", "w.csv"); }).path, "line 1");
}

TEST(BenchmarkFormats, OptionsThatDoNotApplyAreRefused) {
  EXPECT_EQ(first_issue([] { import(BenchmarkSet::tpcap, tpcap(1), options(ImportRobot::benchmark, 0.5)); }).path,
            "scale");
  EXPECT_EQ(first_issue([] { import(BenchmarkSet::tpcap, tpcap(1), options(std::nullopt, std::nullopt, 3)); }).path,
            "index");
  EXPECT_EQ(first_issue([] { import(BenchmarkSet::tpcap, tpcap(1), options(ImportRobot::quadsteer, -1.0)); }).path,
            "scale");
  const InputIssue missing = first_issue([] { import(BenchmarkSet::tpcap, kData + "/tpcap/Case99.csv"); });
  EXPECT_NE(missing.message.find("cannot read"), std::string::npos);
}

TEST(BenchmarkSets, CasesAreListedInTheirNaturalOrder) {
  const std::vector<BenchmarkCase> t = benchmark_cases(BenchmarkSet::tpcap, kData + "/tpcap");
  ASSERT_EQ(t.size(), 20u);
  EXPECT_EQ(t[0].label, "Case1");
  EXPECT_EQ(t[1].label, "Case2");
  EXPECT_EQ(t[19].label, "Case20");
  const std::vector<BenchmarkCase> b = benchmark_cases(BenchmarkSet::barn, kData + "/barn");
  ASSERT_EQ(b.size(), 20u);
  EXPECT_EQ(b[1].label, "world_15");
  EXPECT_EQ(b[19].label, "world_285");
  EXPECT_EQ(benchmark_cases(BenchmarkSet::benchmr, kData + "/benchmr").size(), 20u);
  const std::vector<BenchmarkCase> m = benchmark_cases(BenchmarkSet::movingai, kData + "/movingai");
  EXPECT_EQ(m.size(), 100u);  // five maps, the first 20 queries of each
  EXPECT_EQ(m[0].label, "32room_000 #0");
}

// ---- End to end ----------------------------------------------------------------------------------------------

/// Every waypoint's footprint misses every exact obstacle shape; the path ends in the goal region.
void expect_valid_path(const Scenario& s, const PlanResult& r) {
  ASSERT_TRUE(r.success) << s.name << ": " << reason_name(r.reason);
  for (const Waypoint& w : r.path.waypoints) {
    const OrientedRect rect{w.pose.position(), w.pose.theta, s.robot.length / 2, s.robot.width / 2};
    for (const Obstacle& o : s.map.obstacles) ASSERT_FALSE(intersects(rect, o)) << s.name;
  }
  const Goal goal = plan_request(s).goal;
  EXPECT_TRUE(goal.reached_by(r.path.waypoints.back().pose));
}

TEST(BenchmarkEndToEnd, TpcapCase4IsSolvedWithTheBenchmarkCar) {
  const Scenario s = import(BenchmarkSet::tpcap, tpcap(4)).scenario;
  const PlanResult r = plan_scenario(s);
  expect_valid_path(s, r);
  const Pose& end = r.path.waypoints.back().pose;
  EXPECT_NEAR(end.x, s.goal.x, 1e-6);
  EXPECT_NEAR(end.y, s.goal.y, 1e-6);
}

TEST(BenchmarkEndToEnd, BarnWorld0IsSolvedUnscaledWithinTheGoalTolerance) {
  const Scenario s = import(BenchmarkSet::barn, kData + "/barn/world_0_cylinders.csv").scenario;
  const PlanResult r = plan_scenario(s);
  expect_valid_path(s, r);
  const Pose& end = r.path.waypoints.back().pose;
  EXPECT_LE(std::hypot(end.x - (-2.25), end.y - 13.0), 1.0 + 1e-6);
}

TEST(BenchmarkEndToEnd, AnImportedScenarioRoundTripsThroughTheScenarioReader) {
  const Scenario s = import(BenchmarkSet::tpcap, tpcap(13)).scenario;
  const ScenarioLoad back = parse_scenario(scenario_to_json(s).dump(), "imported.json", ".");
  EXPECT_EQ(back.scenario.map.obstacles.size(), s.map.obstacles.size());
  EXPECT_DOUBLE_EQ(back.scenario.start.x, s.start.x);
  EXPECT_DOUBLE_EQ(back.scenario.planner.xy_resolution, s.planner.xy_resolution);
}

}  // namespace
}  // namespace quadsteer::io
