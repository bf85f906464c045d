#include "quadsteer/io/curve_json.hpp"

namespace quadsteer::io {

Path modal_curve_path(const ModalCurve& curve, const Pose& from, const ModalConnector& connector) {
  std::vector<PathElement> elements(curve.pieces.begin(), curve.pieces.end());
  return make_path(from, curve.mode, std::move(elements), connector.robot(), connector.cost_model());
}

nlohmann::json modal_curve_to_json(const ModalCurve& curve, const Pose& from, const ModalConnector& connector) {
  nlohmann::json j;
  j["mode"] = std::string(mode_name(curve.mode));
  j["exists"] = curve.exists;
  if (!curve.exists) return j;
  j["length"] = curve.length;
  j["cost"] = curve.cost;
  j["word"] = curve.word;
  nlohmann::json pieces = nlohmann::json::array();
  for (const MotionPiece& p : curve.pieces) {
    pieces.push_back({{"direction", p.motion.direction},
                      {"steer", p.motion.steer},
                      {"length", p.motion.length},
                      {"yaw_rate", p.yaw_rate},
                      {"course_rate", p.course_rate}});
  }
  j["pieces"] = std::move(pieces);
  nlohmann::json waypoints = nlohmann::json::array();
  for (const Waypoint& w : modal_curve_path(curve, from, connector).waypoints) {
    nlohmann::json wheels = nlohmann::json::array();
    for (const WheelState& s : w.wheels) wheels.push_back({{"angle", s.angle}, {"speed", s.speed}});
    waypoints.push_back({{"x", w.pose.x},
                         {"y", w.pose.y},
                         {"theta", w.pose.theta},
                         {"direction", w.direction},
                         {"steer", w.steer},
                         {"s", w.s},
                         {"wheels", std::move(wheels)}});
  }
  j["waypoints"] = std::move(waypoints);
  return j;
}

}  // namespace quadsteer::io
