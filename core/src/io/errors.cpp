#include "quadsteer/io/errors.hpp"

namespace quadsteer {

std::string InputIssue::to_string() const {
  std::string out;
  for (const std::string* part : {&file, &path}) {
    if (part->empty()) continue;
    out += *part;
    out += ": ";
  }
  out += message;
  return out;
}

namespace {

std::string join_issues(const std::vector<InputIssue>& issues) {
  std::string out;
  for (const InputIssue& issue : issues) {
    if (!out.empty()) out += '\n';
    out += issue.to_string();
  }
  return out.empty() ? std::string("invalid input") : out;
}

}  // namespace

InputError::InputError(std::vector<InputIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

}  // namespace quadsteer
