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

json metrics_json(const PlanResult& r, Objective objective) {
  const PathMetrics& m = r.path.metrics;
  json j = {{"objective", objective_name(objective)},
            {"length", m.length},
            {"cost", m.cost},
            {"drive_time", m.drive_time},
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
    j["lower_bound"] = r.lower_bound;
    j["gap"] = r.gap;
    j["clearance"] = r.clearance;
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

json pose_json(const Pose& p) { return {{"x", p.x}, {"y", p.y}, {"theta", p.theta}}; }

json trace_generated_json(const std::vector<TraceGenerated>& generated) {
  json out = json::array();
  for (const TraceGenerated& n : generated)
    out.push_back({{"x", n.pose.x}, {"y", n.pose.y}, {"theta", n.pose.theta}, {"mode", name_of(n.mode)},
                   {"by", n.by}, {"expanded", n.expanded}, {"left", n.left}});
  return out;
}

json trace_connections_json(const std::vector<TraceConnection>& connections) {
  json out = json::array();
  for (const TraceConnection& c : connections) {
    json points = json::array();
    for (const Pose& p : c.points) points.push_back(pose_json(p));
    out.push_back({{"expansion", c.expansion}, {"mode", name_of(c.mode)}, {"word", c.word}, {"cost", c.cost},
                   {"points", std::move(points)}});
  }
  return out;
}

json trajectory_segment_json(const trajectory::TrajectorySegment& seg) {
  const trajectory::DriveSegment& d = seg.drive;
  return {{"mode", name_of(d.mode)},
          {"direction", d.direction},
          {"mode_before", name_of(seg.mode_before)},
          {"switches", d.switches_before},
          {"in_place", seg.in_place},
          {"smoothing", std::string(trajectory::smoothing_status_name(seg.smoothing))},
          {"start_time", seg.start_time},
          {"dwell", seg.dwell},
          {"depart_time", seg.depart_time()},
          {"end_time", seg.end_time},
          {"raw_duration", seg.raw_duration},
          {"length", seg.length},
          {"max_curvature", seg.max_curvature},
          {"curvature_limit", finite_or_null(seg.curvature_limit)},
          {"start", pose_json(d.start_pose)},
          {"end", pose_json(d.end_pose)}};
}

json trajectory_sample_json(const trajectory::TrajectorySample& x) {
  json wheels = json::array();
  for (const trajectory::WheelSample& w : x.wheels) wheels.push_back({{"angle", w.angle}, {"rate", w.rate}, {"speed", w.speed}});
  return {{"t", x.t},
          {"x", x.pose.x},
          {"y", x.pose.y},
          {"theta", x.pose.theta},
          {"mode", name_of(x.mode)},
          {"direction", x.direction},
          {"phase", std::string(trajectory::phase_name(x.phase))},
          {"segment", x.segment},
          {"s", x.s},
          {"v", x.speed},
          {"a", x.acceleration},
          {"vx", x.twist.vx},
          {"vy", x.twist.vy},
          {"omega", x.twist.omega},
          {"wheels", wheels}};
}

json trajectory_json(const trajectory::Trajectory& t) {
  const trajectory::TrajectoryMetrics& m = t.metrics;
  json segments = json::array(), samples = json::array();
  for (const trajectory::TrajectorySegment& seg : t.segments) segments.push_back(trajectory_segment_json(seg));
  for (const trajectory::TrajectorySample& x : t.samples) samples.push_back(trajectory_sample_json(x));
  return {{"limits", {{"v_max", t.limits.v_max}, {"a_max", t.limits.a_max}, {"max_steer_rate", t.limits.steer_rate}}},
          {"sample_period", t.sample_period},
          {"requested_sample_period", t.requested_sample_period},
          {"metrics",
           {{"execution_time", m.execution_time},
            {"raw_execution_time", m.raw_execution_time},
            {"length", m.length},
            {"max_speed", m.max_speed},
            {"max_acceleration", m.max_acceleration},
            {"max_wheel_steer_rate", m.max_wheel_steer_rate},
            {"min_clearance", m.min_clearance},
            {"min_clearance_time", m.min_clearance_time},
            {"smoothed_segments", m.smoothed_segments},
            {"time_ms", m.time_ms}}},
          {"segments", segments},
          {"samples", samples}};
}

json refinement_json(const RefinementReport& r) {
  return {{"passes", r.passes},
          {"replaced", r.replaced},
          {"curves_checked", r.curves_checked},
          {"cost_before", r.cost_before},
          {"cost_after", r.cost_after},
          {"drive_time_before", r.drive_time_before},
          {"drive_time_after", r.drive_time_after},
          {"switches_before", r.switches_before},
          {"switches_after", r.switches_after},
          {"reversals_before", r.reversals_before},
          {"reversals_after", r.reversals_after},
          {"stopped_by", r.stopped_by_time ? "time" : "none"},
          {"time_ms", r.time_ms}};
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
  j["metrics"] = metrics_json(result, scenario.planner.objective);
  // No search runs when the start or goal already rules the request out.
  const bool searched = result.reason != FailureReason::start_in_collision &&
                        result.reason != FailureReason::goal_in_collision && result.reason != FailureReason::out_of_map;
  if (searched) {
    j["searches"] = {{"main", search_json(result.search)}};
    if (result.single_mode) j["searches"]["single_mode"] = search_json(*result.single_mode);
  }
  if (result.refinement.ran) j["refinement"] = refinement_json(result.refinement);
  j["segments"] = segments_json(result.path);
  j["waypoints"] = waypoints_json(result.path);
  if (result.trajectory) j["trajectory"] = trajectory_json(*result.trajectory);
  if (!result.trace.empty()) {
    j["trace"] = trace_json(result.trace);
    j["trace_generated"] = trace_generated_json(result.trace_generated);
    j["trace_connections"] = trace_connections_json(result.trace_connections);
  }
  return j;
}

std::string plan_result_to_string(const PlanResult& result, const Scenario& scenario, const std::string& label,
                                  int indent) {
  return plan_result_to_json(result, scenario, label).dump(indent < 0 ? -1 : indent) + "\n";
}

}  // namespace quadsteer::io
