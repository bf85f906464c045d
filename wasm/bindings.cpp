// The JavaScript API of quadsteer (embind), documented in docs/js-api.md; build and flags in docs/wasm.md.
// Marshalling only: JS values in, the io/ parsers and serialisers and the core planner, plain JS values out
// (nothing that needs .delete()). Every C++ exception becomes a JS Error carrying the message the CLI prints
// after "error: "; the module stays usable afterwards.
#include <emscripten/bind.h>
#include <emscripten/heap.h>
#include <emscripten/val.h>
#include <malloc.h>

#include <cmath>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadsteer/benchmark.hpp"
#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/errors.hpp"
#include "quadsteer/io/curve_json.hpp"
#include "quadsteer/io/result_json.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/planner.hpp"
#include "quadsteer/robot.hpp"
#include "quadsteer/world.hpp"

namespace {

using emscripten::val;
using nlohmann::json;
using namespace quadsteer;

/// The file label of scenario text given in memory: messages read "scenario: start.x: …".
const char* const kMemoryLabel = "scenario";
/// The file label of problems in plan()'s overrides object: "overrides: modes[1]: …".
const char* const kOverridesLabel = "overrides";
/// plan() records the run as `quadsteer plan --out` does (without --baseline).
const char* const kPlanLabel = "multi-modal";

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
json to_json(const val& v, const std::string& path, int depth = 0) {
  constexpr int kMaxDepth = 32;  // also stops at cycles, which JSON cannot express
  if (depth > kMaxDepth) throw InputError({{kOverridesLabel, path, "nested too deeply (a cycle?)"}});
  if (absent(v)) return nullptr;
  const std::string type = v.typeOf().as<std::string>();
  if (type == "boolean") return v.as<bool>();
  if (type == "string") return v.as<std::string>();
  if (type == "number") {
    const double d = v.as<double>();
    if (std::isfinite(d) && std::floor(d) == d && std::abs(d) <= 9007199254740992.0) return static_cast<long long>(d);
    return d;
  }
  if (v.isArray()) {
    json out = json::array();
    const int n = v["length"].as<int>();
    for (int i = 0; i < n; ++i) out.push_back(to_json(v[i], path + "[" + std::to_string(i) + "]", depth + 1));
    return out;
  }
  if (type == "object") {
    json out = json::object();
    for (const std::string& key : emscripten::vecFromJSArray<std::string>(val::global("Object").call<val>("keys", v))) {
      const val member = v[key];
      if (!member.isUndefined()) out[key] = to_json(member, path.empty() ? key : path + "." + key, depth + 1);
    }
    return out;
  }
  throw InputError({{kOverridesLabel, path, "must be JSON data, got " + describe(v)}});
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
val guarded(Body&& body) {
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

std::string version() { return QUADSTEER_VERSION; }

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
io::ScenarioLoad scenario_argument(const val& text, const val& overrides, const val& options) {
  const Source source = source_argument(options);
  io::ScenarioLoad load = io::parse_scenario(text_argument(text, "jsonText"), source.label, source.base_dir);
  if (!absent(overrides)) {
    io::apply_planner_overrides(load.scenario.planner, to_json(overrides, ""), kOverridesLabel, load.warnings);
    io::check_scenario(load.scenario, source.label);
  }
  return load;
}

val plan_text(const val& text, const val& overrides, const val& options, bool trace) {
  return guarded([&] {
    io::ScenarioLoad load = scenario_argument(text, overrides, options);
    const Scenario& s = load.scenario;
    const PlanResult result = plan_scenario(s, trace);  // set-up within planner.time_limit_ms, as in the CLI

    val out = parse_json_text(io::plan_result_to_string(result, s, kPlanLabel, -1));
    std::vector<double> xyt;
    xyt.reserve(3 * result.path.waypoints.size());
    for (const Waypoint& w : result.path.waypoints) xyt.insert(xyt.end(), {w.pose.x, w.pose.y, w.pose.theta});
    out.set("waypointArray", val::global("Float64Array").new_(emscripten::typed_memory_view(xyt.size(), xyt.data())));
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
    const World world(s.map, s.robot);
    const HybridAStar planner(world, s.planner);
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
  return out;
}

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

}  // namespace

EMSCRIPTEN_BINDINGS(quadsteer) {
  using emscripten::function;
  function("version", &version);
  function("validateScenario", &validate_1);
  function("validateScenario", &validate_scenario);
  function("plan", &plan_1);
  function("plan", &plan_2);
  function("plan", &plan_3);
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
}
