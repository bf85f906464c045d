// libFuzzer target 1: the scenario reader and its validator, the map_server YAML reader and the PGM decoder on
// arbitrary bytes. The first byte picks the reader (the seed corpus has every kind); any outcome but a report,
// an InputError or a parsed value — a crash, a sanitizer report, another exception — is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "quadsteer/io/ros_map.hpp"
#include "quadsteer/io/scenario_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  using namespace quadsteer;
  switch (data[0] % 3) {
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
