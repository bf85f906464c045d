#include "quadsteer/common/portable_math.hpp"

#include <cstdint>
#include <cstring>
#include <limits>

namespace quadsteer::portable {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoOverPi = 6.36619772367581382433e-01;
// π/2 as a 33-bit head and the rest: n·kPiOver2Head is exact for |n| < 2^20, so x − n·head loses nothing.
constexpr double kPiOver2Head = 1.57079632673412561417e+00;
constexpr double kPiOver2Tail = 6.07710050650619224932e-11;
constexpr double kPiOver2 = 1.57079632679489655800e+00;
constexpr double kPiOver2Low = 6.12323399573676603587e-17;  // π/2 − kPiOver2
constexpr double kPiOver4 = 7.85398163397448278999e-01;
constexpr double kPi = 3.14159265358979311600e+00;
constexpr double kPiLow = 1.22464679914735317720e-16;       // π − kPi
constexpr double kLargeArgument = 1.0e6;                    // below 2^20·π/2: the reduction is exact
constexpr double kTwoPiDouble = 6.28318530717958647692e+00;

/// sin on [−π/4, π/4], for the reduced argument r + tail.
double sin_kernel(double r, double tail) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double z = r * r;
  const double v = z * r;
  const double p = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  return r - ((z * (0.5 * tail - v * p) - tail) - v * S1);
}

/// cos on [−π/4, π/4], for the reduced argument r + tail.
double cos_kernel(double r, double tail) {
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = r * r;
  const double p = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  const double half_z = 0.5 * z;
  const double w = 1.0 - half_z;
  // 1 − z/2 rounded, plus what the rounding lost, plus the series' remainder: accurate where z/2 is near 1/4.
  return w + (((1.0 - w) - half_z) + (z * p - r * tail));
}

/// a = quadrant·π/2 + (r + tail) with |r + tail| ≤ π/4 (a little more from rounding); returns quadrant mod 4.
int reduce(double a, double& r, double& tail) {
  if (std::fabs(a) > kLargeArgument) a = std::fmod(a, kTwoPiDouble);
  const double n = std::floor(a * kTwoOverPi + 0.5);
  const double head = a - n * kPiOver2Head;  // exact
  const double product = n * kPiOver2Tail;
  r = head - product;
  tail = (head - r) - product;
  const long quadrant = static_cast<long>(n);
  return static_cast<int>(quadrant & 3);
}

/// atan on [0, ∞) by fdlibm's breakpoints: atan(x) = atan(c) + atan((x − c)/(1 + c·x)) for c in {½, 1, 3/2, ∞}.
double atan_nonnegative(double x) {
  static constexpr double kAtanHigh[] = {4.63647609000806093515e-01, 7.85398163397448278999e-01,
                                         9.82793723247329054082e-01, 1.57079632679489655800e+00};
  static constexpr double kAtanLow[] = {2.26987774529616870924e-17, 3.06161699786838301793e-17,
                                        1.39033110312309984516e-17, 6.12323399573676603587e-17};
  static constexpr double T[] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01,
                                 1.42857142725034663711e-01,  -1.11111104054623557880e-01,
                                 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                                 6.66107313738753120669e-02,  -5.83357013379057348645e-02,
                                 4.97687799461593236017e-02,  -3.65315727442169155270e-02,
                                 1.62858201153657823623e-02};
  if (x >= 7.378697629483820646e19) return kPiOver2 + kPiOver2Low;  // 2^66: atan is π/2 to double precision
  int breakpoint;
  double t;
  if (x < 0.4375) {
    if (x < 7.450580596923828125e-9) return x;  // 2^-27: x − x³/3 rounds to x
    breakpoint = -1;
    t = x;
  } else if (x < 0.6875) {
    breakpoint = 0;
    t = (2.0 * x - 1.0) / (2.0 + x);
  } else if (x < 1.1875) {
    breakpoint = 1;
    t = (x - 1.0) / (x + 1.0);
  } else if (x < 2.4375) {
    breakpoint = 2;
    t = (x - 1.5) / (1.0 + 1.5 * x);
  } else {
    breakpoint = 3;
    t = -1.0 / x;
  }
  const double z = t * t;
  const double w = z * z;
  const double odd = z * (T[0] + w * (T[2] + w * (T[4] + w * (T[6] + w * (T[8] + w * T[10])))));
  const double even = w * (T[1] + w * (T[3] + w * (T[5] + w * (T[7] + w * T[9]))));
  if (breakpoint < 0) return t - t * (odd + even);
  return kAtanHigh[breakpoint] - ((t * (odd + even) - kAtanLow[breakpoint]) - t);
}

/// R(z) with asin(x) = x + x·R(x²): fdlibm's rational minimax approximation on [0, ¼].
double asin_ratio(double z) {
  constexpr double P0 = 1.66666666666666657415e-01, P1 = -3.25565818622400915405e-01,
                   P2 = 2.01212532134862925881e-01, P3 = -4.00555345006794114027e-02,
                   P4 = 7.91534994289814532176e-04, P5 = 3.47933107596021167570e-05;
  constexpr double Q1 = -2.40339491173441421878e+00, Q2 = 2.02094576023350569471e+00,
                   Q3 = -6.88283971605453293030e-01, Q4 = 7.70381505559019352791e-02;
  const double p = z * (P0 + z * (P1 + z * (P2 + z * (P3 + z * (P4 + z * P5)))));
  const double q = 1.0 + z * (Q1 + z * (Q2 + z * (Q3 + z * Q4)));
  return p / q;
}

/// `v` with the low 32 bits of its significand cleared: a head whose square is exact.
double without_low_word(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  bits &= 0xffffffff00000000ULL;
  std::memcpy(&v, &bits, sizeof bits);
  return v;
}

}  // namespace

SineCosine sine_cosine(double a) {
  if (!std::isfinite(a)) return {kNaN, kNaN};
  double r, tail;
  const int quadrant = reduce(a, r, tail);
  const double s = a == 0.0 ? a : sin_kernel(r, tail);  // a == 0 keeps the sign of zero
  const double c = cos_kernel(r, tail);
  switch (quadrant) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

double tan(double a) {
  if (!std::isfinite(a)) return kNaN;
  double r, tail;
  const int quadrant = reduce(a, r, tail);
  const double s = sin_kernel(r, tail), c = cos_kernel(r, tail);
  if (a == 0.0) return a;
  return (quadrant & 1) ? -c / s : s / c;
}

double atan(double x) {
  if (std::isnan(x)) return x;
  const double magnitude = atan_nonnegative(std::fabs(x));
  return std::signbit(x) ? -magnitude : magnitude;
}

double atan2(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return x + y;
  const bool y_negative = std::signbit(y);
  const auto with_sign_of_y = [y_negative](double v) { return y_negative ? -v : v; };
  if (y == 0.0) return std::signbit(x) ? with_sign_of_y(kPi + kPiLow) : y;
  if (x == 0.0) return with_sign_of_y(kPiOver2 + kPiOver2Low);
  if (std::isinf(x)) {
    if (std::isinf(y)) return with_sign_of_y(x > 0 ? 0.5 * kPiOver2 : 3.0 * (0.5 * kPiOver2));
    return x > 0 ? with_sign_of_y(0.0) : with_sign_of_y(kPi + kPiLow);
  }
  if (std::isinf(y)) return with_sign_of_y(kPiOver2 + kPiOver2Low);
  const double ratio = std::fabs(y / x);  // may overflow to ∞ (atan gives π/2) or underflow to 0
  double angle = atan_nonnegative(ratio);
  if (x < 0.0) angle = kPi - (angle - kPiLow);
  return with_sign_of_y(angle);
}

double asin(double x) {
  const double magnitude = std::fabs(x);
  if (!(magnitude <= 1.0)) return kNaN;
  if (magnitude < 0.5) {
    if (magnitude < 7.450580596923828125e-9) return x;  // 2^-27: x + x³/6 rounds to x
    return x + x * asin_ratio(x * x);
  }
  // asin|x| = π/2 − 2·asin√z with z = (1 − |x|)/2, √z split in a short head and the rest for accuracy.
  const double z = 0.5 * (1.0 - magnitude);
  const double s = std::sqrt(z);
  double angle;
  if (magnitude >= 0.975) {
    angle = kPiOver2 - (2.0 * (s + s * asin_ratio(z)) - kPiOver2Low);
  } else {
    const double head = without_low_word(s);
    const double correction = (z - head * head) / (s + head);
    const double p = 2.0 * s * asin_ratio(z) - (kPiOver2Low - 2.0 * correction);
    const double q = kPiOver4 - 2.0 * head;
    angle = kPiOver4 - (p - q);
  }
  return std::signbit(x) ? -angle : angle;
}

double acos(double x) {
  if (!(std::fabs(x) <= 1.0)) return kNaN;
  if (std::fabs(x) < 0.5) return kPiOver2 - (x - (kPiOver2Low - x * asin_ratio(x * x)));
  if (x < 0.0) {  // acos x = π − 2·asin√z, z = (1 + x)/2
    const double z = 0.5 * (1.0 + x);
    const double s = std::sqrt(z);
    return kPi - 2.0 * (s + (s * asin_ratio(z) - kPiOver2Low));
  }
  if (x == 1.0) return 0.0;  // √z = 0 below would give 0/0
  const double z = 0.5 * (1.0 - x);  // acos x = 2·asin√z
  const double s = std::sqrt(z);
  const double head = without_low_word(s);
  const double correction = (z - head * head) / (s + head);
  return 2.0 * (head + (s * asin_ratio(z) + correction));
}

}  // namespace quadsteer::portable
