// Internal header, installed because a public header includes it: not part of the stable API (docs/packaging.md).
// Trigonometry that gives the same bits in every build: native (glibc) and WebAssembly (Emscripten's musl) have
// different libm implementations, and sin, cos, atan2 … differ in the last bit on a few inputs in a thousand. One
// bit in a pose or a cost can reorder a search, so a plan would expand 7 340 nodes natively and 7 341 in the page.
// These functions use only IEEE-754 +, −, ×, ÷, sqrt, floor and fmod (all exact or correctly rounded everywhere)
// with floating-point contraction off (CMakeLists.txt: -ffp-contract=off), so the result depends on the input alone.
//
// The algorithms are the classic ones of Cody & Waite and of Sun's fdlibm: reduce the argument to a small interval
// and evaluate a minimax polynomial there; the coefficients are fdlibm's published ones. Accuracy is within about
// one unit in the last place of the correctly rounded value (tests/test_portable_math.cpp measures it against
// the C library). Arguments beyond 1e6 rad (never met in planning: angles are wrapped) are first reduced with fmod
// by the double nearest 2π, which is deterministic but not accurate.
#pragma once

#include <cmath>

// "const": the result depends on the arguments alone, as for the C library's functions, which the compiler knows
// as builtins. It lets calls with the same argument be merged and calls in a loop on a loop-invariant argument be
// hoisted, as they were with std::sin: without it the planner ran up to 1.8× slower.
#if defined(__GNUC__) || defined(__clang__)
#define QUADSTEER_PURE_FUNCTION __attribute__((const))
#else
#define QUADSTEER_PURE_FUNCTION
#endif

namespace quadsteer::portable {

struct SineCosine {
  double sine;
  double cosine;
};

/// sin(a) and cos(a) with one argument reduction. Being "const", two calls on the same angle (one for sin, one
/// for cos) become one, as GCC merges std::sin and std::cos into sincos.
QUADSTEER_PURE_FUNCTION SineCosine sine_cosine(double a);

inline double sin(double a) { return sine_cosine(a).sine; }
inline double cos(double a) { return sine_cosine(a).cosine; }
inline void sin_cos(double a, double& sine, double& cosine) {
  const SineCosine both = sine_cosine(a);
  sine = both.sine;
  cosine = both.cosine;
}

QUADSTEER_PURE_FUNCTION double tan(double a);

/// atan(x) in [−π/2, π/2].
QUADSTEER_PURE_FUNCTION double atan(double x);

/// The angle of (x, y) in [−π, π], with the C library's conventions for signed zeros and infinities.
QUADSTEER_PURE_FUNCTION double atan2(double y, double x);

/// asin(x) and acos(x) for x in [−1, 1] (NaN outside).
QUADSTEER_PURE_FUNCTION double asin(double x);
QUADSTEER_PURE_FUNCTION double acos(double x);

/// √(x² + y²) from the correctly rounded sqrt. Arguments here are far from overflow (< 1e150).
inline double hypot(double x, double y) { return std::sqrt(x * x + y * y); }

}  // namespace quadsteer::portable
