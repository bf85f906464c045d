// Internal header: not installed, not part of the API (docs/packaging.md, "Public and internal headers").
// std::min and std::max of doubles that stay branch-free in WebAssembly.
// V8 compiles a scalar f64 select, and f64.min / f64.max, to compare-and-jump on x64: where the outcome depends
// on the data (the collision checker's clamps and chain extremes, the distance field's clearance) every
// misprediction costs ~20 cycles, which made those functions 3–5× slower than native code (docs/wasm.md,
// "Performance"). The SIMD pseudo-minimum f64x2.pmin is defined as `b < a ? b : a` — exactly std::min(a, b),
// NaN and signed zeros included — and V8 lowers it to one minpd; likewise pmax and std::max. So the results are
// bit-identical on every target; natively these are std::min and std::max.
#pragma once

#include <algorithm>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

namespace quadsteer {

/// std::min(a, b): `b < a ? b : a`.
inline double min_of(double a, double b) {
#if defined(__wasm_simd128__)
  return wasm_f64x2_extract_lane(wasm_f64x2_pmin(wasm_f64x2_splat(a), wasm_f64x2_splat(b)), 0);
#else
  return std::min(a, b);
#endif
}

/// std::max(a, b): `a < b ? b : a`.
inline double max_of(double a, double b) {
#if defined(__wasm_simd128__)
  return wasm_f64x2_extract_lane(wasm_f64x2_pmax(wasm_f64x2_splat(a), wasm_f64x2_splat(b)), 0);
#else
  return std::max(a, b);
#endif
}

}  // namespace quadsteer
