#include "quadsteer/io/scenario_json.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <initializer_list>
#include <utility>

#include <nlohmann/json.hpp>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/io/input_file.hpp"
#include "quadsteer/io/json_input.hpp"
#include "quadsteer/io/ros_map.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/search/primitives.hpp"

namespace quadsteer::io {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxIssues = 200;  // per list; a runaway document should not bury the first problems

// ---------------------------------------------------------------------------------------------------
// Paths and text

using json_input::child;
using json_input::item;

std::string json_text(const json& v) { return json_input::text(v); }

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string quote_text(const std::string& s) { return json_input::quote(s); }

std::string mode_list(const std::vector<Mode>& modes) {
  std::string out;
  for (const Mode m : modes) out += (out.empty() ? "" : ", ") + std::string(mode_name(m));
  return out;
}

std::string all_mode_names() {
  std::string out;
  for (const Mode m : kAllModes) out += (out.empty() ? "" : ", ") + std::string(mode_name(m));
  return out;
}

// ---------------------------------------------------------------------------------------------------
// Syntax pass: a SAX scan that reports malformed JSON with its line and column, finds duplicate keys, and
// locates numbers too large for a double (nlohmann stops at those without saying where they are).

struct SyntaxScan {
  std::optional<std::pair<std::size_t, std::string>> syntax_error;  // byte position, message
  struct Overflow {
    std::string path, token;
    std::size_t start = 0;
  };
  std::optional<Overflow> overflow;
  std::vector<std::string> duplicate_keys;  // paths
};

class ScanSax {
 public:
  explicit ScanSax(SyntaxScan& out) : out_(out) {}

  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(json::number_integer_t) { return value(); }
  bool number_unsigned(json::number_unsigned_t) { return value(); }
  bool number_float(json::number_float_t, const json::string_t&) { return value(); }
  bool string(json::string_t&) { return value(); }
  bool binary(json::binary_t&) { return value(); }
  bool start_object(std::size_t) {
    value();
    frames_.push_back({false, 0, {}, {}});
    return true;
  }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second && out_.duplicate_keys.size() < kMaxIssues) out_.duplicate_keys.push_back(path());
    return true;
  }
  bool end_object() {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    value();
    frames_.push_back({true, 0, {}, {}});
    return true;
  }
  bool end_array() {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token, const json::exception& ex) {
    if (ex.id == 406) {  // number overflow: position is just past the token
      out_.overflow = SyntaxScan::Overflow{path(), token, position >= token.size() ? position - token.size() : 0};
    } else {
      out_.syntax_error = std::make_pair(position, std::string(ex.what()));
    }
    return false;
  }

 private:
  struct Frame {
    bool array;
    std::size_t next_index;
    std::string key;
    std::set<std::string> keys;
  };

  // Path of the value about to be read (built only when needed: documents may nest deeply).
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      // The innermost array is about to read element next_index; outer ones are inside element next_index − 1.
      p = f.array ? item(p, i + 1 == frames_.size() ? f.next_index : f.next_index - 1) : child(p, f.key);
    }
    return p;
  }

  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().next_index;
    return true;
  }

  SyntaxScan& out_;
  std::vector<Frame> frames_;
};

/// Line and column (1-based) of the character before byte position `position` (nlohmann's convention:
/// the position counts the characters read, the last of which is the offending one).
std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t position) {
  const std::size_t offset = std::min(position > 0 ? position - 1 : 0, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, offset - line_start + 1};
}

/// `s` with every byte that is not part of a valid UTF-8 sequence (or is a control character) written as \xHH:
/// nlohmann quotes the offending input, which may be any byte.
std::string printable(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool ok = n > 0 && i + n <= s.size() && (n > 1 || c >= 0x20 || c == '\t') && c != 0x7F;
    for (std::size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(s[i + k]) >> 6) == 0x2;
    if (ok) {
      out.append(s, i, n);
      i += n;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
      ++i;
    }
  }
  return out;
}

std::string syntax_message(std::string_view text, std::size_t position, const std::string& what) {
  // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 6: syntax error while ..."
  std::string detail = what;
  const std::size_t col = what.find(", column ");
  if (col != std::string::npos) {
    const std::size_t colon = what.find(": ", col);
    if (colon != std::string::npos) detail = what.substr(colon + 2);
  }
  const auto [line, column] = line_column(text, position);
  return "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + printable(detail);
}

// ---------------------------------------------------------------------------------------------------
// The semantic reader

struct Range {
  double lo = -kInf;
  bool lo_open = false;
  double hi = kInf;
  bool hi_open = false;

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    std::string lower = lo == -kInf ? "" : std::string(lo_open ? "> " : "≥ ") + num(lo);
    std::string upper = hi == kInf ? "" : std::string(hi_open ? "< " : "≤ ") + num(hi);
    if (lower.empty()) return upper;
    if (upper.empty()) return lower;
    return lower + " and " + upper;
  }
};

constexpr Range kAny{};

/// One of the core's accepted ranges (common/limits.hpp).
constexpr Range accepted(const limits::Range& r) { return Range{r.lo, false, r.hi, false}; }
/// |v| ≤ bound.
constexpr Range within(double bound) { return Range{-bound, false, bound, false}; }
constexpr Range kCoordinate = within(limits::kMaxCoordinate);            // a position [m]
constexpr Range kExtent{0.0, true, 2.0 * limits::kMaxCoordinate, false};  // a size [m]
constexpr Range kHeading = within(limits::kMaxHeading);                  // theta [rad]
constexpr Range kMapExtent{limits::kMapResolution.lo, false, 2.0 * limits::kMaxCoordinate, false};  // ≥ one finest cell

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  void error(const std::string& path, const std::string& message) { add(errors, path, message); }
  void warn(const std::string& path, const std::string& message) { add(warnings, path, message); }

  const std::string& file() const { return file_; }

  std::map<std::string, std::string> overflowed;  // path → the number's text, for values read as null

  /// "an object", "the string \"x\"", "a number too large for a double (1e999)", ...
  std::string describe(const json& v, const std::string& path) const {
    if (v.is_null()) {
      const auto it = overflowed.find(path);
      if (it != overflowed.end()) return "a number too large for a double (" + it->second + ")";
      return "null";
    }
    return json_input::describe(v);
  }

  bool object(const json& v, const std::string& path) {
    if (v.is_object()) return true;
    error(path, "must be an object, got " + describe(v, path));
    return false;
  }

  /// The member `key` of object `obj`, or nullptr (reporting "missing" when required).
  const json* member(const json& obj, const std::string& obj_path, const std::string& key, bool required) {
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (required) error(child(obj_path, key), "missing (required)");
      return nullptr;
    }
    return &*it;
  }

  std::optional<double> number(const json& v, const std::string& path, Range range = kAny) {
    if (v.is_null() && overflowed.count(path)) {
      error(path, "must be a finite number, got " + describe(v, path));
      return std::nullopt;
    }
    if (!v.is_number()) {
      error(path, "must be a number, got " + describe(v, path));
      return std::nullopt;
    }
    const double d = v.get<double>();
    if (!std::isfinite(d)) {  // only from JSON built in memory (overrides, requests): JSON text cannot hold one
      const char* const what = std::isnan(d) ? "NaN" : d > 0 ? "Infinity" : "-Infinity";  // as JS writes them
      error(path, std::string("must be a finite number, got ") + what);
      return std::nullopt;
    }
    if (!range.contains(d)) {
      error(path, "must be " + range.text() + ", got " + num(d));
      return std::nullopt;
    }
    return d;
  }

  std::optional<long long> integer(const json& v, const std::string& path, long long lo, long long hi) {
    // Limits at INT_MAX are the int fields' range, not a tuning bound: say "≥ lo" and name the top only if hit.
    const bool open_top = hi >= INT_MAX;
    const std::string bounds =
        "an integer " + (open_top ? "≥ " + std::to_string(lo) : "from " + std::to_string(lo) + " to " + std::to_string(hi));
    std::optional<long long> out;
    if (v.is_number_unsigned() && v.get<json::number_unsigned_t>() > static_cast<json::number_unsigned_t>(LLONG_MAX)) {
      error(path, "must be " + bounds + " and at most " + std::to_string(hi) + ", got " + json_text(v));
      return std::nullopt;
    }
    if (v.is_number_integer()) {  // signed or unsigned
      out = v.get<long long>();
    } else if (v.is_number_float() && std::isfinite(v.get<double>()) && std::floor(v.get<double>()) == v.get<double>() &&
               std::abs(v.get<double>()) < 9e15) {
      out = static_cast<long long>(v.get<double>());  // 72.0 is accepted as 72
    } else if (v.is_number() || (v.is_null() && overflowed.count(path))) {
      error(path, "must be " + bounds + ", got " + describe(v, path));
      return std::nullopt;
    } else {
      error(path, "must be an integer, got " + describe(v, path));
      return std::nullopt;
    }
    if (*out < lo || *out > hi) {
      error(path, "must be " + bounds + (open_top && *out > hi ? " and at most " + std::to_string(hi) : "") +
                      ", got " + std::to_string(*out));
      return std::nullopt;
    }
    return out;
  }

  std::optional<std::string> string(const json& v, const std::string& path) {
    if (!v.is_string()) {
      error(path, "must be a string, got " + describe(v, path));
      return std::nullopt;
    }
    return v.get<std::string>();
  }

  std::optional<Mode> mode(const json& v, const std::string& path) {
    const auto s = string(v, path);
    if (!s) return std::nullopt;
    const auto m = mode_from_name(*s);
    if (!m) error(path, "unknown mode " + quote_text(*s) + " (expected one of " + all_mode_names() + ")");
    return m;
  }

  /// Refuses every key of `obj` not in `known`, suggesting the closest known key: a misspelt key left as a warning
  /// let its value silently fall back to the default (goal.thetta made the goal "any heading").
  void unknown_keys(const json& obj, const std::string& path, const std::vector<std::string>& known) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const std::string& k = it.key();
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      const std::string hint = json_input::unknown_key_hint(k, known);
      error(child(path, k), "unknown key" + hint);
    }
  }

  std::vector<InputIssue> errors;
  std::vector<InputIssue> warnings;

 private:
  void add(std::vector<InputIssue>& list, const std::string& path, const std::string& message) {
    if (list.size() < kMaxIssues) {
      list.push_back({file_, path, message});
    } else if (list.size() == kMaxIssues) {
      list.push_back({file_, "", "too many problems; only the first " + std::to_string(kMaxIssues) + " are listed"});
    }
  }

  std::string file_;
};

// ---------------------------------------------------------------------------------------------------
// Robot and planner keys: one table each, used to read, to write, and to list the known keys.

struct RobotReal {
  const char* key;
  double RobotParams::*member;
  Range range;
  bool degrees;  // given in degrees in JSON, stored in radians
};

const RobotReal kRobotReals[] = {
    {"length", &RobotParams::length, accepted(limits::kBodySize), false},
    {"width", &RobotParams::width, accepted(limits::kBodySize), false},
    {"wheelbase", &RobotParams::wheelbase, accepted(limits::kAxleSpacing), false},
    {"track", &RobotParams::track, accepted(limits::kAxleSpacing), false},
    {"max_steer_deg", &RobotParams::max_steer, accepted(limits::kMaxSteerDeg), true},
    {"max_steer_rate_deg", &RobotParams::max_steer_rate, accepted(limits::kMaxSteerRateDeg), true},
    {"v_ref", &RobotParams::v_ref, accepted(limits::kSpeed), false},
    {"dt", &RobotParams::dt, accepted(limits::kSamplingTime), false},
    {"t_switch", &RobotParams::t_switch, accepted(limits::kSwitchTime), false},
    {"a_max", &RobotParams::a_max, accepted(limits::kAcceleration), false},
};

struct PlannerReal {
  const char* key;
  double& (*ref)(PlannerConfig&);
  Range range;
  bool degrees;
};

const PlannerReal kPlannerReals[] = {
    {"reverse_penalty", [](PlannerConfig& c) -> double& { return c.weights.reverse; }, accepted(limits::kPenalty), false},
    {"steer_penalty", [](PlannerConfig& c) -> double& { return c.weights.steer; }, accepted(limits::kPenalty), false},
    {"steer_change_penalty", [](PlannerConfig& c) -> double& { return c.weights.steer_change; }, accepted(limits::kPenalty), false},
    {"direction_change_penalty", [](PlannerConfig& c) -> double& { return c.weights.direction_change; },
     accepted(limits::kPenalty), false},
    {"heuristic_weight", [](PlannerConfig& c) -> double& { return c.heuristic_weight; }, accepted(limits::kHeuristicWeight), false},
    {"heuristic_weight_max", [](PlannerConfig& c) -> double& { return c.heuristic_weight_max; }, accepted(limits::kHeuristicWeight), false},
    {"xy_resolution", [](PlannerConfig& c) -> double& { return c.xy_resolution; }, accepted(limits::kXyResolution), false},
    {"spin_step_deg", [](PlannerConfig& c) -> double& { return c.spin_step; }, accepted(limits::kSpinStepDeg), true},
    {"analytic_expansion_distance", [](PlannerConfig& c) -> double& { return c.analytic_expansion_distance; },
     accepted(limits::kAnalyticDistance), false},
    {"analytic_expansion_ratio", [](PlannerConfig& c) -> double& { return c.analytic_expansion_ratio; }, accepted(limits::kAnalyticRatio),
     false},
    {"time_limit_ms", [](PlannerConfig& c) -> double& { return c.time_limit_ms; }, accepted(limits::kTimeLimitMs), false},
    {"improvement_ratio", [](PlannerConfig& c) -> double& { return c.improvement_ratio; }, accepted(limits::kImprovementRatio), false},
    {"max_gap", [](PlannerConfig& c) -> double& { return c.max_gap; }, accepted(limits::kMaxGap), false},
    {"refine_reach", [](PlannerConfig& c) -> double& { return c.refine_reach; }, accepted(limits::kRefineReach), false},
    {"clearance", [](PlannerConfig& c) -> double& { return c.clearance; }, accepted(limits::kClearance), false},
};

struct PlannerInt {
  const char* key;
  int& (*ref)(PlannerConfig&);
  long long lo, hi;
};

const PlannerInt kPlannerInts[] = {
    {"theta_bins", [](PlannerConfig& c) -> int& { return c.theta_bins; }, limits::kThetaBins.lo, limits::kThetaBins.hi},
    {"steer_samples", [](PlannerConfig& c) -> int& { return c.steer_samples; }, limits::kSteerSamples.lo,
     limits::kSteerSamples.hi},
    {"parallel_directions", [](PlannerConfig& c) -> int& { return c.parallel_directions; },
     limits::kParallelDirections.lo, limits::kParallelDirections.hi},
    {"connection_curves", [](PlannerConfig& c) -> int& { return c.connection_curves; }, 1, 4},
    {"improvement_min_expansions", [](PlannerConfig& c) -> int& { return c.improvement_min_expansions; }, 0, INT_MAX},
    {"max_expansions", [](PlannerConfig& c) -> int& { return c.max_expansions; }, 1, limits::kMaxExpansions},
    {"trace_limit", [](PlannerConfig& c) -> int& { return c.trace_limit; }, 0, INT_MAX},
};

const std::vector<std::string>& robot_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const RobotReal& f : kRobotReals) k.emplace_back(f.key);
    return k;
  }();
  return keys;
}

const std::vector<std::string>& planner_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k{"objective", "modes", "mode_selection", "heuristic", "single_mode_search", "refine"};
    for (const PlannerReal& f : kPlannerReals) k.emplace_back(f.key);
    for (const PlannerInt& f : kPlannerInts) k.emplace_back(f.key);
    return k;
  }();
  return keys;
}

/// Degrees for a stored radian value: the shortest decimal that converts back to exactly `rad`
/// (so 30° is written as 30, not 29.999999999999996), else the nearest.
double degrees_for_json(double rad) {
  for (int digits = 1; digits <= 17; ++digits) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, rad_to_deg(rad));
    const double deg = std::strtod(buf, nullptr);
    if (deg_to_rad(deg) == rad) return deg;
  }
  return rad_to_deg(rad);
}

void read_robot(Reader& r, const json& j, const std::string& path, RobotParams& robot) {
  if (!r.object(j, path)) return;
  r.unknown_keys(j, path, robot_keys());
  const std::size_t errors_before = r.errors.size();
  for (const RobotReal& f : kRobotReals) {
    const json* v = r.member(j, path, f.key, false);
    if (!v) continue;
    if (const auto d = r.number(*v, child(path, f.key), f.range)) robot.*f.member = f.degrees ? deg_to_rad(*d) : *d;
  }
  if (r.errors.size() != errors_before) return;
  // Wheels outside the body are physically possible, but the collision footprint is the body only.
  if (robot.wheelbase > robot.length) {
    r.warn(child(path, "wheelbase"), num(robot.wheelbase) + " m exceeds the body length " + num(robot.length) +
                                         " m: the wheels lie outside the collision footprint");
  }
  if (robot.track > robot.width) {
    r.warn(child(path, "track"), num(robot.track) + " m exceeds the body width " + num(robot.width) +
                                     " m: the wheels lie outside the collision footprint");
  }
}

/// The trajectory back-end's options (docs/scenario-format.md, "trajectory").
void read_trajectory(Reader& r, const json& j, const std::string& path, trajectory::TrajectoryOptions& options) {
  if (!r.object(j, path)) return;
  r.unknown_keys(j, path, {"enabled", "smooth", "v_max", "sample_period", "smoothing_length", "knot_spacing", "free_clearance"});
  for (const auto& [key, flag] : {std::pair<const char*, bool*>{"enabled", &options.enabled}, {"smooth", &options.smooth}}) {
    const json* v = r.member(j, path, key, false);
    if (!v) continue;
    const std::string p = child(path, key);
    if (v->is_boolean()) *flag = v->get<bool>();
    else r.error(p, "must be true or false, got " + r.describe(*v, p));
  }
  if (const json* v = r.member(j, path, "v_max", false)) {
    // null: the robot's v_ref, as when absent.
    if (!v->is_null()) {
      if (const auto d = r.number(*v, child(path, "v_max"), accepted(limits::kSpeed))) options.v_max = *d;
    }
  }
  struct Real {
    const char* key;
    double* value;
    Range range;
  };
  for (const Real& f : {Real{"sample_period", &options.sample_period, accepted(limits::kSamplePeriod)},
                        Real{"smoothing_length", &options.smoothing.smoothing_length, accepted(limits::kSmoothingLength)},
                        Real{"knot_spacing", &options.smoothing.knot_spacing, accepted(limits::kKnotSpacing)},
                        Real{"free_clearance", &options.smoothing.free_clearance, accepted(limits::kFreeClearance)}}) {
    const json* v = r.member(j, path, f.key, false);
    if (!v) continue;
    if (const auto d = r.number(*v, child(path, f.key), f.range)) *f.value = *d;
  }
}

/// Which planner values are trustworthy for the cross-section checks.
struct PlannerRead {
  bool modes_ok = false;
  bool xy_resolution_ok = false;
};

/// Keys that older files carry and that no longer mean anything, with what replaced them.
const std::map<std::string, std::string>& retired_planner_keys() {
  static const std::map<std::string, std::string> keys{
      {"parallel_heading_tolerance_deg",
       "no longer used (ignored): paths end at the goal heading exactly; to accept a heading range, give "
       "goal.tolerance.theta_deg"}};
  return keys;
}

/// A key whose value is one of a few strings, e.g. "objective": "cost" | "time". Absent: `target` keeps its default;
/// another string is an error listing the choices ("must be \"a\", \"b\" or \"c\", got …").
template <class Choice>
void read_choice(Reader& r, const json& j, const std::string& path, const char* key,
                 std::initializer_list<std::pair<const char*, Choice>> choices, Choice& target) {
  const json* v = r.member(j, path, key, false);
  if (!v) return;
  const std::string p = child(path, key);
  const auto s = r.string(*v, p);
  if (!s) return;
  std::string listed;
  std::size_t i = 0;
  for (const auto& [name, value] : choices) {
    if (*s == name) {
      target = value;
      return;
    }
    listed += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + quote_text(name);
    ++i;
  }
  r.error(p, "must be " + listed + ", got " + quote_text(*s));
}

PlannerRead read_planner(Reader& r, const json& j, const std::string& path, PlannerConfig& cfg) {
  PlannerRead result;
  if (!r.object(j, path)) return result;
  std::vector<std::string> known = planner_keys();
  for (const auto& [key, why] : retired_planner_keys()) {
    if (j.contains(key)) r.warn(child(path, key), why);
    known.push_back(key);
  }
  r.unknown_keys(j, path, known);

  std::size_t errors_before = r.errors.size();
  if (const json* v = r.member(j, path, "modes", false)) {
    const std::string mpath = child(path, "modes");
    if (!v->is_array()) {
      r.error(mpath, "must be an array of mode names, got " + r.describe(*v, mpath));
    } else if (v->empty()) {
      r.error(mpath, "must list at least one mode");
    } else {
      std::vector<Mode> modes;
      bool ok = true;
      for (std::size_t i = 0; i < v->size(); ++i) {
        const std::string ipath = item(mpath, i);
        const auto m = r.mode((*v)[i], ipath);
        if (!m) {
          ok = false;
        } else if (std::find(modes.begin(), modes.end(), *m) != modes.end()) {
          r.error(ipath, quote_text(std::string(mode_name(*m))) + " is listed more than once");
          ok = false;
        } else {
          modes.push_back(*m);
        }
      }
      if (ok) cfg.modes = modes;
    }
  }
  result.modes_ok = r.errors.size() == errors_before;

  read_choice(r, j, path, "objective", {{"cost", Objective::cost}, {"time", Objective::time}}, cfg.objective);
  read_choice(r, j, path, "mode_selection", {{"all", ModeSelection::all}, {"heuristic", ModeSelection::heuristic}},
              cfg.mode_selection);
  read_choice(r, j, path, "heuristic",
              {{"paper", HeuristicKind::paper}, {"cost", HeuristicKind::cost}, {"admissible", HeuristicKind::admissible}},
              cfg.heuristic);

  if (const json* v = r.member(j, path, "single_mode_search", false)) {
    const std::string p = child(path, "single_mode_search");
    if (v->is_boolean()) cfg.single_mode_search = v->get<bool>();
    else r.error(p, "must be true or false, got " + r.describe(*v, p));
  }
  if (const json* v = r.member(j, path, "refine", false)) {
    const std::string p = child(path, "refine");
    if (v->is_boolean()) cfg.refine = v->get<bool>();
    else r.error(p, "must be true or false, got " + r.describe(*v, p));
  }

  for (const PlannerReal& f : kPlannerReals) {
    const json* v = r.member(j, path, f.key, false);
    if (!v) continue;
    errors_before = r.errors.size();
    if (const auto d = r.number(*v, child(path, f.key), f.range)) f.ref(cfg) = f.degrees ? deg_to_rad(*d) : *d;
    if (std::string(f.key) == "xy_resolution") result.xy_resolution_ok = r.errors.size() == errors_before;
  }
  if (!j.contains("xy_resolution")) result.xy_resolution_ok = true;
  for (const PlannerInt& f : kPlannerInts) {
    const json* v = r.member(j, path, f.key, false);
    if (!v) continue;
    if (const auto n = r.integer(*v, child(path, f.key), f.lo, f.hi)) {
      f.ref(cfg) = static_cast<int>(*n);
      if (std::string(f.key) == "steer_samples" && *n % 2 == 0) {
        r.warn(child(path, f.key), "an even count leaves out driving straight (steer angle 0)");
      }
    }
  }
  return result;
}

// --- map --------------------------------------------------------------------------------------------

struct Box {
  double x0, y0, x1, y1;
};

Box bounds(const Obstacle& o) {
  if (const auto* rect = std::get_if<RectObstacle>(&o)) return {rect->x, rect->y, rect->x + rect->w, rect->y + rect->h};
  if (const auto* c = std::get_if<CircleObstacle>(&o)) return {c->x - c->r, c->y - c->r, c->x + c->r, c->y + c->r};
  const auto& pts = std::get<PolygonObstacle>(o).points;
  Box b{kInf, kInf, -kInf, -kInf};
  for (const Vec2& p : pts) b = {std::min(b.x0, p.x()), std::min(b.y0, p.y()), std::max(b.x1, p.x()), std::max(b.y1, p.y())};
  return b;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(a, c, d)) || (d2 == 0 && on_segment(b, c, d)) || (d3 == 0 && on_segment(c, a, b)) ||
         (d4 == 0 && on_segment(d, a, b));
}

void check_polygon_shape(Reader& r, const std::vector<Vec2>& pts, const std::string& path) {
  const std::size_t n = pts.size();
  if (n <= 1000) {  // a quadratic check; larger polygons come from tools that make simple ones
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = i + 2; k < n; ++k) {
        if (i == 0 && k == n - 1) continue;  // adjacent through the closing edge
        if (segments_touch(pts[i], pts[(i + 1) % n], pts[k], pts[(k + 1) % n])) {
          r.warn(path, "edges " + std::to_string(i) + " and " + std::to_string(k) +
                           " touch or cross: obstacles should be simple polygons");
          return;
        }
      }
    }
  }
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) area2 += cross(Vec2(0, 0), pts[i], pts[(i + 1) % n]);
  if (area2 == 0.0) r.warn(path, "has zero area (all points on a line)");
}

std::optional<Obstacle> read_obstacle(Reader& r, const json& o, const std::string& path) {
  if (!r.object(o, path)) return std::nullopt;
  const json* type_v = r.member(o, path, "type", false);
  if (!type_v) {
    r.error(child(path, "type"), "missing (required: \"rect\", \"circle\" or \"polygon\")");
    return std::nullopt;
  }
  const auto type = r.string(*type_v, child(path, "type"));
  if (!type) return std::nullopt;
  const std::size_t errors_before = r.errors.size();
  auto coord = [&](const char* key, Range range) -> double {
    const json* v = r.member(o, path, key, true);
    if (!v) return 0.0;
    return r.number(*v, child(path, key), range).value_or(0.0);
  };
  std::optional<Obstacle> out;
  if (*type == "rect") {
    r.unknown_keys(o, path, {"type", "x", "y", "w", "h"});
    RectObstacle rect;
    rect.x = coord("x", kCoordinate);
    rect.y = coord("y", kCoordinate);
    rect.w = coord("w", kExtent);
    rect.h = coord("h", kExtent);
    out = rect;
  } else if (*type == "circle") {
    r.unknown_keys(o, path, {"type", "x", "y", "r"});
    CircleObstacle c;
    c.x = coord("x", kCoordinate);
    c.y = coord("y", kCoordinate);
    c.r = coord("r", kExtent);
    out = c;
  } else if (*type == "polygon") {
    r.unknown_keys(o, path, {"type", "points"});
    PolygonObstacle poly;
    const std::string ppath = child(path, "points");
    if (const json* pts = r.member(o, path, "points", true)) {
      if (!pts->is_array()) {
        r.error(ppath, "must be an array of [x, y] points, got " + r.describe(*pts, ppath));
      } else {
        if (pts->size() < 3) r.error(ppath, "a polygon needs at least 3 points, got " + std::to_string(pts->size()));
        for (std::size_t i = 0; i < pts->size(); ++i) {
          const json& p = (*pts)[i];
          const std::string ip = item(ppath, i);
          if (!p.is_array() || p.size() != 2) {
            r.error(ip, "must be a point [x, y], got " + (p.is_array() ? "an array of " + std::to_string(p.size()) +
                                                                              " values"
                                                                        : r.describe(p, ip)));
            continue;
          }
          const auto x = r.number(p[0], item(ip, 0), kCoordinate);
          const auto y = r.number(p[1], item(ip, 1), kCoordinate);
          if (x && y) poly.points.emplace_back(*x, *y);
        }
      }
    }
    if (r.errors.size() == errors_before) check_polygon_shape(r, poly.points, ppath);
    out = poly;
  } else {
    r.error(child(path, "type"), "unknown obstacle type " + quote_text(*type) + " (expected \"rect\", \"circle\" or \"polygon\")");
    return std::nullopt;
  }
  if (r.errors.size() != errors_before) return std::nullopt;
  return out;
}

/// Cell count along one axis, as the grid will have it (a partial cell at the edge counts).
double cells_along(double extent, double resolution) { return std::ceil(extent / resolution - 1e-9); }

void read_raster(Reader& r, const json& j, const std::string& path, MapSpec& map) {
  if (!r.object(j, path)) return;
  r.unknown_keys(j, path, {"cols", "rows", "runs"});
  // cols and rows must match the grid that width, height and resolution describe; 0 marks a problem.
  auto size = [&](const char* key, double expected, const char* expected_text) -> long long {
    const json* v = r.member(j, path, key, true);
    if (!v) return 0;
    const auto n = r.integer(*v, child(path, key), 1, kMaxMapCells);
    if (!n) return 0;
    if (static_cast<double>(*n) != expected) {
      r.error(child(path, key), std::string("must equal ") + expected_text + " = " + num(expected) + ", got " +
                                    std::to_string(*n));
      return 0;
    }
    return *n;
  };
  const long long cols = size("cols", cells_along(map.width, map.resolution), "width / resolution");
  const long long rows = size("rows", cells_along(map.height, map.resolution), "height / resolution");
  const json* runs = r.member(j, path, "runs", true);
  if (!runs) return;
  const std::string rpath = child(path, "runs");
  if (!runs->is_array()) {
    r.error(rpath, "must be an array of run lengths, got " + r.describe(*runs, rpath));
    return;
  }
  if (cols == 0 || rows == 0) return;
  const long long total = cols * rows;
  std::vector<std::uint8_t> cells;
  cells.reserve(static_cast<std::size_t>(total));
  std::uint8_t value = 0;
  for (std::size_t i = 0; i < runs->size(); ++i) {
    const auto n = r.integer((*runs)[i], item(rpath, i), 0, total);
    if (!n) return;
    if (static_cast<long long>(cells.size()) + *n > total) {
      r.error(rpath, "the runs cover more than cols × rows = " + std::to_string(total) + " cells");
      return;
    }
    cells.insert(cells.end(), static_cast<std::size_t>(*n), value);
    value = static_cast<std::uint8_t>(1 - value);
  }
  if (static_cast<long long>(cells.size()) != total) {
    r.error(rpath, "the runs cover " + std::to_string(cells.size()) + " cells; cols × rows = " + std::to_string(total));
    return;
  }
  map.raster_cols = static_cast<int>(cols);
  map.raster_rows = static_cast<int>(rows);
  map.raster = std::move(cells);
}

struct MapRead {
  bool extent_ok = false;  // width, height, origin known (for the start/goal checks)
};

MapRead read_map_image(Reader& r, const json& m, const std::string& path, const std::string& base_dir,
                       MapSpec& map) {
  MapRead result;
  for (const char* key : {"width", "height", "resolution", "origin", "raster"}) {
    if (m.contains(key)) r.error(child(path, key), "given by the map image; remove it");
  }
  r.unknown_keys(m, path, {"image", "obstacles", "width", "height", "resolution", "origin", "raster"});
  const std::string ipath = child(path, "image");
  const auto image = r.string(m["image"], ipath);
  if (!image) return result;
  if (image->empty()) {
    r.error(ipath, "must not be empty");
    return result;
  }
  const fs::path rel(*image);
  const std::string resolved = rel.is_absolute() ? *image : (fs::path(base_dir) / rel).string();
  const std::string label =
      rel.is_absolute() ? *image : (fs::path(r.file()).parent_path() / rel).lexically_normal().string();
  std::string why;
  const auto text = read_input_file(resolved, kMaxYamlBytes, why);
  if (!text) {
    r.error(ipath, "cannot read " + quote_text(label) + ": " + why);
    return result;
  }
  if (text->size() >= 2 && (*text)[0] == 'P' && ((*text)[1] == '5' || (*text)[1] == '2')) {
    r.error(ipath, quote_text(label) + " is a PGM image; give the map_server YAML file that describes it");
    return result;
  }
  try {
    RosMap ros = parse_ros_map(*text, label, fs::path(resolved).parent_path().string());
    for (InputIssue& w : ros.warnings) r.warnings.push_back(std::move(w));
    std::vector<Obstacle> keep = std::move(map.obstacles);
    map = std::move(ros.spec);
    map.obstacles = std::move(keep);
    result.extent_ok = true;
  } catch (const InputError& e) {
    for (const InputIssue& issue : e.issues()) r.errors.push_back(issue);
  }
  return result;
}

MapRead read_map_inline(Reader& r, const json& m, const std::string& path, MapSpec& map) {
  MapRead result;
  r.unknown_keys(m, path, {"width", "height", "resolution", "origin", "obstacles", "raster"});
  std::optional<double> width, height, resolution = map.resolution;
  if (const json* v = r.member(m, path, "width", true)) width = r.number(*v, child(path, "width"), kMapExtent);
  if (const json* v = r.member(m, path, "height", true)) height = r.number(*v, child(path, "height"), kMapExtent);
  if (const json* v = r.member(m, path, "resolution", false)) {
    resolution = r.number(*v, child(path, "resolution"), accepted(limits::kMapResolution));
  }
  bool origin_ok = true;
  if (const json* v = r.member(m, path, "origin", false)) {
    const std::string opath = child(path, "origin");
    if (!v->is_array() || v->size() != 2) {
      r.error(opath, "must be [x, y], got " + (v->is_array() ? "an array of " + std::to_string(v->size()) + " values"
                                                              : r.describe(*v, opath)));
      origin_ok = false;
    } else {
      const auto x = r.number((*v)[0], item(opath, 0), kCoordinate);
      const auto y = r.number((*v)[1], item(opath, 1), kCoordinate);
      if (x && y) {
        map.origin = Vec2(*x, *y);
      } else {
        origin_ok = false;
      }
    }
  }
  if (!width || !height) return result;
  map.width = *width;
  map.height = *height;
  result.extent_ok = origin_ok;  // enough to check start and goal, even when the resolution is bad
  if (!resolution) return result;
  map.resolution = *resolution;
  const double cols = cells_along(*width, *resolution), rows = cells_along(*height, *resolution);
  if (cols > kMaxMapCells || rows > kMaxMapCells) {
    r.error(path, "the map is " + num(cols) + " × " + num(rows) + " cells (width/resolution × height/resolution); at most " +
                      std::to_string(kMaxMapCells) + " × " + std::to_string(kMaxMapCells) +
                      " are supported: use a coarser resolution");
    return result;
  }
  if (const json* v = r.member(m, path, "raster", false)) read_raster(r, *v, child(path, "raster"), map);
  return result;
}

MapRead read_map(Reader& r, const json& m, const std::string& path, const std::string& base_dir, MapSpec& map) {
  if (!r.object(m, path)) return {};
  const MapRead result = m.contains("image") ? read_map_image(r, m, path, base_dir, map) : read_map_inline(r, m, path, map);
  if (const json* v = r.member(m, path, "obstacles", false)) {
    const std::string opath = child(path, "obstacles");
    if (!v->is_array()) {
      r.error(opath, "must be an array of obstacles, got " + r.describe(*v, opath));
    } else {
      for (std::size_t i = 0; i < v->size(); ++i) {
        const std::string ip = item(opath, i);
        auto o = read_obstacle(r, (*v)[i], ip);
        if (!o) continue;
        if (result.extent_ok) {
          const Box b = bounds(*o);
          if (b.x1 < map.origin.x() || b.x0 > map.origin.x() + map.width || b.y1 < map.origin.y() ||
              b.y0 > map.origin.y() + map.height) {
            r.warn(ip, "lies entirely outside the map");
          }
        }
        map.obstacles.push_back(std::move(*o));
      }
    }
  }
  return result;
}

// --- start, goal ------------------------------------------------------------------------------------

/// Whether a pose must give its heading: the start must; the goal may leave theta out, or null, for any heading.
enum class Heading { required, optional };

/// The x, y and theta of the pose object `j` at `path`. Returns false when an optional theta is absent or null
/// (pose.theta is then 0). A theta beyond 2π was likely meant in degrees, which gets a warning.
bool read_pose_fields(Reader& r, const json& j, const std::string& path, Heading heading, Pose& pose) {
  auto read = [&](const char* key, const json* v, Range range, double& out) {
    const std::optional<double> d = v ? r.number(*v, child(path, key), range) : std::nullopt;
    if (d) out = *d;
    return d.has_value();
  };
  const std::size_t errors_before = r.errors.size();
  read("x", r.member(j, path, "x", true), kCoordinate, pose.x);
  read("y", r.member(j, path, "y", true), kCoordinate, pose.y);
  const json* theta = r.member(j, path, "theta", heading == Heading::required);
  if (heading == Heading::optional && (!theta || theta->is_null())) {
    pose.theta = 0.0;
    return false;
  }
  const bool theta_read = read("theta", theta, kHeading, pose.theta);
  // The start's warning has always waited for the whole pose to read cleanly, the goal's only for its theta.
  const bool theta_checked = heading == Heading::required ? r.errors.size() == errors_before : theta_read;
  if (theta_checked && std::abs(pose.theta) > kTwoPi + 1e-9) {
    r.warn(child(path, "theta"), num(pose.theta) + " is more than 2π: theta is in radians (" + num(pose.theta) +
                                     "° would be " + num(deg_to_rad(pose.theta)) + ")");
  }
  return true;
}

/// The pose object's optional "mode" into `mode` (left as it is when absent); false when it names no mode.
bool read_pose_mode(Reader& r, const json& j, const std::string& path, std::optional<Mode>& mode) {
  const json* v = r.member(j, path, "mode", false);
  if (!v) return true;
  mode = r.mode(*v, child(path, "mode"));
  return mode.has_value();
}

/// The goal's tolerance object; its theta_deg means nothing for a goal without theta (`tolerance.any_heading`).
void read_goal_tolerance(Reader& r, const json& t, GoalTolerance& tolerance) {
  if (!r.object(t, "goal.tolerance")) return;
  r.unknown_keys(t, "goal.tolerance", {"xy", "theta_deg"});
  if (const json* v = r.member(t, "goal.tolerance", "xy", false)) {
    const Range range{0.0, false, limits::kMaxGoalTolerance, false};
    if (const auto d = r.number(*v, "goal.tolerance.xy", range)) tolerance.xy = *d;
  }
  if (const json* v = r.member(t, "goal.tolerance", "theta_deg", false)) {
    if (const auto d = r.number(*v, "goal.tolerance.theta_deg", {0.0, false, 180.0, false})) {
      tolerance.heading = deg_to_rad(*d);
      if (tolerance.any_heading)
        r.warn("goal.tolerance.theta_deg", "ignored: the goal has no theta, so any heading is accepted");
    }
  }
}

/// The start: a pose with theta, and a mode.
bool read_pose(Reader& r, const json& j, const std::string& path, Pose& pose, std::optional<Mode>& mode,
               bool& mode_ok) {
  mode_ok = false;
  if (!r.object(j, path)) return false;
  r.unknown_keys(j, path, {"x", "y", "theta", "mode"});
  const std::size_t errors_before = r.errors.size();
  read_pose_fields(r, j, path, Heading::required, pose);
  mode_ok = read_pose_mode(r, j, path, mode);
  return r.errors.size() == errors_before;
}

/// The goal: a pose whose theta may be absent or null (any final heading), a mode, and a tolerance.
bool read_goal(Reader& r, const json& j, Scenario& s, bool& mode_ok) {
  mode_ok = false;
  if (!r.object(j, "goal")) return false;
  r.unknown_keys(j, "goal", {"x", "y", "theta", "mode", "tolerance"});
  const std::size_t errors_before = r.errors.size();
  s.goal_tolerance = GoalTolerance{};
  s.goal_tolerance.any_heading = !read_pose_fields(r, j, "goal", Heading::optional, s.goal);
  if (const json* t = r.member(j, "goal", "tolerance", false)) read_goal_tolerance(r, *t, s.goal_tolerance);
  mode_ok = read_pose_mode(r, j, "goal", s.goal_mode);
  return r.errors.size() == errors_before;
}

// --- consistency ------------------------------------------------------------------------------------

struct PartsOk {
  bool map = true, start = true, goal = true, start_mode = true, goal_mode = true;
  bool modes = true, xy_resolution = true;
  bool start_mode_defaulted = false;  // start.mode was not given
};

void consistency(Reader& r, const Scenario& s, const PartsOk& ok) {
  const MapSpec& m = s.map;
  if (ok.map) {
    const double x0 = m.origin.x(), y0 = m.origin.y(), x1 = x0 + m.width, y1 = y0 + m.height;
    auto inside = [&](const Pose& p, const std::string& path) {
      if (!(p.x >= x0 && p.x <= x1)) {
        r.error(child(path, "x"), num(p.x) + " is outside the map (x from " + num(x0) + " to " + num(x1) + ")");
      }
      if (!(p.y >= y0 && p.y <= y1)) {
        r.error(child(path, "y"), num(p.y) + " is outside the map (y from " + num(y0) + " to " + num(y1) + ")");
      }
    };
    if (ok.start) inside(s.start, "start");
    if (ok.goal) inside(s.goal, "goal");
  }
  const auto& modes = s.planner.modes;
  auto enabled = [&](Mode mode) { return std::find(modes.begin(), modes.end(), mode) != modes.end(); };
  if (ok.modes && ok.start_mode && !enabled(s.start_mode)) {
    r.error("start.mode", quote_text(std::string(mode_name(s.start_mode))) + " is not enabled in planner.modes (" +
                              mode_list(modes) + ")" +
                              (ok.start_mode_defaulted ? "; ackermann is the default when start.mode is not given" : ""));
  }
  if (ok.modes && ok.goal_mode && s.goal_mode && !enabled(*s.goal_mode)) {
    r.error("goal.mode", quote_text(std::string(mode_name(*s.goal_mode))) + " is not enabled in planner.modes (" +
                             mode_list(modes) + ")");
  }
  // The set-up's size and the step against the cells, once every value they depend on is known to be in range.
  if (r.errors.empty() && ok.xy_resolution) {
    const std::string problem = limits::step_problem(s.robot.v_ref * s.robot.dt, s.planner.xy_resolution);
    if (!problem.empty()) r.error("planner.xy_resolution", problem);
  }
  if (r.errors.empty() && ok.map && ok.xy_resolution) {
    const std::string problem =
        primitive_check_problem(primitive_check_count(s.robot, s.planner, s.map.resolution));
    if (!problem.empty()) r.error("robot", problem);
  }
  if (ok.map && ok.xy_resolution && s.planner.xy_resolution > 0.0) {
    const double cols = cells_along(m.width, s.planner.xy_resolution);
    const double rows = cells_along(m.height, s.planner.xy_resolution);
    if (cols > kMaxMapCells || rows > kMaxMapCells) {
      r.error("planner.xy_resolution", num(s.planner.xy_resolution) + " m gives " + num(cols) + " × " + num(rows) +
                                           " search cells over this map; at most " + std::to_string(kMaxMapCells) +
                                           " × " + std::to_string(kMaxMapCells) + " are supported");
    }
  }
}

// --- the document -----------------------------------------------------------------------------------

std::string default_name(const std::string& file_label) {
  const std::string stem = fs::path(file_label).stem().string();
  return stem.empty() ? "scenario" : stem;
}

/// Parses into `out`; every problem goes to `r`.
void read_document(Reader& r, std::string_view json_text_in, const std::string& base_dir, ScenarioLoad& out) {
  // 1. Syntax: malformed JSON stops here; numbers too large for a double are replaced by null (same length,
  //    so later positions stay right) and remembered by path, to be reported where they are read.
  if (const std::string nul = nul_byte_problem(json_text_in); !nul.empty()) {
    r.error("", nul);
    return;
  }
  std::string text(json_text_in);
  SyntaxScan scan;
  for (int pass = 0;; ++pass) {
    scan = SyntaxScan{};
    ScanSax sax(scan);
    json::sax_parse(text, &sax);
    if (!scan.overflow || pass >= static_cast<int>(kMaxIssues)) break;
    const auto& o = *scan.overflow;
    r.overflowed[o.path] = o.token;
    text.replace(o.start, o.token.size(), "null" + std::string(o.token.size() - std::min<std::size_t>(4, o.token.size()), ' '));
  }
  if (scan.syntax_error) {
    r.error("", syntax_message(text, scan.syntax_error->first, scan.syntax_error->second));
    return;
  }
  if (scan.overflow) {  // more overflows than we care to patch
    r.error(scan.overflow->path, "must be a finite number, got a number too large for a double (" +
                                     scan.overflow->token + ")");
    return;
  }
  for (const std::string& p : scan.duplicate_keys) r.error(p, "key given more than once");

  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // the scan above accepted it, so this is not expected
    r.error("", std::string("invalid JSON: ") + e.what());
    return;
  }
  if (!doc.is_object()) {
    r.error("", "a scenario must be a JSON object, got " + r.describe(doc, ""));
    return;
  }

  // 2. Sections.
  Scenario& s = out.scenario;
  r.unknown_keys(doc, "", {"name", "description", "map", "start", "goal", "robot", "planner", "trajectory"});
  s.name = default_name(r.file());
  if (const json* v = r.member(doc, "", "name", false)) {
    if (const auto name = r.string(*v, "name")) {
      if (name->empty()) {
        r.error("name", "must not be empty");
      } else {
        s.name = *name;
      }
    }
  }
  if (const json* v = r.member(doc, "", "description", false)) {
    if (const auto d = r.string(*v, "description")) s.description = *d;
  }

  PartsOk ok;
  ok.map = false;
  if (const json* v = r.member(doc, "", "map", true)) ok.map = read_map(r, *v, "map", base_dir, s.map).extent_ok;

  std::optional<Mode> start_mode;
  ok.start = false;
  ok.start_mode = false;
  if (const json* v = r.member(doc, "", "start", true)) ok.start = read_pose(r, *v, "start", s.start, start_mode, ok.start_mode);
  if (start_mode) s.start_mode = *start_mode;
  ok.start_mode_defaulted = ok.start_mode && !start_mode;

  ok.goal = false;
  ok.goal_mode = false;
  if (const json* v = r.member(doc, "", "goal", true)) ok.goal = read_goal(r, *v, s, ok.goal_mode);

  if (const json* v = r.member(doc, "", "robot", false)) read_robot(r, *v, "robot", s.robot);

  if (const json* v = r.member(doc, "", "planner", false)) {
    const PlannerRead planner = read_planner(r, *v, "planner", s.planner);
    ok.modes = planner.modes_ok;
    ok.xy_resolution = planner.xy_resolution_ok;
  }

  if (const json* v = r.member(doc, "", "trajectory", false)) read_trajectory(r, *v, "trajectory", s.trajectory);

  // 3. Relations between sections.
  consistency(r, s, ok);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------

ValidationReport validate_scenario(std::string_view json_text, const std::string& file_label,
                                   const std::string& base_dir) {
  ValidationReport report;
  try {
    Reader r(file_label);
    ScenarioLoad load;
    read_document(r, json_text, base_dir, load);
    report.errors = std::move(r.errors);
    report.warnings = std::move(r.warnings);
  } catch (const std::exception& e) {
    report.errors.push_back({file_label, "", std::string("internal error while reading the scenario: ") + e.what()});
  }
  report.ok = report.errors.empty();
  return report;
}

ScenarioLoad parse_scenario(std::string_view json_text, const std::string& file_label, const std::string& base_dir) {
  Reader r(file_label);
  ScenarioLoad load;
  read_document(r, json_text, base_dir, load);
  if (!r.errors.empty()) throw InputError(std::move(r.errors));
  load.warnings = std::move(r.warnings);
  return load;
}

namespace {
std::string read_scenario_text(const std::string& path) {
  std::string why;
  auto text = read_input_file(path, kMaxScenarioBytes, why);
  if (!text) throw InputError({{path, "", "cannot read file: " + why}});
  return std::move(*text);
}
}  // namespace

ScenarioLoad load_scenario_file(const std::string& path) {
  const std::string text = read_scenario_text(path);
  return parse_scenario(text, path, fs::path(path).parent_path().string());
}

ValidationReport validate_scenario_file(const std::string& path) {
  std::string why;
  const auto text = read_input_file(path, kMaxScenarioBytes, why);
  if (!text) return {false, {{path, "", "cannot read file: " + why}}, {}};
  return validate_scenario(*text, path, fs::path(path).parent_path().string());
}

void apply_planner_overrides(PlannerConfig& cfg, const nlohmann::json& overrides, const std::string& label,
                             std::vector<InputIssue>& warnings, const std::string& path_prefix) {
  Reader r(label);
  PlannerConfig updated = cfg;
  read_planner(r, overrides, path_prefix, updated);
  if (!r.errors.empty()) throw InputError(std::move(r.errors));
  for (InputIssue& w : r.warnings) warnings.push_back(std::move(w));
  cfg = std::move(updated);
}

std::vector<InputIssue> scenario_consistency_issues(const Scenario& scenario, const std::string& label) {
  Reader r(label);
  consistency(r, scenario, PartsOk{});
  return std::move(r.errors);
}

void check_scenario(const Scenario& scenario, const std::string& label) {
  std::vector<InputIssue> issues = scenario_consistency_issues(scenario, label);
  if (!issues.empty()) throw InputError(std::move(issues));
}

PlanRequest read_plan_request(const Scenario& scenario, const nlohmann::json& sections, const std::string& label,
                              std::vector<InputIssue>& warnings) {
  Reader r(label);
  if (!r.object(sections, "")) throw InputError(std::move(r.errors));
  // Only what the sections and the checks below touch: the scenario's start and goal, and its enabled modes.
  Scenario s;
  s.start = scenario.start;
  s.start_mode = scenario.start_mode;
  s.goal = scenario.goal;
  s.goal_mode = scenario.goal_mode;
  s.goal_tolerance = scenario.goal_tolerance;
  s.planner.modes = scenario.planner.modes;
  PartsOk ok;
  ok.map = false;            // a position outside the map is the caller's to report (the planner: out_of_map)
  ok.xy_resolution = false;  // checked with the scenario; the sections do not change it
  if (const json* v = r.member(sections, "", "start", false)) {
    std::optional<Mode> start_mode;
    ok.start = read_pose(r, *v, "start", s.start, start_mode, ok.start_mode);
    s.start_mode = start_mode.value_or(Mode::ackermann);  // as in a scenario: ackermann when start.mode is not given
    ok.start_mode_defaulted = ok.start_mode && !start_mode;
  }
  if (const json* v = r.member(sections, "", "goal", false)) {
    s.goal_mode.reset();  // the section replaces the whole goal: no mode unless it gives one
    ok.goal = read_goal(r, *v, s, ok.goal_mode);
  }
  consistency(r, s, ok);
  if (!r.errors.empty()) throw InputError(std::move(r.errors));
  for (InputIssue& w : r.warnings) warnings.push_back(std::move(w));
  return plan_request(s);
}

// --- writing ----------------------------------------------------------------------------------------

nlohmann::json robot_to_json(const RobotParams& robot) {
  json j = json::object();
  for (const RobotReal& f : kRobotReals) j[f.key] = f.degrees ? degrees_for_json(robot.*f.member) : robot.*f.member;
  return j;
}

nlohmann::json trajectory_options_to_json(const trajectory::TrajectoryOptions& options) {
  return {{"enabled", options.enabled},
          {"smooth", options.smooth},
          {"v_max", options.v_max ? json(*options.v_max) : json(nullptr)},
          {"sample_period", options.sample_period},
          {"smoothing_length", options.smoothing.smoothing_length},
          {"knot_spacing", options.smoothing.knot_spacing},
          {"free_clearance", options.smoothing.free_clearance}};
}

nlohmann::json planner_to_json(const PlannerConfig& planner) {
  PlannerConfig cfg = planner;  // the tables hand out non-const references
  json j = json::object();
  json modes = json::array();
  for (const Mode m : cfg.modes) modes.push_back(std::string(mode_name(m)));
  j["objective"] = objective_name(cfg.objective);
  j["modes"] = modes;
  j["mode_selection"] = cfg.mode_selection == ModeSelection::all ? "all" : "heuristic";
  j["heuristic"] = cfg.heuristic == HeuristicKind::admissible ? "admissible"
                   : cfg.heuristic == HeuristicKind::cost     ? "cost"
                                                              : "paper";
  for (const PlannerReal& f : kPlannerReals) j[f.key] = f.degrees ? degrees_for_json(f.ref(cfg)) : f.ref(cfg);
  for (const PlannerInt& f : kPlannerInts) j[f.key] = f.ref(cfg);
  j["single_mode_search"] = cfg.single_mode_search;
  j["refine"] = cfg.refine;
  return j;
}

namespace {

json obstacle_to_json(const Obstacle& o) {
  if (const auto* r = std::get_if<RectObstacle>(&o)) return {{"type", "rect"}, {"x", r->x}, {"y", r->y}, {"w", r->w}, {"h", r->h}};
  if (const auto* c = std::get_if<CircleObstacle>(&o)) return {{"type", "circle"}, {"x", c->x}, {"y", c->y}, {"r", c->r}};
  json points = json::array();
  for (const Vec2& p : std::get<PolygonObstacle>(o).points) points.push_back(json::array({p.x(), p.y()}));
  return {{"type", "polygon"}, {"points", points}};
}

json pose_to_json(const Pose& p) { return {{"x", p.x}, {"y", p.y}, {"theta", p.theta}}; }

}  // namespace

nlohmann::json scenario_to_json(const Scenario& s) {
  json j = json::object();
  j["name"] = s.name;
  if (!s.description.empty()) j["description"] = s.description;

  json map = json::object();
  map["width"] = s.map.width;
  map["height"] = s.map.height;
  map["resolution"] = s.map.resolution;
  if (s.map.origin.x() != 0.0 || s.map.origin.y() != 0.0) map["origin"] = json::array({s.map.origin.x(), s.map.origin.y()});
  json obstacles = json::array();
  for (const Obstacle& o : s.map.obstacles) obstacles.push_back(obstacle_to_json(o));
  map["obstacles"] = obstacles;
  if (!s.map.raster.empty()) {
    json runs = json::array();
    std::uint8_t value = 0;
    std::size_t count = 0;
    for (const std::uint8_t cell : s.map.raster) {
      const std::uint8_t v = cell ? 1 : 0;
      if (v != value) {
        runs.push_back(count);
        value = v;
        count = 0;
      }
      ++count;
    }
    runs.push_back(count);
    map["raster"] = {{"cols", s.map.raster_cols}, {"rows", s.map.raster_rows}, {"runs", runs}};
  }
  j["map"] = map;

  json start = pose_to_json(s.start);
  start["mode"] = std::string(mode_name(s.start_mode));
  j["start"] = start;
  json goal = pose_to_json(s.goal);
  if (s.goal_tolerance.any_heading) goal["theta"] = nullptr;
  if (s.goal_mode) goal["mode"] = std::string(mode_name(*s.goal_mode));
  const GoalTolerance& tol = s.goal_tolerance;
  if (tol.xy != 0.0 || (tol.heading != 0.0 && !tol.any_heading)) {
    goal["tolerance"] = json::object();
    if (tol.xy != 0.0) goal["tolerance"]["xy"] = tol.xy;
    if (tol.heading != 0.0 && !tol.any_heading) goal["tolerance"]["theta_deg"] = degrees_for_json(tol.heading);
  }
  j["goal"] = goal;

  j["robot"] = robot_to_json(s.robot);
  j["planner"] = planner_to_json(s.planner);
  j["trajectory"] = trajectory_options_to_json(s.trajectory);
  return j;
}

}  // namespace quadsteer::io
