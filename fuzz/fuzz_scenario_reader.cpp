// libFuzzer target 1: the scenario reader and its validator, the map_server YAML reader, the PGM decoder and the
// benchmark formats (TPCAP vectors, BARN cylinders and outlines, MovingAI maps and scenario files) on arbitrary bytes. The first byte picks the reader (the seed corpus has every kind); any outcome but a report,
// an InputError or a parsed value — a crash, a sanitizer report, another exception — is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "quadsteer/io/benchmark_import.hpp"
#include "quadsteer/io/ros_map.hpp"
#include "quadsteer/io/scenario_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  using namespace quadsteer;
  switch (data[0] % 7) {
    case 0: {
      // validate_scenario reports; parse_scenario must agree with it.
      const io::ValidationReport report = io::validate_scenario(text, "fuzz.json", "/nonexistent");
      bool parsed = true;
      try {
        (void)io::parse_scenario(text, "fuzz.json", "/nonexistent");
      } catch (const InputError&) {
        parsed = false;
      }
      if (parsed != report.ok) std::abort();
      break;
    }
    case 1:
      try {
        (void)io::parse_ros_map(text, "fuzz.yaml", "/nonexistent");
      } catch (const InputError&) {
      }
      break;
    case 3:
      try {
        const io::PolygonCase c = io::parse_polygon_case(text, "fuzz.csv");
        for (const auto& polygon : c.polygons)
          if (polygon.size() < 3) std::abort();
      } catch (const InputError&) {
      }
      break;
    case 4:
      try {
        for (const CircleObstacle& c : io::parse_barn_cylinders(text, "fuzz.csv"))
          if (!(c.r > 0)) std::abort();
      } catch (const InputError&) {
      }
      try {
        if (io::parse_outline_csv(text, "fuzz.csv").size() < 3) std::abort();
      } catch (const InputError&) {
      }
      break;
    case 5:
      try {
        const io::CharGrid grid = io::parse_movingai_map(text, "fuzz.map");
        if (grid.blocked.size() != static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height))
          std::abort();
        io::GridQuery corner_to_corner;  // the heading rule on whatever grid came out
        corner_to_corner.map_width = grid.width, corner_to_corner.map_height = grid.height;
        corner_to_corner.goal_x = grid.width - 1, corner_to_corner.goal_y = grid.height - 1;
        if (grid.blocked.size() <= 4096 && !std::isfinite(io::movingai_first_step_heading(grid, corner_to_corner)))
          std::abort();
      } catch (const InputError&) {
      }
      break;
    case 6:
      try {
        for (const io::GridQuery& q : io::parse_movingai_scen(text, "fuzz.scen"))
          if (q.start_x >= q.map_width || q.goal_y >= q.map_height) std::abort();
      } catch (const InputError&) {
      }
      break;
    default:
      try {
        const io::GrayImage image = io::parse_pgm(text, "fuzz.pgm");
        if (image.pixels.size() != static_cast<std::size_t>(image.cols) * static_cast<std::size_t>(image.rows))
          std::abort();
      } catch (const InputError&) {
      }
      break;
  }
  return 0;
}
