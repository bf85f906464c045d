#include "quadsteer/common/limits.hpp"

#include <cstdio>

namespace quadsteer::limits {

namespace {

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

}  // namespace

std::string range_text(const Range& range) { return "from " + number(range.lo) + " to " + number(range.hi); }

std::string step_problem(double step, double xy_resolution) {
  if (step >= xy_resolution) return "";
  return "is " + number(xy_resolution) + " m, longer than the search step robot.v_ref × robot.dt = " + number(step) +
         " m: a step would stay in its own closed cell and the search would stall (a false \"no path\"); use an "
         "xy_resolution of at most the step, or a longer step";
}

void require(const char* name, double value, const Range& range) {
  if (!range.contains(value))
    throw std::invalid_argument(std::string(name) + ": must be " + range_text(range) + ", got " + number(value));
}

void require(const char* name, long long value, const IntRange& range) {
  if (!range.contains(value))
    throw std::invalid_argument(std::string(name) + ": must be from " + std::to_string(range.lo) + " to " +
                                std::to_string(range.hi) + ", got " + std::to_string(value));
}

}  // namespace quadsteer::limits
