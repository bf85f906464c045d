// libFuzzer target 3: the analytic curves on arbitrary doubles. Poses may be anything (NaN, ±inf, 1e300); the
// robot is any within the accepted ranges (common/limits.hpp). Nothing may crash or trip a sanitizer, and for finite
// poses within 1e6 m every curve that exists must end where it was asked to, with a finite, non-negative length
// and cost; the Reeds–Shepp distance must equal the shortest path's length bit for bit (reeds_shepp.hpp).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/curves/reeds_shepp.hpp"

namespace {

using namespace quadsteer;

class Doubles {
 public:
  Doubles(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  double next() {
    double v = 0.0;
    if (pos_ + sizeof v <= size_) std::memcpy(&v, data_ + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  /// A value in `range`, whatever the bytes.
  double in(const limits::Range& range) {
    const double v = next();
    if (!std::isfinite(v)) return range.lo;
    return range.lo + std::fmod(std::abs(v), range.hi - range.lo);
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

[[noreturn]] void violated(const char* what, Mode mode, const Pose& from, const Pose& to) {
  std::fprintf(stderr, "%s (mode %d, from %.17g %.17g %.17g to %.17g %.17g %.17g)\n", what, static_cast<int>(mode),
               from.x, from.y, from.theta, to.x, to.y, to.theta);
  std::abort();
}

bool modest(const Pose& p) {
  return std::isfinite(p.theta) && std::abs(p.theta) <= 1e6 && std::abs(p.x) <= 1e6 && std::abs(p.y) <= 1e6;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Doubles d(data, size);
  RobotParams params;
  params.wheelbase = d.in(limits::kAxleSpacing);
  params.track = d.in(limits::kAxleSpacing);
  params.max_steer = deg_to_rad(d.in(limits::kMaxSteerDeg));
  params.max_steer_rate = deg_to_rad(d.in(limits::kMaxSteerRateDeg));
  params.v_ref = d.in(limits::kSpeed);
  const Robot robot(params);
  const Pose from{d.next(), d.next(), d.next()};
  const Pose to{d.next(), d.next(), d.next()};
  const double heading_tolerance = d.in({0.0, kPi});

  const ModalConnector connector(robot, CostWeights{});
  const bool check = modest(from) && modest(to);
  const double scale = 1.0 + std::hypot(to.x - from.x, to.y - from.y);
  for (const Mode mode : kAllModes) {
    const ModalCurve curve = connector.connect(mode, from, to, std::nullopt, CurveChoice::cheapest, heading_tolerance);
    std::vector<ModalCurve> cheapest;
    connector.cheapest(mode, from, to, std::nullopt, heading_tolerance, rs::kMaxCheapest, cheapest);
    (void)connector.cheapest_cost(mode, from, to, heading_tolerance);
    (void)connector.length(mode, from, to, heading_tolerance);
    if (!check) continue;
    cheapest.push_back(curve);
    for (const ModalCurve& c : cheapest) {
      if (!c.exists) continue;
      if (!(std::isfinite(c.length) && c.length >= 0.0 && std::isfinite(c.cost) && c.cost >= 0.0))
        violated("a curve with a non-finite or negative length or cost", mode, from, to);
      const Pose end = c.end();
      if (std::hypot(end.x - to.x, end.y - to.y) > 1e-6 * scale) violated("a curve ends away from its goal", mode, from, to);
      const double heading_error = std::abs(angle_difference(end.theta, to.theta));
      if (mode != Mode::parallel && heading_error > 1e-6) violated("a curve ends at another heading", mode, from, to);
      if (mode == Mode::parallel && heading_error > heading_tolerance + 1e-6)
        violated("a parallel curve ends outside the heading tolerance", mode, from, to);
    }
  }
  const rs::ReedsShepp rs(1.0 / robot.max_curvature(Mode::ackermann));
  const double distance = rs.distance(from, to);
  if (check && !(distance == rs.shortest(from, to).length)) violated("distance() differs from shortest()", Mode::ackermann, from, to);
  return 0;
}
