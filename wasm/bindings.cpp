// The JavaScript API of quadsteer (embind), documented in docs/js-api.md; build and flags in docs/wasm.md.
// Marshalling only: JS values in, the io/ parsers and serialisers and the core planner, plain JS values out
// (nothing that needs .delete()). Every C++ exception becomes a JS Error carrying the message the CLI prints
// after "error: "; the module stays usable afterwards. The one class, PlannerHandle (a world kept between
// plans), is wrapped by wasm/planner.js (--post-js) as createPlanner()'s Planner, whose dispose() deletes it.
// track() and planner.track() add the closed-loop tracking of the plan's trajectory (tracking/, io/tracking_json),
// as `quadsteer track` writes it.
#include <emscripten/bind.h>
#include <emscripten/em_js.h>
#include <emscripten/heap.h>
#include <emscripten/val.h>
#include <malloc.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/io/curve_json.hpp"
#include "quadsteer/io/errors.hpp"
#include "quadsteer/io/result_json.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/io/tracking_json.hpp"
#include "quadsteer/kinematics/robot.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/tools/benchmark.hpp"
#include "quadsteer/tracking/tracker.hpp"
#include "quadsteer/trajectory/trajectory.hpp"
#include "quadsteer/version.hpp"
#include "quadsteer/world/world.hpp"

// The object of `n` Columns (below), made in one call into JS: each typed array is one slice of the module's
// memory (a copy). Through embind, each array took ~10 calls between WebAssembly and JS (the view, its slice, the
// key, the set, releasing the handles).
EM_JS(emscripten::EM_VAL, columns_to_js, (const void* columns, int n), {
  var out = {};
  for (var i = 0; i < n; i++) {
    var c = (columns >> 2) + 4 * i;
    var kind = HEAPU32[c + 1], at = HEAPU32[c + 2], length = HEAPU32[c + 3];
    out[UTF8ToString(HEAPU32[c])] = kind === 0 ? length
      : kind === 1 ? HEAPF64.slice(at >> 3, (at >> 3) + length)
      : kind === 2 ? HEAPU8.slice(at, at + length)
      : kind === 3 ? HEAP8.slice(at, at + length)
      : HEAP32.slice(at >> 2, (at >> 2) + length);
  }
  return Emval.toHandle(out);
});

namespace {

using emscripten::val;
using nlohmann::json;
using namespace quadsteer;

/// The file label of scenario text given in memory: messages read "scenario: start.x: …".
const char* const kMemoryLabel = "scenario";
/// The file label of problems in plan()'s overrides object: "overrides: modes[1]: …".
const char* const kOverridesLabel = "overrides";
/// The file label of problems in a Planner's plan() request: "request: goal.x: …".
const char* const kRequestLabel = "request";
/// The path of problems in track()'s options (tracking options, raw, file): "options.noise: …".
const char* const kTrackOptionsPath = "options";
/// The path of a Planner track() request's tracking options: "request: tracking.noise: …".
const char* const kRequestTrackingPath = "tracking";
/// plan() records the run as `quadsteer plan --out` does (without --baseline).
const char* const kPlanLabel = "multi-modal";

/// For memoryStats(): the worlds the module's calls have built, and the Planners alive (not yet disposed).
double g_world_builds = 0;
double g_live_planners = 0;

[[noreturn]] void argument_error(const std::string& argument, const std::string& message) {
  throw InputError({{"", argument, message}});
}

bool absent(const val& v) { return v.isUndefined() || v.isNull(); }

/// "NaN", "the string \"x\"", "an object", … for messages about JS arguments.
std::string describe(const val& v) {
  if (v.isNull()) return "null";
  if (v.isUndefined()) return "undefined";
  const std::string type = v.typeOf().as<std::string>();
  if (type == "string") {
    std::string text = v.as<std::string>();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return "the string \"" + text + "\"";
  }
  if (type == "number" || type == "boolean" || type == "bigint") return val::global("String")(v).as<std::string>();
  if (v.isArray()) return "an array";
  if (type == "object") return "an object";
  return "a " + type;
}

std::string text_argument(const val& v, const std::string& argument) {
  if (!v.isString()) argument_error(argument, "must be a string (JSON text), got " + describe(v));
  return v.as<std::string>();
}

double number_argument(const val& v, const std::string& argument) {
  if (!v.isNumber()) argument_error(argument, "must be a finite number, got " + describe(v));
  const double d = v.as<double>();
  if (!std::isfinite(d)) argument_error(argument, "must be a finite number, got " + describe(v));
  return d;
}

/// {x, y, theta} or [x, y, theta].
Pose pose_argument(const val& v, const std::string& argument) {
  if (v.isArray()) {
    const int n = v["length"].as<int>();
    if (n != 3) argument_error(argument, "must be [x, y, theta], got an array of " + std::to_string(n) + " values");
    return {number_argument(v[0], argument + "[0]"), number_argument(v[1], argument + "[1]"),
            number_argument(v[2], argument + "[2]")};
  }
  if (absent(v) || v.typeOf().as<std::string>() != "object")
    argument_error(argument, "must be {x, y, theta} or [x, y, theta], got " + describe(v));
  return {number_argument(v["x"], argument + ".x"), number_argument(v["y"], argument + ".y"),
          number_argument(v["theta"], argument + ".theta")};
}

std::string mode_list(bool with_all) {
  std::string out;
  for (std::size_t i = 0; i < kAllModes.size(); ++i) {
    const bool last = i + 1 == kAllModes.size();
    out += (i == 0 ? "" : last && !with_all ? " or " : ", ") + std::string(mode_name(kAllModes[i]));
  }
  return with_all ? out + " or all" : out;
}

/// A mode name; with `allow_all`, "all" gives every mode.
std::vector<Mode> modes_argument(const val& v, bool allow_all) {
  if (!v.isString()) argument_error("mode", "must be a string (" + mode_list(allow_all) + "), got " + describe(v));
  const std::string name = v.as<std::string>();
  if (allow_all && name == "all") return {kAllModes.begin(), kAllModes.end()};
  if (const auto m = mode_from_name(name)) return {*m};
  argument_error("mode", "unknown mode '" + name + "' (" + mode_list(allow_all) + ")");
}

/// A JS value as JSON data, as JSON.stringify would write it (undefined members left out), but keeping
/// NaN and ±Infinity as numbers so the planner-key rules report them as "must be a finite number".
json to_json(const val& v, const std::string& path, const char* label = kOverridesLabel, int depth = 0) {
  constexpr int kMaxDepth = 32;  // also stops at cycles, which JSON cannot express
  if (depth > kMaxDepth) throw InputError({{label, path, "nested too deeply (a cycle?)"}});
  if (absent(v)) return nullptr;
  const std::string type = v.typeOf().as<std::string>();
  if (type == "boolean") return v.as<bool>();
  if (type == "string") return v.as<std::string>();
  if (type == "number") {
    const double d = v.as<double>();
    // a whole number as the JSON parser reads one: unsigned when not negative (the readers of seeds and counts ask)
    if (std::isfinite(d) && std::floor(d) == d && std::abs(d) <= 9007199254740992.0)
      return d >= 0 ? json(static_cast<std::uint64_t>(d)) : json(static_cast<std::int64_t>(d));
    return d;
  }
  if (v.isArray()) {
    json out = json::array();
    const int n = v["length"].as<int>();
    for (int i = 0; i < n; ++i) out.push_back(to_json(v[i], path + "[" + std::to_string(i) + "]", label, depth + 1));
    return out;
  }
  if (type == "object") {
    json out = json::object();
    for (const std::string& key : emscripten::vecFromJSArray<std::string>(val::global("Object").call<val>("keys", v))) {
      const val member = v[key];
      if (!member.isUndefined()) out[key] = to_json(member, path.empty() ? key : path + "." + key, label, depth + 1);
    }
    return out;
  }
  throw InputError({{label, path, "must be JSON data, got " + describe(v)}});
}

/// options.file: the name of the text in messages and the default scenario name, as the CLI's file argument;
/// map.image paths are relative to its folder in the module's file system. Default "scenario", folder "".
struct Source {
  std::string label = kMemoryLabel;
  std::string base_dir;
};

Source source_argument(const val& options) {
  Source source;
  if (absent(options)) return source;
  if (options.typeOf().as<std::string>() != "object" || options.isArray())
    argument_error("options", "must be an object such as {file: \"scenarios/x.json\"}, got " + describe(options));
  const val file = options["file"];
  if (absent(file)) return source;
  if (!file.isString() || file.as<std::string>().empty())
    argument_error("options.file", "must be a non-empty string, got " + describe(file));
  source.label = file.as<std::string>();
  source.base_dir = std::filesystem::path(source.label).parent_path().string();
  return source;
}

val issues_val(const std::vector<InputIssue>& issues) {
  val out = val::array();
  for (const InputIssue& issue : issues) {
    val item = val::object();
    item.set("file", issue.file);
    item.set("path", issue.path);
    item.set("message", issue.message);
    out.call<void>("push", item);
  }
  return out;
}

/// JSON text → JS value. TextDecoder reads the UTF-8 straight out of the module's memory, much faster than
/// embind's std::string conversion for results of several hundred kB.
val parse_json_text(const std::string& text) {
  const val decoded = val::global("TextDecoder").new_().call<val>(
      "decode", emscripten::typed_memory_view(text.size(), reinterpret_cast<const unsigned char*>(text.data())));
  return val::global("JSON").call<val>("parse", decoded);
}

/// The robot and planner weights of a scenario given as text, or the defaults (as `quadsteer curve --scenario`).
Scenario scenario_or_defaults(const val& scenario_text) {
  if (absent(scenario_text)) return {};
  return io::parse_scenario(text_argument(scenario_text, "scenarioJson"), kMemoryLabel, "").scenario;
}

/// Runs `body`; any C++ exception leaves as a JS Error with the CLI's message. The message is copied out of
/// the handler first, so nothing of C++ is alive in this frame when the JS exception is thrown.
template <class Body>
auto guarded(Body&& body) -> decltype(body()) {
  std::string message;
  try {
    return body();
  } catch (const InputError& e) {
    message = e.what();  // the issues' "file: path: message", one per line
  } catch (const std::exception& e) {
    message = std::string("internal error: ") + e.what();
  }
  val error = val::global("Error").new_(val(message));
  message = std::string();
  error.throw_();
}

// ---- the API -------------------------------------------------------------------------------------------

std::string version() { return QUADSTEER_VERSION_STRING; }

val validate_scenario(const val& text, const val& options) {
  return guarded([&] {
    const Source source = source_argument(options);
    const io::ValidationReport report = io::validate_scenario(text_argument(text, "jsonText"), source.label,
                                                              source.base_dir);
    val out = val::object();
    out.set("ok", report.ok);
    out.set("errors", issues_val(report.errors));
    out.set("warnings", issues_val(report.warnings));
    return out;
  });
}

/// The scenario of plan() and benchmarkPlan(): parsed, with the overrides applied and checked again.
io::ScenarioLoad scenario_argument(const val& text, const val& overrides, const Source& source) {
  io::ScenarioLoad load = io::parse_scenario(text_argument(text, "jsonText"), source.label, source.base_dir);
  if (!absent(overrides)) {
    io::apply_planner_overrides(load.scenario.planner, to_json(overrides, ""), kOverridesLabel, load.warnings);
    io::check_scenario(load.scenario, source.label);
  }
  return load;
}
io::ScenarioLoad scenario_argument(const val& text, const val& overrides, const val& options) {
  return scenario_argument(text, overrides, source_argument(options));
}

/// plan()'s waypointArray: the poses, stride 3, a fresh Float64Array.
val waypoint_array(const std::vector<Waypoint>& waypoints) {
  std::vector<double> xyt;
  xyt.reserve(3 * waypoints.size());
  for (const Waypoint& w : waypoints) xyt.insert(xyt.end(), {w.pose.x, w.pose.y, w.pose.theta});
  return val::global("Float64Array").new_(emscripten::typed_memory_view(xyt.size(), xyt.data()));
}

val plan_text(const val& text, const val& overrides, const val& options, bool trace) {
  return guarded([&] {
    io::ScenarioLoad load = scenario_argument(text, overrides, options);
    const Scenario& s = load.scenario;
    ++g_world_builds;
    const PlanResult result = plan_scenario(s, trace);  // set-up within planner.time_limit_ms, as in the CLI

    val out = parse_json_text(io::plan_result_to_string(result, s, kPlanLabel, -1));
    out.set("waypointArray", waypoint_array(result.path.waypoints));
    out.set("warnings", issues_val(load.warnings));
    return out;
  });
}

/// The trajectory `quadsteer track` drives: the scenario's trajectory options, computed whatever `enabled` says, and
/// with `raw` (the CLI's --raw) not smoothed: the planner's path as it is, stopping at every steer step.
trajectory::TrajectoryOptions tracked_trajectory(trajectory::TrajectoryOptions options, bool raw) {
  options.enabled = true;
  if (raw) options.smooth = false;
  return options;
}

/// The tracking run of a trajectory as the JS value of `quadsteer track --out`'s "tracking" key. Options that the
/// reader took one by one but whose mix the tracker refuses are bad input named after the options (`file`, `path`).
val tracking_val(const trajectory::Trajectory& t, const World& world, const tracking::TrackingOptions& options,
                 const char* file, const char* path) {
  std::optional<tracking::TrackingResult> run;
  try {
    run = tracking::track(t, world, options);
  } catch (const std::invalid_argument& e) {
    throw InputError({{file, path, e.what()}});
  }
  return parse_json_text(io::tracking_result_to_json(*run).dump());
}

/// track()'s options: {file?, raw?, ...the tracking options}, each problem named "options.…".
struct TrackArguments {
  Source source;
  bool raw = false;
  tracking::TrackingOptions options;
};

TrackArguments track_arguments(const val& options) {
  TrackArguments out;
  if (absent(options)) return out;
  if (options.typeOf().as<std::string>() != "object" || options.isArray())
    argument_error(kTrackOptionsPath, "must be an object such as {seed: 2, noise: \"high\"}, got " + describe(options));
  out.source = source_argument(options);
  json tracking = to_json(options, kTrackOptionsPath, "");
  tracking.erase("file");
  if (tracking.contains("raw")) {
    const val raw = options["raw"];
    if (raw.typeOf().as<std::string>() != "boolean")
      argument_error(std::string(kTrackOptionsPath) + ".raw", "must be true or false, got " + describe(raw));
    out.raw = raw.as<bool>();
    tracking.erase("raw");
  }
  out.options = io::read_tracking_options(tracking, {}, "", kTrackOptionsPath);
  try {  // what the reader took key by key but whose mix the tracker refuses, before anything is planned
    tracking::require_accepted(out.options);
  } catch (const std::invalid_argument& e) {
    throw InputError({{"", kTrackOptionsPath, e.what()}});
  }
  return out;
}

/// `quadsteer track FILE --out`: plan() of the scenario with the trajectory tracking follows, plus "tracking" (on a
/// successful plan): track_scenario, in one world.
val track_text(const val& text, const val& overrides, const val& options) {
  return guarded([&] {
    const TrackArguments args = track_arguments(options);
    io::ScenarioLoad load = scenario_argument(text, overrides, args.source);
    Scenario& s = load.scenario;
    s.trajectory = tracked_trajectory(s.trajectory, args.raw);
    ++g_world_builds;
    const TrackedPlan tracked = track_scenario(s, args.options, args.raw);
    const PlanResult& result = tracked.plan;

    val out = parse_json_text(io::plan_result_to_string(result, s, kPlanLabel, -1));
    if (tracked.run) out.set("tracking", parse_json_text(io::tracking_result_to_json(*tracked.run).dump()));
    out.set("waypointArray", waypoint_array(result.path.waypoints));
    out.set("warnings", issues_val(load.warnings));
    return out;
  });
}

/// The planning time of a scenario as `quadsteer bench` measures it, through the same loop (time_plans): the
/// world built once, then `repeat` plans timed one by one. No result JSON: only what a benchmark reports.
val benchmark_plan(const val& text, const val& repeat_arg, const val& overrides, const val& options) {
  return guarded([&] {
    const double repeat = number_argument(repeat_arg, "repeat");
    if (repeat < 1 || repeat > 100000 || std::floor(repeat) != repeat)
      argument_error("repeat", "must be a whole number from 1 to 100000, got " + describe(repeat_arg));
    const io::ScenarioLoad load = scenario_argument(text, overrides, options);
    const Scenario& s = load.scenario;
    ++g_world_builds;
    const World world(s.map, s.robot);
    const HybridAStar planner(world, planner_config(s));
    const TimedPlans timed =
        time_plans(planner, plan_request(s), static_cast<int>(repeat));
    val out = val::object();
    out.set("success", timed.first.success);
    out.set("reason", std::string(reason_name(timed.first.reason)));
    out.set("expansions", timed.first.expansions);
    out.set("times_ms", val::array(timed.times_ms));
    out.set("median_ms", median(timed.times_ms));
    return out;
  });
}

/// options.choice: "shortest" (the default, the paper's curve) or "cheapest" (under the cost model, what the planner
/// connects with).
CurveChoice choice_argument(const val& options) {
  if (absent(options)) return CurveChoice::shortest;
  if (options.typeOf().as<std::string>() != "object" || options.isArray())
    argument_error("options", "must be an object such as {choice: \"cheapest\"}, got " + describe(options));
  const val choice = options["choice"];
  if (absent(choice)) return CurveChoice::shortest;
  if (choice.isString() && choice.as<std::string>() == "shortest") return CurveChoice::shortest;
  if (choice.isString() && choice.as<std::string>() == "cheapest") return CurveChoice::cheapest;
  argument_error("options.choice", "must be \"shortest\" or \"cheapest\", got " + describe(choice));
}

val curve(const val& mode, const val& from_arg, const val& to_arg, const val& scenario_text, const val& options) {
  return guarded([&] {
    const std::vector<Mode> modes = modes_argument(mode, true);
    const Pose from = pose_argument(from_arg, "from"), to = pose_argument(to_arg, "to");
    const Scenario s = scenario_or_defaults(scenario_text);
    const CurveChoice choice = choice_argument(options);
    const Robot robot(s.robot);
    const ModalConnector connector(robot, s.planner.weights);
    json out = json::array();
    for (const Mode m : modes)
      out.push_back(io::modal_curve_to_json(connector.connect(m, from, to, std::nullopt, choice), from, connector));
    return parse_json_text((mode.as<std::string>() == "all" ? out : out[0]).dump());
  });
}

val wheel_states(const val& mode, const val& v, const val& phi, const val& scenario_text) {
  return guarded([&] {
    const Mode m = modes_argument(mode, false).front();
    const double speed = number_argument(v, "v"), steer = number_argument(phi, "phi");
    const Robot robot(scenario_or_defaults(scenario_text).robot);
    val out = val::array();
    for (const WheelState& w : robot.inverse_kinematics(m, speed, steer)) {
      val item = val::object();
      item.set("angle", w.angle);
      item.set("speed", w.speed);
      out.call<void>("push", item);
    }
    return out;
  });
}

/// The scenario in the documented format with every default filled in (io::scenario_to_json): a map from a
/// ROS map_server image comes back embedded as map.raster, so the browser can use it without the image file.
val export_scenario(const val& text, const val& options) {
  return guarded([&] {
    const Source source = source_argument(options);
    const io::ScenarioLoad load = io::parse_scenario(text_argument(text, "jsonText"), source.label, source.base_dir);
    return val(io::scenario_to_json(load.scenario).dump());
  });
}

/// For leak checks: the WebAssembly memory's size and the allocator's totals, in bytes.
val memory_stats() {
  const struct mallinfo m = mallinfo();
  val out = val::object();
  out.set("heapSize", static_cast<double>(emscripten_get_heap_size()));
  out.set("mallocArena", m.arena);
  out.set("mallocInUse", m.uordblks);
  out.set("worldBuilds", g_world_builds);
  out.set("livePlanners", g_live_planners);
  return out;
}

// ---- createPlanner(): a world kept between plans, results as JS values ---------------------------------
// The result has plan()'s keys, in the order JSON.parse gives them (nlohmann writes object keys sorted), with the
// same numbers: a double as the result JSON holds it (non-finite ones as null, as JSON has none), built straight
// from the C++ structs. Waypoints, trajectory samples and the trace are structures of typed arrays, each a copy
// made in one go from a C++ vector (docs/js-api.md#plannerplanrequest).

/// A double as plan()'s result holds it: JSON has no NaN or infinity, so those are null there.
val number(double d) { return std::isfinite(d) ? val(d) : val::null(); }

struct NamedNumber {
  const char* key;
  double value;
};

/// An object of numbers, each as number() writes it, its keys in the order given (plan()'s: sorted).
val numbers_val(std::initializer_list<NamedNumber> members) {
  val o = val::object();
  for (const NamedNumber& m : members) o.set(m.key, number(m.value));
  return o;
}

val name_val(Mode m) { return val(std::string(mode_name(m))); }

val modes_val(const std::vector<Mode>& modes) {
  val out = val::array();
  for (std::size_t i = 0; i < modes.size(); ++i) out.set(i, name_val(modes[i]));
  return out;
}

/// One member of a structure of arrays: a number (kind count: `length` itself), or a fresh typed array holding a
/// copy of `length` elements at `data` in the module's memory.
struct Column {
  enum Kind : std::uint32_t { count, f64, u8, i8, i32 };
  const char* key;
  Kind kind;
  const void* data;
  std::uint32_t length;
};
template <class T>
Column column_of(const char* key, Column::Kind kind, const std::vector<T>& v) {
  return {key, kind, v.data(), static_cast<std::uint32_t>(v.size())};
}
Column column(const char* key, const std::vector<double>& v) { return column_of(key, Column::f64, v); }
Column column(const char* key, const std::vector<std::uint8_t>& v) { return column_of(key, Column::u8, v); }
Column column(const char* key, const std::vector<std::int8_t>& v) { return column_of(key, Column::i8, v); }
Column column(const char* key, const std::vector<std::int32_t>& v) { return column_of(key, Column::i32, v); }
Column count_column(std::size_t n) { return {"count", Column::count, nullptr, std::uint32_t(n)}; }

template <std::size_t N>
val columns_val(const Column (&columns)[N]) {
  static_assert(sizeof(Column) == 16, "columns_to_js reads four 32-bit words per column");
  return val::take_ownership(columns_to_js(columns, static_cast<int>(N)));
}

val cost_terms_val(const CostTerms& t) {
  return numbers_val({{"direction_change", t.direction_change}, {"length", t.length}, {"reverse", t.reverse},
                      {"steer", t.steer}, {"steer_change", t.steer_change}, {"switch", t.mode_switch}});
}

val first_solution_val(double cost, int expansions) {
  val o = val::object();
  o.set("cost", number(cost));
  o.set("expansions", expansions);
  return o;
}

val search_val(const SearchReport& s) {
  val o = val::object();
  if (s.found) o.set("best_cost", number(s.best_cost));
  o.set("converged", s.converged);
  o.set("expansions", s.expansions);
  if (s.found) o.set("first_solution", first_solution_val(s.first_cost, s.first_expansions));
  o.set("found", s.found);
  o.set("lower_bound", number(s.lower_bound));
  o.set("modes", modes_val(s.modes));
  o.set("stopped_by", std::string(stop_name(s.stopped_by)));
  return o;
}

val refinement_val(const RefinementReport& r) {
  val o = val::object();
  o.set("cost_after", number(r.cost_after));
  o.set("cost_before", number(r.cost_before));
  o.set("curves_checked", r.curves_checked);
  o.set("drive_time_after", number(r.drive_time_after));
  o.set("drive_time_before", number(r.drive_time_before));
  o.set("passes", r.passes);
  o.set("replaced", r.replaced);
  o.set("reversals_after", r.reversals_after);
  o.set("reversals_before", r.reversals_before);
  o.set("stopped_by", std::string(r.stopped_by_time ? "time" : "none"));
  o.set("switches_after", r.switches_after);
  o.set("switches_before", r.switches_before);
  o.set("time_ms", number(r.time_ms));
  return o;
}

val metrics_val(const PlanResult& r, Objective objective) {
  const PathMetrics& m = r.path.metrics;
  val o = val::object();
  if (r.success) o.set("clearance", number(r.clearance));
  o.set("converged", r.converged());
  o.set("cost", number(m.cost));
  o.set("cost_terms", cost_terms_val(m.cost_terms));
  o.set("drive_time", number(m.drive_time));
  o.set("expansions", r.expansions);
  if (r.success) o.set("first_solution", first_solution_val(r.first_cost, r.first_expansions));
  if (r.success) o.set("gap", number(r.gap));
  o.set("length", number(m.length));
  if (r.success) o.set("lower_bound", number(r.lower_bound));
  o.set("objective", std::string(objective_name(objective)));
  if (r.success) o.set("produced_by", std::string(source_name(r.source)));
  o.set("reversals", m.reversals);
  o.set("stopped_by", std::string(stop_name(r.stopped_by())));
  o.set("switches", m.switches);
  o.set("time_ms", number(r.time_ms));
  return o;
}

val segments_val(const Path& path) {
  val out = val::array();
  for (std::size_t i = 0; i < path.segments.size(); ++i) {
    const PathSegment& s = path.segments[i];
    val o = val::object();
    o.set("cost", number(s.cost_terms.total()));
    o.set("cost_terms", cost_terms_val(s.cost_terms));
    o.set("direction", s.direction);
    o.set("length", number(s.length));
    o.set("mode", name_val(s.mode));
    out.set(i, o);
  }
  return out;
}

std::uint8_t mode_index(Mode m) { return static_cast<std::uint8_t>(m); }  // kAllModes order: planner.js's modeNames

/// Element i of a pose column (x, y, theta an element).
void put_pose(std::vector<double>& column, std::size_t i, const Pose& p) {
  column[3 * i] = p.x;
  column[3 * i + 1] = p.y;
  column[3 * i + 2] = p.theta;
}

/// Element i of a wheel column: one field of the four wheels (FL, FR, RL, RR) an element.
template <class Wheel>
void put_wheels(std::vector<double>& column, std::size_t i, const std::array<Wheel, 4>& wheels, double Wheel::*field) {
  for (std::size_t k = 0; k < 4; ++k) column[4 * i + k] = wheels[k].*field;
}

val waypoints_val(const std::vector<Waypoint>& ws) {
  const std::size_t n = ws.size();
  std::vector<double> pose(3 * n), steer(n), s(n), angle(4 * n), speed(4 * n);
  std::vector<std::uint8_t> mode(n);
  std::vector<std::int8_t> direction(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Waypoint& w = ws[i];
    put_pose(pose, i, w.pose);
    mode[i] = mode_index(w.mode);
    direction[i] = static_cast<std::int8_t>(w.direction);
    steer[i] = w.steer;
    s[i] = w.s;
    put_wheels(angle, i, w.wheels, &WheelState::angle);
    put_wheels(speed, i, w.wheels, &WheelState::speed);
  }
  return columns_val({count_column(n), column("pose", pose), column("mode", mode), column("direction", direction),
                      column("steer", steer), column("s", s), column("wheelAngle", angle),
                      column("wheelSpeed", speed)});
}

val trace_val(const std::vector<TraceNode>& trace) {
  const std::size_t n = trace.size();
  std::vector<double> pose(3 * n);
  std::vector<std::uint8_t> mode(n);
  std::vector<std::int32_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) {
    put_pose(pose, i, trace[i].pose);
    mode[i] = mode_index(trace[i].mode);
    parent[i] = trace[i].parent;
  }
  return columns_val({count_column(n), column("pose", pose), column("mode", mode), column("parent", parent)});
}

val pose_val(const Pose& p) { return numbers_val({{"theta", p.theta}, {"x", p.x}, {"y", p.y}}); }

val trace_generated_val(const std::vector<TraceGenerated>& generated) {
  const std::size_t n = generated.size();
  std::vector<double> pose(3 * n);
  std::vector<std::uint8_t> mode(n);
  std::vector<std::int32_t> by(n), expanded(n), left(n);
  for (std::size_t i = 0; i < n; ++i) {
    put_pose(pose, i, generated[i].pose);
    mode[i] = mode_index(generated[i].mode);
    by[i] = generated[i].by;
    expanded[i] = generated[i].expanded;
    left[i] = generated[i].left;
  }
  return columns_val({count_column(n), column("pose", pose), column("mode", mode), column("by", by),
                      column("expanded", expanded), column("left", left)});
}

/// plan()'s `trace_connections` as it is (a few short curves: plain objects, keys sorted).
val trace_connections_val(const std::vector<TraceConnection>& connections) {
  val out = val::array();
  for (std::size_t i = 0; i < connections.size(); ++i) {
    const TraceConnection& c = connections[i];
    val points = val::array();
    for (std::size_t k = 0; k < c.points.size(); ++k) points.set(k, pose_val(c.points[k]));
    val o = val::object();
    o.set("cost", number(c.cost));
    o.set("expansion", c.expansion);
    o.set("mode", name_val(c.mode));
    o.set("points", points);
    o.set("word", c.word);
    out.set(i, o);
  }
  return out;
}

val trajectory_segment_val(const trajectory::TrajectorySegment& seg) {
  const trajectory::DriveSegment& d = seg.drive;
  val o = val::object();
  o.set("curvature_limit", number(seg.curvature_limit));
  o.set("depart_time", number(seg.depart_time()));
  o.set("direction", d.direction);
  o.set("dwell", number(seg.dwell));
  o.set("end", pose_val(d.end_pose));
  o.set("end_time", number(seg.end_time));
  o.set("in_place", seg.in_place);
  o.set("length", number(seg.length));
  o.set("max_curvature", number(seg.max_curvature));
  o.set("mode", name_val(d.mode));
  o.set("mode_before", name_val(seg.mode_before));
  o.set("raw_duration", number(seg.raw_duration));
  o.set("smoothing", std::string(trajectory::smoothing_status_name(seg.smoothing)));
  o.set("start", pose_val(d.start_pose));
  o.set("start_time", number(seg.start_time));
  o.set("switches", d.switches_before);
  return o;
}

val samples_val(const std::vector<trajectory::TrajectorySample>& samples) {
  const std::size_t n = samples.size();
  std::vector<double> t(n), pose(3 * n), s(n), v(n), a(n), vx(n), vy(n), omega(n), angle(4 * n), rate(4 * n),
      speed(4 * n);
  std::vector<std::uint8_t> mode(n), phase(n);
  std::vector<std::int8_t> direction(n);
  std::vector<std::int32_t> segment(n);
  for (std::size_t i = 0; i < n; ++i) {
    const trajectory::TrajectorySample& x = samples[i];
    t[i] = x.t;
    put_pose(pose, i, x.pose);
    mode[i] = mode_index(x.mode);
    direction[i] = static_cast<std::int8_t>(x.direction);
    phase[i] = static_cast<std::uint8_t>(x.phase);  // planner.js's phaseNames: drive, switch, steer
    segment[i] = x.segment;
    s[i] = x.s;
    v[i] = x.speed;
    a[i] = x.acceleration;
    vx[i] = x.twist.vx;
    vy[i] = x.twist.vy;
    omega[i] = x.twist.omega;
    put_wheels(angle, i, x.wheels, &trajectory::WheelSample::angle);
    put_wheels(rate, i, x.wheels, &trajectory::WheelSample::rate);
    put_wheels(speed, i, x.wheels, &trajectory::WheelSample::speed);
  }
  return columns_val({count_column(n), column("t", t), column("pose", pose), column("mode", mode),
                      column("direction", direction), column("phase", phase), column("segment", segment),
                      column("s", s), column("v", v), column("a", a), column("vx", vx), column("vy", vy),
                      column("omega", omega), column("wheelAngle", angle), column("wheelRate", rate),
                      column("wheelSpeed", speed)});
}

val trajectory_val(const trajectory::Trajectory& t) {
  const trajectory::TrajectoryMetrics& m = t.metrics;
  const val limits = numbers_val(
      {{"a_max", t.limits.a_max}, {"max_steer_rate", t.limits.steer_rate}, {"v_max", t.limits.v_max}});
  val metrics = numbers_val({{"execution_time", m.execution_time}, {"length", m.length},
                             {"max_acceleration", m.max_acceleration}, {"max_speed", m.max_speed},
                             {"max_wheel_steer_rate", m.max_wheel_steer_rate}, {"min_clearance", m.min_clearance},
                             {"min_clearance_time", m.min_clearance_time},
                             {"raw_execution_time", m.raw_execution_time}});
  metrics.set("smoothed_segments", m.smoothed_segments);  // an integer: not through number()
  metrics.set("time_ms", number(m.time_ms));
  val segments = val::array();
  for (std::size_t i = 0; i < t.segments.size(); ++i) segments.set(i, trajectory_segment_val(t.segments[i]));
  val o = val::object();
  o.set("limits", limits);
  o.set("metrics", metrics);
  o.set("requested_sample_period", number(t.requested_sample_period));
  o.set("sample_period", number(t.sample_period));
  o.set("samples", samples_val(t.samples));
  o.set("segments", segments);
  return o;
}

/// Does a warning belong to a section the request replaced ("start", "start.x", "goal.tolerance.xy", …)?
bool under_section(const std::string& path, const char* section) {
  const std::size_t n = std::char_traits<char>::length(section);
  return path.compare(0, n, section) == 0 && (path.size() == n || path[n] == '.' || path[n] == '[');
}

/// What createPlanner() keeps: the scenario with its overrides applied and its ScenarioPlanner (its World and
/// HybridAStar, and with planner.clearance those of the footprint grown by it), built once.
class PlannerHandle {
 public:
  explicit PlannerHandle(io::ScenarioLoad load)
      : scenario_(std::move(load.scenario)),
        warnings_(std::move(load.warnings)),
        planners_(scenario_) {  // not under planner.time_limit_ms: that limits each plan
    ++g_world_builds;
    ++g_live_planners;
  }
  ~PlannerHandle() { --g_live_planners; }
  PlannerHandle(const PlannerHandle&) = delete;
  PlannerHandle& operator=(const PlannerHandle&) = delete;

  static PlannerHandle* create(const val& text, const val& overrides, const val& options) {
    return guarded([&] { return new PlannerHandle(scenario_argument(text, overrides, options)); });
  }

  /// The read-only facts planner.js puts on the Planner: {scenario, modes, map, start, goal, warnings}.
  val info() const {
    return guarded([&] {
      const json exported = io::scenario_to_json(scenario_);
      const MapSpec& m = scenario_.map;
      json facts = {{"scenario", scenario_.name},
                    {"modes", exported["planner"]["modes"]},
                    {"map", {{"origin", json::array({m.origin.x(), m.origin.y()})},
                             {"width", m.width},
                             {"height", m.height},
                             {"resolution", m.resolution}}},
                    {"start", exported["start"]},
                    {"goal", exported["goal"]}};
      val out = parse_json_text(facts.dump());
      out.set("warnings", issues_val(warnings_));
      return out;
    });
  }

  val plan(const val& request) const {
    return guarded([&] {
      const Request r = read_request(request, kPlanKeys);
      // The trajectory when asked, whatever the scenario's enabled says.
      const PlanResult result = plan_request(r, r.trajectory ? std::optional(scenario_.trajectory) : std::nullopt);
      return result_val(result, r.warnings);
    });
  }

  /// plan({start, goal, trajectory: true}) with the trajectory `quadsteer track` drives (raw: not smoothed), and
  /// track()'s "tracking" in the kept world.
  val track(const val& request) const {
    return guarded([&] {
      const Request r = read_request(request, kTrackKeys);
      const PlanResult result = plan_request(r, tracked_trajectory(scenario_.trajectory, r.raw));
      val out = result_val(result, r.warnings);
      // the robot drives in the true world, as `quadsteer track`'s
      if (result.trajectory)
        out.set("tracking",
                tracking_val(*result.trajectory, planners_.world(), r.tracking, kRequestLabel, kRequestTrackingPath));
      return out;
    });
  }

 private:
  /// A request's keys: plan()'s and track()'s; the message of an unknown key lists them.
  struct RequestKeys {
    std::vector<std::string> flags;  ///< the boolean keys besides start and goal
    bool tracking;                   ///< the "tracking" key (tracking options)
    const char* expected;
  };
  inline static const RequestKeys kPlanKeys{{"trace", "trajectory"}, false, "start, goal, trace, trajectory or cancel"};
  inline static const RequestKeys kTrackKeys{{"raw"}, true, "start, goal, tracking, raw or cancel"};

  /// A request as read: the plan request, its flags, the tracking options, and plan()'s warnings (the
  /// scenario's and the overrides', but those of a replaced section, then the request's).
  struct Request {
    PlanRequest plan;
    bool trace = false, trajectory = false, raw = false;
    tracking::TrackingOptions tracking;
    std::vector<InputIssue> warnings;
  };

  Request read_request(const val& request, const RequestKeys& keys) const {
    Request out;
    json sections = json::object();
    std::vector<InputIssue> issues, request_warnings;
    CancelCheck cancel;
    if (!absent(request)) {
      if (request.typeOf().as<std::string>() != "object" || request.isArray())
        throw InputError({{kRequestLabel, "", "must be an object such as {start, goal}, got " + describe(request)}});
      for (const std::string& key :
           emscripten::vecFromJSArray<std::string>(val::global("Object").call<val>("keys", request))) {
        const val v = request[key];
        const bool flag = std::find(keys.flags.begin(), keys.flags.end(), key) != keys.flags.end();
        if (key == "start" || key == "goal" || (keys.tracking && key == kRequestTrackingPath)) {
          if (absent(v)) continue;  // as left out: the scenario's own (the default tracking options)
          try {
            json section = to_json(v, key, kRequestLabel);
            if (key == kRequestTrackingPath)
              out.tracking = io::read_tracking_options(section, {}, kRequestLabel, kRequestTrackingPath);
            else
              sections[key] = std::move(section);
          } catch (const InputError& e) {
            issues.insert(issues.end(), e.issues().begin(), e.issues().end());
          }
        } else if (key == "cancel") {
          if (absent(v)) continue;
          if (v.typeOf().as<std::string>() != "function")
            issues.push_back({kRequestLabel, key, "must be a function returning true to stop, got " + describe(v)});
          else
            cancel = [v] { return v().as<bool>(); };  // polled as the deadline is (PlanRequest::cancel)
        } else if (flag) {
          if (absent(v)) continue;  // undefined or null: as left out, like start and goal
          if (v.typeOf().as<std::string>() != "boolean") {
            issues.push_back({kRequestLabel, key, "must be true or false, got " + describe(v)});
          } else {
            (key == "trace" ? out.trace : key == "trajectory" ? out.trajectory : out.raw) = v.as<bool>();
          }
        } else {
          issues.push_back({kRequestLabel, key, std::string("unknown key (expected ") + keys.expected + ")"});
        }
      }
    }
    try {
      out.plan = io::read_plan_request(scenario_, sections, kRequestLabel, request_warnings);
    } catch (const InputError& e) {
      issues.insert(issues.end(), e.issues().begin(), e.issues().end());
    }
    if (!issues.empty()) throw InputError(std::move(issues));
    out.plan.record_trace = out.trace;
    out.plan.cancel = std::move(cancel);
    for (const InputIssue& w : warnings_) {
      if (!(sections.contains("start") && under_section(w.path, "start")) &&
          !(sections.contains("goal") && under_section(w.path, "goal")))
        out.warnings.push_back(w);
    }
    out.warnings.insert(out.warnings.end(), request_warnings.begin(), request_warnings.end());
    return out;
  }

  /// Plans a request in the kept planners, as plan_scenario does (ScenarioPlanner::plan).
  PlanResult plan_request(const Request& r, const std::optional<trajectory::TrajectoryOptions>& trajectory) const {
    const PlanRequest& req = r.plan;
    const Clock::time_point started = Clock::now();
    if (outside_map(req.start.position()) || outside_map(req.goal.pose.position())) {
      // What HybridAStar::plan answers for a start or an exact goal whose footprint leaves the map, also for a
      // goal region centred outside it (which parse_scenario refuses and the planner is not built for).
      PlanResult result;
      result.search.modes = planners_.planner().config().modes;
      result.reason = FailureReason::out_of_map;
      result.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
      return result;
    }
    return planners_.plan(req, started, trajectory);
  }

  bool outside_map(const Vec2& p) const {
    const MapSpec& m = scenario_.map;
    const double x0 = m.origin.x(), y0 = m.origin.y();
    return !(p.x() >= x0 && p.x() <= x0 + m.width) || !(p.y() >= y0 && p.y() <= y0 + m.height);
  }

  val result_val(const PlanResult& r, const std::vector<InputIssue>& warnings) const {
    val o = val::object();
    o.set("format_version", io::kResultFormatVersion);
    o.set("label", std::string(kPlanLabel));
    if (!r.message.empty()) o.set("message", r.message);
    o.set("metrics", metrics_val(r, scenario_.planner.objective));
    o.set("modes", modes_val(scenario_.planner.modes));
    o.set("reason", std::string(reason_name(r.reason)));
    if (r.refinement.ran) o.set("refinement", refinement_val(r.refinement));
    o.set("scenario", scenario_.name);
    // No search runs when the start or goal already rules the request out (as plan_result_to_json).
    const bool searched = r.reason != FailureReason::start_in_collision &&
                          r.reason != FailureReason::goal_in_collision && r.reason != FailureReason::out_of_map;
    if (searched) {
      val searches = val::object();
      searches.set("main", search_val(r.search));
      if (r.single_mode) searches.set("single_mode", search_val(*r.single_mode));
      o.set("searches", searches);
    }
    o.set("segments", segments_val(r.path));
    o.set("success", r.success);
    if (!r.trace.empty()) {
      o.set("trace", trace_val(r.trace));
      o.set("trace_connections", trace_connections_val(r.trace_connections));
      o.set("trace_generated", trace_generated_val(r.trace_generated));
    }
    if (r.trajectory) o.set("trajectory", trajectory_val(*r.trajectory));
    o.set("waypoints", waypoints_val(r.path.waypoints));
    o.set("warnings", issues_val(warnings));
    return o;
  }

  Scenario scenario_;
  std::vector<InputIssue> warnings_;
  ScenarioPlanner planners_;
};

// embind dispatches on the number of arguments, so each optional trailing argument is one more overload.
val none() { return val::undefined(); }
val validate_1(const val& t) { return validate_scenario(t, none()); }
val export_1(const val& t) { return export_scenario(t, none()); }
val plan_1(const val& t) { return plan_text(t, none(), none(), false); }
val plan_2(const val& t, const val& o) { return plan_text(t, o, none(), false); }
val plan_3(const val& t, const val& o, const val& opt) { return plan_text(t, o, opt, false); }
val trace_1(const val& t) { return plan_text(t, none(), none(), true); }
val trace_2(const val& t, const val& o) { return plan_text(t, o, none(), true); }
val trace_3(const val& t, const val& o, const val& opt) { return plan_text(t, o, opt, true); }
val bench_2(const val& t, const val& r) { return benchmark_plan(t, r, none(), none()); }
val bench_3(const val& t, const val& r, const val& o) { return benchmark_plan(t, r, o, none()); }
val bench_4(const val& t, const val& r, const val& o, const val& opt) { return benchmark_plan(t, r, o, opt); }
val curve_3(const val& m, const val& a, const val& b) { return curve(m, a, b, none(), none()); }
val curve_4(const val& m, const val& a, const val& b, const val& t) { return curve(m, a, b, t, none()); }
val wheels_3(const val& m, const val& v, const val& phi) { return wheel_states(m, v, phi, none()); }
val track_1(const val& t) { return track_text(t, none(), none()); }
val track_2(const val& t, const val& o) { return track_text(t, o, none()); }

}  // namespace

EMSCRIPTEN_BINDINGS(quadsteer) {
  using emscripten::function;
  function("version", &version);
  function("validateScenario", &validate_1);
  function("validateScenario", &validate_scenario);
  function("plan", &plan_1);
  function("plan", &plan_2);
  function("plan", &plan_3);
  function("track", &track_1);
  function("track", &track_2);
  function("track", &track_text);
  function("planWithTrace", &trace_1);
  function("planWithTrace", &trace_2);
  function("planWithTrace", &trace_3);
  function("benchmarkPlan", &bench_2);
  function("benchmarkPlan", &bench_3);
  function("benchmarkPlan", &bench_4);
  function("curve", &curve_3);
  function("curve", &curve_4);
  function("curve", &curve);
  function("wheelStates", &wheels_3);
  function("wheelStates", &wheel_states);
  function("exportScenario", &export_1);
  function("exportScenario", &export_scenario);
  function("memoryStats", &memory_stats);
  // Used through createPlanner() (wasm/planner.js), which wraps it in a Planner with dispose().
  emscripten::class_<PlannerHandle>("PlannerHandle")
      .class_function("create", &PlannerHandle::create, emscripten::allow_raw_pointers())
      .function("info", &PlannerHandle::info)
      .function("plan", &PlannerHandle::plan)
      .function("track", &PlannerHandle::track);
}
