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

json cost_terms_json(const CostTerms& t) {
  return {{"length", t.length},
          {"reverse", t.reverse},
          {"steer", t.steer},
          {"steer_change", t.steer_change},
          {"direction_change", t.direction_change},
          {"switch", t.mode_switch}};
}

/// +inf (nothing left to bound) as null: JSON has no infinity.
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json search_json(const SearchReport& s) {
  json j = {{"modes", modes_json(s.modes)},
            {"expansions", s.expansions},
            {"found", s.found},
            {"stopped_by", std::string(stop_name(s.stopped_by))},
            {"converged", s.converged},
            {"lower_bound", finite_or_null(s.lower_bound)}};
  if (s.found) {
    j["first_solution"] = {{"cost", s.first_cost}, {"expansions", s.first_expansions}};
    j["best_cost"] = s.best_cost;
  }
  return j;
}

json metrics_json(const PlanResult& r) {
  const PathMetrics& m = r.path.metrics;
  json j = {{"length", m.length},
            {"cost", m.cost},
            {"cost_terms", cost_terms_json(m.cost_terms)},
            {"switches", m.switches},
            {"reversals", m.reversals},
            {"expansions", r.expansions},
            {"time_ms", r.time_ms},
            {"stopped_by", std::string(stop_name(r.stopped_by()))},
            {"converged", r.converged()}};
  if (r.success) {
    j["first_solution"] = {{"cost", r.first_cost}, {"expansions", r.first_expansions}};
    j["produced_by"] = source_name(r.source);
  }
  return j;
}

json segments_json(const Path& path) {
  json out = json::array();
  for (const PathSegment& s : path.segments)
    out.push_back({{"mode", name_of(s.mode)},
                   {"direction", s.direction},
                   {"length", s.length},
                   {"cost", s.cost_terms.total()},
                   {"cost_terms", cost_terms_json(s.cost_terms)}});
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
  if (!result.message.empty()) j["message"] = result.message;
  j["scenario"] = scenario.name;
  if (!label.empty()) j["label"] = label;
  j["modes"] = modes_json(scenario.planner.modes);
  j["metrics"] = metrics_json(result);
  // No search runs when the start or goal already rules the request out.
  const bool searched = result.reason != FailureReason::start_in_collision &&
                        result.reason != FailureReason::goal_in_collision && result.reason != FailureReason::out_of_map;
  if (searched) {
    j["searches"] = {{"main", search_json(result.search)}};
    if (result.single_mode) j["searches"]["single_mode"] = search_json(*result.single_mode);
  }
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
