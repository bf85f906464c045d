// Internal header: not installed, not part of the API (docs/packaging.md, "Public and internal headers").
// Reading an input file (scenario, map_server YAML, PGM image) with limits: only regular files, and only up to
// a size that the largest accepted map could need, checked before reading. /dev/zero, a FIFO or a 10 GB file
// named as a map image would otherwise be read until memory runs out.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace quadsteer::io {

/// Size limits per kind of file [bytes].
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{64} << 20;  ///< a 4000 × 4000 raster as runs fits
inline constexpr std::size_t kMaxYamlBytes = std::size_t{1} << 20;      ///< a map_server YAML is a few lines
/// An ASCII (P2) 16-bit PGM of 4000 × 4000 samples at up to 6 characters each, with room for comments.
inline constexpr std::size_t kMaxImageBytes = std::size_t{128} << 20;

/// The whole file, or nullopt with the reason in `error` ("is a directory", "is not a regular file",
/// "is 2147483648 bytes, more than the 67108864 accepted", or the system's message).
std::optional<std::string> read_input_file(const std::string& path, std::size_t max_bytes, std::string& error);

/// "NUL byte at offset N" for the first NUL in `text`, or "" when there is none: text formats never contain
/// one, and a parser that stops at it would silently ignore whatever follows.
std::string nul_byte_problem(std::string_view text);

}  // namespace quadsteer::io
