#include "quadsteer/io/ros_map.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <utility>

#include "quadsteer/io/input_file.hpp"

namespace quadsteer::io {
namespace {

namespace fs = std::filesystem;

// Reads a whole input file; failures are reported at (label, issue_path) as "cannot read <what>: <reason>".
std::string read_whole_file(const std::string& path, std::size_t max_bytes, const std::string& label,
                            const std::string& issue_path, const std::string& what) {
  std::string why;
  std::optional<std::string> data = read_input_file(path, max_bytes, why);
  if (!data) throw InputError({{label, issue_path, "cannot read " + what + ": " + why}});
  return std::move(*data);
}

std::string quote_text(std::string_view s) { return "\"" + std::string(s) + "\""; }

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// ---------------------------------------------------------------------------------------------------
// PGM

class PgmReader {
 public:
  PgmReader(std::string_view bytes, const std::string& label) : s_(bytes), label_(label) {}

  GrayImage read() {
    if (s_.size() < 2 || s_[0] != 'P' || (s_[1] != '5' && s_[1] != '2')) {
      fail("", "not a PGM image (expected the magic number P5 or P2); only PGM images are supported — "
               "convert other formats first, e.g. `convert map.png map.pgm`");
    }
    const bool binary = s_[1] == '5';
    pos_ = 2;
    GrayImage img;
    img.cols = static_cast<int>(header_number("width", 1, 1'000'000'000));
    img.rows = static_cast<int>(header_number("height", 1, 1'000'000'000));
    img.maxval = static_cast<int>(header_number("maxval", 1, 65535));
    // Before any size arithmetic: 100000 × 100000 pixels overflow a 32-bit size_t (WebAssembly's), and
    // 65536 × 65536 wrap to exactly 0 there, which would pass the truncation check below with an empty image.
    if (img.cols > kMaxMapCells || img.rows > kMaxMapCells) {
      fail("", "the image is " + std::to_string(img.cols) + " × " + std::to_string(img.rows) + " pixels; at most " +
                   std::to_string(kMaxMapCells) + " × " + std::to_string(kMaxMapCells) + " are supported");
    }
    const std::size_t count = static_cast<std::size_t>(img.cols) * static_cast<std::size_t>(img.rows);
    if (binary) {
      // Exactly one whitespace character separates maxval from the raster.
      if (pos_ >= s_.size() || !is_space(s_[pos_])) fail("header", "missing whitespace after maxval");
      ++pos_;
      const std::size_t bytes_per = img.maxval > 255 ? 2 : 1;
      const std::size_t available = s_.size() - pos_;
      if (available / bytes_per < count) {
        fail("", "image data truncated: " + std::to_string(img.cols) + " × " + std::to_string(img.rows) +
                     " pixels need " + std::to_string(count * bytes_per) + " bytes, the file has " +
                     std::to_string(available));
      }
      img.pixels.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        const auto* p = reinterpret_cast<const unsigned char*>(s_.data() + pos_ + i * bytes_per);
        const unsigned v = bytes_per == 2 ? (unsigned{p[0]} << 8) | p[1] : p[0];
        check_sample(v, i, img);
        img.pixels[i] = static_cast<std::uint16_t>(v);
      }
    } else {
      // Every sample takes at least two characters, so the file size bounds the allocation.
      if (count > s_.size()) {
        fail("", "image data truncated: " + std::to_string(img.cols) + " × " + std::to_string(img.rows) +
                     " pixels cannot fit in " + std::to_string(s_.size()) + " bytes");
      }
      img.pixels.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        skip_space_and_comments();
        if (pos_ >= s_.size()) {
          fail("", "image data truncated: found " + std::to_string(i) + " of " + std::to_string(count) +
                       " samples");
        }
        const unsigned long long v = digits("pixel " + pixel_name(i, img), 65535);
        check_sample(static_cast<unsigned>(v), i, img);
        img.pixels[i] = static_cast<std::uint16_t>(v);
      }
    }
    return img;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw InputError({{label_, path, message}});
  }

  void skip_space_and_comments() {
    while (pos_ < s_.size()) {
      if (is_space(s_[pos_])) {
        ++pos_;
      } else if (s_[pos_] == '#') {
        while (pos_ < s_.size() && s_[pos_] != '\n' && s_[pos_] != '\r') ++pos_;
      } else {
        break;
      }
    }
  }

  unsigned long long digits(const std::string& what, unsigned long long max) {
    const std::size_t start = pos_;
    unsigned long long v = 0;
    while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') {
      v = v * 10 + static_cast<unsigned>(s_[pos_] - '0');
      if (v > max) fail("", what + " is too large (at most " + std::to_string(max) + ")");
      ++pos_;
    }
    if (pos_ == start || (pos_ < s_.size() && !is_space(s_[pos_]) && s_[pos_] != '#')) {
      fail("", what + ": expected a non-negative decimal integer");
    }
    return v;
  }

  unsigned long long header_number(const std::string& what, unsigned long long min, unsigned long long max) {
    skip_space_and_comments();
    if (pos_ >= s_.size()) fail("header", "truncated header: missing " + what);
    const unsigned long long v = digits("header " + what, max);
    if (v < min) fail("header", what + " must be ≥ " + std::to_string(min));
    return v;
  }

  static std::string pixel_name(std::size_t i, const GrayImage& img) {
    return "(row " + std::to_string(i / static_cast<std::size_t>(img.cols)) + ", column " +
           std::to_string(i % static_cast<std::size_t>(img.cols)) + ")";
  }

  void check_sample(unsigned v, std::size_t i, const GrayImage& img) const {
    if (v > static_cast<unsigned>(img.maxval)) {
      fail("", "pixel " + pixel_name(i, img) + " has value " + std::to_string(v) + ", above maxval " +
                   std::to_string(img.maxval));
    }
  }

  std::string_view s_;
  const std::string& label_;
  std::size_t pos_ = 0;
};

// ---------------------------------------------------------------------------------------------------
// The flat map_server YAML

struct YamlEntry {
  std::string key;
  int line = 0;
  bool is_list = false;
  std::string scalar;
  std::vector<std::string> items;
};

class FlatYamlReader {
 public:
  FlatYamlReader(std::string_view text, const std::string& label) : text_(text), label_(label) {}

  std::vector<YamlEntry> read() {
    std::size_t pos = 0;
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;  // UTF-8 byte-order mark
    int line_no = 0;
    bool seen_content = false;
    YamlEntry* pending_block_list = nullptr;
    while (pos <= text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos), text_.size());
      std::string line(text_.substr(pos, end - pos));
      pos = end + 1;
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      line = strip_comment(line);
      const std::string trimmed = trim(line);
      if (trimmed.empty()) {
        if (end == text_.size()) break;
        continue;
      }
      if (trimmed == "---" || trimmed == "...") {
        if (seen_content) error(line_no, "several YAML documents in one file are not supported");
        continue;
      }
      seen_content = true;
      if (trimmed.rfind("- ", 0) == 0 || trimmed == "-") {
        if (!pending_block_list) {
          error(line_no, "a list item outside a list; expected flat `key: value` lines");
          continue;
        }
        pending_block_list->items.push_back(unquote(trim(trimmed.substr(1)), line_no));
        continue;
      }
      const bool indented = line[0] == ' ' || line[0] == '\t';
      if (pending_block_list && pending_block_list->items.empty() && !indented) {
        error(pending_block_list->line, pending_block_list->key + ": missing value");
      }
      pending_block_list = nullptr;
      if (indented) {
        error(line_no, "indented (nested) YAML is not supported; expected flat `key: value` lines");
        continue;
      }
      const std::size_t colon = find_key_colon(line);
      if (colon == std::string::npos) {
        error(line_no, "expected `key: value`");
        continue;
      }
      YamlEntry entry;
      entry.key = trim(line.substr(0, colon));
      entry.line = line_no;
      const std::string value = trim(line.substr(colon + 1));
      if (entry.key.empty()) {
        error(line_no, "empty key");
        continue;
      }
      if (const YamlEntry* first = find(entry.key)) {
        error(line_no, "duplicate key " + quote_text(entry.key) + " (first given on line " +
                           std::to_string(first->line) + ")");
        continue;
      }
      if (value.empty()) {
        entry.is_list = true;  // a block sequence ("- item" lines) must follow
        entries_.push_back(std::move(entry));
        pending_block_list = &entries_.back();
        continue;
      }
      if (!parse_value(value, line_no, entry)) continue;
      entries_.push_back(std::move(entry));
    }
    if (pending_block_list && pending_block_list->items.empty()) {
      error(pending_block_list->line, pending_block_list->key + ": missing value");
    }
    if (!errors_.empty()) throw InputError(errors_);
    return entries_;
  }

 private:
  void error(int line, const std::string& message) {
    errors_.push_back({label_, "line " + std::to_string(line), message});
  }

  const YamlEntry* find(const std::string& key) const {
    for (const YamlEntry& e : entries_) {
      if (e.key == key) return &e;
    }
    return nullptr;
  }

  static std::string trim(const std::string& s) {
    const std::size_t b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    const std::size_t e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
  }

  // A '#' starts a comment at the start of a line or after whitespace, outside quotes.
  static std::string strip_comment(const std::string& line) {
    char quote = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
        return line.substr(0, i);
      }
    }
    return line;
  }

  // The ':' that ends the key is followed by a blank or the end of the line (so "C:\maps" is not split).
  static std::size_t find_key_colon(const std::string& line) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == ':' && (i + 1 == line.size() || line[i + 1] == ' ' || line[i + 1] == '\t')) return i;
    }
    return std::string::npos;
  }

  std::string unquote(const std::string& v, int line_no) {
    if (v.size() >= 1 && (v[0] == '"' || v[0] == '\'')) {
      if (v.size() < 2 || v.back() != v[0]) {
        error(line_no, "unterminated quoted string");
        return v;
      }
      std::string inner = v.substr(1, v.size() - 2);
      std::string out;
      for (std::size_t i = 0; i < inner.size(); ++i) {
        if (v[0] == '\'' && inner[i] == '\'' && i + 1 < inner.size() && inner[i + 1] == '\'') {
          out += '\'';
          ++i;
        } else if (v[0] == '"' && inner[i] == '\\' && i + 1 < inner.size()) {
          out += inner[++i];
        } else {
          out += inner[i];
        }
      }
      return out;
    }
    if (!v.empty() && (v[0] == '&' || v[0] == '*' || v[0] == '!')) {
      error(line_no, "YAML anchors, aliases and tags are not supported");
    }
    return v;
  }

  bool parse_value(const std::string& value, int line_no, YamlEntry& entry) {
    const std::size_t errors_before = errors_.size();
    if (value[0] == '{') {
      error(line_no, entry.key + ": nested mappings are not supported");
    } else if (value[0] == '|' || value[0] == '>') {
      error(line_no, entry.key + ": block scalars are not supported");
    } else if (value[0] == '[') {
      if (value.back() != ']') {
        error(line_no, entry.key + ": a list must end with ']' on the same line");
      } else {
        entry.is_list = true;
        const std::string inner = trim(value.substr(1, value.size() - 2));
        if (inner.find_first_of("[]{}") != std::string::npos) {
          error(line_no, entry.key + ": nested lists are not supported");
        } else if (!inner.empty()) {
          std::size_t start = 0;
          while (true) {
            const std::size_t comma = inner.find(',', start);
            entry.items.push_back(unquote(trim(inner.substr(start, comma - start)), line_no));
            if (comma == std::string::npos) break;
            start = comma + 1;
          }
        }
      }
    } else {
      entry.scalar = unquote(value, line_no);
    }
    return errors_.size() == errors_before;
  }

  std::string_view text_;
  const std::string& label_;
  std::vector<YamlEntry> entries_;
  std::vector<InputIssue> errors_;
};

std::optional<double> to_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

enum class RosMode { trinary, scale, raw };

// Reads the recognised keys, collecting every problem.
class RosYamlInterpreter {
 public:
  RosYamlInterpreter(const std::vector<YamlEntry>& entries, const std::string& label)
      : entries_(entries), label_(label) {}

  void error(const std::string& path, const std::string& message) { errors.push_back({label_, path, message}); }
  void warn(const std::string& path, const std::string& message) { warnings.push_back({label_, path, message}); }

  const YamlEntry* get(const std::string& key) const {
    for (const YamlEntry& e : entries_) {
      if (e.key == key) return &e;
    }
    return nullptr;
  }

  std::optional<std::string> string(const std::string& key, bool required) {
    const YamlEntry* e = get(key);
    if (!e) {
      if (required) error(key, "missing (required by map_server)");
      return std::nullopt;
    }
    if (e->is_list) {
      error(key, "must be a single value, not a list");
      return std::nullopt;
    }
    if (e->scalar.empty()) {
      error(key, "must not be empty");
      return std::nullopt;
    }
    return e->scalar;
  }

  std::optional<double> number(const std::string& key, bool required) {
    const auto s = string(key, required);
    if (!s) return std::nullopt;
    const auto v = to_number(*s);
    if (!v) error(key, "must be a finite number, got " + quote_text(*s));
    return v;
  }

  void warn_unknown_keys() {
    static const char* const kKnown[] = {"image", "resolution", "origin", "negate", "occupied_thresh",
                                         "free_thresh", "mode"};
    for (const YamlEntry& e : entries_) {
      bool known = false;
      for (const char* k : kKnown) known = known || e.key == k;
      if (!known) warn(e.key, "unknown key (ignored)");
    }
  }

  std::vector<InputIssue> errors;
  std::vector<InputIssue> warnings;

 private:
  const std::vector<YamlEntry>& entries_;
  const std::string& label_;
};

}  // namespace

GrayImage parse_pgm(std::string_view bytes, const std::string& label) { return PgmReader(bytes, label).read(); }

RosMap parse_ros_map(std::string_view yaml_text, const std::string& label, const std::string& base_dir) {
  if (const std::string nul = nul_byte_problem(yaml_text); !nul.empty()) throw InputError({{label, "", nul}});
  const std::vector<YamlEntry> entries = FlatYamlReader(yaml_text, label).read();
  RosYamlInterpreter in(entries, label);
  in.warn_unknown_keys();

  const std::optional<std::string> image = in.string("image", true);

  const std::optional<double> resolution = in.number("resolution", true);
  if (resolution && !limits::kMapResolution.contains(*resolution))
    in.error("resolution", "must be " + limits::range_text(limits::kMapResolution) + ", got " + number_text(*resolution));

  std::optional<Vec2> origin;
  if (const YamlEntry* e = in.get("origin")) {
    if (!e->is_list || e->items.size() != 3) {
      in.error("origin", "must be a list [x, y, yaw]");
    } else {
      double v[3];
      bool ok = true;
      for (int i = 0; i < 3; ++i) {
        const auto n = to_number(e->items[i]);
        if (!n) {
          in.error("origin[" + std::to_string(i) + "]", "must be a finite number, got " + quote_text(e->items[i]));
          ok = false;
        } else if (std::abs(*n) > limits::kMaxCoordinate) {
          in.error("origin[" + std::to_string(i) + "]", "must be from -" + number_text(limits::kMaxCoordinate) +
                                                           " to " + number_text(limits::kMaxCoordinate) + ", got " +
                                                           number_text(*n));
          ok = false;
        } else {
          v[i] = *n;
        }
      }
      if (ok && std::abs(v[2]) > 1e-9) {
        in.error("origin", "rotated maps are not supported (yaw = " + number_text(v[2]) + " rad; must be 0)");
      } else if (ok) {
        origin = Vec2(v[0], v[1]);
      }
    }
  } else {
    in.error("origin", "missing (required by map_server)");
  }

  bool negate = false;
  if (const auto s = in.string("negate", false)) {
    if (*s == "0" || *s == "false") {
      negate = false;
    } else if (*s == "1" || *s == "true") {
      negate = true;
    } else {
      in.error("negate", "must be 0 or 1, got " + quote_text(*s));
    }
  } else if (!in.get("negate")) {
    in.warn("negate", "missing; using 0 (map_server requires it)");
  }

  auto threshold = [&](const std::string& key, double fallback) {
    std::optional<double> v = in.number(key, false);
    if (!in.get(key)) {
      in.warn(key, "missing; using " + number_text(fallback) + " (map_server requires it)");
      return std::optional<double>(fallback);
    }
    if (v && !(*v >= 0.0 && *v <= 1.0)) {
      in.error(key, "must be between 0 and 1");
      v.reset();
    }
    return v;
  };
  const std::optional<double> occupied_thresh = threshold("occupied_thresh", 0.65);
  const std::optional<double> free_thresh = threshold("free_thresh", 0.196);
  if (occupied_thresh && free_thresh && *free_thresh > *occupied_thresh) {
    in.error("free_thresh", "must not exceed occupied_thresh (" + number_text(*free_thresh) + " > " +
                                number_text(*occupied_thresh) + ")");
  }

  RosMode mode = RosMode::trinary;
  if (const auto s = in.string("mode", false)) {
    if (*s == "trinary") {
      mode = RosMode::trinary;
    } else if (*s == "scale") {
      mode = RosMode::scale;
    } else if (*s == "raw") {
      mode = RosMode::raw;
    } else {
      in.error("mode", "must be \"trinary\", \"scale\" or \"raw\", got " + quote_text(*s));
    }
  }

  if (!in.errors.empty()) throw InputError(in.errors);

  RosMap out;
  out.warnings = std::move(in.warnings);
  const fs::path image_rel(*image);
  out.image_path = image_rel.is_absolute() ? image_rel.string() : (fs::path(base_dir) / image_rel).string();
  const std::string image_label =
      image_rel.is_absolute() ? image_rel.string() : (fs::path(label).parent_path() / image_rel).lexically_normal().string();

  const std::string bytes = read_whole_file(out.image_path, kMaxImageBytes, label, "image", "image " + quote_text(image_label));
  const GrayImage img = parse_pgm(bytes, image_label);  // at most kMaxMapCells × kMaxMapCells

  MapSpec& spec = out.spec;
  spec.resolution = *resolution;
  spec.origin = *origin;
  spec.width = img.cols * *resolution;
  spec.height = img.rows * *resolution;
  spec.raster_cols = img.cols;
  spec.raster_rows = img.rows;
  spec.raster.assign(static_cast<std::size_t>(img.cols) * static_cast<std::size_t>(img.rows), 1);
  const double maxval = img.maxval;
  for (int r = 0; r < img.rows; ++r) {
    const std::size_t dst_row = static_cast<std::size_t>(img.rows - 1 - r) * static_cast<std::size_t>(img.cols);
    for (int c = 0; c < img.cols; ++c) {
      const double shade = img.pixels[static_cast<std::size_t>(r) * img.cols + c] / maxval;  // 0 black, 1 white
      double p;  // occupancy probability; unknown (NaN) counts as occupied
      if (mode == RosMode::raw) {
        const double value = std::round(shade * 255.0);
        p = value <= 100.0 ? value / 100.0 : std::nan("");
      } else {
        p = negate ? shade : 1.0 - shade;
      }
      // p > occupied_thresh is occupied and thresholds in between are unknown: both are stored as occupied,
      // so a cell is free exactly when p < free_thresh.
      spec.raster[dst_row + c] = (p < *free_thresh) ? 0 : 1;
    }
  }
  return out;
}

RosMap load_ros_map(const std::string& yaml_path, const std::string& label_for_messages) {
  const std::string text = read_whole_file(yaml_path, kMaxYamlBytes, label_for_messages, "", "file");
  const std::string base_dir = fs::path(yaml_path).parent_path().string();
  return parse_ros_map(text, label_for_messages, base_dir);
}

}  // namespace quadsteer::io
