// Tracking options and results as JSON (docs/result-format.md, "tracking"; docs/tracking.md): the options a user
// gives (CLI flags, the module's options object) read with the JSON path of every problem, and a run written as
// {options, disturbances, metrics, samples, …}. Doubles are written as result_json writes them (shortest round trip).
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "quadsteer/tracking/tracker.hpp"

namespace quadsteer::io {

/// Reads tracking options from `json` (an object; every key optional, unknown keys refused):
///   {"seed": 1, "noise": "none"|"default"|"high", "rate": 100, "sample_period": 0.05, "steer_time_constant": 0.05,
///    "wheel_speed_factor": 2, "wheel_acceleration_factor": 2, "settle_time": 3, "goal_tolerance": 0.1,
///    "switch_radius": 0.5, "gains": {"along", "lateral", "heading", "cross", "yaw", "steer_margin", "steer_feedback",
///    "fade_speed", "fade_yaw_rate", "depart_tolerance", "slow_misalignment", "stop_misalignment"},
///    "push": null | {"time", "longitudinal", "lateral", "heading"}}
/// starting from `base` ("push" given as an object turns the push on, with 0 for what it leaves out; null turns it
/// off). The seed is a whole number from 0 to 2^53 (what a JavaScript number holds exactly). Throws InputError with
/// every problem, naming `file` and each problem's JSON path under `path_prefix` (e.g. "options" gives
/// "options.noise"), with the accepted ranges of common/limits.hpp ("must be from 10 to 1000, got 5").
tracking::TrackingOptions read_tracking_options(const nlohmann::json& json, const tracking::TrackingOptions& base = {},
                                                const std::string& file = "", const std::string& path_prefix = "");

/// The options as JSON, in read_tracking_options' form (reading it back gives the same options).
nlohmann::json tracking_options_to_json(const tracking::TrackingOptions& options);

/// A tracking run as JSON: {"options", "disturbances", "steer_offsets_deg", "steer_time_constants", "sample_period",
/// "metrics", "samples"}; metrics with every field of TrackingMetrics (per_mode keyed by mode name, only the modes
/// with steps); each sample {t, x, y, theta, mode, lateral_error, longitudinal_error, heading_error,
/// wheels_commanded[4], wheels_actual[4]} (angles in radians, mode by name). Zero is written as 0, never -0.
nlohmann::json tracking_result_to_json(const tracking::TrackingResult& result);

}  // namespace quadsteer::io
