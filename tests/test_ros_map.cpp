// ROS map_server maps: YAML keys, PGM decoding, occupancy thresholds, the vertical flip and the origin.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "quadsteer/io/ros_map.hpp"
#include "quadsteer/io/scenario_json.hpp"

namespace quadsteer::io {
namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(QUADSTEER_SOURCE_DIR) + "/tests/data";

/// A fresh folder per test for generated maps.
class RosMapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / (std::string("quadsteer_ros_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }

  /// Binary PGM, rows given top first; maxval > 255 writes 16-bit big-endian samples.
  std::string write_p5(const std::string& name, int cols, int rows, int maxval,
                       const std::vector<unsigned>& pixels) const {
    std::string s = "P5\n" + std::to_string(cols) + " " + std::to_string(rows) + "\n" + std::to_string(maxval) + "\n";
    for (const unsigned v : pixels) {
      if (maxval > 255) s += static_cast<char>(v >> 8);
      s += static_cast<char>(v & 0xFF);
    }
    return write(name, s);
  }

  std::string write_yaml(const std::string& name, const std::string& image, const std::string& extra) const {
    return write(name, "image: " + image + "\nresolution: 0.1\norigin: [2.0, -3.0, 0.0]\n" + extra);
  }

  fs::path dir_;
};

/// Occupancy as a vector of rows, row 0 at the bottom (MapSpec convention).
std::vector<std::vector<int>> cells(const MapSpec& m) {
  std::vector<std::vector<int>> out(static_cast<std::size_t>(m.raster_rows));
  for (int r = 0; r < m.raster_rows; ++r) {
    for (int c = 0; c < m.raster_cols; ++c) out[r].push_back(m.raster[static_cast<std::size_t>(r) * m.raster_cols + c]);
  }
  return out;
}

using Rows = std::vector<std::vector<int>>;

TEST_F(RosMapTest, AsciiFixtureIsFlippedSoRowZeroIsTheBottomAndKeepsItsOrigin) {
  const RosMap map = load_ros_map(kData + "/tiny.yaml", "tiny.yaml");
  EXPECT_TRUE(map.warnings.empty());
  EXPECT_EQ(map.spec.raster_cols, 4);
  EXPECT_EQ(map.spec.raster_rows, 3);
  EXPECT_DOUBLE_EQ(map.spec.resolution, 0.5);
  EXPECT_DOUBLE_EQ(map.spec.width, 2.0);
  EXPECT_DOUBLE_EQ(map.spec.height, 1.5);
  EXPECT_DOUBLE_EQ(map.spec.origin.x(), -1.0);
  EXPECT_DOUBLE_EQ(map.spec.origin.y(), 2.0);
  EXPECT_TRUE(map.spec.obstacles.empty());
  // Image (top row first):  0 254 254 205 / 254 254 0 254 / 254 100 254 0.
  // 205 is map_saver's unknown grey and 100 lies between the thresholds: both count as occupied.
  EXPECT_EQ(cells(map.spec), (Rows{{0, 1, 0, 1}, {0, 0, 1, 0}, {1, 0, 0, 1}}));
  EXPECT_EQ(fs::path(map.image_path).filename(), "tiny.pgm");
}

TEST_F(RosMapTest, NegateMakesDarkPixelsFree) {
  const std::string pgm = write_p5("m.pgm", 4, 3, 255, {0, 254, 254, 205, 254, 254, 0, 254, 254, 100, 254, 0});
  (void)pgm;
  const std::string yaml = write_yaml("m.yaml", "m.pgm", "negate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const RosMap map = load_ros_map(yaml, "m.yaml");
  // p = value/255: 0 → free, 254 and 205 → occupied, 100 (p = 0.39) → unknown → occupied.
  EXPECT_EQ(cells(map.spec), (Rows{{1, 1, 1, 0}, {1, 1, 0, 1}, {0, 1, 1, 1}}));
  EXPECT_DOUBLE_EQ(map.spec.origin.x(), 2.0);
  EXPECT_DOUBLE_EQ(map.spec.origin.y(), -3.0);
  EXPECT_NEAR(map.spec.width, 0.4, 1e-12);
  EXPECT_NEAR(map.spec.height, 0.3, 1e-12);
}

TEST_F(RosMapTest, FreeThresholdDecidesWhichGreysAreFree) {
  // One row of greys: p = (255 − v)/255 = 1.0, 0.608, 0.392, 0.196, 0.0039.
  write_p5("m.pgm", 5, 1, 255, {0, 100, 155, 205, 254});
  const std::string strict = write_yaml("a.yaml", "m.pgm", "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(cells(load_ros_map(strict, "a.yaml").spec), (Rows{{1, 1, 1, 1, 0}}));
  const std::string loose = write_yaml("b.yaml", "m.pgm", "negate: 0\noccupied_thresh: 0.9\nfree_thresh: 0.5\n");
  EXPECT_EQ(cells(load_ros_map(loose, "b.yaml").spec), (Rows{{1, 1, 0, 0, 0}}));
}

TEST_F(RosMapTest, SixteenBitSamplesAreBigEndianAndScaledByMaxval) {
  write_p5("m.pgm", 3, 2, 65535, {65535, 0, 32768, 0, 65535, 65000});
  const std::string yaml = write_yaml("m.yaml", "m.pgm", "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  // Top row 65535 0 32768 → free, occupied, unknown; bottom row 0 65535 65000 → occupied, free, free.
  EXPECT_EQ(cells(load_ros_map(yaml, "m.yaml").spec), (Rows{{1, 0, 0}, {0, 1, 1}}));
}

TEST_F(RosMapTest, AsciiPgmWithSmallMaxval) {
  write("m.pgm", "P2\n3 1\n15 # maxval\n15 0 7\n");
  const std::string yaml = write_yaml("m.yaml", "m.pgm", "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(cells(load_ros_map(yaml, "m.yaml").spec), (Rows{{0, 1, 1}}));
}

TEST_F(RosMapTest, RawModeReadsPercentagesAndTreatsAbove100AsUnknown) {
  write_p5("m.pgm", 5, 1, 255, {0, 10, 50, 100, 255});
  const std::string yaml =
      write_yaml("m.yaml", "m.pgm", "mode: raw\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  // 0 % and 10 % are below free_thresh; 50 % and 100 % are not; 255 is unknown. negate is ignored in raw mode.
  EXPECT_EQ(cells(load_ros_map(yaml, "m.yaml").spec), (Rows{{0, 0, 1, 1, 1}}));
}

TEST_F(RosMapTest, ScaleModeBinarisesLikeTrinary) {
  write_p5("m.pgm", 4, 1, 255, {0, 100, 205, 254});
  const std::string yaml =
      write_yaml("m.yaml", "m.pgm", "mode: scale\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(cells(load_ros_map(yaml, "m.yaml").spec), (Rows{{1, 1, 1, 0}}));
}

InputError expect_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError({});
}

bool has_issue(const std::vector<InputIssue>& issues, const std::string& file, const std::string& path,
               const std::string& message_part) {
  for (const InputIssue& i : issues) {
    if (i.file == file && i.path == path && i.message.find(message_part) != std::string::npos) return true;
  }
  return false;
}

TEST_F(RosMapTest, RotatedOriginIsRejected) {
  const InputError e = expect_error([] { load_ros_map(kData + "/rotated.yaml", "maps/rotated.yaml"); });
  ASSERT_EQ(e.issues().size(), 1u);
  EXPECT_EQ(e.issues()[0].to_string(), "maps/rotated.yaml: origin: rotated maps are not supported (yaw = 0.5 rad; must be 0)");
}

TEST_F(RosMapTest, EveryMissingRequiredKeyIsReportedAtOnce) {
  const std::string yaml = write("m.yaml", "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const InputError e = expect_error([&] { load_ros_map(yaml, "m.yaml"); });
  EXPECT_EQ(e.issues().size(), 3u);
  EXPECT_TRUE(has_issue(e.issues(), "m.yaml", "image", "missing"));
  EXPECT_TRUE(has_issue(e.issues(), "m.yaml", "resolution", "missing"));
  EXPECT_TRUE(has_issue(e.issues(), "m.yaml", "origin", "missing"));
}

TEST_F(RosMapTest, BadValuesAreReportedPerKey) {
  const std::string yaml = write("m.yaml",
                                 "image: m.pgm\nresolution: -1\norigin: [0, zero, 0]\nnegate: 2\n"
                                 "occupied_thresh: 0.3\nfree_thresh: 0.5\nmode: fancy\n");
  const InputError e = expect_error([&] { load_ros_map(yaml, "m.yaml"); });
  EXPECT_TRUE(has_issue(e.issues(), "m.yaml", "resolution", "must be from 0.001 to 100, got -1"));
  EXPECT_TRUE(has_issue(e.issues(), "m.yaml", "origin[1]", "finite number"));
  EXPECT_TRUE(has_issue(e.issues(), "m.yaml", "negate", "must be 0 or 1"));
  EXPECT_TRUE(has_issue(e.issues(), "m.yaml", "free_thresh", "must not exceed occupied_thresh"));
  EXPECT_TRUE(has_issue(e.issues(), "m.yaml", "mode", "\"trinary\", \"scale\" or \"raw\""));
  EXPECT_EQ(e.issues().size(), 5u);
}

TEST_F(RosMapTest, MissingThresholdsFallBackToRosValuesWithWarnings) {
  write_p5("m.pgm", 2, 1, 255, {0, 254});
  const std::string yaml = write_yaml("m.yaml", "m.pgm", "extra_key: 3\n");
  const RosMap map = load_ros_map(yaml, "m.yaml");
  EXPECT_EQ(cells(map.spec), (Rows{{1, 0}}));
  EXPECT_TRUE(has_issue(map.warnings, "m.yaml", "negate", "missing; using 0"));
  EXPECT_TRUE(has_issue(map.warnings, "m.yaml", "occupied_thresh", "using 0.65"));
  EXPECT_TRUE(has_issue(map.warnings, "m.yaml", "free_thresh", "using 0.196"));
  EXPECT_TRUE(has_issue(map.warnings, "m.yaml", "extra_key", "unknown key (ignored)"));
  EXPECT_EQ(map.warnings.size(), 4u);
}

TEST_F(RosMapTest, ToleratesCommentsQuotesBlockListsAndCrLf) {
  write_p5("my map.pgm", 1, 1, 255, {254});
  const std::string yaml = write("m.yaml",
                                 "---\r\n# saved by map_saver\r\nimage: \"my map.pgm\"  # quoted\r\n"
                                 "resolution: 0.25\r\norigin:\r\n  - -1.5\r\n  - 2.5\r\n  - 0.0\r\n"
                                 "negate: false\r\noccupied_thresh: 0.65\r\nfree_thresh: 0.196\r\n");
  const RosMap map = load_ros_map(yaml, "m.yaml");
  EXPECT_TRUE(map.warnings.empty());
  EXPECT_DOUBLE_EQ(map.spec.origin.x(), -1.5);
  EXPECT_DOUBLE_EQ(map.spec.origin.y(), 2.5);
  EXPECT_DOUBLE_EQ(map.spec.resolution, 0.25);
  EXPECT_EQ(cells(map.spec), (Rows{{0}}));
}

TEST_F(RosMapTest, NestedYamlIsAClearErrorWithItsLine) {
  const std::string yaml = write("m.yaml", "image: m.pgm\nmap:\n  resolution: 0.05\n");
  const InputError e = expect_error([&] { load_ros_map(yaml, "m.yaml"); });
  EXPECT_TRUE(has_issue(e.issues(), "m.yaml", "line 3", "indented (nested) YAML is not supported"));
}

TEST_F(RosMapTest, DuplicateYamlKeyIsAnError) {
  const std::string yaml = write("m.yaml", "image: m.pgm\nresolution: 0.05\nresolution: 0.1\n");
  const InputError e = expect_error([&] { load_ros_map(yaml, "m.yaml"); });
  EXPECT_TRUE(has_issue(e.issues(), "m.yaml", "line 3", "duplicate key \"resolution\" (first given on line 2)"));
}

TEST_F(RosMapTest, UnreadableImageNamesTheYamlKey) {
  const InputError e = expect_error([] { load_ros_map(kData + "/missing-image.yaml", "maps/missing-image.yaml"); });
  ASSERT_EQ(e.issues().size(), 1u);
  EXPECT_EQ(e.issues()[0].file, "maps/missing-image.yaml");
  EXPECT_EQ(e.issues()[0].path, "image");
  EXPECT_NE(e.issues()[0].message.find("cannot read image"), std::string::npos);
  EXPECT_NE(e.issues()[0].message.find("No such file"), std::string::npos);
}

TEST_F(RosMapTest, UnreadableYamlIsAnInputError) {
  const InputError e = expect_error([&] { load_ros_map((dir_ / "nope.yaml").string(), "nope.yaml"); });
  ASSERT_EQ(e.issues().size(), 1u);
  EXPECT_EQ(e.issues()[0].to_string().rfind("nope.yaml: cannot read file: ", 0), 0u);
}

TEST_F(RosMapTest, PgmProblemsNameTheImage) {
  struct Case {
    std::string bytes, message_part;
  };
  const std::vector<Case> cases = {
      {"\x89PNG\r\n", "not a PGM image"},
      {"P6\n1 1\n255\nabc", "not a PGM image"},
      {"P5\n4 4\n255\nabc", "image data truncated"},
      {"P5\n2 1\n100\n\x05\xC8", "above maxval 100"},
      {"P2\n2 2\n255\n1 2 3\n", "found 3 of 4 samples"},
      {"P2\n2 1\n255\n1 x\n", "expected a non-negative decimal integer"},
      {"P5\n0 3\n255\n", "width must be ≥ 1"},
      {"P5\n1 1\n70000\n", "maxval is too large"},
      {"P5\n3", "missing height"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.message_part);
    const InputError e = expect_error([&] { parse_pgm(c.bytes, "maps/x.pgm"); });
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].file, "maps/x.pgm");
    EXPECT_NE(e.issues()[0].message.find(c.message_part), std::string::npos) << e.issues()[0].message;
  }
}

TEST_F(RosMapTest, ImagesOverTheCellLimitAreRejected) {
  write_p5("wide.pgm", 4001, 1, 255, std::vector<unsigned>(4001, 254));
  const std::string yaml = write_yaml("m.yaml", "wide.pgm", "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const InputError e = expect_error([&] { load_ros_map(yaml, "maps/m.yaml"); });
  ASSERT_EQ(e.issues().size(), 1u);
  EXPECT_EQ(e.issues()[0].file, "maps/wide.pgm");
  EXPECT_NE(e.issues()[0].message.find("4001 × 1 pixels"), std::string::npos);
}

TEST_F(RosMapTest, ScenarioDrawsObstaclesOnTopAndChecksStartAgainstTheOrigin) {
  const std::string json = R"({
    "map": {"image": "tiny.yaml", "obstacles": [{"type": "circle", "x": 0.0, "y": 2.75, "r": 0.1}]},
    "start": {"x": -0.5, "y": 2.5, "theta": 0},
    "goal": {"x": 0.5, "y": 3.4, "theta": 0}})";
  const ScenarioLoad load = parse_scenario(json, "tests/data/s.json", kData);
  const MapSpec& m = load.scenario.map;
  EXPECT_EQ(m.raster_cols, 4);
  EXPECT_EQ(m.raster_rows, 3);
  EXPECT_DOUBLE_EQ(m.origin.x(), -1.0);
  ASSERT_EQ(m.obstacles.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<CircleObstacle>(m.obstacles[0]));
  EXPECT_TRUE(load.warnings.empty());

  // x = 1.5 lies right of the map's x range [-1, 1].
  const std::string outside = R"({"map": {"image": "tiny.yaml"},
    "start": {"x": 1.5, "y": 2.5, "theta": 0}, "goal": {"x": 0.5, "y": 1.9, "theta": 0}})";
  const ValidationReport report = validate_scenario(outside, "tests/data/s.json", kData);
  EXPECT_FALSE(report.ok);
  EXPECT_TRUE(has_issue(report.errors, "tests/data/s.json", "start.x", "outside the map (x from -1 to 1)"));
  EXPECT_TRUE(has_issue(report.errors, "tests/data/s.json", "goal.y", "outside the map (y from 2 to 3.5)"));
  EXPECT_EQ(report.errors.size(), 2u);
}

TEST_F(RosMapTest, YamlProblemsInsideAScenarioNameTheYamlFile) {
  const std::string json = R"({"map": {"image": "rotated.yaml"},
    "start": {"x": 0, "y": 2.5, "theta": 0}, "goal": {"x": 0.5, "y": 3, "theta": 0}})";
  const ValidationReport report = validate_scenario(json, "tests/data/s.json", kData);
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_EQ(report.errors[0].to_string(),
            "tests/data/rotated.yaml: origin: rotated maps are not supported (yaw = 0.5 rad; must be 0)");
}

}  // namespace
}  // namespace quadsteer::io
