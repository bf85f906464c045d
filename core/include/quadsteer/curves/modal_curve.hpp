// Multi-modal analytic curves (paper, "Multi-Modal Reeds-Shepp Curves"): the obstacle-free connection
// of two poses within one motion mode, used as the heuristic and for the terminal connection.
//   ackermann  Reeds–Shepp with κ = 2·tan(φmax)/L
//   lateral    Reeds–Shepp in the frame θ − π/2 (the body's right side leads), κ = 2·tan(φmax)/W
//   parallel   heading fixed; only within the heading tolerance; from rest a straight translation, with the
//              wheels already rolling in direction ψ the shortest turn-then-straight path with κ = φ̇max/v_ref
//   spin       rotation in place; only when the positions coincide; length = wheels' arc |Δθ|·√(L²+W²)/2
// Conventions and their reasons: docs/curves.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "quadsteer/cost.hpp"
#include "quadsteer/curves/reeds_shepp.hpp"
#include "quadsteer/motion.hpp"

namespace quadsteer {

struct ModalCurve {
  Mode mode = Mode::ackermann;
  bool exists = false;
  double length = 0.0;  ///< Σ piece lengths [m]
  double cost = 0.0;    ///< the planner's g(n) increment over the curve (cost.hpp), without any switch
  std::string word;     ///< "L+S+R-" for the Reeds–Shepp modes, "S"/"CS" for parallel, "spin"
  std::vector<MotionPiece> pieces;

  Pose end() const;
};

class ModalConnector {
 public:
  /// Position tolerance under which a spin connects two poses [m].
  static constexpr double kSpinPositionTolerance = 1e-6;

  ModalConnector(const Robot& robot, const CostWeights& weights, double parallel_heading_tolerance);

  /// The curve of `mode` from `from` to `to`. `previous` is the motion arriving at `from` in the same
  /// mode (steer-change and direction-change costs at the junction; parallel's rolling direction);
  /// nullopt when the robot is at rest there (start, or right after a switch).
  ModalCurve connect(Mode mode, const Pose& from, const Pose& to,
                     const std::optional<Motion>& previous = std::nullopt) const;

  /// The curve's length only (fast; +inf when the mode cannot connect the poses). For parallel this is
  /// the straight distance, a lower bound for any rolling direction.
  double length(Mode mode, const Pose& from, const Pose& to) const;

  const Robot& robot() const { return robot_; }
  const CostModel& cost_model() const { return cost_; }
  double parallel_heading_tolerance() const { return parallel_tolerance_; }

 private:
  ModalCurve reeds_shepp_curve(Mode mode, const Pose& from, const Pose& to) const;
  ModalCurve parallel_curve(const Pose& from, const Pose& to, const std::optional<Motion>& previous) const;
  ModalCurve spin_curve(const Pose& from, const Pose& to) const;
  void finish(ModalCurve& curve, const std::optional<Motion>& previous) const;

  Robot robot_;
  CostModel cost_;
  double parallel_tolerance_;
  rs::ReedsShepp ackermann_rs_;
  rs::ReedsShepp lateral_rs_;
};

/// The pose in the lateral mode's virtual frame (forward axis = the body's right side), and back.
inline Pose to_lateral_frame(const Pose& p) { return {p.x, p.y, normalize_angle(p.theta - kPi / 2)}; }
inline Pose from_lateral_frame(const Pose& p) { return {p.x, p.y, normalize_angle(p.theta + kPi / 2)}; }

}  // namespace quadsteer
