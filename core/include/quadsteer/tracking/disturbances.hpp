// The disturbances a tracked robot meets, drawn from a seeded generator so that a seed gives the same run natively
// and in WebAssembly: each wheel's steering offset (a calibration error, constant for the run), each wheel's slip
// (the ground moving slower than the rim) and the pose estimate's error, both slowly varying (first-order
// Gauss–Markov processes, as a localisation filter's output drifts rather than jumps), and each steering actuator's
// lag differing from the one the controller compensates (a model error). docs/tracking.md has the
// presets and why they were chosen.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace quadsteer::tracking {

/// The presets of `quadsteer track --noise`.
enum class NoiseLevel { none, moderate, high };
std::string_view noise_name(NoiseLevel level);  ///< "none", "default", "high"
std::optional<NoiseLevel> noise_from_name(std::string_view name);

/// Standard deviations of the disturbances (0: none of that kind).
struct Disturbances {
  double steer_offset = 0.0;    ///< each wheel's constant steering offset [rad]
  double slip_mean = 0.0;       ///< each wheel's mean slip, a fraction of its rim speed lost
  double slip = 0.0;            ///< the slip's variation about its mean (stationary σ of the process)
  double position_noise = 0.0;  ///< the pose estimate's error along x and along y (stationary σ) [m]
  double heading_noise = 0.0;   ///< the pose estimate's heading error (stationary σ) [rad]
  double lag_mismatch = 0.0;    ///< each wheel's steering lag is the controller's model × (1 ± this), drawn uniformly
  double correlation_time = 0.2;  ///< of the slip and estimate processes [s]
};

/// none: all zero; default: 0.5° offsets, 2 ± 1 % slip, 5 mm and 0.3° estimate error, steering lags 20 % off the
/// controller's model; high: three times those.
Disturbances disturbances_for(NoiseLevel level);

/// splitmix64 (Steele, Lea and Flood 2014): a tiny generator whose output is the same on every platform, with
/// normal variates made from additions only (Irwin–Hall: the sum of 12 uniforms less 6), so that no library
/// function whose last bit differs between C libraries enters a run.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform();   ///< in [0, 1)
  double normal();    ///< mean 0, variance 1 (support ±6)

 private:
  std::uint64_t state_;
};

/// A first-order Gauss–Markov process x' = −x/τ + noise, sampled every dt, with stationary standard deviation σ:
/// x ← a·x + σ·√(1 − a²)·n, a = (1 − dt/2τ)/(1 + dt/2τ) (no exp, for the same bits everywhere).
class DriftingValue {
 public:
  DriftingValue() = default;
  DriftingValue(double sigma, double correlation_time, double dt, SeededRandom& random);
  double value() const { return value_; }
  double advance(SeededRandom& random);

 private:
  double decay_ = 0.0;
  double kick_ = 0.0;
  double value_ = 0.0;
};

}  // namespace quadsteer::tracking
