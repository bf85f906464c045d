// Internal header: not installed, not part of the API (docs/packaging.md, "Public and internal headers").
// What every JSON reader of io/ shares, so that each reports its problems alike: JSON paths ("map.width",
// map["my key"], "obstacles[2]"), values described as a message quotes them, and the known key an unknown one was
// probably meant to be.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace quadsteer::io::json_input {

/// "map" + "width" → "map.width" ("width" under ""); a key that is not an identifier is quoted: map["my key"].
std::string child(const std::string& parent, const std::string& key);
/// "obstacles" + 2 → "obstacles[2]".
std::string item(const std::string& parent, std::size_t i);

/// `v` as compact JSON text (invalid UTF-8 replaced).
std::string text(const nlohmann::json& v);
/// `s` as a JSON string literal: "\"x\"".
std::string quote(const std::string& s);

/// "an object", "an array", "null", "a boolean (true)", "the number 5", "the string \"x\"" (long strings cut).
std::string describe(const nlohmann::json& v);

/// "; did you mean \"KEY\"?" for the known key `key` was probably meant to be (its degrees form `key_deg`, the
/// key with a unit suffix, or one within a small edit distance), else "".
std::string unknown_key_hint(const std::string& key, const std::vector<std::string>& known);

}  // namespace quadsteer::io::json_input
