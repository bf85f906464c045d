// ROS map_server maps: a flat YAML file (image, resolution, origin, negate, occupied_thresh, free_thresh,
// mode) and a PGM image (P5 binary or P2 ASCII, 8- or 16-bit), read into a MapSpec raster.
// Semantics follow map_server (wiki.ros.org/map_server, "YAML format"); rules in docs/scenario-format.md.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/io/errors.hpp"
#include "quadsteer/world/grid_map.hpp"

namespace quadsteer::io {

/// Maps larger than this along either axis are rejected (scenario maps and ROS images alike).
constexpr int kMaxMapCells = limits::kMaxCellsPerSide;

/// A grey-level image as stored in a PGM file: row 0 is the image's top row.
struct GrayImage {
  int cols = 0;
  int rows = 0;
  int maxval = 255;                  ///< 1..65535; samples are 0..maxval
  std::vector<std::uint16_t> pixels; ///< cols·rows samples, row-major from the top-left
};

/// Decodes a P5 (binary) or P2 (ASCII) PGM. Throws InputError; issues name `label` as the file.
GrayImage parse_pgm(std::string_view bytes, const std::string& label);

/// A loaded ROS map: MapSpec with width/height/resolution/origin and the raster set (no obstacles),
/// plus warnings (unknown keys, map_server keys left to their defaults).
struct RosMap {
  MapSpec spec;
  std::vector<InputIssue> warnings;
  std::string image_path;  ///< the PGM file that was read, as resolved from the YAML's folder
};

/// Parses map_server YAML text; `base_dir` is the YAML's folder (the image path is relative to it) and
/// `label` names the YAML in messages (the image is named `label`'s folder + image). Throws InputError.
RosMap parse_ros_map(std::string_view yaml_text, const std::string& label, const std::string& base_dir);

/// Reads and parses a map_server YAML file and its image. Throws InputError (unreadable files included).
RosMap load_ros_map(const std::string& yaml_path, const std::string& label_for_messages);

}  // namespace quadsteer::io
