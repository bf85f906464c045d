// The portable trigonometry (core/include/quadsteer/common/portable_math.hpp) against long-double references computed by
// the C library, and the C library's conventions at the edges (signed zeros, infinities, NaN, |x| > 1). That the
// bits are the same natively and in WebAssembly is checked where both run: tests/node/parity.test.mjs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "quadsteer/common/portable_math.hpp"

namespace quadsteer {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The distance in units in the last place between two finite doubles.
std::int64_t ulps_between(double a, double b) {
  const auto ordered = [](double d) {
    std::int64_t i;
    std::memcpy(&i, &d, sizeof d);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

/// The long-double value rounded to double: the correctly rounded result but for double rounding (≤ ½ ulp more).
double reference(long double v) { return static_cast<double>(v); }

struct Sweep {
  std::mt19937_64 rng{20261221};
  /// Magnitudes spread over 10^-4 … 10^4 with either sign: small arguments and many turns alike.
  double spread() {
    const double magnitude = std::pow(10.0, std::uniform_real_distribution<double>(-4.0, 4.0)(rng));
    return std::uniform_int_distribution<int>(0, 1)(rng) ? magnitude : -magnitude;
  }
  double unit() { return std::uniform_real_distribution<double>(-1.0, 1.0)(rng); }
};

TEST(PortableMath, SinCosAndTanAreWithinOneOrTwoUlpsOfTheLongDoubleValues) {
  Sweep sweep;
  for (int i = 0; i < 200000; ++i) {
    const double x = sweep.spread();
    const long double lx = x;
    double s, c;
    portable::sin_cos(x, s, c);
    ASSERT_LE(ulps_between(s, reference(std::sin(lx))), 1) << "sin " << x;
    ASSERT_LE(ulps_between(c, reference(std::cos(lx))), 1) << "cos " << x;
    ASSERT_EQ(s, portable::sin(x));
    ASSERT_EQ(c, portable::cos(x));
    ASSERT_LE(ulps_between(portable::tan(x), reference(std::tan(lx))), 2) << "tan " << x;
  }
}

TEST(PortableMath, InverseFunctionsAreWithinOneUlpOfTheLongDoubleValues) {
  Sweep sweep;
  for (int i = 0; i < 200000; ++i) {
    const double x = sweep.spread(), y = sweep.spread(), u = sweep.unit();
    ASSERT_LE(ulps_between(portable::atan(x), reference(std::atan(static_cast<long double>(x)))), 1) << "atan " << x;
    ASSERT_LE(ulps_between(portable::atan2(y, x), reference(std::atan2(static_cast<long double>(y), x))), 1)
        << "atan2 " << y << ", " << x;
    ASSERT_LE(ulps_between(portable::asin(u), reference(std::asin(static_cast<long double>(u)))), 1) << "asin " << u;
    ASSERT_LE(ulps_between(portable::acos(u), reference(std::acos(static_cast<long double>(u)))), 1) << "acos " << u;
  }
}

TEST(PortableMath, AsinAndAcosAreAccurateAtTheirBranchPoints) {
  for (const double centre : {-1.0, -0.975, -0.5, 0.0, 0.5, 0.975, 1.0}) {
    double x = centre;
    for (int i = 0; i < 2000; ++i) {
      for (const double v : {x, -x}) {
        if (std::fabs(v) > 1.0) continue;
        const long double lv = v;
        ASSERT_LE(ulps_between(portable::asin(v), reference(std::asin(lv))), 1) << "asin " << v;
        ASSERT_LE(ulps_between(portable::acos(v), reference(std::acos(lv))), 1) << "acos " << v;
      }
      x = std::nextafter(x, centre < 0.5 ? 2.0 : -2.0);
    }
  }
}

TEST(PortableMath, ArgumentsNearMultiplesOfAQuarterTurnKeepTheirAbsoluteAccuracy) {
  // Where sin or cos crosses zero the reduction's cancellation is largest; the planner needs absolute accuracy.
  for (int k = -400; k <= 400; ++k) {
    const double x = k * (3.14159265358979323846 / 2);
    for (const double dx : {0.0, 1e-12, -1e-9}) {
      const long double lx = static_cast<long double>(x + dx);
      EXPECT_NEAR(portable::sin(x + dx), static_cast<double>(std::sin(lx)), 1e-15) << k;
      EXPECT_NEAR(portable::cos(x + dx), static_cast<double>(std::cos(lx)), 1e-15) << k;
    }
  }
}

TEST(PortableMath, ClosedFormValues) {
  const double pi = 3.14159265358979323846;
  EXPECT_EQ(portable::atan2(1.0, 1.0), pi / 4);
  EXPECT_EQ(portable::atan2(0.0, -1.0), pi);
  EXPECT_EQ(portable::atan2(-1.0, 0.0), -pi / 2);
  EXPECT_EQ(portable::acos(-1.0), pi);
  EXPECT_EQ(portable::acos(1.0), 0.0);
  EXPECT_EQ(portable::asin(1.0), pi / 2);
  EXPECT_EQ(portable::atan(1.0), pi / 4);
  EXPECT_LE(ulps_between(portable::sin(pi / 6), 0.5), 1);
  EXPECT_LE(ulps_between(portable::cos(pi / 3), 0.5), 1);
  EXPECT_LE(ulps_between(portable::tan(pi / 4), 1.0), 1);
  EXPECT_EQ(portable::hypot(3.0, 4.0), 5.0);
}

TEST(PortableMath, EdgesFollowTheCLibrary) {
  const double specials[] = {0.0, -0.0, 1.0, -1.0, kInf, -kInf, 1e-300, -1e300};
  for (const double y : specials) {
    for (const double x : specials) {
      const double ours = portable::atan2(y, x), libc = std::atan2(y, x);
      EXPECT_EQ(std::signbit(ours), std::signbit(libc)) << y << ", " << x;
      EXPECT_LE(ulps_between(ours, libc), 1) << y << ", " << x;
    }
  }
  EXPECT_TRUE(std::signbit(portable::sin(-0.0)));
  EXPECT_TRUE(std::signbit(portable::tan(-0.0)));
  EXPECT_TRUE(std::signbit(portable::atan(-0.0)));
  EXPECT_TRUE(std::signbit(portable::asin(-0.0)));
  EXPECT_EQ(portable::cos(-0.0), 1.0);
  EXPECT_EQ(portable::atan(kInf), std::atan(kInf));
  EXPECT_EQ(portable::atan(-kInf), std::atan(-kInf));
  for (const double bad : {kInf, -kInf, kNaN}) {
    EXPECT_TRUE(std::isnan(portable::sin(bad)));
    EXPECT_TRUE(std::isnan(portable::cos(bad)));
    EXPECT_TRUE(std::isnan(portable::tan(bad)));
  }
  EXPECT_TRUE(std::isnan(portable::atan(kNaN)));
  EXPECT_TRUE(std::isnan(portable::atan2(kNaN, 1.0)));
  EXPECT_TRUE(std::isnan(portable::atan2(1.0, kNaN)));
  EXPECT_TRUE(std::isnan(portable::asin(1.0000000000000002)));
  EXPECT_TRUE(std::isnan(portable::acos(-1.5)));
  EXPECT_TRUE(std::isnan(portable::asin(kNaN)));
}

TEST(PortableMath, HugeArgumentsGiveFiniteValuesInRange) {
  for (const double x : {1.5e6, -3e9, 1e15, 1e300}) {
    double s, c;
    portable::sin_cos(x, s, c);
    EXPECT_LE(std::fabs(s), 1.0) << x;
    EXPECT_LE(std::fabs(c), 1.0) << x;
    EXPECT_NEAR(s * s + c * c, 1.0, 1e-15) << x;
  }
}

}  // namespace
}  // namespace quadsteer
