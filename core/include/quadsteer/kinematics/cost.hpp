// The extended accumulated cost g(n) of the paper ("Cost and Heuristic Functions"), applied to motions:
//   per step   Δs + C_reverse·[d = −1] + C_steer·|φ| + C_steer-change·|Δφ| + C_direction-change·[d ≠ d_prev]
//   per switch C_switch (all other terms zero at a switch node).
// The search always steps Δs; analytic curves are cut into Δs steps with a shorter last one, whose
// per-step terms (reverse, steer) are scaled by its length/Δs. Conventions for each mode are in
// docs/planner.md: C_reverse applies to Ackermann only (sideways travel has no preferred sense), parallel's
// φ is a travel direction (no C_steer, C_steer-change on its wrapped change), spin has neither steer nor
// direction penalties.
#pragma once

#include <optional>

#include "quadsteer/kinematics/drive_time.hpp"
#include "quadsteer/kinematics/motion.hpp"

namespace quadsteer {

/// Per-step weights of the extended g(n) (paper eq. for g(n), Table II).
struct CostWeights {
  double reverse = 2.0;           ///< C_reverse, per step driven with d = −1
  double steer = 1.0;             ///< C_steer, times |φ| [rad] per step
  double steer_change = 1.0;      ///< C_steer-change, times |Δφ| [rad] between consecutive steps
  double direction_change = 1.0;  ///< C_direction-change, once per change of d
};

/// A cost split by the term of g(n) that charged it; total() is the cost.
struct CostTerms {
  double length = 0.0;            ///< Σ Δs: metres travelled (spin: the wheels' arc)
  double reverse = 0.0;           ///< C_reverse per Δs driven in Ackermann reverse
  double steer = 0.0;             ///< C_steer·|φ| per Δs
  double steer_change = 0.0;      ///< C_steer-change·|Δφ|
  double direction_change = 0.0;  ///< C_direction-change per cusp
  double mode_switch = 0.0;       ///< C_switch per mode switch

  /// The sum, always added in this order, so a reader that adds the terms in it gets the same number.
  double total() const { return length + reverse + steer + steer_change + direction_change + mode_switch; }
  CostTerms& operator+=(const CostTerms& o);
};

class CostModel {
 public:
  /// `drive_speed`: the v_max that driving times (PathMetrics::drive_time, the time objective) are taken at; the
  /// robot's v_ref when absent. The trajectory's v_max, so that a plan's time is the one its trajectory drives.
  CostModel(const CostWeights& weights, const Robot& robot, const std::optional<double>& drive_speed = std::nullopt);

  const CostWeights& weights() const { return weights_; }
  const MotionLimits& drive_limits() const { return drive_limits_; }
  double step_length() const { return step_length_; }

  /// C_switch, with the acceleration part halved at the start node (the robot is already at rest).
  double switch_cost(bool at_start) const { return at_start ? start_switch_cost_ : switch_cost_; }

  /// The terms of one motion piece following `previous` (nullopt at the start or right after a mode switch:
  /// the robot is at rest with its wheels re-oriented, so no steer-change or direction-change is charged).
  /// Length-proportional terms are charged per Δs of travel, so a search step of exactly Δs costs exactly
  /// the paper's per-step g(n) increment. A parallel arc also pays C_steer-change for its course turn.
  CostTerms piece_terms(const MotionPiece& piece, const std::optional<Motion>& previous) const;
  double piece_cost(const MotionPiece& piece, const std::optional<Motion>& previous) const {
    return piece_terms(piece, previous).total();
  }

 private:
  CostWeights weights_;
  double step_length_;
  double switch_cost_;
  double start_switch_cost_;
  MotionLimits drive_limits_;
};

}  // namespace quadsteer
