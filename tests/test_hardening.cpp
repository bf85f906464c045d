// Regression tests of the hardening audit (issue 11): every value the core cannot use is refused with its path,
// set-up work is bounded, a path that fails the planner's own check is never a success, hostile files are refused
// before they are read, and float-to-int conversions saturate instead of overflowing.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <type_traits>

#include "planner_checks.hpp"
#include "quadsteer/common/limits.hpp"
#include "quadsteer/io/input_file.hpp"
#include "quadsteer/io/ros_map.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/path_check.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/search/primitives.hpp"

namespace quadsteer {
namespace {

namespace fs = std::filesystem;
using testing::empty_map;

const std::string kScenarios = std::string(QUADSTEER_SOURCE_DIR) + "/scenarios";

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// --- finding 1: a path that says success reaches the goal ------------------------------------------------

class OwnCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = io::load_scenario_file(kScenarios + "/env1-s1.json").scenario;
    world_ = std::make_unique<World>(scenario_.map, scenario_.robot);
    const HybridAStar planner(*world_, scenario_.planner);
    result_ = planner.plan(plan_request(scenario_));
    ASSERT_TRUE(result_.success);
    request_ = plan_request(scenario_);
  }
  std::optional<std::string> check(const Path& path) const {
    return check_path(path, request_.start, request_.start_mode, request_.goal, *world_);
  }

  Scenario scenario_;
  std::unique_ptr<World> world_;
  PlanResult result_;
  PlanRequest request_;
};

TEST_F(OwnCheck, AcceptsThePlannersPathAndRefusesEveryKindOfTamperedOne) {
  EXPECT_EQ(check(result_.path), std::nullopt);

  Path short_of_goal = result_.path;  // the false success of the audit: a path that stops before the goal
  short_of_goal.waypoints.resize(short_of_goal.waypoints.size() / 2);
  EXPECT_NE(check(short_of_goal), std::nullopt);

  Path elsewhere = result_.path;
  elsewhere.waypoints.front().pose.x += 0.5;  // does not start at the start
  EXPECT_NE(check(elsewhere), std::nullopt);

  Path into_wall = result_.path;  // a waypoint inside the maze's bottom wall (y from 0 to 0.2)
  Waypoint& w = into_wall.waypoints[into_wall.waypoints.size() / 3];
  w.pose.y = 0.1;
  EXPECT_NE(check(into_wall), std::nullopt);

  Path not_a_number = result_.path;
  not_a_number.waypoints.back().pose.theta = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(check(not_a_number), std::nullopt);

  Path over_steered = result_.path;  // a piece beyond φmax
  int steered = 0;
  for (PathElement& e : over_steered.elements)
    if (auto* piece = std::get_if<MotionPiece>(&e); piece && piece->motion.mode != Mode::parallel && piece->motion.mode != Mode::spin) {
      piece->motion.steer = scenario_.robot.max_steer * 1.5;
      ++steered;
    }
  ASSERT_GT(steered, 0);
  EXPECT_NE(check(over_steered), std::nullopt);

  Path sharper = result_.path;  // a piece turning beyond the mode's curvature
  for (PathElement& e : sharper.elements)
    if (auto* piece = std::get_if<MotionPiece>(&e); piece && piece->motion.mode == Mode::ackermann)
      piece->yaw_rate = 2.0 * world_->robot().max_curvature(Mode::ackermann);
  EXPECT_NE(check(sharper), std::nullopt);
}

TEST(Hardening, TheAuditsFalseSuccessesAreRefusedBeforePlanning) {
  // Each value made `plan` report success with a path that never reached the goal (or exit 1). The reader now
  // refuses them with their path; World refuses them for a library caller.
  const std::string base = R"({"map": {"width": 6, "height": 4, "resolution": 0.1},
    "start": {"x": 1, "y": 2, "theta": 0}, "goal": {"x": 4.6, "y": 1.2, "theta": 0}, "robot": )";
  struct Case {
    const char* robot;
    const char* path;
  };
  for (const Case& c : {Case{R"({"max_steer_deg": 1e-12})", "robot.max_steer_deg"},
                        Case{R"({"max_steer_deg": 89.99999999})", "robot.max_steer_deg"},
                        Case{R"({"max_steer_deg": 5e-324})", "robot.max_steer_deg"},
                        Case{R"({"wheelbase": 1e20})", "robot.wheelbase"}, Case{R"({"track": 1e20})", "robot.track"},
                        Case{R"({"track": 1e12})", "robot.track"}, Case{R"({"wheelbase": 1e-320})", "robot.wheelbase"},
                        Case{R"({"a_max": 1e-320})", "robot.a_max"}, Case{R"({"length": 1e6})", "robot.length"}}) {
    const io::ValidationReport report = io::validate_scenario(base + c.robot + "}", "x.json", "");
    ASSERT_EQ(report.errors.size(), 1u) << c.robot;
    EXPECT_EQ(report.errors[0].path, c.path) << c.robot;
    EXPECT_NE(report.errors[0].message.find("must be ≥"), std::string::npos) << report.errors[0].message;
  }
  const io::ValidationReport heading = io::validate_scenario(
      R"({"map": {"width": 6, "height": 4}, "start": {"x": 1, "y": 2, "theta": 0},
          "goal": {"x": 4.6, "y": 1.2, "theta": 1e15}})",
      "x.json", "");
  ASSERT_EQ(heading.errors.size(), 1u);
  EXPECT_EQ(heading.errors[0].path, "goal.theta");

  RobotParams robot;
  robot.max_steer = deg_to_rad(1e-12);
  EXPECT_EQ(what_of([&] { World(empty_map(6, 4), robot); }).rfind("robot.max_steer [rad]: must be from", 0), 0u);
  robot = {};
  robot.a_max = 1e-320;
  EXPECT_EQ(what_of([&] { World(empty_map(6, 4), robot); }).rfind("robot.a_max: must be from 0.01 to 50", 0), 0u);
}

TEST(Hardening, ALibraryCallerGetsTheReadersRefusalsForTheMapThePlannerAndTheTrajectory) {
  // Found by the C++ guide (docs/cpp-api.md): these limits were only enforced by the scenario reader, so a program
  // building the structs itself could make a 8192-cell-wide map or a trajectory that runs for minutes.
  MapSpec map = empty_map(6, 4);
  map.resolution = 1e-4;  // 60 000 cells along x
  EXPECT_EQ(what_of([&] { World(map, RobotParams{}); }).rfind("map.resolution: must be from 0.001 to 100, got 0.0001", 0), 0u);
  map.resolution = 0.001;  // in range, but 6000 cells along x
  EXPECT_EQ(what_of([&] { World(map, RobotParams{}); }),
            "map: 6000 x 4000 cells (width/resolution x height/resolution); at most 4000 along a side");
  map = empty_map(6, 4);
  map.origin = {2e9, 0.0};
  EXPECT_EQ(what_of([&] { World(map, RobotParams{}); }).rfind("map.origin.x: must be from -1000000000 to 1000000000, got 2000000000", 0), 0u);
  map = empty_map(4, 4);
  map.resolution = 0.001;  // exactly 4000 cells a side: accepted, as by the reader
  EXPECT_EQ(what_of([&] { World(map, RobotParams{}); }), "");

  const World world(empty_map(6, 4), RobotParams{});
  struct Case {
    void (*set)(PlannerConfig&);
    const char* message;
  };
  for (const Case& c : {Case{[](PlannerConfig& p) { p.theta_bins = 4; }, "planner.theta_bins: must be from 8 to 3600, got 4"},
                        Case{[](PlannerConfig& p) { p.steer_samples = 1000; }, "planner.steer_samples: must be from 1 to 101, got 1000"},
                        Case{[](PlannerConfig& p) { p.parallel_directions = 2; },
                             "planner.parallel_directions: must be from 4 to 360, got 2"}}) {
    PlannerConfig config;
    c.set(config);
    EXPECT_EQ(what_of([&] { HybridAStar(world, config); }), c.message);
  }

  // A planner keeps a reference to its world: one built over a temporary would dangle, so it does not compile.
  static_assert(!std::is_constructible_v<HybridAStar, World&&, const PlannerConfig&>);
  static_assert(std::is_constructible_v<HybridAStar, const World&, const PlannerConfig&>);

  const HybridAStar planner(world, PlannerConfig{});
  const PlanResult result = planner.plan({Pose{1, 2, 0}, Mode::ackermann, Goal{Pose{4, 2, 0}, {}, {}}});
  ASSERT_TRUE(result.success);
  const Goal goal{Pose{4, 2, 0}, {}, {}};
  EXPECT_EQ(what_of([&] { planner.plan({Pose{std::nan(""), 2, 0}, Mode::ackermann, goal}); }),
            "start.x: must be from -1000000000 to 1000000000, got nan");
  EXPECT_EQ(what_of([&] { planner.plan({Pose{1, 2, 1e15}, Mode::ackermann, goal}); }),
            "start.theta: must be from -1000000 to 1000000, got 1e+15");
  Goal far = goal;
  far.tolerance.xy = -1.0;
  EXPECT_EQ(what_of([&] { planner.plan({Pose{1, 2, 0}, Mode::ackermann, far}); }),
            "goal.tolerance.xy: must be from 0 to 1000000, got -1");
  trajectory::TrajectoryOptions options;
  options.smoothing.knot_spacing = 1e-6;
  EXPECT_EQ(what_of([&] { trajectory::make_trajectory(result.path, world, options); })
                .rfind("trajectory.knot_spacing: must be from 0.01 to 1, got 1e-06", 0),
            0u);
  options = {};
  options.v_max = 0.0;
  EXPECT_EQ(what_of([&] { trajectory::make_trajectory(result.path, world, options); })
                .rfind("trajectory.v_max: must be from 0.01 to 30, got 0", 0),
            0u);
  EXPECT_NO_THROW(trajectory::make_trajectory(result.path, world, trajectory::TrajectoryOptions{}));
}

TEST(Hardening, EveryAcceptedRangeKeepsTheDerivedQuantitiesFiniteAndPositive) {
  // The corners of the accepted ranges: turning radii, step length, switch cost and curvatures stay usable.
  for (double length : {limits::kAxleSpacing.lo, limits::kAxleSpacing.hi})
    for (double steer : {limits::kMaxSteerDeg.lo, limits::kMaxSteerDeg.hi})
      for (double v : {limits::kSpeed.lo, limits::kSpeed.hi})
        for (double a : {limits::kAcceleration.lo, limits::kAcceleration.hi}) {
          RobotParams p;
          p.wheelbase = p.track = length;
          p.max_steer = deg_to_rad(steer);
          p.v_ref = v;
          p.a_max = a;
          p.t_switch = limits::kSwitchTime.hi;
          ASSERT_NO_THROW(require_accepted(p));
          const Robot robot(p);
          for (Mode m : {Mode::ackermann, Mode::lateral, Mode::parallel}) {
            EXPECT_TRUE(std::isfinite(robot.max_curvature(m)) && robot.max_curvature(m) > 0);
            EXPECT_TRUE(std::isfinite(1.0 / robot.max_curvature(m)) && 1.0 / robot.max_curvature(m) > 0);
          }
          EXPECT_TRUE(std::isfinite(robot.switch_cost(false)) && robot.switch_cost(false) < 1e6);
          EXPECT_GT(robot.step_length(), 0.0);
        }
}

// --- finding 3: set-up work is bounded by what validation accepts -----------------------------------------

TEST(Hardening, PrimitiveSetUpIsCountedBeforeItIsBuiltAndRefusedAboveItsCap) {
  RobotParams big;  // the largest robot, fastest and slowest sampled, over the finest map
  big.length = big.width = limits::kBodySize.hi;
  big.wheelbase = big.track = limits::kAxleSpacing.hi;
  big.v_ref = limits::kSpeed.hi;
  big.dt = limits::kSamplingTime.hi;
  PlannerConfig config;
  config.steer_samples = 101;
  config.parallel_directions = 360;
  config.spin_step = deg_to_rad(90);
  const long long count = primitive_check_count(big, config, limits::kMapResolution.lo);
  // A 300 m step over 1 mm cells: (300 / 0.001) checks for each of the 762 steps at least.
  EXPECT_GT(count, 762LL * 300000);
  EXPECT_NE(primitive_check_problem(count), "");
  EXPECT_EQ(primitive_check_problem(limits::kMaxPrimitiveChecks), "");
  // Table I: a few hundred checks.
  EXPECT_LT(primitive_check_count(RobotParams{}, PlannerConfig{}, 0.05), 2000);

  // The reader refuses such a set-up with exit-2 errors, before anything is allocated.
  const auto started = std::chrono::steady_clock::now();
  const io::ValidationReport report = io::validate_scenario(
      R"({"map": {"width": 4, "height": 4, "resolution": 0.001}, "start": {"x": 1, "y": 2, "theta": 0},
          "goal": {"x": 3, "y": 2, "theta": 0}, "robot": {"v_ref": 30, "dt": 10},
          "planner": {"steer_samples": 101, "parallel_directions": 360}})",
      "x.json", "");
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_EQ(report.errors[0].path, "robot");
  EXPECT_NE(report.errors[0].message.find("collision checks"), std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 1.0);
}

TEST(Hardening, AStepShorterThanAClosedSetCellIsRefusedNotReportedAsNoPath) {
  // v_ref 0.01 m/s × dt 0.2 s = 2 mm steps over 10 cm cells: every straight step stayed in its closed cell and
  // env2-s2 ended in a false no_path; 100 m cells on a 400 km map did the same with 0.2 m steps.
  EXPECT_EQ(limits::step_problem(0.2, 0.1), "");
  EXPECT_EQ(limits::step_problem(0.1, 0.1), "");
  EXPECT_NE(limits::step_problem(0.002, 0.1).find("stay in its own closed cell"), std::string::npos);
  const io::ValidationReport report = io::validate_scenario(
      R"({"map": {"width": 6, "height": 4}, "start": {"x": 1, "y": 2, "theta": 0}, "goal": {"x": 4, "y": 2, "theta": 0},
          "robot": {"v_ref": 0.01}})",
      "x.json", "");
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_EQ(report.errors[0].path, "planner.xy_resolution");
  RobotParams slow;
  slow.v_ref = 0.01;
  const World world(empty_map(6, 4), slow);
  EXPECT_EQ(what_of([&] { HybridAStar(world, PlannerConfig{}); }).rfind("planner.xy_resolution: is 0.1 m", 0), 0u);
}

TEST(Hardening, ACornerClippedBetweenTwoSamplesNoLongerBecomesAnInvalidPath) {
  // Found by fuzz_plan: with the goal heading free by ±100°, the search accepted a parallel translation whose
  // footprint corner clipped the block's corner between two of its samples; the planner's own check then refused
  // the path (invalid_path, exit 1). The search now checks every waypoint make_path will put on a piece.
  const io::ScenarioLoad load = io::parse_scenario(
      R"({"map": {"width": 6, "height": 4, "resolution": 0.1, "obstacles": [{"type": "rect", "x": 2.8, "y": 0,
          "w": 0.4, "h": 1.2}]}, "start": {"x": 1, "y": 2, "theta": 0},
          "goal": {"x": 4.2, "y": 1.2, "theta": 0, "tolerance": {"theta_deg": 100}}})",
      "clip.json", "");
  const PlanResult r = plan_scenario(load.scenario);
  EXPECT_NE(r.reason, FailureReason::invalid_path) << r.message;
  testing::expect_valid_path(load.scenario, r, load.scenario.planner);
}

// --- finding 5: conversions saturate ----------------------------------------------------------------------

TEST(Hardening, SaturatingIntIsDefinedForEveryDouble) {
  EXPECT_EQ(saturating_int(3.7), 3);
  EXPECT_EQ(saturating_int(-3.7), -3);
  EXPECT_EQ(saturating_int(1e300), std::numeric_limits<int>::max());
  EXPECT_EQ(saturating_int(-1e300), std::numeric_limits<int>::min());
  EXPECT_EQ(saturating_int(std::numeric_limits<double>::infinity()), std::numeric_limits<int>::max());
  EXPECT_EQ(saturating_int(std::numeric_limits<double>::quiet_NaN()), std::numeric_limits<int>::min());
  EXPECT_EQ(saturating_int(std::numeric_limits<double>::quiet_NaN(), 1), 1);
  EXPECT_EQ(saturating_int(0.5, 1, 10), 1);
  EXPECT_EQ(saturating_int(1e9, 1, 10), 10);
}

TEST(Hardening, CurvesBetweenHugeOrNonFinitePosesDoNotExistRatherThanOverflow) {
  // Found by fuzz_curves: 1e154 m apart, the Reeds–Shepp squares can overflow to infinite lengths, whose pieces'
  // sampling divided by a zero rate: such a curve does not exist. A NaN pose has no curve either.
  const ModalConnector connector(Robot{}, CostWeights{});
  const Pose huge{-2.6815615859885194e+154, 4.4794894843556711e+102, 0.0};
  const Pose nan{0.0, std::numeric_limits<double>::quiet_NaN(), 0.0};
  for (Mode m : {Mode::ackermann, Mode::lateral}) {
    const ModalCurve far = connector.connect(m, huge, Pose{3, 1, 1.5});
    EXPECT_TRUE(!far.exists || std::isfinite(far.length));
    EXPECT_FALSE(connector.connect(m, nan, Pose{3, 1, 1.5}).exists);
    EXPECT_TRUE(std::isinf(connector.length(m, nan, Pose{3, 1, 1.5})));
  }
  // A curve of no pieces ends where it starts (it ended at the origin).
  const ModalCurve still = connector.connect(Mode::parallel, Pose{-1e6, 2, 1e6}, Pose{-1e6, 2, 1e6});
  ASSERT_TRUE(still.exists);
  EXPECT_EQ(still.end().x, -1e6);
  EXPECT_EQ(still.end().y, 2.0);
}

// --- findings 6 and 7: files -----------------------------------------------------------------------------

class InputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           (std::string("quadsteer_files_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(InputFiles, NonRegularAndOversizedFilesAreRefusedBeforeReading) {
  std::string why;
  EXPECT_FALSE(io::read_input_file("/dev/zero", io::kMaxImageBytes, why));
  EXPECT_NE(why.find("not a regular file"), std::string::npos) << why;
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(io::read_input_file(fifo, io::kMaxScenarioBytes, why));  // would block forever if opened
  EXPECT_NE(why.find("not a regular file"), std::string::npos) << why;
  EXPECT_FALSE(io::read_input_file(dir_.string(), io::kMaxScenarioBytes, why));
  EXPECT_EQ(why, "is a directory");
  // A sparse file of 1 GiB: refused by its size, without reading (or allocating) any of it.
  const fs::path big = dir_ / "big.json";
  std::ofstream(big).put('{');
  fs::resize_file(big, std::uintmax_t{1} << 30);
  const auto started = std::chrono::steady_clock::now();
  EXPECT_FALSE(io::read_input_file(big.string(), io::kMaxScenarioBytes, why));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 0.5);
  EXPECT_NE(why.find("1073741824 bytes, more than the 67108864 accepted"), std::string::npos) << why;
  std::ofstream(dir_ / "small.json") << "{}";
  const auto small = io::read_input_file((dir_ / "small.json").string(), 2, why);
  ASSERT_TRUE(small);
  EXPECT_EQ(*small, "{}");
  EXPECT_FALSE(io::read_input_file((dir_ / "small.json").string(), 1, why));
}

TEST_F(InputFiles, AMapImageThatIsADeviceIsRefusedWithItsPath) {
  std::ofstream(dir_ / "zero.yaml") << "image: /dev/zero\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                       "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  std::ofstream(dir_ / "s.json") << R"({"map": {"image": "zero.yaml"}, "start": {"x": 1, "y": 1, "theta": 0},
                                        "goal": {"x": 2, "y": 2, "theta": 0}})";
  const io::ValidationReport report = io::validate_scenario_file((dir_ / "s.json").string());
  ASSERT_FALSE(report.ok);
  EXPECT_EQ(report.errors[0].path, "image");
  EXPECT_NE(report.errors[0].message.find("/dev/zero\": is not a regular file"), std::string::npos)
      << report.errors[0].message;
}

TEST(Hardening, BytesAfterANulAreNotIgnored) {
  const std::string good = R"({"map": {"width": 6, "height": 4}, "start": {"x": 1, "y": 2, "theta": 0},
                               "goal": {"x": 4, "y": 2, "theta": 0}})";
  ASSERT_TRUE(io::validate_scenario(good, "x.json", "").ok);
  const std::string with_nul = good + std::string(1, '\0') + "garbage";
  const io::ValidationReport report = io::validate_scenario(with_nul, "x.json", "");
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_EQ(report.errors[0].message.rfind("NUL byte at offset " + std::to_string(good.size()), 0), 0u)
      << report.errors[0].message;
  EXPECT_THROW(io::parse_ros_map(std::string("image: a.pgm\0x", 14), "m.yaml", ""), InputError);
}

}  // namespace
}  // namespace quadsteer
