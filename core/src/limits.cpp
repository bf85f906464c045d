#include "quadsteer/limits.hpp"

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

void require(const char* name, double value, const Range& range) {
  if (!range.contains(value))
    throw std::invalid_argument(std::string(name) + ": must be " + range_text(range) + ", got " + number(value));
}

}  // namespace quadsteer::limits
