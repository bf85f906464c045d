// Multi-modal analytic curves (paper, "Multi-Modal Reeds-Shepp Curves"): the obstacle-free connection
// of two poses within one motion mode, used as the heuristic and for the terminal connection.
//   ackermann  Reeds–Shepp with κ = 2·tan(φmax)/L
//   lateral    Reeds–Shepp in the frame θ − π/2 (the body's right side leads), κ = 2·tan(φmax)/W
//   parallel   heading fixed; only when the headings agree (within a tolerance the caller gives); from rest a
//              straight translation, with the wheels already rolling in direction ψ the shortest
//              turn-then-straight path with κ = φ̇max/v_ref
//   spin       rotation in place; only when the positions coincide; length = wheels' arc |Δθ|·√(L²+W²)/2
// Each mode's curve comes in two flavours: the shortest (the paper's curve, shown by the curve explorer) and
// the cheapest under the planner's cost model (what the heuristic prices and the terminal connection tries).
// Conventions and their reasons: docs/curves.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "quadsteer/curves/reeds_shepp.hpp"
#include "quadsteer/kinematics/cost.hpp"
#include "quadsteer/kinematics/motion.hpp"

namespace quadsteer {

struct ModalCurve {
  Mode mode = Mode::ackermann;
  bool exists = false;
  double length = 0.0;  ///< Σ piece lengths [m]
  double cost = 0.0;    ///< the planner's g(n) increment over the curve (kinematics/cost.hpp), without any switch
  std::string word;     ///< "L+S+R-" for the Reeds–Shepp modes, "S"/"CS" for parallel, "spin"
  std::vector<MotionPiece> pieces;
  Pose start;  ///< where the curve begins (a curve of no pieces ends there too)

  Pose end() const;
};

/// Which of a mode's curves connect() builds.
enum class CurveChoice {
  shortest,  ///< the least length (the paper's Reeds–Shepp curve)
  cheapest,  ///< the least cost under the cost model, the arriving motion's junction included
};

class ModalConnector {
 public:
  /// Position tolerance under which a spin connects two poses [m].
  static constexpr double kSpinPositionTolerance = 1e-6;
  /// Headings this close count as equal for a parallel curve: rounding, not tolerance [rad].
  static constexpr double kParallelHeadingSlack = 1e-9;

  /// With `time_limits`, the cheapest curves are the quickest instead (the time objective): Reeds–Shepp words are
  /// priced by an estimate of their driving time within those limits — 1/v_max a metre, and at every junction where
  /// the steer changes or the direction reverses a stop (v_max/a_max) and the wheels' turn at φ̇max — and a parallel
  /// or spin curve by its length at v_max. The estimate picks words; the planner times the chosen ones exactly
  /// (kinematics/drive_time.hpp). ModalCurve::cost stays the cost model's.
  ModalConnector(const Robot& robot, const CostWeights& weights,
                 const std::optional<MotionLimits>& time_limits = std::nullopt);

  /// One curve of `mode` from `from` to `to`. `previous` is the motion arriving at `from` in the same
  /// mode (steer-change and direction-change costs at the junction; parallel's rolling direction);
  /// nullopt when the robot is at rest there (start, or right after a switch). A parallel curve exists when
  /// the headings differ by at most `heading_tolerance` (and ends with `from`'s heading).
  ModalCurve connect(Mode mode, const Pose& from, const Pose& to, const std::optional<Motion>& previous = std::nullopt,
                     CurveChoice choice = CurveChoice::shortest, double heading_tolerance = 0.0) const;

  /// Up to `count` (≤ rs::kMaxCheapest) of the mode's cheapest curves, cheapest first, appended to `out`: distinct
  /// Reeds–Shepp words for ackermann and lateral, the one curve of parallel and spin.
  void cheapest(Mode mode, const Pose& from, const Pose& to, const std::optional<Motion>& previous,
                double heading_tolerance, int count, std::vector<ModalCurve>& out) const;

  /// The cost of the cheapest curve from rest (fast; +inf when the mode cannot connect the poses). For
  /// parallel this is the straight distance, a lower bound for any rolling direction.
  double cheapest_cost(Mode mode, const Pose& from, const Pose& to, double heading_tolerance = 0.0) const;

  /// The shortest curve's length only (fast; +inf when the mode cannot connect the poses).
  double length(Mode mode, const Pose& from, const Pose& to, double heading_tolerance = 0.0) const;

  const Robot& robot() const { return robot_; }
  const CostModel& cost_model() const { return cost_; }

 private:
  const rs::ReedsShepp& solver(Mode mode) const { return mode == Mode::lateral ? lateral_rs_ : ackermann_rs_; }
  /// The cost model on `mode`'s Reeds–Shepp arcs and lines, from rest.
  const rs::Pricing& rest_pricing(Mode mode) const {
    return mode == Mode::lateral ? lateral_pricing_ : ackermann_pricing_;
  }
  rs::Pricing pricing(Mode mode, const std::optional<Motion>& previous) const;
  ModalCurve reeds_shepp_curve(Mode mode, const Pose& from, const rs::Path& path) const;
  ModalCurve parallel_curve(const Pose& from, const Pose& to, const std::optional<Motion>& previous,
                            double heading_tolerance) const;
  ModalCurve spin_curve(const Pose& from, const Pose& to) const;
  void finish(ModalCurve& curve, const std::optional<Motion>& previous) const;

  Robot robot_;
  CostModel cost_;
  rs::ReedsShepp ackermann_rs_;
  rs::ReedsShepp lateral_rs_;
  rs::Pricing ackermann_pricing_;  ///< the cost model on the Reeds–Shepp arcs and lines, from rest
  rs::Pricing lateral_pricing_;
  double parallel_price_per_metre_ = 1.0;  ///< cheapest_cost of a parallel or spin curve per metre
};

/// The pose in the lateral mode's virtual frame (forward axis = the body's right side), and back.
inline Pose to_lateral_frame(const Pose& p) { return {p.x, p.y, normalize_angle(p.theta - kPi / 2)}; }
inline Pose from_lateral_frame(const Pose& p) { return {p.x, p.y, normalize_angle(p.theta + kPi / 2)}; }

}  // namespace quadsteer
