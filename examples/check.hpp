// What every example uses to say it failed: a message on stderr and exit code 1, which fails its ctest test
// (assert() would not do: NDEBUG removes it from the Release build the tests run). Not part of the library.
#pragma once

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace example {

inline void check(bool ok, const std::string& what) {
  if (ok) return;
  std::fprintf(stderr, "check failed: %s\n", what.c_str());
  std::exit(1);
}

/// Milliseconds since `t`, for the times an example prints (never for what it checks).
inline double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace example
