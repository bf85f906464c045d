// Input errors as values with a location: `file: json.path: message`.
// The core never prints; adapters (CLI, bindings) format these for their users.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace quadsteer {

struct InputIssue {
  std::string file;     ///< the file the problem is in ("" when the input came from memory)
  std::string path;     ///< JSON path such as "map.obstacles[2].r" ("" for the whole document)
  std::string message;  ///< what is wrong, e.g. "must be > 0"

  /// "file: path: message", leaving out empty parts.
  std::string to_string() const;
};

/// Thrown when input is invalid; carries every problem found, not just the first.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<InputIssue> issues);
  const std::vector<InputIssue>& issues() const { return issues_; }

 private:
  std::vector<InputIssue> issues_;
};

}  // namespace quadsteer
