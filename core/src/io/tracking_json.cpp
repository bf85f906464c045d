#include "quadsteer/io/tracking_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <optional>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/io/errors.hpp"
#include "quadsteer/io/json_input.hpp"

namespace quadsteer::io {

namespace {

using json_input::child;
using nlohmann::json;

/// The largest seed: every whole number up to 2^53 is a JSON number that JavaScript holds exactly.
constexpr std::uint64_t kMaxSeed = std::uint64_t{1} << 53;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

using tracking::ControllerGains;
using tracking::TrackingOptions;
using tracking::kGainOptions;
using tracking::kPushOptions;
using tracking::kRealOptions;
template <class Owner>
using RealKey = tracking::RealOption<Owner>;

constexpr tracking::NoiseLevel kNoiseLevels[] = {tracking::NoiseLevel::none, tracking::NoiseLevel::moderate,
                                                 tracking::NoiseLevel::high};

/// "\"none\", \"default\" or \"high\"".
std::string noise_choices() {
  std::string out;
  for (std::size_t i = 0; i < std::size(kNoiseLevels); ++i) {
    out += (i == 0 ? "" : i + 1 == std::size(kNoiseLevels) ? " or " : ", ") +
           json_input::quote(std::string(tracking::noise_name(kNoiseLevels[i])));
  }
  return out;
}

/// Collects every problem of one options object, each with its JSON path.
class OptionsReader {
 public:
  explicit OptionsReader(std::string file) : file_(std::move(file)) {}

  std::vector<InputIssue> errors;

  void error(const std::string& path, const std::string& message) { errors.push_back({file_, path, message}); }

  bool object(const json& v, const std::string& path) {
    if (v.is_object()) return true;
    error(path, "must be an object, got " + json_input::describe(v));
    return false;
  }

  /// Refuses every key of `obj` that is not in `known`, naming the one it was probably meant to be.
  void known_keys(const json& obj, const std::string& path, const std::vector<std::string>& known) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
      std::string hint = json_input::unknown_key_hint(it.key(), known);
      if (hint.empty()) {
        for (const std::string& k : known) hint += (hint.empty() ? " (expected one of " : ", ") + k;
        hint += ")";
      }
      error(child(path, it.key()), "unknown key" + hint);
    }
  }

  void real(const json& v, const std::string& path, const limits::Range& range, double& target) {
    if (!v.is_number()) {
      error(path, "must be a number, got " + json_input::describe(v));
      return;
    }
    const double d = v.get<double>();
    if (!std::isfinite(d)) {  // only from JSON built in memory (the module's options): JSON text cannot hold one
      error(path, std::string("must be a finite number, got ") + (std::isnan(d) ? "NaN" : d > 0 ? "Infinity" : "-Infinity"));
    } else if (!range.contains(d)) {
      error(path, "must be " + limits::range_text(range) + ", got " + num(d));
    } else {
      target = d;
    }
  }

  /// Every key of `table` that `obj` has, into `target`.
  template <class Owner, std::size_t N>
  void reals(const json& obj, const std::string& path, const RealKey<Owner> (&table)[N], Owner& target) {
    for (const RealKey<Owner>& k : table)
      if (const auto it = obj.find(k.key); it != obj.end()) real(*it, child(path, k.key), k.range, target.*k.member);
  }

  void seed(const json& v, const std::string& path, std::uint64_t& target) {
    const std::string bounds = "a whole number from 0 to " + std::to_string(kMaxSeed) + " (2^53)";
    if (v.is_number_integer()) {  // signed (from memory: json(7)) or unsigned (parsed: 7)
      const bool fits = v.is_number_unsigned() ? v.get<std::uint64_t>() <= kMaxSeed
                                               : v.get<std::int64_t>() >= 0 &&
                                                     static_cast<std::uint64_t>(v.get<std::int64_t>()) <= kMaxSeed;
      if (fits) {
        target = v.get<std::uint64_t>();
        return;
      }
    } else if (v.is_number_float()) {
      const double d = v.get<double>();  // 7.0 is 7
      if (std::isfinite(d) && d >= 0 && d <= static_cast<double>(kMaxSeed) && std::floor(d) == d) {
        target = static_cast<std::uint64_t>(d);
        return;
      }
    }
    error(path, "must be " + bounds + ", got " + json_input::describe(v));
  }

  void noise(const json& v, const std::string& path, tracking::NoiseLevel& target) {
    const auto level = v.is_string() ? tracking::noise_from_name(v.get<std::string>()) : std::nullopt;
    if (level) target = *level;
    else error(path, "must be " + noise_choices() + ", got " + json_input::describe(v));
  }

 private:
  std::string file_;
};

/// `first` and then the keys of `table`.
template <class Owner, std::size_t N>
std::vector<std::string> keys(std::vector<std::string> first, const RealKey<Owner> (&table)[N]) {
  for (const RealKey<Owner>& k : table) first.emplace_back(k.key);
  return first;
}

/// A number for the result: 0 for −0 (no "-0" in the output), null for what JSON cannot hold (never expected).
json number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v == 0.0 ? 0.0 : v;
}

json four(const std::array<double, 4>& values) {
  json out = json::array();
  for (const double v : values) out.push_back(number(v));
  return out;
}

json error_stats_json(const tracking::ErrorStats& s) {
  return {{"steps", s.steps},
          {"mean_lateral", number(s.mean_lateral)},
          {"max_lateral", number(s.max_lateral)},
          {"mean_longitudinal", number(s.mean_longitudinal)},
          {"max_longitudinal", number(s.max_longitudinal)},
          {"mean_heading", number(s.mean_heading)},
          {"max_heading", number(s.max_heading)}};
}

json metrics_json(const tracking::TrackingMetrics& m) {
  json per_mode = json::object();
  for (const Mode mode : kAllModes) {
    const tracking::ErrorStats& s = m.per_mode[static_cast<std::size_t>(mode)];
    if (s.steps > 0) per_mode[std::string(mode_name(mode))] = error_stats_json(s);
  }
  return {{"overall", error_stats_json(m.overall)},
          {"per_mode", per_mode},
          {"near_switches", error_stats_json(m.near_switches)},
          {"switches", m.switches},
          {"goal_position_error", number(m.goal_position_error)},
          {"goal_heading_error", number(m.goal_heading_error)},
          {"planned_time", number(m.planned_time)},
          {"completion_time", number(m.completion_time)},
          {"settled", m.settled},
          {"min_clearance", number(m.min_clearance)},
          {"min_clearance_time", number(m.min_clearance_time)},
          {"collision", m.collision},
          {"collision_time", number(m.collision_time)},
          {"success", m.success},
          {"time_ms", number(m.time_ms)}};
}

json disturbances_json(const tracking::Disturbances& d) {
  return {{"steer_offset", number(d.steer_offset)},
          {"slip_mean", number(d.slip_mean)},
          {"slip", number(d.slip)},
          {"position_noise", number(d.position_noise)},
          {"heading_noise", number(d.heading_noise)},
          {"lag_mismatch", number(d.lag_mismatch)},
          {"correlation_time", number(d.correlation_time)}};
}

json sample_json(const tracking::TrackingSample& x) {
  return {{"t", number(x.t)},
          {"x", number(x.pose.x)},
          {"y", number(x.pose.y)},
          {"theta", number(x.pose.theta)},
          {"mode", std::string(mode_name(x.mode))},
          {"lateral_error", number(x.error.lateral)},
          {"longitudinal_error", number(x.error.longitudinal)},
          {"heading_error", number(x.error.heading)},
          {"wheels_commanded", four(x.commanded)},
          {"wheels_actual", four(x.actual)}};
}

}  // namespace

tracking::TrackingOptions read_tracking_options(const nlohmann::json& j, const tracking::TrackingOptions& base,
                                                const std::string& file, const std::string& path_prefix) {
  OptionsReader r(file);
  tracking::TrackingOptions options = base;
  if (r.object(j, path_prefix)) {
    r.known_keys(j, path_prefix, keys({"seed", "noise", "gains", "push"}, kRealOptions));
    if (const auto it = j.find("seed"); it != j.end()) r.seed(*it, child(path_prefix, "seed"), options.seed);
    if (const auto it = j.find("noise"); it != j.end()) r.noise(*it, child(path_prefix, "noise"), options.noise);
    r.reals(j, path_prefix, kRealOptions, options);
    if (const auto it = j.find("gains"); it != j.end()) {
      const std::string path = child(path_prefix, "gains");
      if (r.object(*it, path)) {
        r.known_keys(*it, path, keys({}, kGainOptions));
        const std::size_t before = r.errors.size();
        r.reals(*it, path, kGainOptions, options.gains);
        const ControllerGains& g = options.gains;
        if (r.errors.size() == before && !(g.stop_misalignment > g.slow_misalignment))
          r.error(child(path, "stop_misalignment"), "must be above slow_misalignment (" + num(g.slow_misalignment) +
                                                        "), got " + num(g.stop_misalignment));
      }
    }
    if (const auto it = j.find("push"); it != j.end() && it->is_null()) {
      options.push = tracking::Push{};
    } else if (it != j.end()) {
      const std::string path = child(path_prefix, "push");
      if (r.object(*it, path)) {
        r.known_keys(*it, path, keys({}, kPushOptions));
        options.push = tracking::Push{};  // the object gives the whole push: what it leaves out is 0
        options.push.enabled = true;
        r.reals(*it, path, kPushOptions, options.push);
      }
    }
  }
  if (!r.errors.empty()) throw InputError(std::move(r.errors));
  return options;
}

nlohmann::json tracking_options_to_json(const tracking::TrackingOptions& options) {
  json j = {{"seed", options.seed}, {"noise", std::string(tracking::noise_name(options.noise))}};
  for (const RealKey<TrackingOptions>& o : kRealOptions) j[o.key] = options.*o.member;
  json gains = json::object();
  for (const RealKey<ControllerGains>& g : kGainOptions) gains[g.key] = options.gains.*g.member;
  j["gains"] = gains;
  json push = nullptr;
  if (options.push.enabled) {
    push = json::object();
    for (const RealKey<tracking::Push>& k : kPushOptions) push[k.key] = options.push.*k.member;
  }
  j["push"] = push;
  return j;
}

nlohmann::json tracking_result_to_json(const tracking::TrackingResult& result) {
  std::array<double, 4> offsets_deg{};
  for (std::size_t i = 0; i < 4; ++i) offsets_deg[i] = rad_to_deg(result.steer_offsets[i]);
  json samples = json::array();
  for (const tracking::TrackingSample& x : result.samples) samples.push_back(sample_json(x));
  return {{"options", tracking_options_to_json(result.options)},
          {"disturbances", disturbances_json(result.disturbances)},
          {"steer_offsets_deg", four(offsets_deg)},
          {"steer_time_constants", four(result.steer_time_constants)},
          {"sample_period", number(result.sample_period)},
          {"metrics", metrics_json(result.metrics)},
          {"samples", samples}};
}

}  // namespace quadsteer::io
