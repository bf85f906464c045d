#include "quadsteer/io/json_input.hpp"

#include <algorithm>
#include <utility>

#include <nlohmann/json.hpp>

namespace quadsteer::io::json_input {

namespace {

using nlohmann::json;

bool is_plain_key(const std::string& key) {
  if (key.empty()) return false;
  for (const char c : key) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string text(const json& v) { return v.dump(-1, ' ', false, json::error_handler_t::replace); }

std::string quote(const std::string& s) { return text(json(s)); }

std::string child(const std::string& parent, const std::string& key) {
  if (!is_plain_key(key)) return parent + "[" + quote(key) + "]";
  return parent.empty() ? key : parent + "." + key;
}

std::string item(const std::string& parent, std::size_t i) { return parent + "[" + std::to_string(i) + "]"; }

std::string describe(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return "the string " + quote(s);
  }
  if (v.is_boolean()) return std::string("a boolean (") + (v.get<bool>() ? "true" : "false") + ")";
  if (v.is_number()) return "the number " + text(v);
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  return v.type_name();
}

std::string unknown_key_hint(const std::string& k, const std::vector<std::string>& known) {
  if (std::find(known.begin(), known.end(), k + "_deg") != known.end())
    return "; angles are given in degrees: did you mean " + quote(k + "_deg") + "?";
  const auto unit = std::find_if(known.begin(), known.end(), [&](const std::string& c) {
    return c.size() > k.size() + 1 && c.compare(0, k.size() + 1, k + "_") == 0 &&
           c.find('_', k.size() + 1) == std::string::npos;
  });
  if (unit != known.end()) return "; did you mean " + quote(*unit) + "?";  // the key with its unit suffix, e.g. time_limit_ms
  std::string hint;
  std::size_t best = 3;
  for (const std::string& cand : known) {
    const std::size_t d = edit_distance(k, cand);
    if (d < best && d * 3 <= std::max(k.size(), cand.size())) {
      best = d;
      hint = "; did you mean " + quote(cand) + "?";
    }
  }
  return hint;
}

}  // namespace quadsteer::io::json_input
