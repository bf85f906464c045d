#include "quadsteer/search/search_report.hpp"

namespace quadsteer {

std::string_view stop_name(StopCause cause) {
  switch (cause) {
    case StopCause::none: return "none";
    case StopCause::improvement: return "improvement";
    case StopCause::gap: return "gap";
    case StopCause::expansions: return "expansions";
    case StopCause::time: return "time";
    case StopCause::cancelled: return "cancelled";
  }
  return "unknown";
}

}  // namespace quadsteer
