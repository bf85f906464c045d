// The readers of the benchmark source formats (benchmark_import.hpp): TPCAP's flat vector, outline and cylinder
// CSVs, MovingAI's .map and .scen. Each checks the structure its format promises and names the entry or line.
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>
#include <string>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/io/benchmark_import.hpp"

namespace quadsteer::io {
namespace {

/// The number in `token`, or nullopt when it is not a whole finite decimal.
std::optional<double> parse_number(std::string_view token) {
  if (token.empty() || token.size() > 64) return std::nullopt;
  const std::string text(token);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> parse_count(std::string_view token, int max) {
  const std::optional<double> v = parse_number(token);
  if (!v || *v < 0 || *v > max || std::floor(*v) != *v) return std::nullopt;
  return static_cast<int>(*v);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

/// The lines of `text` without their line ending ("\n" or "\r\n").
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

std::vector<std::string_view> split(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  for (;;) {
    const std::size_t end = line.find(separator);
    fields.push_back(trim(line.substr(0, end)));
    if (end == std::string_view::npos) return fields;
    line.remove_prefix(end + 1);
  }
}

std::string line_path(std::size_t zero_based) { return "line " + std::to_string(zero_based + 1); }

[[noreturn]] void fail(const std::string& label, const std::string& path, const std::string& message) {
  throw InputError({{label, path, message}});
}

/// Rows of numbers after a header line that must start with `header`; each row has exactly `columns` numbers.
std::vector<std::vector<double>> numeric_rows(std::string_view text, const std::string& label, std::string_view header,
                                              std::size_t columns) {
  const std::vector<std::string_view> lines = split_lines(text);
  if (lines.empty() || trim(lines[0]).substr(0, header.size()) != header)
    fail(label, "line 1", "expected the header \"" + std::string(header) + "…\"");
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    const std::vector<std::string_view> fields = split(lines[i], ',');
    if (fields.size() != columns)
      fail(label, line_path(i), "has " + std::to_string(fields.size()) + " fields, expected " + std::to_string(columns));
    std::vector<double> row;
    for (std::size_t c = 0; c < columns; ++c) {
      const std::optional<double> v = parse_number(fields[c]);
      if (!v) fail(label, line_path(i), "field " + std::to_string(c + 1) + " (\"" + std::string(fields[c]) +
                                            "\") is not a finite number");
      row.push_back(*v);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

PolygonCase parse_polygon_case(std::string_view text, const std::string& label) {
  std::vector<double> v;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const bool separator = i == text.size() || text[i] == ',' || text[i] == '\n' || text[i] == '\r' ||
                           text[i] == ' ' || text[i] == '\t';
    if (!separator) continue;
    const std::string_view token = text.substr(start, i - start);
    start = i + 1;
    if (token.empty()) continue;
    const std::optional<double> number = parse_number(token);
    if (!number)
      fail(label, "V[" + std::to_string(v.size() + 1) + "]", "\"" + std::string(token.substr(0, 40)) +
                                                                 "\" is not a finite number");
    v.push_back(*number);
  }
  // 1-based entry names, as the format's documentation counts.
  auto at = [&](std::size_t one_based) { return v[one_based - 1]; };
  if (v.size() < 7)
    fail(label, "", "has " + std::to_string(v.size()) + " numbers; a case needs at least 7 (two poses and a count)");
  if (!(at(7) >= 0 && at(7) <= 1e6 && std::floor(at(7)) == at(7)))
    fail(label, "V[7]", "the polygon count must be a whole number from 0 to 1000000");
  const std::optional<int> m = static_cast<int>(at(7));
  if (v.size() < 7 + static_cast<std::size_t>(*m))
    fail(label, "V[7]", std::to_string(*m) + " polygons need " + std::to_string(*m) + " vertex counts, but only " +
                            std::to_string(v.size() - 7) + " numbers follow");
  PolygonCase out;
  out.start = {at(1), at(2), at(3)};
  out.goal = {at(4), at(5), at(6)};
  std::size_t expected = 7 + static_cast<std::size_t>(*m);
  std::vector<int> counts;
  for (int i = 0; i < *m; ++i) {
    const double n = at(8 + i);
    if (!(n >= 3 && n <= 1e6 && std::floor(n) == n))
      fail(label, "V[" + std::to_string(8 + i) + "]", "polygon " + std::to_string(i + 1) +
                                                           " must have a whole number of vertices, at least 3");
    counts.push_back(static_cast<int>(n));
    expected += 2 * static_cast<std::size_t>(n);
  }
  if (v.size() != expected)
    fail(label, "", "has " + std::to_string(v.size()) + " numbers, but its polygon counts make it " +
                        std::to_string(expected) + " long (7 + m + 2·Σn_i)");
  std::size_t next = 8 + static_cast<std::size_t>(*m);
  for (const int n : counts) {
    std::vector<Vec2> polygon;
    for (int k = 0; k < n; ++k, next += 2) polygon.emplace_back(at(next), at(next + 1));
    out.polygons.push_back(std::move(polygon));
  }
  return out;
}

std::vector<Vec2> parse_outline_csv(std::string_view text, const std::string& label) {
  std::vector<Vec2> outline;
  for (const std::vector<double>& row : numeric_rows(text, label, "x,y", 2)) outline.emplace_back(row[0], row[1]);
  if (outline.size() < 3) fail(label, "", "a robot outline needs at least 3 points");
  return outline;
}

std::vector<CircleObstacle> parse_barn_cylinders(std::string_view text, const std::string& label) {
  std::vector<CircleObstacle> cylinders;
  std::size_t line = 1;
  for (const std::vector<double>& row : numeric_rows(text, label, "x_m,y_m,radius_m", 3)) {
    ++line;
    if (row[2] <= 0) fail(label, line_path(line - 1), "the radius must be > 0");
    cylinders.push_back({row[0], row[1], row[2]});
  }
  if (cylinders.empty()) fail(label, "", "no cylinders");
  return cylinders;
}

CharGrid parse_movingai_map(std::string_view text, const std::string& label) {
  const std::vector<std::string_view> lines = split_lines(text);
  auto header_value = [&](std::size_t i, std::string_view key) {
    if (i >= lines.size()) fail(label, line_path(i), "missing: expected \"" + std::string(key) + " N\"");
    const std::vector<std::string_view> f = split(trim(lines[i]), ' ');
    const std::optional<int> n = f.size() == 2 && f[0] == key ? parse_count(f[1], limits::kMaxCellsPerSide)
                                                              : std::nullopt;
    if (!n || *n < 1)
      fail(label, line_path(i), "expected \"" + std::string(key) + " N\" with N from 1 to " +
                                    std::to_string(limits::kMaxCellsPerSide));
    return *n;
  };
  if (lines.empty() || trim(lines[0]).substr(0, 4) != "type") fail(label, "line 1", "expected \"type octile\"");
  CharGrid grid;
  grid.height = header_value(1, "height");
  grid.width = header_value(2, "width");
  if (lines.size() < 4 || trim(lines[3]) != "map") fail(label, "line 4", "expected \"map\"");
  std::size_t rows_given = lines.size() - 4;
  while (rows_given > 0 && trim(lines[4 + rows_given - 1]).empty()) --rows_given;
  if (rows_given != static_cast<std::size_t>(grid.height))
    fail(label, "", "has " + std::to_string(rows_given) + " grid rows, the header says height " +
                        std::to_string(grid.height));
  grid.blocked.reserve(static_cast<std::size_t>(grid.width) * grid.height);
  for (int r = 0; r < grid.height; ++r) {
    const std::string_view row = lines[4 + r];
    if (row.size() != static_cast<std::size_t>(grid.width))
      fail(label, line_path(4 + r), "has " + std::to_string(row.size()) + " characters, the header says width " +
                                        std::to_string(grid.width));
    for (const char ch : row) grid.blocked.push_back(ch == '.' || ch == 'G' || ch == 'S' ? 0 : 1);
  }
  return grid;
}

std::vector<GridQuery> parse_movingai_scen(std::string_view text, const std::string& label) {
  const std::vector<std::string_view> lines = split_lines(text);
  if (lines.empty() || trim(lines[0]).substr(0, 7) != "version") fail(label, "line 1", "expected \"version 1\"");
  std::vector<GridQuery> queries;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    const std::vector<std::string_view> f = split(lines[i], '\t');
    if (f.size() != 9) fail(label, line_path(i), "has " + std::to_string(f.size()) + " tab-separated fields, expected 9");
    GridQuery q;
    q.map = std::string(f[1]);
    const int max = limits::kMaxCellsPerSide;
    const std::array<std::optional<int>, 7> ints{parse_count(f[0], 1 << 30), parse_count(f[2], max),
                                                 parse_count(f[3], max),      parse_count(f[4], max),
                                                 parse_count(f[5], max),      parse_count(f[6], max),
                                                 parse_count(f[7], max)};
    const std::optional<double> length = parse_number(f[8]);
    for (std::size_t k = 0; k < ints.size(); ++k)
      if (!ints[k]) fail(label, line_path(i), "field " + std::to_string(k < 1 ? 1 : k + 2) + " (\"" +
                                                  std::string(f[k < 1 ? 0 : k + 1]) + "\") must be a whole number ≥ 0");
    if (!length || *length < 0) fail(label, line_path(i), "field 9 (the optimal length) must be a number ≥ 0");
    q.bucket = *ints[0];
    q.map_width = *ints[1];
    q.map_height = *ints[2];
    q.start_x = *ints[3];
    q.start_y = *ints[4];
    q.goal_x = *ints[5];
    q.goal_y = *ints[6];
    q.optimal_length = *length;
    if (q.start_x >= q.map_width || q.goal_x >= q.map_width || q.start_y >= q.map_height || q.goal_y >= q.map_height)
      fail(label, line_path(i), "a start or goal cell lies outside the " + std::to_string(q.map_width) + " × " +
                                    std::to_string(q.map_height) + " map");
    queries.push_back(std::move(q));
  }
  if (queries.empty()) fail(label, "", "no queries");
  return queries;
}

double movingai_first_step_heading(const CharGrid& grid, const GridQuery& query) {
  // E, NE, N, NW, W, SW, S, SE in file coordinates (rows grow downwards).
  static constexpr std::array<int, 8> kDx{1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr std::array<int, 8> kDy{0, -1, -1, -1, 0, 1, 1, 1};
  const int w = grid.width, h = grid.height;
  auto free = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && !grid.is_blocked(x, y); };
  // A diagonal step needs both cells it cuts past free (MovingAI's rule: no corner cutting).
  auto step_allowed = [&](int x, int y, int k) {
    const int nx = x + kDx[k], ny = y + kDy[k];
    if (!free(nx, ny)) return false;
    return kDx[k] == 0 || kDy[k] == 0 || (free(x + kDx[k], y) && free(x, y + kDy[k]));
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<std::size_t>(w) * h, inf);
  auto index = [w](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
  if (!free(query.goal_x, query.goal_y) || !free(query.start_x, query.start_y)) return 0.0;
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[index(query.goal_x, query.goal_y)] = 0.0;
  open.push({0.0, index(query.goal_x, query.goal_y)});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    for (int k = 0; k < 8; ++k) {
      if (!step_allowed(x, y, k)) continue;  // symmetric: the reverse step cuts past the same two cells
      const std::size_t j = index(x + kDx[k], y + kDy[k]);
      const double nd = d + (k % 2 == 0 ? 1.0 : std::sqrt(2.0));
      if (nd < dist[j]) {
        dist[j] = nd;
        open.push({nd, j});
      }
    }
  }
  const double here = dist[index(query.start_x, query.start_y)];
  if (here == 0.0 || here == inf) return 0.0;
  int best = -1;
  double best_total = inf;
  for (int k = 0; k < 8; ++k) {
    if (!step_allowed(query.start_x, query.start_y, k)) continue;
    const double total = (k % 2 == 0 ? 1.0 : std::sqrt(2.0)) + dist[index(query.start_x + kDx[k], query.start_y + kDy[k])];
    if (total < best_total - 1e-9) {
      best_total = total;
      best = k;
    }
  }
  return best < 0 ? 0.0 : normalize_angle(best * kPi / 4.0);
}

}  // namespace quadsteer::io
