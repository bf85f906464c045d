#include "quadsteer/io/result_json.hpp"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

namespace quadsteer::io {

namespace {

using nlohmann::json;

std::string name_of(Mode m) { return std::string(mode_name(m)); }

json modes_json(const std::vector<Mode>& modes) {
  json out = json::array();
  for (const Mode m : modes) out.push_back(name_of(m));
  return out;
}

json metrics_json(const PlanResult& r) {
  const PathMetrics& m = r.path.metrics;
  return {{"length", m.length},   {"cost", m.cost},           {"switches", m.switches},
          {"reversals", m.reversals}, {"expansions", r.expansions}, {"time_ms", r.time_ms}};
}

json segments_json(const Path& path) {
  json out = json::array();
  for (const PathSegment& s : path.segments)
    out.push_back({{"mode", name_of(s.mode)}, {"direction", s.direction}, {"length", s.length}});
  return out;
}

json wheels_json(const WheelStates& wheels) {
  json out = json::array();
  for (const WheelState& w : wheels) out.push_back({{"angle", w.angle}, {"speed", w.speed}});
  return out;
}

json waypoints_json(const Path& path) {
  json out = json::array();
  for (const Waypoint& w : path.waypoints) {
    out.push_back({{"x", w.pose.x},
                   {"y", w.pose.y},
                   {"theta", w.pose.theta},
                   {"mode", name_of(w.mode)},
                   {"direction", w.direction},
                   {"steer", w.steer},
                   {"s", w.s},
                   {"wheels", wheels_json(w.wheels)}});
  }
  return out;
}

json trace_json(const std::vector<TraceNode>& trace) {
  json out = json::array();
  for (const TraceNode& n : trace)
    out.push_back({{"x", n.pose.x}, {"y", n.pose.y}, {"theta", n.pose.theta}, {"mode", name_of(n.mode)},
                   {"parent", n.parent}});
  return out;
}

}  // namespace

nlohmann::json plan_result_to_json(const PlanResult& result, const Scenario& scenario, const std::string& label) {
  json j = json::object();
  j["format_version"] = kResultFormatVersion;
  j["success"] = result.success;
  j["reason"] = std::string(reason_name(result.reason));
  j["scenario"] = scenario.name;
  if (!label.empty()) j["label"] = label;
  j["modes"] = modes_json(scenario.planner.modes);
  j["metrics"] = metrics_json(result);
  j["segments"] = segments_json(result.path);
  j["waypoints"] = waypoints_json(result.path);
  if (!result.trace.empty()) j["trace"] = trace_json(result.trace);
  return j;
}

std::string plan_result_to_string(const PlanResult& result, const Scenario& scenario, const std::string& label,
                                  int indent) {
  return plan_result_to_json(result, scenario, label).dump(indent < 0 ? -1 : indent) + "\n";
}

}  // namespace quadsteer::io
