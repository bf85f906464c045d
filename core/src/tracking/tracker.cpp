#include "quadsteer/tracking/tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/trajectory/clearance.hpp"

namespace quadsteer::tracking {

namespace {

using trajectory::TrajectorySample;

/// The world direction the reference's errors are measured in: its direction of motion while it drives (the mode's
/// forward axis, turned by parallel's travel direction, reversed when it backs up), the mode's forward axis at rest and
/// in spin.
double travel_frame(const TrajectorySample& reference) {
  const double theta = reference.pose.theta;
  const double reverse = reference.direction < 0 ? kPi : 0.0;
  switch (reference.mode) {
    case Mode::ackermann: return theta + reverse;
    case Mode::lateral: return theta - kPi / 2 + reverse;
    case Mode::parallel: return theta + reference.steer + reverse;
    case Mode::spin: return theta;
  }
  return theta;
}

/// Running sums of |error| and their maxima.
struct ErrorAccumulator {
  ErrorStats stats;
  void add(const TrackingError& e) {
    ErrorStats& s = stats;
    ++s.steps;
    s.mean_lateral += std::abs(e.lateral);
    s.mean_longitudinal += std::abs(e.longitudinal);
    s.mean_heading += std::abs(e.heading);
    s.max_lateral = std::max(s.max_lateral, std::abs(e.lateral));
    s.max_longitudinal = std::max(s.max_longitudinal, std::abs(e.longitudinal));
    s.max_heading = std::max(s.max_heading, std::abs(e.heading));
  }
  ErrorStats finished() const {
    ErrorStats s = stats;
    if (s.steps > 0) {
      s.mean_lateral /= s.steps;
      s.mean_longitudinal /= s.steps;
      s.mean_heading /= s.steps;
    }
    return s;
  }
};

/// The trajectory's switch points: where a segment with mode switches before it begins.
std::vector<Vec2> switch_points(const trajectory::Trajectory& trajectory) {
  std::vector<Vec2> out;
  for (const trajectory::TrajectorySegment& seg : trajectory.segments)
    if (seg.drive.switches_before > 0) out.push_back(seg.drive.start_pose.position());
  return out;
}

bool near_any(const std::vector<Vec2>& points, const Vec2& p, double radius) {
  return std::any_of(points.begin(), points.end(), [&](const Vec2& q) { return (q - p).norm() <= radius; });
}

/// The disturbances of one run, drawn in a fixed order from the seed.
class DisturbanceDraw {
 public:
  DisturbanceDraw(const Disturbances& d, std::uint64_t seed, double dt) : d_(d), random_(seed) {
    for (double& offset : offsets_) offset = d.steer_offset * random_.normal();
    for (double& scale : lag_scale_) scale = 1.0 + d.lag_mismatch * (2.0 * random_.uniform() - 1.0);
    for (DriftingValue& slip : slip_) slip = DriftingValue(d.slip, d.correlation_time, dt, random_);
    for (DriftingValue& error : estimate_) error = DriftingValue(1.0, d.correlation_time, dt, random_);
  }
  const std::array<double, 4>& offsets() const { return offsets_; }
  const std::array<double, 4>& lag_scale() const { return lag_scale_; }
  std::array<double, 4> slip() const {
    std::array<double, 4> out{};
    for (int i = 0; i < 4; ++i) out[i] = std::clamp(d_.slip_mean + slip_[i].value(), -0.5, 0.9);
    return out;
  }
  Pose estimate(const Pose& truth) const {
    return {truth.x + d_.position_noise * estimate_[0].value(), truth.y + d_.position_noise * estimate_[1].value(),
            normalize_angle(truth.theta + d_.heading_noise * estimate_[2].value())};
  }
  void advance() {
    for (DriftingValue& slip : slip_) slip.advance(random_);
    for (DriftingValue& error : estimate_) error.advance(random_);
  }

 private:
  Disturbances d_;
  SeededRandom random_;
  std::array<double, 4> offsets_{};
  std::array<double, 4> lag_scale_{};
  std::array<DriftingValue, 4> slip_{};
  std::array<DriftingValue, 3> estimate_{};
};


/// Scales every wheel's speed by one factor so that the fastest stays within `limit`: the wheels keep their common
/// centre of rotation (one wheel clipped alone would turn the body).
void scale_within(WheelCommand& command, double limit) {
  double fastest = 0.0;
  for (const WheelState& w : command) fastest = std::max(fastest, std::abs(w.speed));
  if (fastest <= limit) return;
  for (WheelState& w : command) w.speed *= limit / fastest;
}

/// Throws std::invalid_argument for the first option of `table` outside its range, named `prefix` + its key.
template <class Owner, std::size_t N>
void require_all(const std::string& prefix, const Owner& owner, const RealOption<Owner> (&table)[N]) {
  for (const RealOption<Owner>& option : table) limits::require((prefix + option.key).c_str(), owner.*option.member, option.range);
}

/// Steps between recorded samples: the requested period, coarser when the run would record more than kMaxSamples.
int sample_stride(double sample_period, double dt, double steps) {
  const int stride = std::max(1, saturating_int(std::round(sample_period / dt)));
  return std::max(stride, saturating_int(std::ceil(steps / trajectory::kMaxSamples)));
}

}  // namespace

void require_accepted(const TrackingOptions& o) {
  require_all("tracking.", o, kRealOptions);
  if (o.push.enabled) require_all("tracking.push.", o.push, kPushOptions);
  const ControllerGains& g = o.gains;
  require_all("tracking.gains.", g, kGainOptions);
  if (!(g.stop_misalignment > g.slow_misalignment))
    throw std::invalid_argument("tracking.gains.stop_misalignment: must be above slow_misalignment");
}

TrackingError tracking_error(const TrajectorySample& reference, const Pose& pose) {
  double s, c;
  sin_cos(travel_frame(reference), s, c);
  const double dx = pose.x - reference.pose.x, dy = pose.y - reference.pose.y;
  return {c * dx + s * dy, -s * dx + c * dy, angle_difference(pose.theta, reference.pose.theta)};
}

TrackingResult track(const trajectory::Trajectory& trajectory, const World& world, const TrackingOptions& options) {
  require_accepted(options);
  const auto started = std::chrono::steady_clock::now();
  const Robot& robot = world.robot();
  const double dt = 1.0 / options.rate;
  const double planned = trajectory.segments.empty() ? 0.0 : trajectory.segments.back().end_time;
  const double steps = std::min(std::ceil((planned + options.settle_time) / dt), limits::kMaxTrackingSteps);
  const int stride = sample_stride(options.sample_period, dt, steps);

  TrackingResult result;
  result.options = options;
  result.disturbances = disturbances_for(options.noise);
  result.sample_period = stride * dt;
  DisturbanceDraw draw(result.disturbances, options.seed, dt);
  result.steer_offsets = draw.offsets();

  const TrajectorySample first = trajectory::sample_at(trajectory, robot, 0.0);
  const TrajectorySample goal = trajectory::sample_at(trajectory, robot, planned);
  std::array<double, 4> start_angles{};
  for (int i = 0; i < 4; ++i) start_angles[i] = first.wheels[i].angle;
  ActuatorLimits limits{{}, trajectory.limits.steer_rate, options.wheel_speed_factor * trajectory.limits.v_max,
                        options.wheel_acceleration_factor * trajectory.limits.a_max};
  for (int i = 0; i < 4; ++i) limits.steer_time_constant[i] = options.steer_time_constant * draw.lag_scale()[i];
  result.steer_time_constants = limits.steer_time_constant;
  SimulatedRobot sim(robot, limits, first.pose, start_angles, draw.offsets(), dt);

  const std::vector<Vec2> switches = switch_points(trajectory);
  TrackingMetrics& m = result.metrics;
  m.switches = static_cast<int>(switches.size());
  m.planned_time = planned;
  ErrorAccumulator overall, near_switch;
  std::array<ErrorAccumulator, kModeCount> per_mode;
  std::vector<trajectory::TimedPose> poses;
  bool departing = true, pushed = false;
  // The wheel-angle feedback stays below deadbeat for the modelled lag (a wheel with no lag would overshoot).
  ControllerGains gains = options.gains;
  gains.steer_feedback = std::min(gains.steer_feedback, std::max(0.0, options.steer_time_constant / dt - 0.5));
  const FootprintChecker& footprint = world.footprint();

  for (long long step = 0;; ++step) {
    const double t = static_cast<double>(step) * dt;
    if (options.push.enabled && !pushed && t >= options.push.time) {
      sim.displace({options.push.longitudinal, options.push.lateral, options.push.heading});
      pushed = true;
    }
    const TrajectorySample reference = trajectory::sample_at(trajectory, robot, t);
    const Pose& pose = sim.pose();
    const TrackingError error = tracking_error(reference, pose);
    overall.add(error);
    per_mode[static_cast<std::size_t>(reference.mode)].add(error);
    if (near_any(switches, reference.pose.position(), options.switch_radius)) near_switch.add(error);
    poses.push_back({pose, t});
    if (!m.collision && !footprint.is_free(pose)) {
      m.collision = true;
      m.collision_time = t;
    }

    RobotEstimate estimate{draw.estimate(pose), {}};
    for (int i = 0; i < 4; ++i) estimate.wheel_angles[i] = sim.wheels()[i].angle;
    const double lag = options.steer_time_constant;
    WheelCommand command{};
    if (t < planned && reference.phase == trajectory::Phase::drive) {
      command = drive_command(robot, gains, reference, estimate, lag, dt, departing);
      scale_within(command, limits.wheel_speed);
      departing = departing && std::all_of(command.begin(), command.end(), [](const WheelState& w) { return w.speed == 0.0; });
    } else {
      command = sim.at_rest() ? rest_command(gains, reference, estimate, lag) : WheelCommand{};
      if (!sim.at_rest())  // still rolling to a stop: hold the wheels where they point
        for (int i = 0; i < 4; ++i) command[i] = {sim.wheels()[i].angle, 0.0};
      departing = true;
    }

    const bool ended = t >= planned && sim.at_rest();
    const bool last = ended || static_cast<double>(step) >= steps;
    if (step % stride == 0 || last) {  // and the state where the run ends, so that the samples end where the robot does
      TrackingSample sample{t, pose, reference.mode, error, {}, {}};
      for (int i = 0; i < 4; ++i) {
        sample.commanded[i] = command[i].angle;
        sample.actual[i] = normalize_angle(sim.wheels()[i].angle + draw.offsets()[i]);
      }
      result.samples.push_back(sample);
    }

    if (last) {
      m.settled = ended;
      m.completion_time = t;
      break;
    }
    sim.step(command, draw.slip());
    draw.advance();
  }

  m.overall = overall.finished();
  for (int k = 0; k < kModeCount; ++k) m.per_mode[static_cast<std::size_t>(k)] = per_mode[static_cast<std::size_t>(k)].finished();
  m.near_switches = near_switch.finished();
  m.goal_position_error = (sim.pose().position() - goal.pose.position()).norm();
  m.goal_heading_error = std::abs(angle_difference(sim.pose().theta, goal.pose.theta));
  const trajectory::ClosestApproach closest = trajectory::closest_approach(footprint, poses);
  m.min_clearance = closest.clearance;
  m.min_clearance_time = closest.t;
  m.success = !m.collision && m.settled && m.goal_position_error <= options.goal_tolerance;
  m.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace quadsteer::tracking
