#include "quadsteer/tracking/disturbances.hpp"

#include <cmath>

#include "quadsteer/kinematics/geometry.hpp"

namespace quadsteer::tracking {

std::string_view noise_name(NoiseLevel level) {
  switch (level) {
    case NoiseLevel::none: return "none";
    case NoiseLevel::moderate: return "default";
    case NoiseLevel::high: return "high";
  }
  return "";
}

std::optional<NoiseLevel> noise_from_name(std::string_view name) {
  for (const NoiseLevel level : {NoiseLevel::none, NoiseLevel::moderate, NoiseLevel::high})
    if (noise_name(level) == name) return level;
  return std::nullopt;
}

Disturbances disturbances_for(NoiseLevel level) {
  Disturbances d;
  if (level == NoiseLevel::none) return d;
  const double scale = level == NoiseLevel::high ? 3.0 : 1.0;
  d.steer_offset = scale * deg_to_rad(0.5);
  d.slip_mean = scale * 0.02;
  d.slip = scale * 0.01;
  d.position_noise = scale * 0.005;
  d.heading_noise = scale * deg_to_rad(0.3);
  d.lag_mismatch = scale * 0.2;
  return d;
}

std::uint64_t SeededRandom::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double SeededRandom::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double SeededRandom::normal() {
  double sum = 0.0;
  for (int i = 0; i < 12; ++i) sum += uniform();
  return sum - 6.0;
}

DriftingValue::DriftingValue(double sigma, double correlation_time, double dt, SeededRandom& random) {
  const double half = dt / (2.0 * correlation_time);
  decay_ = (1.0 - half) / (1.0 + half);
  kick_ = sigma * std::sqrt(1.0 - decay_ * decay_);
  value_ = sigma * random.normal();  // drawn from the stationary distribution: no warm-up transient
}

double DriftingValue::advance(SeededRandom& random) {
  value_ = decay_ * value_ + kick_ * random.normal();
  return value_;
}

}  // namespace quadsteer::tracking
