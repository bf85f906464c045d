// Tracking options and runs at the edge (io/tracking_json.hpp, io/tracking_csv.hpp): options round-trip through
// JSON, every bad option is refused at its JSON path with the range the core accepts, and a run is written with the
// documented keys (docs/result-format.md, "tracking") and its samples as CSV.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/io/errors.hpp"
#include "quadsteer/io/tracking_csv.hpp"
#include "quadsteer/io/tracking_json.hpp"

namespace quadsteer::io {
namespace {

using nlohmann::json;
using tracking::TrackingOptions;

/// The issues read_tracking_options reports for `j` under "options" (none: the read succeeded).
std::vector<InputIssue> problems(const json& j) {
  try {
    read_tracking_options(j, {}, "opts.json", "options");
  } catch (const InputError& e) {
    return e.issues();
  }
  return {};
}

std::string all(const std::vector<InputIssue>& issues) {
  std::string out;
  for (const InputIssue& i : issues) out += "\n  " + i.to_string();
  return out;
}

/// The one issue of `j`, as "path: message".
std::string only_problem(const json& j) {
  const std::vector<InputIssue> issues = problems(j);
  if (issues.size() != 1) return "expected one issue, got " + std::to_string(issues.size()) + ":" + all(issues);
  EXPECT_EQ(issues[0].file, "opts.json");
  return issues[0].path + ": " + issues[0].message;
}

/// Every real-valued option with its accepted range, as docs/result-format.md lists them (a field added to
/// TrackingOptions or ControllerGains belongs here too).
struct Keyed {
  json::json_pointer pointer;
  limits::Range range;
};
const std::vector<Keyed> kReals{
    {json::json_pointer("/rate"), limits::kTrackingRate},
    {json::json_pointer("/sample_period"), limits::kTrackingSamplePeriod},
    {json::json_pointer("/steer_time_constant"), limits::kSteerTimeConstant},
    {json::json_pointer("/wheel_speed_factor"), limits::kWheelLimitFactor},
    {json::json_pointer("/wheel_acceleration_factor"), limits::kWheelLimitFactor},
    {json::json_pointer("/settle_time"), limits::kSettleTime},
    {json::json_pointer("/goal_tolerance"), limits::kGoalTolerance},
    {json::json_pointer("/switch_radius"), limits::kSwitchRadius},
    {json::json_pointer("/gains/along"), limits::kGain},
    {json::json_pointer("/gains/lateral"), limits::kGain},
    {json::json_pointer("/gains/heading"), limits::kGain},
    {json::json_pointer("/gains/cross"), limits::kGain},
    {json::json_pointer("/gains/yaw"), limits::kGain},
    {json::json_pointer("/gains/steer_margin"), limits::kSteerMargin},
    {json::json_pointer("/gains/steer_feedback"), limits::kGain},
    {json::json_pointer("/gains/fade_speed"), limits::kFade},
    {json::json_pointer("/gains/fade_yaw_rate"), limits::kFade},
    {json::json_pointer("/gains/depart_tolerance"), limits::kDepartTolerance},
    {json::json_pointer("/gains/slow_misalignment"), limits::kDepartTolerance},
    {json::json_pointer("/gains/stop_misalignment"), limits::kDepartTolerance},
    {json::json_pointer("/push/time"), limits::kPushTime},
    {json::json_pointer("/push/longitudinal"), limits::kPushOffset},
    {json::json_pointer("/push/lateral"), limits::kPushOffset},
    {json::json_pointer("/push/heading"), limits::kPushHeading},
};

/// "/gains/yaw" → "options.gains.yaw".
std::string json_path(const json::json_pointer& p) {
  std::string out = "options" + p.to_string();
  for (char& c : out)
    if (c == '/') c = '.';
  return out;
}

// ---- reading and writing options -------------------------------------------------------------------

TEST(TrackingOptionsJson, TheDefaultsWriteEveryKeyAndReadBackUnchanged) {
  const json j = tracking_options_to_json(TrackingOptions{});
  EXPECT_EQ(j["seed"], 1);
  EXPECT_EQ(j["noise"], "default");
  for (const Keyed& k : kReals)
    if (k.pointer.to_string().rfind("/push/", 0) != 0) {
      EXPECT_TRUE(j.contains(k.pointer)) << k.pointer.to_string();
    }
  EXPECT_EQ(j.size(), 2 + 8 + 2u);  // seed, noise, the eight reals, gains, push
  EXPECT_EQ(j["gains"].size(), 12u);  // every field of ControllerGains
  EXPECT_TRUE(j["push"].is_null());  // no push
  EXPECT_EQ(tracking_options_to_json(read_tracking_options(j)), j);
}

TEST(TrackingOptionsJson, EveryKeyRoundTrips) {
  json j = tracking_options_to_json(TrackingOptions{});
  j["seed"] = 9007199254740992ULL;  // 2^53, the largest seed
  j["noise"] = "high";
  for (const Keyed& k : kReals) j[k.pointer] = k.range.lo + 0.25 * (std::min(k.range.hi, k.range.lo + 4.0) - k.range.lo);
  j["gains"]["stop_misalignment"] = 0.5;  // above slow_misalignment
  const TrackingOptions read = read_tracking_options(j);
  EXPECT_TRUE(read.push.enabled);
  EXPECT_EQ(j["push"].size(), 4u);
  EXPECT_EQ(read.seed, std::uint64_t{1} << 53);
  EXPECT_EQ(read.noise, tracking::NoiseLevel::high);
  EXPECT_EQ(tracking_options_to_json(read), j);
  EXPECT_NO_THROW(tracking::require_accepted(read));
}

TEST(TrackingOptionsJson, ReadsOnTopOfTheBaseAndAcceptsAnEmptyObject) {
  TrackingOptions base;
  base.seed = 7;
  base.gains.yaw = 1.5;
  const TrackingOptions read = read_tracking_options(json{{"rate", 200}, {"gains", {{"lateral", 12}}}}, base);
  EXPECT_EQ(read.seed, 7u);
  EXPECT_EQ(read.rate, 200.0);
  EXPECT_EQ(read.gains.lateral, 12.0);
  EXPECT_EQ(read.gains.yaw, 1.5);
  EXPECT_EQ(tracking_options_to_json(read_tracking_options(json::object(), base)), tracking_options_to_json(base));
}

TEST(TrackingOptionsJson, APushIsOnWhenGivenAndOffWhenNull) {
  const TrackingOptions pushed = read_tracking_options(json{{"push", {{"time", 2.5}, {"lateral", 0.2}}}});
  EXPECT_TRUE(pushed.push.enabled);
  EXPECT_EQ(pushed.push.time, 2.5);
  EXPECT_EQ(pushed.push.lateral, 0.2);
  EXPECT_EQ(pushed.push.longitudinal, 0.0);
  EXPECT_EQ(pushed.push.heading, 0.0);
  EXPECT_EQ(tracking_options_to_json(pushed)["push"],
            (json{{"time", 2.5}, {"longitudinal", 0.0}, {"lateral", 0.2}, {"heading", 0.0}}));
  EXPECT_TRUE(read_tracking_options(json{{"push", json::object()}}).push.enabled);  // at t = 0, by nothing
  EXPECT_FALSE(read_tracking_options(json{{"push", nullptr}}, pushed).push.enabled);
  EXPECT_EQ(only_problem(json{{"push", {{"lateral", 2}}}}), "options.push.lateral: must be from -1 to 1, got 2");
  EXPECT_EQ(only_problem(json{{"push", {{"side", 0.1}}}}),
            "options.push.side: unknown key (expected one of time, longitudinal, lateral, heading)");
  EXPECT_EQ(only_problem(json{{"push", true}}), "options.push: must be an object, got a boolean (true)");
}

TEST(TrackingOptionsJson, SeedsAreWholeNumbersFromZeroTo2To53) {
  EXPECT_EQ(read_tracking_options(json{{"seed", 0}}).seed, 0u);
  EXPECT_EQ(read_tracking_options(json{{"seed", 12.0}}).seed, 12u);  // 12.0 is 12
  EXPECT_EQ(read_tracking_options(json{{"seed", 9007199254740992.0}}).seed, std::uint64_t{1} << 53);
  const std::string must = "options.seed: must be a whole number from 0 to 9007199254740992 (2^53), got ";
  EXPECT_EQ(only_problem(json{{"seed", -1}}), must + "the number -1");
  EXPECT_EQ(only_problem(json{{"seed", 1.5}}), must + "the number 1.5");
  EXPECT_EQ(only_problem(json{{"seed", 9007199254740993ULL}}), must + "the number 9007199254740993");
  EXPECT_EQ(only_problem(json{{"seed", 1e300}}), must + "the number 1e+300");
  EXPECT_EQ(only_problem(json{{"seed", "1"}}), must + "the string \"1\"");
  EXPECT_EQ(only_problem(json{{"seed", true}}), must + "a boolean (true)");
  EXPECT_EQ(only_problem(json{{"seed", nullptr}}), must + "null");
}

TEST(TrackingOptionsJson, NoiseIsOneOfThreeNames) {
  EXPECT_EQ(read_tracking_options(json{{"noise", "none"}}).noise, tracking::NoiseLevel::none);
  EXPECT_EQ(read_tracking_options(json{{"noise", "default"}}).noise, tracking::NoiseLevel::moderate);
  EXPECT_EQ(read_tracking_options(json{{"noise", "high"}}).noise, tracking::NoiseLevel::high);
  EXPECT_EQ(only_problem(json{{"noise", "loud"}}),
            "options.noise: must be \"none\", \"default\" or \"high\", got the string \"loud\"");
  EXPECT_EQ(only_problem(json{{"noise", 2}}), "options.noise: must be \"none\", \"default\" or \"high\", got the number 2");
}

TEST(TrackingOptionsJson, EveryRealIsRefusedOutsideTheCoresRangeAndAcceptedAtItsEnds) {
  for (const Keyed& k : kReals) {
    for (const double v : {k.range.lo, k.range.hi}) {
      // stop_misalignment stays above slow_misalignment (the next test): neither can stand at the other's end.
      const std::string key = k.pointer.to_string();
      if ((key == "/gains/slow_misalignment" && v == k.range.hi) || (key == "/gains/stop_misalignment" && v == k.range.lo))
        continue;
      json j = json::object();
      j[k.pointer] = v;
      EXPECT_NO_THROW(tracking::require_accepted(read_tracking_options(j))) << k.pointer.to_string() << " = " << v;
    }
    for (const double v : {k.range.lo - 1e-3 * (1 + std::abs(k.range.lo)), k.range.hi * 1.001 + 1e-3}) {
      json j = json::object();
      j[k.pointer] = v;
      const std::string p = only_problem(j);
      EXPECT_EQ(p.rfind(json_path(k.pointer) + ": must be " + limits::range_text(k.range) + ", got ", 0), 0u) << p;
    }
  }
  EXPECT_EQ(only_problem(json{{"rate", 5}}), "options.rate: must be from 10 to 1000, got 5");
}

TEST(TrackingOptionsJson, TheRobotStopsAtALargerMisalignmentThanItSlowsAt) {
  EXPECT_EQ(only_problem(json{{"gains", {{"slow_misalignment", 0.3}}}}),
            "options.gains.stop_misalignment: must be above slow_misalignment (0.3), got 0.3");
  EXPECT_EQ(only_problem(json{{"gains", {{"slow_misalignment", 0.2}, {"stop_misalignment", 0.1}}}}),
            "options.gains.stop_misalignment: must be above slow_misalignment (0.2), got 0.1");
  EXPECT_NO_THROW(tracking::require_accepted(
      read_tracking_options(json{{"gains", {{"slow_misalignment", 0.2}, {"stop_misalignment", 0.2000001}}}})));
}

TEST(TrackingOptionsJson, WrongTypesAndNonFiniteNumbersAreRefused) {
  EXPECT_EQ(only_problem(json{{"rate", "fast"}}), "options.rate: must be a number, got the string \"fast\"");
  EXPECT_EQ(only_problem(json{{"gains", {{"yaw", json::array()}}}}), "options.gains.yaw: must be a number, got an array");
  EXPECT_EQ(only_problem(json{{"settle_time", std::numeric_limits<double>::quiet_NaN()}}),
            "options.settle_time: must be a finite number, got NaN");
  EXPECT_EQ(only_problem(json{{"settle_time", std::numeric_limits<double>::infinity()}}),
            "options.settle_time: must be a finite number, got Infinity");
  EXPECT_EQ(only_problem(json{{"gains", 3}}), "options.gains: must be an object, got the number 3");
  EXPECT_EQ(only_problem(json::array({1})), "options: must be an object, got an array");
}

TEST(TrackingOptionsJson, UnknownKeysAreRefusedWithTheKeyTheyProbablyMeant) {
  EXPECT_EQ(only_problem(json{{"rat", 100}}), "options.rat: unknown key; did you mean \"rate\"?");
  EXPECT_EQ(only_problem(json{{"gains", {{"lateal", 1}}}}), "options.gains.lateal: unknown key; did you mean \"lateral\"?");
  const std::string listed = only_problem(json{{"colour", "red"}});
  EXPECT_EQ(listed.rfind("options.colour: unknown key (expected one of seed, noise, gains, push, rate, ", 0), 0u) << listed;
}

TEST(TrackingOptionsJson, EveryProblemIsReportedAtOnceAndThePrefixMayBeEmpty) {
  const std::vector<InputIssue> issues =
      problems(json{{"rate", 1}, {"seed", -2}, {"noise", "x"}, {"gains", {{"yaw", -1}, {"typo", 0}}}});
  EXPECT_EQ(issues.size(), 5u) << all(issues);
  try {
    read_tracking_options(json{{"rate", 1}});
    FAIL() << "rate 1 was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].to_string(), "rate: must be from 10 to 1000, got 1");
  }
}

// ---- writing a run ---------------------------------------------------------------------------------

/// A run made by hand: two samples, errors in ackermann and parallel only, one wheel angle −0.
tracking::TrackingResult sample_run() {
  tracking::TrackingResult r;
  r.options.seed = 42;
  r.disturbances = tracking::disturbances_for(tracking::NoiseLevel::moderate);
  r.steer_offsets = {deg_to_rad(0.5), deg_to_rad(-0.25), 0.0, deg_to_rad(1.0)};
  r.steer_time_constants = {0.05, 0.04, 0.06, 0.05};
  r.sample_period = 0.05;
  tracking::TrackingSample a;
  a.t = 0.0;
  a.pose = {1.0, 2.0, 0.1};
  a.mode = Mode::ackermann;
  a.error.lateral = 0.01;
  a.error.longitudinal = -0.02;
  a.error.heading = 0.003;
  a.commanded = {0.1, 0.2, -0.1, -0.2};
  a.actual = {0.11, 0.19, -0.0, -0.21};
  tracking::TrackingSample b = a;
  b.t = 0.05;
  b.pose = {1.05, 2.0, 0.1};
  b.mode = Mode::parallel;
  b.error.lateral = -0.0;
  b.error.longitudinal = 0.1 + 0.2;
  b.error.heading = -0.004;
  r.samples = {a, b};
  tracking::TrackingMetrics& m = r.metrics;
  m.overall = {10, 0.01, 0.02, 0.03, 0.04, 0.005, 0.006};
  m.per_mode[static_cast<std::size_t>(Mode::ackermann)] = {6, 0.01, 0.02, 0.03, 0.04, 0.005, 0.006};
  m.per_mode[static_cast<std::size_t>(Mode::parallel)] = {4, 0.01, 0.02, 0.03, 0.04, 0.005, 0.006};
  m.near_switches = {3, 0.01, 0.02, 0.03, 0.04, 0.005, 0.006};
  m.switches = 1;
  m.goal_position_error = 0.012;
  m.goal_heading_error = 0.001;
  m.planned_time = 4.5;
  m.completion_time = 4.6;
  m.settled = true;
  m.min_clearance = 0.2;
  m.min_clearance_time = 1.25;
  m.success = true;
  m.time_ms = 0.7;
  return r;
}

TEST(TrackingResultJson, HasTheDocumentedKeys) {
  const tracking::TrackingResult r = sample_run();
  const json j = tracking_result_to_json(r);
  for (const char* key : {"options", "disturbances", "steer_offsets_deg", "steer_time_constants", "sample_period",
                          "metrics", "samples"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.size(), 7u);
  EXPECT_EQ(j["steer_time_constants"], json::array({0.05, 0.04, 0.06, 0.05}));
  EXPECT_EQ(j["options"]["seed"], 42);
  EXPECT_EQ(j["sample_period"], 0.05);
  EXPECT_EQ(j["disturbances"].size(), 7u);
  EXPECT_EQ(j["disturbances"]["lag_mismatch"], r.disturbances.lag_mismatch);
  EXPECT_EQ(j["disturbances"]["position_noise"], 0.005);
  ASSERT_EQ(j["steer_offsets_deg"].size(), 4u);
  EXPECT_NEAR(j["steer_offsets_deg"][0].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(j["steer_offsets_deg"][1].get<double>(), -0.25, 1e-12);

  const json& m = j["metrics"];
  for (const char* key : {"overall", "per_mode", "near_switches", "switches", "goal_position_error", "goal_heading_error",
                          "planned_time", "completion_time", "settled", "min_clearance", "min_clearance_time",
                          "collision", "collision_time", "success", "time_ms"})
    EXPECT_TRUE(m.contains(key)) << key;
  EXPECT_EQ(m.size(), 15u);
  for (const char* key : {"steps", "mean_lateral", "max_lateral", "mean_longitudinal", "max_longitudinal",
                          "mean_heading", "max_heading"})
    EXPECT_TRUE(m["overall"].contains(key)) << key;
  EXPECT_EQ(m["overall"]["steps"], 10);
  // Only the modes driven in.
  EXPECT_EQ(m["per_mode"].size(), 2u);
  EXPECT_EQ(m["per_mode"]["ackermann"]["steps"], 6);
  EXPECT_EQ(m["per_mode"]["parallel"]["steps"], 4);
  EXPECT_EQ(m["success"], true);
  EXPECT_EQ(m["collision"], false);
}

TEST(TrackingResultJson, SamplesCarryPoseModeErrorsAndBothWheelAngles) {
  const json j = tracking_result_to_json(sample_run());
  ASSERT_EQ(j["samples"].size(), 2u);
  const json& a = j["samples"][0];
  for (const char* key : {"t", "x", "y", "theta", "mode", "lateral_error", "longitudinal_error", "heading_error",
                          "wheels_commanded", "wheels_actual"})
    EXPECT_TRUE(a.contains(key)) << key;
  EXPECT_EQ(a.size(), 10u);
  EXPECT_EQ(a["mode"], "ackermann");
  EXPECT_EQ(j["samples"][1]["mode"], "parallel");
  EXPECT_EQ(a["lateral_error"], 0.01);
  EXPECT_EQ(a["longitudinal_error"], -0.02);
  EXPECT_EQ(a["wheels_commanded"], json::array({0.1, 0.2, -0.1, -0.2}));
  EXPECT_EQ(j["samples"][1]["longitudinal_error"], 0.1 + 0.2);  // exactly: the shortest text that round-trips
  // No −0 in the output.
  const std::string text = j.dump();
  EXPECT_EQ(text.find("-0.0,"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0.0]"), std::string::npos) << text;
  EXPECT_EQ(json::parse(text), j);
}

TEST(TrackingCsv, HeaderThenOneRowPerSampleWithTheJsonsColumns) {
  const tracking::TrackingResult run = sample_run();
  std::istringstream in(tracking_to_csv(run));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, kTrackingCsvHeader);
  EXPECT_EQ(line,
            "t,x,y,theta,mode,lateral_error,longitudinal_error,heading_error,fl_commanded,fr_commanded,rl_commanded,"
            "rr_commanded,fl_actual,fr_actual,rl_actual,rr_actual");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string c; std::getline(cells_in, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), run.samples.size());
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 16u);
    for (const std::string& c : row) EXPECT_NE(c, "-0");
  }
  EXPECT_EQ(rows[0][4], "ackermann");
  EXPECT_EQ(rows[0][14], "0");  // the −0 wheel angle
  EXPECT_EQ(rows[1][5], "0");   // the −0 lateral error
  EXPECT_EQ(std::strtod(rows[1][6].c_str(), nullptr), 0.1 + 0.2);
  EXPECT_EQ(std::strtod(rows[0][8].c_str(), nullptr), 0.1);
}

TEST(TrackingCsv, ARunWithoutSamplesIsTheHeaderAlone) {
  EXPECT_EQ(tracking_to_csv(tracking::TrackingResult{}), std::string(kTrackingCsvHeader) + "\n");
}

}  // namespace
}  // namespace quadsteer::io
