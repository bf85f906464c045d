#include "quadsteer/io/svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "quadsteer/trajectory/trajectory.hpp"

namespace quadsteer::io {

namespace {

// ---- Style -----------------------------------------------------------------------------------------

constexpr const char* kFontFamily = "DejaVu Sans, Helvetica, Arial, sans-serif";
constexpr double kTitleSize = 16.0;
constexpr double kTextSize = 12.5;
constexpr double kSmallSize = 10.5;
constexpr double kMargin = 16.0;
constexpr const char* kInk = "#222222";
constexpr const char* kObstacleFill = "#5b5b5b";
constexpr const char* kBaselineColour = "#8c8c8c";
constexpr const char* kGridMinor = "#ececec";
constexpr const char* kGridMajor = "#d4d4d4";
constexpr double kPathWidth = 2.6;

// ---- Text and numbers ------------------------------------------------------------------------------

/// Pixel coordinates with at most two decimals, no trailing zeros.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string fixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string escape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// A generous estimate of the rendered width of `text` (sans-serif, UTF-8) for layout.
double text_width(std::string_view text, double size) {
  int chars = 0;
  for (const char c : text)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++chars;
  return chars * 0.6 * size;
}

std::string metres_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g m", v);
  return buf;
}

// ---- Canvas ----------------------------------------------------------------------------------------

/// A world rectangle drawn into a pixel rectangle, y up.
struct Frame {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;  ///< world extent shown [m]
  double left = 0, top = 0;               ///< pixel position of the world point (x0, y1)
  double ppm = 1;                         ///< pixels per metre

  double px(double x) const { return left + (x - x0) * ppm; }
  double py(double y) const { return top + (y1 - y) * ppm; }
  double width() const { return (x1 - x0) * ppm; }
  double height() const { return (y1 - y0) * ppm; }
  std::string pt(double x, double y) const { return num(px(x)) + "," + num(py(y)); }
  std::string pt(const Vec2& p) const { return pt(p.x(), p.y()); }
};

class Svg {
 public:
  void add(const std::string& element) {
    body_ += element;
    body_ += '\n';
  }
  void text(double x, double y, std::string_view s, double size, const std::string& extra = "") {
    add("<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(size) + "\"" +
        (extra.empty() ? "" : " " + extra) + ">" + escape(s) + "</text>");
  }
  std::string finish(double width, double height) const {
    const std::string w = num(std::ceil(width)), h = num(std::ceil(height));
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w +
           " " + h + "\" font-family=\"" + kFontFamily + "\" fill=\"" + kInk + "\">\n" +
           "<rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" fill=\"#ffffff\"/>\n" + body_ + "</svg>\n";
  }

 private:
  std::string body_;
};

std::string points_attr(const Frame& f, const std::vector<Vec2>& points) {
  std::string out;
  for (const Vec2& p : points) out += (out.empty() ? "" : " ") + f.pt(p);
  return out;
}

Vec2 body_to_world(const Pose& pose, double bx, double by) {
  const double c = portable::cos(pose.theta), s = portable::sin(pose.theta);
  return {pose.x + c * bx - s * by, pose.y + s * bx + c * by};
}

/// A rectangle of half sizes (hl, hw) about body point (cx, cy), rotated by `angle` relative to the body.
std::vector<Vec2> body_rect(const Pose& pose, double cx, double cy, double angle, double hl, double hw) {
  const double c = portable::cos(angle), s = portable::sin(angle);
  std::vector<Vec2> out;
  for (const auto& [a, b] : std::array<std::pair<double, double>, 4>{{{hl, -hw}, {hl, hw}, {-hl, hw}, {-hl, -hw}}})
    out.push_back(body_to_world(pose, cx + c * a - s * b, cy + s * a + c * b));
  return out;
}

/// "1, 2, 5 × 10^k" steps: the smallest one at least `at_least`.
double nice_step(double at_least) {
  double base = std::pow(10.0, std::floor(std::log10(std::max(at_least, 1e-6))));
  for (;;) {
    for (const double k : {1.0, 2.0, 5.0})
      if (k * base >= at_least - 1e-12) return k * base;
    base *= 10.0;
  }
}

// ---- Pieces of a figure ----------------------------------------------------------------------------

/// Light grid lines every `step` metres (darker every 5 steps) across the frame, clipped to it.
void draw_grid(Svg& svg, const Frame& f, double step) {
  std::string minor, major;
  auto lines = [&](double lo, double hi, bool vertical) {
    const long first = static_cast<long>(std::ceil(lo / step - 1e-9));
    const long last = static_cast<long>(std::floor(hi / step + 1e-9));
    for (long i = first; i <= last; ++i) {
      const double v = i * step;
      std::string& d = (i % 5 == 0) ? major : minor;
      if (vertical) d += "M" + num(f.px(v)) + "," + num(f.py(f.y1)) + "V" + num(f.py(f.y0));
      else d += "M" + num(f.px(f.x0)) + "," + num(f.py(v)) + "H" + num(f.px(f.x1));
    }
  };
  lines(f.x0, f.x1, true);
  lines(f.y0, f.y1, false);
  if (!minor.empty()) svg.add("<path d=\"" + minor + "\" stroke=\"" + kGridMinor + "\" stroke-width=\"0.8\" fill=\"none\"/>");
  if (!major.empty()) svg.add("<path d=\"" + major + "\" stroke=\"" + kGridMajor + "\" stroke-width=\"0.9\" fill=\"none\"/>");
}

/// Axis labels in metres along the bottom and left edges of the frame.
void draw_axis_labels(Svg& svg, const Frame& f) {
  const double step = nice_step(45.0 / f.ppm);
  std::string ticks;
  for (long i = static_cast<long>(std::ceil(f.x0 / step - 1e-9)); i * step <= f.x1 + 1e-9; ++i) {
    const double x = i * step;
    ticks += "M" + num(f.px(x)) + "," + num(f.py(f.y0)) + "v4";
    svg.text(f.px(x), f.py(f.y0) + 15, fixed(x, step < 1 ? 1 : 0), kSmallSize, "text-anchor=\"middle\" fill=\"#555\"");
  }
  for (long i = static_cast<long>(std::ceil(f.y0 / step - 1e-9)); i * step <= f.y1 + 1e-9; ++i) {
    const double y = i * step;
    ticks += "M" + num(f.px(f.x0)) + "," + num(f.py(y)) + "h-4";
    svg.text(f.px(f.x0) - 6, f.py(y) + 3.5, fixed(y, step < 1 ? 1 : 0), kSmallSize, "text-anchor=\"end\" fill=\"#555\"");
  }
  svg.add("<path d=\"" + ticks + "\" stroke=\"#555\" stroke-width=\"1\" fill=\"none\"/>");
}

/// A scale bar with its lower-left corner at (x, y) [px]; returns its width.
double draw_scale_bar(Svg& svg, double x, double y, double ppm) {
  const double metres = nice_step(std::max(70.0 / ppm, 1e-3));
  const double w = metres * ppm, h = 5.0;
  svg.add("<rect x=\"" + num(x) + "\" y=\"" + num(y - h) + "\" width=\"" + num(w / 2) + "\" height=\"" + num(h) +
          "\" fill=\"" + kInk + "\" stroke=\"" + kInk + "\" stroke-width=\"1\"/>");
  svg.add("<rect x=\"" + num(x + w / 2) + "\" y=\"" + num(y - h) + "\" width=\"" + num(w / 2) + "\" height=\"" +
          num(h) + "\" fill=\"#ffffff\" stroke=\"" + kInk + "\" stroke-width=\"1\"/>");
  svg.text(x + w / 2, y - h - 4, metres_text(metres), kSmallSize, "text-anchor=\"middle\"");
  return w;
}

/// Obstacles as given (exact shapes) plus raster cells merged into rectangles, clipped to the map.
void draw_obstacles(Svg& svg, const Frame& f, const MapSpec& map, const std::string& clip_id) {
  svg.add("<g clip-path=\"url(#" + clip_id + ")\" fill=\"" + kObstacleFill + "\">");
  if (map.raster_cols > 0 && map.raster_rows > 0 &&
      map.raster.size() == static_cast<std::size_t>(map.raster_cols) * static_cast<std::size_t>(map.raster_rows)) {
    // Horizontal runs of occupied cells, merged with identical runs in the rows above.
    std::string d;
    std::map<std::pair<int, int>, int> open;  // run [c0, c1) → first row
    const double res = map.resolution;
    auto emit = [&](int c0, int c1, int r0, int r1) {
      const double xa = map.origin.x() + c0 * res, xb = map.origin.x() + c1 * res;
      const double ya = map.origin.y() + r0 * res, yb = map.origin.y() + r1 * res;
      d += "M" + f.pt(xa, yb) + "H" + num(f.px(xb)) + "V" + num(f.py(ya)) + "H" + num(f.px(xa)) + "z";
    };
    for (int r = 0; r <= map.raster_rows; ++r) {
      std::set<std::pair<int, int>> runs;
      if (r < map.raster_rows) {
        const std::uint8_t* row = map.raster.data() + static_cast<std::size_t>(r) * map.raster_cols;
        for (int c = 0; c < map.raster_cols;) {
          if (!row[c]) {
            ++c;
            continue;
          }
          int e = c;
          while (e < map.raster_cols && row[e]) ++e;
          runs.insert({c, e});
          c = e;
        }
      }
      for (auto it = open.begin(); it != open.end();) {
        if (runs.count(it->first)) {
          ++it;
          continue;
        }
        emit(it->first.first, it->first.second, it->second, r);
        it = open.erase(it);
      }
      for (const auto& run : runs) open.emplace(run, r);
    }
    if (!d.empty()) svg.add("<path class=\"raster\" d=\"" + d + "\"/>");
  }
  for (const Obstacle& o : map.obstacles) {
    if (const auto* r = std::get_if<RectObstacle>(&o)) {
      if (!(r->w >= 0 && r->h >= 0)) continue;
      svg.add("<rect class=\"obstacle\" x=\"" + num(f.px(r->x)) + "\" y=\"" + num(f.py(r->y + r->h)) + "\" width=\"" +
              num(r->w * f.ppm) + "\" height=\"" + num(r->h * f.ppm) + "\"/>");
    } else if (const auto* c = std::get_if<CircleObstacle>(&o)) {
      if (!(c->r >= 0)) continue;
      svg.add("<circle class=\"obstacle\" cx=\"" + num(f.px(c->x)) + "\" cy=\"" + num(f.py(c->y)) + "\" r=\"" +
              num(c->r * f.ppm) + "\"/>");
    } else if (const auto* p = std::get_if<PolygonObstacle>(&o)) {
      svg.add("<polygon class=\"obstacle\" fill-rule=\"evenodd\" points=\"" + points_attr(f, p->points) + "\"/>");
    }
  }
  svg.add("</g>");
}

void add_clip(Svg& svg, const Frame& f, const std::string& id) {
  svg.add("<defs><clipPath id=\"" + id + "\"><rect x=\"" + num(f.px(f.x0)) + "\" y=\"" + num(f.py(f.y1)) +
          "\" width=\"" + num(f.width()) + "\" height=\"" + num(f.height()) + "\"/></clipPath></defs>");
}

/// The robot's body rectangle at `pose` with a heading mark and its four wheels at their steering angles.
void draw_footprint(Svg& svg, const Frame& f, const Robot& robot, const Pose& pose, const WheelStates& wheels,
                    std::string_view colour, double fill_opacity, bool dashed = false) {
  const RobotParams& p = robot.params();
  const double hl = p.length / 2, hw = p.width / 2;
  std::string g = "<g class=\"footprint\">";
  g += "<polygon points=\"" + points_attr(f, body_rect(pose, 0, 0, 0, hl, hw)) + "\" fill=\"" + std::string(colour) +
       "\" fill-opacity=\"" + num(fill_opacity) + "\" stroke=\"" + std::string(colour) + "\" stroke-width=\"1\"" +
       (dashed ? " stroke-dasharray=\"4 3\"" : "") + "/>";
  // Heading mark: a small triangle pointing forward near the front edge.
  const std::vector<Vec2> nose{body_to_world(pose, 0.92 * hl, 0), body_to_world(pose, 0.55 * hl, 0.32 * hw),
                               body_to_world(pose, 0.55 * hl, -0.32 * hw)};
  g += "<polygon points=\"" + points_attr(f, nose) + "\" fill=\"" + std::string(colour) + "\" fill-opacity=\"0.75\"/>";
  const double wl = 0.07 * p.length, ww = 0.022 * p.width + 0.008;  // half sizes of a wheel
  std::string d;
  for (int i = 0; i < 4; ++i) {
    const Vec2 at = robot.wheel_position(i);
    const std::vector<Vec2> r = body_rect(pose, at.x(), at.y(), wheels[i].angle, wl, ww);
    d += "M" + f.pt(r[0]) + "L" + f.pt(r[1]) + "L" + f.pt(r[2]) + "L" + f.pt(r[3]) + "z";
  }
  g += "<path d=\"" + d + "\" fill=\"#333333\" fill-opacity=\"0.85\"/></g>";
  svg.add(g);
}

/// An arrow from `pose` along its heading, `length` metres long.
void draw_arrow(Svg& svg, const Frame& f, const Pose& pose, double length, std::string_view colour,
                const std::string& css_class) {
  const double x0 = f.px(pose.x), y0 = f.py(pose.y);
  const double dx = portable::cos(pose.theta), dy = -portable::sin(pose.theta);  // pixel space, y down
  const double len = std::max(length * f.ppm, 18.0), head = 9.0, half = 4.5;
  const double x1 = x0 + dx * len, y1 = y0 + dy * len;
  const double bx = x1 - dx * head, by = y1 - dy * head;
  const std::string c(colour);
  svg.add("<g class=\"" + css_class + "\"><line x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(bx) +
          "\" y2=\"" + num(by) + "\" stroke=\"" + c + "\" stroke-width=\"2.2\"/><polygon points=\"" + num(x1) + "," +
          num(y1) + " " + num(bx - dy * half) + "," + num(by + dx * half) + " " + num(bx + dy * half) + "," +
          num(by - dx * half) + "\" fill=\"" + c + "\"/><circle cx=\"" + num(x0) + "\" cy=\"" + num(y0) +
          "\" r=\"3\" fill=\"" + c + "\"/></g>");
}

/// A label next to a pose, placed on the side opposite its heading arrow.
void draw_pose_label(Svg& svg, const Frame& f, const Pose& pose, const std::string& label, double offset_px) {
  const double dx = -portable::cos(pose.theta), dy = portable::sin(pose.theta);
  const double x = f.px(pose.x) + dx * offset_px, y = f.py(pose.y) + dy * offset_px + 4;
  const char* anchor = dx > 0.35 ? "start" : (dx < -0.35 ? "end" : "middle");
  svg.text(x, y, label, kTextSize,
           std::string("text-anchor=\"") + anchor +
               "\" font-weight=\"bold\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\"");
}

/// Spin runs have no translation: an arc with an arrowhead around the centre shows the rotation.
std::string spin_arc_d(const Frame& f, const Vec2& centre, double from, double yaw, double radius) {
  const double r = radius * f.ppm;
  yaw = std::clamp(yaw, -kTwoPi * 0.97, kTwoPi * 0.97);
  if (std::abs(yaw) < 1e-6) yaw = 1e-6;
  std::string d;
  const int n = saturating_int(std::ceil(std::abs(yaw) / 0.1), 8, 100000);
  for (int k = 0; k <= n; ++k) {
    const double a = from + yaw * k / n;
    d += (k == 0 ? "M" : "L") + num(f.px(centre.x()) + r * portable::cos(a)) + "," + num(f.py(centre.y()) - r * portable::sin(a));
  }
  // Arrowhead at the end, tangent to the arc.
  const double a = from + yaw, sgn = yaw > 0 ? 1.0 : -1.0;
  const double ex = f.px(centre.x()) + r * portable::cos(a), ey = f.py(centre.y()) - r * portable::sin(a);
  const double tx = -portable::sin(a) * sgn, ty = -portable::cos(a) * sgn;  // pixel-space tangent
  d += "M" + num(ex - tx * 6 - ty * 4) + "," + num(ey - ty * 6 + tx * 4) + "L" + num(ex) + "," + num(ey) + "L" +
       num(ex - tx * 6 + ty * 4) + "," + num(ey - ty * 6 - tx * 4);
  return d;
}

/// An × of half size `r` [px] at (x, y), white-haloed so that it shows on any colour.
std::string cross_element(double x, double y, double r, const std::string& colour, const std::string& css_class) {
  const std::string d = "M" + num(x - r) + "," + num(y - r) + "L" + num(x + r) + "," + num(y + r) + "M" + num(x - r) +
                        "," + num(y + r) + "L" + num(x + r) + "," + num(y - r);
  return "<g" + (css_class.empty() ? "" : " class=\"" + css_class + "\"") + "><path d=\"" + d +
         "\" stroke=\"#ffffff\" stroke-width=\"5\" stroke-linecap=\"round\"/><path d=\"" + d + "\" stroke=\"" + colour +
         "\" stroke-width=\"2.4\" stroke-linecap=\"round\"/></g>";
}

// ---- Legend ----------------------------------------------------------------------------------------

struct LegendItem {
  enum class Kind { line, dashed, switch_marker, cusp, cross, footprint, arrow, heading, row_break, thin, band, ramp };
  LegendItem(Kind kind_, std::string colour_, std::string label_, std::string low_ = "", std::string high_ = "")
      : kind(kind_), colour(std::move(colour_)), label(std::move(label_)), low(std::move(low_)), high(std::move(high_)) {}
  Kind kind;
  std::string colour;  ///< ramp: the id of its linearGradient
  std::string label;
  std::string low, high;  ///< ramp: the values at its ends; line: `high` its width, band: `low` its opacity,
                          ///< footprint: `low` its dash pattern (each if set)
};

constexpr double kRampLength = 72.0;  ///< the legend's speed ramp [px]

double legend_item_width(const LegendItem& item) {
  if (item.kind == LegendItem::Kind::heading) return text_width(item.label, kTextSize) + 8;
  if (item.kind == LegendItem::Kind::ramp)
    return text_width(item.label, kTextSize) + 6 + text_width(item.low, kSmallSize) + 4 + kRampLength + 4 +
           text_width(item.high, kSmallSize) + 18;
  return 30 + text_width(item.label, kTextSize) + 18;
}

/// Draws the items left to right from (x, y) [px, y = top], wrapping at `max_width`; returns the height used.
double draw_legend(Svg& svg, double x, double y, double max_width, const std::vector<LegendItem>& items) {
  const double row_height = 20;
  double cx = x, cy = y + 10;
  std::string g = "<g class=\"legend\">";
  svg.add(g);
  for (const LegendItem& item : items) {
    if (item.kind == LegendItem::Kind::row_break) {
      if (cx > x) cx = x, cy += row_height;
      continue;
    }
    const double w = legend_item_width(item);
    if (cx > x && cx + w > x + max_width) {
      cx = x;
      cy += row_height;
    }
    const std::string c = item.colour;
    switch (item.kind) {
      case LegendItem::Kind::line:
        svg.add("<line x1=\"" + num(cx) + "\" y1=\"" + num(cy) + "\" x2=\"" + num(cx + 24) + "\" y2=\"" + num(cy) +
                "\" stroke=\"" + c + "\" stroke-width=\"" + (item.high.empty() ? num(kPathWidth) : item.high) +
                "\" stroke-linecap=\"round\"/>");
        break;
      case LegendItem::Kind::dashed:
        svg.add("<line x1=\"" + num(cx) + "\" y1=\"" + num(cy) + "\" x2=\"" + num(cx + 24) + "\" y2=\"" + num(cy) +
                "\" stroke=\"" + c + "\" stroke-width=\"2.2\" stroke-dasharray=\"6 4\"/>");
        break;
      case LegendItem::Kind::switch_marker:
        svg.add("<circle cx=\"" + num(cx + 12) + "\" cy=\"" + num(cy) + "\" r=\"4.5\" fill=\"#ffffff\" stroke=\"" +
                std::string(kInk) + "\" stroke-width=\"1.6\"/>");
        break;
      case LegendItem::Kind::cusp:
        svg.add("<rect x=\"" + num(cx + 9) + "\" y=\"" + num(cy - 3) + "\" width=\"6\" height=\"6\" fill=\"" + c +
                "\" transform=\"rotate(45 " + num(cx + 12) + " " + num(cy) + ")\"/>");
        break;
      case LegendItem::Kind::cross:
        svg.add(cross_element(cx + 12, cy, 5.0, c, ""));
        break;
      case LegendItem::Kind::footprint:
        svg.add("<rect x=\"" + num(cx + 3) + "\" y=\"" + num(cy - 6) + "\" width=\"18\" height=\"12\" fill=\"" + c +
                "\" fill-opacity=\"0.12\" stroke=\"" + c + "\" stroke-width=\"1\"" +
                (item.low.empty() ? "" : " stroke-dasharray=\"" + item.low + "\"") + "/>");
        break;
      case LegendItem::Kind::arrow:
        svg.add("<line x1=\"" + num(cx + 2) + "\" y1=\"" + num(cy) + "\" x2=\"" + num(cx + 16) + "\" y2=\"" + num(cy) +
                "\" stroke=\"" + c + "\" stroke-width=\"2.2\"/><polygon points=\"" + num(cx + 24) + "," + num(cy) + " " +
                num(cx + 15) + "," + num(cy - 4.5) + " " + num(cx + 15) + "," + num(cy + 4.5) + "\" fill=\"" + c + "\"/>");
        break;
      case LegendItem::Kind::thin:
        svg.add("<line x1=\"" + num(cx) + "\" y1=\"" + num(cy) + "\" x2=\"" + num(cx + 24) + "\" y2=\"" + num(cy) +
                "\" stroke=\"" + c + "\" stroke-width=\"1.3\"/>");
        break;
      case LegendItem::Kind::band:
        svg.add("<rect x=\"" + num(cx + 2) + "\" y=\"" + num(cy - 6) + "\" width=\"20\" height=\"12\" fill=\"" + c +
                "\" fill-opacity=\"" + (item.low.empty() ? "0.3" : item.low) + "\" stroke=\"" + c +
                "\" stroke-opacity=\"0.5\" stroke-width=\"0.8\"/>");
        break;
      case LegendItem::Kind::ramp: {  // "label  low ▬▬▬ high"
        svg.text(cx, cy + 4.5, item.label, kTextSize);
        double x = cx + text_width(item.label, kTextSize) + 6;
        svg.text(x, cy + 4, item.low, kSmallSize, "fill=\"#555555\"");
        x += text_width(item.low, kSmallSize) + 4;
        svg.add("<rect x=\"" + num(x) + "\" y=\"" + num(cy - 5) + "\" width=\"" + num(kRampLength) +
                "\" height=\"10\" fill=\"url(#" + c + ")\" stroke=\"#777777\" stroke-width=\"0.8\"/>");
        svg.text(x + kRampLength + 4, cy + 4, item.high, kSmallSize, "fill=\"#555555\"");
        cx += w;
        continue;
      }
      case LegendItem::Kind::heading:
        svg.text(cx, cy + 4.5, item.label, kTextSize, "font-weight=\"bold\"");
        cx += w;
        continue;
      case LegendItem::Kind::row_break:
        continue;
    }
    svg.text(cx + 30, cy + 4.5, item.label, kTextSize);
    cx += w;
  }
  svg.add("</g>");
  return cy - y + 10;
}

// ---- Paths -----------------------------------------------------------------------------------------

/// Within rounding (a switch's two waypoints can differ in the last bit, as the path is integrated piece by piece).
bool same_position(const Pose& a, const Pose& b) { return portable::hypot(a.x - b.x, a.y - b.y) <= 1e-9; }

bool is_switch(const std::vector<Waypoint>& w, std::size_t i) {
  return i + 1 < w.size() && w[i].mode != w[i + 1].mode && same_position(w[i].pose, w[i + 1].pose);
}

/// Cusps: waypoints where the direction flips within one mode (spin excluded). The waypoint at a cusp already
/// carries the new direction (path/path.hpp), so it is the first one that differs from its predecessor.
std::vector<Vec2> cusps_of(const std::vector<Waypoint>& w) {
  std::vector<Vec2> out;
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (w[i - 1].mode == w[i].mode && w[i].mode != Mode::spin && w[i - 1].direction != w[i].direction)
      out.push_back(w[i].pose.position());
  }
  return out;
}

std::string polyline_d(const Frame& f, const std::vector<Waypoint>& w, std::size_t first, std::size_t last) {
  std::string d;
  std::string previous;
  for (std::size_t i = first; i <= last; ++i) {
    const std::string p = f.pt(w[i].pose.x, w[i].pose.y);
    if (p == previous) continue;
    d += (d.empty() ? "M" : "L") + p;
    previous = p;
  }
  if (d.find('L') == std::string::npos) d += "L" + previous;  // a single point: round caps draw a dot
  return d;
}

double yaw_travelled(const std::vector<Waypoint>& w, std::size_t first, std::size_t last) {
  double yaw = 0;
  for (std::size_t i = first; i < last; ++i) yaw += angle_difference(w[i + 1].pose.theta, w[i].pose.theta);
  return yaw;
}

void draw_cusps(Svg& svg, const Frame& f, const std::vector<Vec2>& cusps, std::string_view colour) {
  for (const Vec2& c : cusps) {
    const double x = f.px(c.x()), y = f.py(c.y());
    svg.add("<rect class=\"cusp\" x=\"" + num(x - 3.2) + "\" y=\"" + num(y - 3.2) +
            "\" width=\"6.4\" height=\"6.4\" fill=\"" + std::string(colour) + "\" stroke=\"#ffffff\" stroke-width=\"0.8\"" +
            " transform=\"rotate(45 " + num(x) + " " + num(y) + ")\"/>");
  }
}

std::string modes_text(const std::vector<Mode>& modes) {
  std::string out;
  for (const Mode m : modes) out += (out.empty() ? "" : ", ") + std::string(mode_name(m));
  return out;
}

std::string summary_text(const std::string& label, const std::string& modes, const PlanResult* r) {
  std::string out = label + (modes.empty() ? "" : " (" + modes + ")") + ": ";
  if (!r) return out + "not planned";
  if (!r->success) return out + "no path (" + std::string(reason_name(r->reason)) + ")";
  const PathMetrics& m = r->path.metrics;
  out += "length " + fixed(m.length, 2) + " m, cost " + fixed(m.cost, 2);
  out += ", " + std::to_string(m.switches) + (m.switches == 1 ? " switch" : " switches");
  out += ", " + std::to_string(m.reversals) + (m.reversals == 1 ? " reversal" : " reversals");
  return out;
}

}  // namespace

std::string_view mode_colour(Mode mode) {
  switch (mode) {
    case Mode::ackermann: return "#1f77b4";
    case Mode::lateral: return "#d62728";
    case Mode::parallel: return "#2ca02c";
    case Mode::spin: return "#9467bd";
  }
  return "#000000";
}

// ---- The trajectory ----------------------------------------------------------------------------------

namespace {

using trajectory::Trajectory;
using trajectory::TrajectorySample;
using trajectory::TrajectorySegment;

constexpr double kOutlineWidth = 8.6;  ///< the trajectory's outline in its mode's colour [px]
constexpr double kTrackWidth = 3.4;    ///< the speed-coloured track inside it [px]
constexpr double kRawWidth = 1.3;      ///< the raw path under it [px]
constexpr int kSpeedBins = 20;
constexpr const char* kSwitchBand = "#8c8c8c";
constexpr const char* kSwitchOpacity = "0.3";
constexpr const char* kModeBandOpacity = "0.13";
constexpr const char* kLimitColour = "#b2182b";
/// Wheel colours in the steering-rate plot (FL, FR, RL, RR): none of them a mode's.
constexpr std::array<const char*, 4> kWheelColours{"#222222", "#ff7f0e", "#17becf", "#8c564b"};
constexpr std::array<const char*, 4> kWheelNames{"FL", "FR", "RL", "RR"};
/// Their widths: drawn widest first, so that wheels turning alike (all of them, in a switch) show as nested stripes.
constexpr std::array<double, 4> kWheelWidths{1.1, 2.2, 3.4, 4.6};

/// The speed ramp, 0 → v_max: pale yellow to orange (ColorBrewer YlOrBr without its dark end): a hue none of the
/// modes has, and lighter than all of them, so the mode outline stays visible around it.
constexpr std::array<std::array<int, 3>, 5> kRamp{{{255, 255, 212}, {254, 227, 145}, {254, 196, 79}, {254, 153, 41},
                                                   {236, 112, 20}}};

std::string ramp_colour(double fraction) {
  const double x = std::clamp(fraction, 0.0, 1.0) * (kRamp.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(x), kRamp.size() - 2);
  const double u = x - static_cast<double>(i);
  char buf[8];
  int rgb[3];
  for (int c = 0; c < 3; ++c) rgb[c] = static_cast<int>(std::lround(kRamp[i][c] + u * (kRamp[i + 1][c] - kRamp[i][c])));
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buf;
}

std::string ramp_gradient(const std::string& id) {
  std::string out = "<defs><linearGradient id=\"" + id + "\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">";
  for (int k = 0; k <= 8; ++k)
    out += "<stop offset=\"" + num(k / 8.0) + "\" stop-color=\"" + ramp_colour(k / 8.0) + "\"/>";
  return out + "</linearGradient></defs>";
}

/// The speed shown for a sample: the centre's |v|, in spin (where the centre stands) the wheels' rim speed, which
/// v_max bounds there.
double shown_speed(const TrajectorySample& x) {
  if (x.mode != Mode::spin) return std::abs(x.speed);
  double rim = 0.0;
  for (const trajectory::WheelSample& w : x.wheels) rim = std::max(rim, std::abs(w.speed));
  return rim;
}

struct TrackPoint {
  Vec2 p;
  double speed = 0.0;
};

/// Points along the driven form of a translating segment, at most `step` metres apart, with the speed at each.
std::vector<TrackPoint> track_of(const TrajectorySegment& seg, const Robot& robot, double step) {
  std::vector<TrackPoint> out;
  const double length = seg.drive.length(robot);
  const int n = saturating_int(std::ceil(length / step), 1, 20000);
  for (int i = 0; i <= n; ++i) {
    const double s = length * i / n;
    const double t = trajectory::time_at_distance(seg.profile, s);
    out.push_back({trajectory::pose_at(seg.drive, robot, s).position(), trajectory::profile_state(seg.profile, t).speed});
  }
  return out;
}

/// The trajectory on the map: each drive segment outlined in its mode's colour, inside it the track coloured by
/// speed (one <path> per speed band); spin segments, which do not move the centre, are the raw path's arcs.
void draw_track(Svg& svg, const Frame& f, const Robot& robot, const Trajectory& tr) {
  const double step = std::clamp(2.0 / f.ppm, 0.005, 0.05);
  std::vector<std::vector<TrackPoint>> tracks;
  for (const TrajectorySegment& seg : tr.segments) {
    if (seg.in_place || !seg.drive.translates() || seg.length <= 0) continue;
    std::vector<TrackPoint> track = track_of(seg, robot, step);
    std::string d;
    for (const TrackPoint& q : track) d += (d.empty() ? "M" : "L") + f.pt(q.p);
    svg.add("<path class=\"trajectory-outline mode-" + std::string(mode_name(seg.drive.mode)) + "\" d=\"" + d +
            "\" fill=\"none\" stroke=\"" + std::string(mode_colour(seg.drive.mode)) + "\" stroke-width=\"" +
            num(kOutlineWidth) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>");
    tracks.push_back(std::move(track));
  }
  // The track: runs of equal speed band, each from its first point to the next run's first point.
  std::vector<std::string> bands(kSpeedBins);
  const double v_max = std::max(tr.limits.v_max, 1e-9);
  for (const std::vector<TrackPoint>& track : tracks) {
    std::size_t first = 0;
    int band = -1;
    for (std::size_t i = 0; i + 1 < track.size(); ++i) {
      const double v = 0.5 * (track[i].speed + track[i + 1].speed);
      const int b = std::clamp(static_cast<int>(v / v_max * kSpeedBins), 0, kSpeedBins - 1);
      if (b == band) continue;
      if (band >= 0) {
        std::string& d = bands[static_cast<std::size_t>(band)];
        for (std::size_t k = first; k <= i; ++k) d += (k == first ? "M" : "L") + f.pt(track[k].p);
      }
      first = i;
      band = b;
    }
    if (band >= 0) {
      std::string& d = bands[static_cast<std::size_t>(band)];
      for (std::size_t k = first; k < track.size(); ++k) d += (k == first ? "M" : "L") + f.pt(track[k].p);
    }
  }
  // A thin white gap between the outline and the track keeps the two colours apart.
  std::string gap;
  for (const std::vector<TrackPoint>& track : tracks)
    for (std::size_t k = 0; k < track.size(); ++k) gap += (k == 0 ? "M" : "L") + f.pt(track[k].p);
  if (!gap.empty())
    svg.add("<path class=\"trajectory-gap\" d=\"" + gap + "\" fill=\"none\" stroke=\"#ffffff\" stroke-width=\"" +
            num(kTrackWidth + 1.6) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>");
  for (int b = 0; b < kSpeedBins; ++b) {
    if (bands[static_cast<std::size_t>(b)].empty()) continue;
    svg.add("<path class=\"trajectory-speed\" d=\"" + bands[static_cast<std::size_t>(b)] + "\" fill=\"none\" stroke=\"" +
            ramp_colour((b + 0.5) / kSpeedBins) + "\" stroke-width=\"" + num(kTrackWidth) +
            "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>");
  }
}

WheelStates wheels_of(const TrajectorySample& x) {
  WheelStates out{};
  for (int i = 0; i < 4; ++i) out[i] = {x.wheels[i].angle, x.wheels[i].speed};
  return out;
}

/// Footprints on the trajectory, with the wheels as they stand: when the robot sets off, after every mode switch (in
/// the new mode), every `spacing` metres of travel and at the end.
void draw_trajectory_footprints(Svg& svg, const Frame& f, const Robot& robot, const Trajectory& tr, double spacing) {
  std::vector<double> times;
  double last = 0.0;
  for (std::size_t k = 0; k < tr.segments.size(); ++k) {
    const TrajectorySegment& seg = tr.segments[k];
    if (seg.in_place) continue;
    const double from = seg.distance_before, to = from + seg.length;
    if (k == 0 || seg.drive.switches_before > 0) {
      times.push_back(seg.depart_time());
      last = from;
    }
    if (spacing <= 0 || !seg.drive.translates()) continue;
    for (double next = last + spacing; next < to - 1e-6; next += spacing) {
      if (next < from - 1e-9) continue;
      times.push_back(seg.depart_time() + trajectory::time_at_distance(seg.profile, next - from));
      last = next;
    }
  }
  times.push_back(tr.metrics.execution_time);
  for (const double t : times) {
    const TrajectorySample x = trajectory::sample_at(tr, robot, t);
    draw_footprint(svg, f, robot, x.pose, wheels_of(x), mode_colour(x.mode), 0.10);
  }
}

/// A small time plot: time [s] right, a value up.
struct Plot {
  double left = 0, top = 0, width = 1, height = 1;
  double t1 = 1, v0 = 0, v1 = 1;
  double x(double t) const { return left + t / t1 * width; }
  double y(double v) const { return top + (v1 - v) / (v1 - v0) * height; }
};

/// The plots' time series: every sample of the trajectory (each phase boundary among them) and one per pixel.
std::vector<TrajectorySample> plot_series(const Trajectory& tr, const Robot& robot, double width_px) {
  std::vector<double> times;
  const double total = tr.metrics.execution_time;
  const int n = saturating_int(std::ceil(width_px), 1, 5000);
  for (int k = 0; k <= n; ++k) times.push_back(total * k / n);
  for (const TrajectorySample& x : tr.samples) times.push_back(x.t);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  std::vector<TrajectorySample> out;
  out.reserve(times.size());
  for (const double t : times) out.push_back(trajectory::sample_at(tr, robot, t));
  return out;
}

/// Background bands: the mode of each stretch of time (its colour, light), a mode switch at rest in grey.
void draw_bands(Svg& svg, const Plot& p, const std::vector<TrajectorySample>& series) {
  std::size_t first = 0;
  for (std::size_t i = 1; i <= series.size(); ++i) {
    const TrajectorySample& a = series[first];
    const bool same = i < series.size() && series[i].mode == a.mode &&
                      (series[i].phase == trajectory::Phase::switch_mode) == (a.phase == trajectory::Phase::switch_mode);
    if (same) continue;
    const double t_end = i < series.size() ? series[i].t : series.back().t;
    const bool switching = a.phase == trajectory::Phase::switch_mode;
    const std::string colour = switching ? kSwitchBand : std::string(mode_colour(a.mode));
    if (t_end > a.t)
      svg.add("<rect class=\"band " + std::string(switching ? "switch" : "mode-" + std::string(mode_name(a.mode))) +
              "\" x=\"" + num(p.x(a.t)) + "\" y=\"" + num(p.top) + "\" width=\"" + num(p.x(t_end) - p.x(a.t)) +
              "\" height=\"" + num(p.height) + "\" fill=\"" + colour + "\" fill-opacity=\"" +
              (switching ? kSwitchOpacity : kModeBandOpacity) + "\"/>");
    first = i;
  }
}

/// Frame, value ticks with labels, and time ticks (labelled when `time_labels`).
void draw_plot_axes(Svg& svg, const Plot& p, double value_step, int value_decimals, double time_step,
                    bool time_labels, const std::string& y_label) {
  std::string grid, ticks;
  for (long i = static_cast<long>(std::ceil(p.v0 / value_step - 1e-9)); i * value_step <= p.v1 + 1e-9; ++i) {
    const double v = i * value_step, y = p.y(v);
    grid += "M" + num(p.left) + "," + num(y) + "h" + num(p.width);
    ticks += "M" + num(p.left) + "," + num(y) + "h-4";
    svg.text(p.left - 6, y + 3.5, fixed(std::abs(v) < 1e-12 ? 0.0 : v, value_decimals), kSmallSize,
             "text-anchor=\"end\" fill=\"#555\"");
  }
  for (long i = 0; i * time_step <= p.t1 + 1e-9; ++i) {
    const double x = p.x(i * time_step);
    grid += "M" + num(x) + "," + num(p.top) + "v" + num(p.height);
    ticks += "M" + num(x) + "," + num(p.top + p.height) + "v4";
    if (time_labels)
      svg.text(x, p.top + p.height + 15, fixed(i * time_step, time_step < 1 ? 1 : 0), kSmallSize,
               "text-anchor=\"middle\" fill=\"#555\"");
  }
  svg.add("<path d=\"" + grid + "\" stroke=\"" + kGridMinor + "\" stroke-width=\"0.8\" fill=\"none\"/>");
  svg.add("<path d=\"" + ticks + "\" stroke=\"#555\" stroke-width=\"1\" fill=\"none\"/>");
  svg.add("<rect x=\"" + num(p.left) + "\" y=\"" + num(p.top) + "\" width=\"" + num(p.width) + "\" height=\"" +
          num(p.height) + "\" fill=\"none\" stroke=\"#9a9a9a\" stroke-width=\"1\"/>");
  const double cx = p.left - 40, cy = p.top + p.height / 2;
  svg.text(cx, cy, y_label, kSmallSize,
           "text-anchor=\"middle\" transform=\"rotate(-90 " + num(cx) + " " + num(cy) + ")\"");
}

/// A horizontal limit line with its label at the right end, above the line (below when `below`).
void draw_limit(Svg& svg, const Plot& p, double v, const std::string& label, bool below) {
  const double y = p.y(v);
  svg.add("<line class=\"limit\" x1=\"" + num(p.left) + "\" y1=\"" + num(y) + "\" x2=\"" + num(p.left + p.width) +
          "\" y2=\"" + num(y) + "\" stroke=\"" + kLimitColour + "\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"/>");
  if (!label.empty())
    svg.text(p.left + p.width - 4, below ? y + 12 : y - 4, label, kSmallSize,
             "text-anchor=\"end\" fill=\"" + std::string(kLimitColour) + "\"");
}

std::string series_d(const Plot& p, const std::vector<TrajectorySample>& series, int wheel) {
  std::string d;
  for (const TrajectorySample& x : series) {
    const double v = wheel < 0 ? shown_speed(x) : x.wheels[static_cast<std::size_t>(wheel)].rate;
    d += (d.empty() ? "M" : "L") + num(p.x(x.t)) + "," + num(p.y(v));
  }
  return d;
}

std::string seconds(double t) { return fixed(t, 2) + " s"; }

/// "−6.6 %", "+6.8 %" (a typographic minus, as on the plots' axes).
std::string signed_percent(double fraction) {
  const std::string digits = fixed(std::abs(100.0 * fraction), 1);
  return (fraction < 0 && digits != "0.0" ? "−" : "+") + digits + " %";
}

/// "7.97 s (raw path 8.53 s, −6.6 %), 1 of 2 segments smoothed"
std::string execution_text(const Trajectory& tr) {
  const trajectory::TrajectoryMetrics& m = tr.metrics;
  std::string out = seconds(m.execution_time) + " (raw path " + seconds(m.raw_execution_time);
  if (m.raw_execution_time > 0 && m.execution_time < m.raw_execution_time - 5e-3)
    out += ", " + signed_percent(m.execution_time / m.raw_execution_time - 1.0);
  int drives = 0;
  for (const TrajectorySegment& seg : tr.segments) drives += seg.in_place ? 0 : 1;
  return out + "), " + std::to_string(m.smoothed_segments) + " of " + std::to_string(drives) +
         (drives == 1 ? " segment" : " segments") + " smoothed";
}

/// The trajectory's header lines: the limits, both planners' execution times (the baseline's left out when a tracked
/// run stands in its place: no baseline and options.tracking), their difference.
std::vector<std::string> trajectory_lines(const Trajectory& tr, const PlanResult* base,
                                          const PlanFigureOptions& options) {
  const trajectory::MotionLimits& l = tr.limits;
  std::vector<std::string> lines;
  lines.push_back("Trajectory: segments smoothed where it helps, timed within v_max " + fixed(l.v_max, 2) + " m/s, a_max " +
                  fixed(l.a_max, 2) + " m/s², wheel steering rate " + fixed(l.steer_rate, 2) + " rad/s");
  lines.push_back("Execution time, " + options.multimodal_label + ": " + execution_text(tr));
  if (!base && options.tracking) return lines;
  std::string b = "Execution time, " + options.baseline_label + ": ";
  if (!base) b += "not planned";
  else if (!base->success) b += "no path (" + std::string(reason_name(base->reason)) + ")";
  else if (!base->trajectory) b += "no trajectory";
  else b += execution_text(*base->trajectory);
  lines.push_back(b);
  if (base && base->success && base->trajectory) {
    const double mm = tr.metrics.execution_time, bl = base->trajectory->metrics.execution_time;
    if (bl > 0) {
      const double change = mm - bl;
      lines.push_back(options.multimodal_label + " drives " + fixed(std::abs(change), 2) + " s " +
                      (change <= 0 ? "faster" : "slower") + " than " + options.baseline_label + " (" +
                      signed_percent(change / bl) + ")");
    }
  }
  return lines;
}

// ---- A tracked run ----------------------------------------------------------------------------------

/// The tracked robot: magenta, a hue that none of the modes, the speed ramp, the baseline or the wheels have.
constexpr const char* kTrackedColour = "#e7298a";
constexpr const char* kLongitudinalColour = "#222222";

WheelStates actual_wheels(const tracking::TrackingSample& x) {
  WheelStates out{};
  for (std::size_t i = 0; i < 4; ++i) out[i] = {x.actual[i], 0.0};
  return out;
}

/// The recorded sample nearest time `t` (`samples` not empty, in time order).
const tracking::TrackingSample& sample_near(const std::vector<tracking::TrackingSample>& samples, double t) {
  const auto later = std::lower_bound(samples.begin(), samples.end(), t,
                                      [](const tracking::TrackingSample& x, double at) { return x.t < at; });
  if (later == samples.end()) return samples.back();
  if (later == samples.begin() || later->t - t <= t - std::prev(later)->t) return *later;
  return *std::prev(later);
}

/// The run on the map: footprints a quarter, half and three quarters of the way and where it ended (dashed, the wheels
/// as they pointed), the true path over them, and a cross where the footprint first touched an obstacle.
void draw_tracked(Svg& svg, const Frame& f, const Robot& robot, const tracking::TrackingResult& run) {
  const std::vector<tracking::TrackingSample>& samples = run.samples;
  if (samples.empty()) return;
  const double last = static_cast<double>(samples.size() - 1);
  for (const double share : {0.25, 0.5, 0.75, 1.0}) {
    const tracking::TrackingSample& x = samples[static_cast<std::size_t>(std::lround(share * last))];
    draw_footprint(svg, f, robot, x.pose, actual_wheels(x), kTrackedColour, 0.05, true);
  }
  std::string d, previous;
  for (const tracking::TrackingSample& x : samples) {
    const std::string p = f.pt(x.pose.x, x.pose.y);
    if (p == previous) continue;
    d += (d.empty() ? "M" : "L") + p;
    previous = p;
  }
  if (d.find('L') == std::string::npos) d += "L" + previous;
  svg.add("<path class=\"tracked\" d=\"" + d + "\" fill=\"none\" stroke=\"" + kTrackedColour +
          "\" stroke-width=\"1.8\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>");
  if (run.metrics.collision) {
    const tracking::TrackingSample& x = sample_near(samples, run.metrics.collision_time);
    draw_footprint(svg, f, robot, x.pose, actual_wheels(x), kInk, 0.12);
    svg.add(cross_element(f.px(x.pose.x), f.py(x.pose.y), 7.0, kInk, "tracked-collision"));
  }
}

/// "Tracked (seed 1, noise default): success; lateral error mean 1.2 cm, max 3.4 cm; …".
std::string tracked_line(const tracking::TrackingResult& run) {
  const tracking::TrackingMetrics& m = run.metrics;
  const tracking::ErrorStats& e = m.overall;
  std::string verdict = m.success ? "success" : "failed";
  if (m.collision) verdict += ", collided at " + seconds(m.collision_time);
  else if (!m.settled) verdict += ", not at rest " + seconds(run.options.settle_time) + " after the planned end";
  else if (!m.success) verdict += ", stopped beyond the goal tolerance " + fixed(100.0 * run.options.goal_tolerance, 1) + " cm";
  return "Tracked (seed " + std::to_string(run.options.seed) + ", noise " + std::string(tracking::noise_name(run.options.noise)) +
         "): " + verdict + "; lateral error mean " + fixed(100.0 * e.mean_lateral, 1) + " cm, max " +
         fixed(100.0 * e.max_lateral, 1) + " cm; longitudinal mean " + fixed(100.0 * e.mean_longitudinal, 1) +
         " cm, max " + fixed(100.0 * e.max_longitudinal, 1) + " cm; goal " + fixed(100.0 * m.goal_position_error, 1) +
         " cm; at rest after " + seconds(m.completion_time) + " (planned " + seconds(m.planned_time) + ")";
}

/// The run's lateral and longitudinal errors over time [cm], on `p` (its time axis as the plots above it).
void draw_error_plot(Svg& svg, Plot p, const std::vector<TrajectorySample>& series, const tracking::TrackingResult& run,
                     double time_step) {
  double largest = 0.0;
  for (const tracking::TrackingSample& x : run.samples)
    largest = std::max({largest, std::abs(x.error.lateral), std::abs(x.error.longitudinal)});
  p.v1 = std::max(1.0, 120.0 * largest);  // cm, with a margin; at least ±1 cm
  p.v0 = -p.v1;
  const std::string id = "error-plot-clip";
  svg.add("<defs><clipPath id=\"" + id + "\"><rect x=\"" + num(p.left) + "\" y=\"" + num(p.top) + "\" width=\"" +
          num(p.width) + "\" height=\"" + num(p.height) + "\"/></clipPath></defs>");
  svg.add("<g class=\"error-plot\">");
  svg.add("<g clip-path=\"url(#" + id + ")\">");
  draw_bands(svg, p, series);
  svg.add("</g>");
  const double step = nice_step(p.v1 / 2.5);
  draw_plot_axes(svg, p, step, step < 0.1 ? 2 : (step < 1 ? 1 : 0), time_step, true, "tracking error [cm]");
  svg.add("<g clip-path=\"url(#" + id + ")\">");
  for (const bool lateral : {false, true}) {
    std::string d;
    for (const tracking::TrackingSample& x : run.samples)
      d += (d.empty() ? "M" : "L") + num(p.x(x.t)) + "," +
           num(p.y(100.0 * (lateral ? x.error.lateral : x.error.longitudinal)));
    svg.add("<path class=\"" + std::string(lateral ? "lateral-error" : "longitudinal-error") + "\" d=\"" + d +
            "\" fill=\"none\" stroke=\"" + (lateral ? kTrackedColour : kLongitudinalColour) + "\" stroke-width=\"" +
            (lateral ? "1.6" : "1.2") + "\" stroke-linejoin=\"round\"/>");
  }
  svg.add("</g></g>");
}

constexpr double kPlotHeight = 120.0;
constexpr double kPlotGap = 14.0;
constexpr double kPlotLeft = 62.0;  ///< room for the value labels and the rotated axis label

/// The trajectory panel from `top` across `width`: header lines, speed over time, wheel steering rates over time, a
/// tracked run's errors over time (when `run` is set), a legend. Returns its height.
double draw_trajectory_panel(Svg& svg, double top, double width, const Robot& robot, const Trajectory& tr,
                             const std::vector<std::string>& lines, const tracking::TrackingResult* run) {
  double y = top;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    y += kTextSize + 5;
    svg.text(kMargin, y, lines[i], kTextSize, i == 0 ? "font-weight=\"bold\"" : "");
  }
  const double total = tr.metrics.execution_time;
  if (!(total > 0)) return y - top + 4;

  Plot speed;
  speed.left = kMargin + kPlotLeft;
  speed.top = y + 16;
  speed.width = std::max(100.0, width - speed.left - kMargin);
  speed.height = kPlotHeight;
  speed.t1 = total;
  if (run && !run->samples.empty()) speed.t1 = std::max(total, run->samples.back().t);  // the robot may stop late
  const double v_max = std::max(tr.limits.v_max, 1e-9);
  speed.v1 = 1.25 * v_max;
  Plot rate = speed;
  rate.top = speed.top + speed.height + kPlotGap;
  const double rate_max = std::max(tr.limits.steer_rate, 1e-9);
  rate.v0 = -1.3 * rate_max, rate.v1 = 1.3 * rate_max;
  const double time_step = nice_step(speed.t1 * 55.0 / speed.width);

  const std::vector<TrajectorySample> series = plot_series(tr, robot, speed.width);
  bool spin = false;
  for (const TrajectorySample& x : series) spin = spin || x.mode == Mode::spin;

  for (const Plot* p : {&speed, &rate}) {
    const std::string id = p == &speed ? "speed-plot-clip" : "rate-plot-clip";
    svg.add("<defs><clipPath id=\"" + id + "\"><rect x=\"" + num(p->left) + "\" y=\"" + num(p->top) + "\" width=\"" +
            num(p->width) + "\" height=\"" + num(p->height) + "\"/></clipPath></defs>");
    svg.add("<g class=\"" + std::string(p == &speed ? "speed-plot" : "rate-plot") + "\">");
    svg.add("<g clip-path=\"url(#" + id + ")\">");
    draw_bands(svg, *p, series);
    svg.add("</g>");
    const double step = p == &speed ? nice_step(speed.v1 / 4) : nice_step(rate.v1 / 2.5);
    const int decimals = step < 0.1 ? 2 : (step < 1 ? 1 : 0);
    draw_plot_axes(svg, *p, step, decimals, time_step, p == &rate && !run,
                   p == &speed ? (spin ? "|v| (spin: rim) [m/s]" : "speed |v| [m/s]") : "steer rate [rad/s]");
    svg.add("<g clip-path=\"url(#" + id + ")\">");
    if (p == &speed) {
      draw_limit(svg, speed, v_max, "v_max " + fixed(v_max, 2) + " m/s", false);
      svg.add("<path class=\"speed\" d=\"" + series_d(speed, series, -1) + "\" fill=\"none\" stroke=\"" + kInk +
              "\" stroke-width=\"1.6\" stroke-linejoin=\"round\"/>");
    } else {
      draw_limit(svg, rate, rate_max, "+" + fixed(rate_max, 2) + " rad/s", false);
      draw_limit(svg, rate, -rate_max, "−" + fixed(rate_max, 2) + " rad/s", true);
      for (int w = 3; w >= 0; --w)
        svg.add("<path class=\"wheel-rate wheel-" + std::string(kWheelNames[static_cast<std::size_t>(w)]) + "\" d=\"" +
                series_d(rate, series, w) + "\" fill=\"none\" stroke=\"" + kWheelColours[static_cast<std::size_t>(w)] +
                "\" stroke-width=\"" + num(kWheelWidths[static_cast<std::size_t>(w)]) + "\" stroke-linejoin=\"round\"/>");
    }
    svg.add("</g></g>");
  }
  Plot bottom = rate;
  if (run) {
    bottom.top = rate.top + rate.height + kPlotGap;
    draw_error_plot(svg, bottom, series, *run, time_step);
  }
  const double axis_y = bottom.top + bottom.height + 30;
  svg.text(bottom.left + bottom.width / 2, axis_y, "time [s]", kSmallSize, "text-anchor=\"middle\"");

  std::vector<LegendItem> legend;
  std::vector<Mode> used;
  for (const TrajectorySample& x : series)
    if (std::find(used.begin(), used.end(), x.mode) == used.end()) used.push_back(x.mode);
  for (const Mode m : kAllModes)
    if (std::find(used.begin(), used.end(), m) != used.end())
      legend.push_back({LegendItem::Kind::band, std::string(mode_colour(m)), std::string(mode_name(m)), kModeBandOpacity});
  legend.push_back({LegendItem::Kind::band, kSwitchBand, "mode switch (at rest)", kSwitchOpacity});
  legend.push_back({LegendItem::Kind::dashed, kLimitColour, "limit"});
  legend.push_back({LegendItem::Kind::row_break, "", ""});
  legend.push_back({LegendItem::Kind::line, kInk, "speed"});
  for (std::size_t w = 0; w < 4; ++w)
    legend.push_back({LegendItem::Kind::line, kWheelColours[w], std::string(kWheelNames[w]) + " wheel", "",
                      num(kWheelWidths[w])});
  if (run) {
    legend.push_back({LegendItem::Kind::row_break, "", ""});
    legend.push_back({LegendItem::Kind::line, kTrackedColour, "lateral error", "", "1.6"});
    legend.push_back({LegendItem::Kind::line, kLongitudinalColour, "longitudinal error", "", "1.2"});
  }
  const double legend_h = draw_legend(svg, rate.left, axis_y + 6, width - rate.left - kMargin, legend);
  return axis_y + 6 + legend_h - top;
}

}  // namespace

// ---- The plan figure ---------------------------------------------------------------------------------

std::string plan_svg(const Scenario& scenario, const PlanResult& multimodal, const PlanResult* baseline,
                     const PlanFigureOptions& options) {
  const MapSpec& map = scenario.map;
  const Robot robot(scenario.robot);
  const double extent = std::max({map.width, map.height, 1e-3});
  const double ppm = options.pixels_per_metre > 0 ? options.pixels_per_metre : std::clamp(800.0 / extent, 4.0, 200.0);

  // Header text.
  const std::string title = scenario.name.empty() ? "scenario" : scenario.name;
  const PlanResult* base = baseline;
  const std::string mm_line = summary_text(options.multimodal_label, modes_text(scenario.planner.modes), &multimodal);
  // The trajectory, when the plan has one (and a path that moves or stands somewhere), and a run of it.
  const Trajectory* traj = options.trajectory && multimodal.success && multimodal.trajectory &&
                                   !multimodal.path.waypoints.empty()
                               ? &*multimodal.trajectory
                               : nullptr;
  const tracking::TrackingResult* run = traj ? options.tracking : nullptr;
  const std::string base_line =
      !base && run ? tracked_line(*run) : summary_text(options.baseline_label, "ackermann only", base);
  const std::vector<std::string> traj_lines = traj ? trajectory_lines(*traj, base, options) : std::vector<std::string>{};

  Frame f;
  f.x0 = map.origin.x();
  f.y0 = map.origin.y();
  f.x1 = f.x0 + map.width;
  f.y1 = f.y0 + map.height;
  f.ppm = ppm;
  f.left = kMargin + 34;
  f.top = kMargin + kTitleSize + 2 * (kTextSize + 6) + 14;

  const double header_width = std::max({text_width(title, kTitleSize), text_width(base_line, kTextSize),
                                        text_width(mm_line, kTextSize)}) + 2 * kMargin;
  double width = std::max({f.left + f.width() + kMargin, header_width, 560.0});
  for (const std::string& line : traj_lines) width = std::max(width, text_width(line, kTextSize) + 2 * kMargin);

  Svg svg;
  svg.text(kMargin, kMargin + kTitleSize - 2, title, kTitleSize, "font-weight=\"bold\"");
  svg.text(kMargin, kMargin + kTitleSize + kTextSize + 4, base_line, kTextSize, "fill=\"#555555\"");
  svg.text(kMargin, kMargin + kTitleSize + 2 * kTextSize + 10, mm_line, kTextSize);

  // Map.
  add_clip(svg, f, "map-clip");
  draw_grid(svg, f, ppm >= 8 ? 1.0 : nice_step(8.0 / ppm));
  draw_obstacles(svg, f, map, "map-clip");
  svg.add("<rect class=\"border\" x=\"" + num(f.px(f.x0)) + "\" y=\"" + num(f.py(f.y1)) + "\" width=\"" +
          num(f.width()) + "\" height=\"" + num(f.height()) + "\" fill=\"none\" stroke=\"" + kInk +
          "\" stroke-width=\"1.5\"/>");
  draw_axis_labels(svg, f);

  std::vector<LegendItem> legend;
  svg.add("<g clip-path=\"url(#map-clip)\">");

  // Goal footprint (target pose), then the baseline underneath the multi-modal path.
  const WheelStates goal_wheels = robot.inverse_kinematics(scenario.goal_mode.value_or(Mode::ackermann), 0.0, 0.0);
  draw_footprint(svg, f, robot, scenario.goal, goal_wheels, kInk, 0.0, true);
  if (base && base->success && !base->path.waypoints.empty()) {
    const auto& w = base->path.waypoints;
    svg.add("<path class=\"baseline\" d=\"" + polyline_d(f, w, 0, w.size() - 1) + "\" fill=\"none\" stroke=\"" +
            kBaselineColour + "\" stroke-width=\"2.2\" stroke-dasharray=\"7 4\" stroke-linejoin=\"round\"/>");
    draw_cusps(svg, f, cusps_of(w), kBaselineColour);
    legend.push_back({LegendItem::Kind::dashed, kBaselineColour, options.baseline_label + " (ackermann only)"});
    legend.push_back({LegendItem::Kind::row_break, "", ""});
  }

  bool any_cusp = base && base->success && !cusps_of(base->path.waypoints).empty();
  if (multimodal.success && !multimodal.path.waypoints.empty()) {
    const std::vector<Waypoint>& w = multimodal.path.waypoints;
    // Footprints: at the start, at every switch (in the new mode), every footprint_spacing, at the end; on the
    // trajectory when there is one.
    if (traj) draw_trajectory_footprints(svg, f, robot, *traj, options.footprint_spacing);
    double last_s = w.front().s;
    for (std::size_t i = 0; i < w.size() && !traj; ++i) {
      const bool first = i == 0, end = i + 1 == w.size();
      const bool after_switch = i > 0 && is_switch(w, i - 1);
      const bool spaced = options.footprint_spacing > 0 && w[i].s - last_s >= options.footprint_spacing - 1e-9;
      if (!(first || end || after_switch || spaced) || is_switch(w, i)) continue;
      draw_footprint(svg, f, robot, w[i].pose, w[i].wheels, mode_colour(w[i].mode), 0.10);
      last_s = w[i].s;
    }
    // One path element per mode run. Under a trajectory the raw path is thin (where smoothing moved the path it
    // shows beside the trajectory's outline), except in spin, which the trajectory leaves to it.
    std::vector<Mode> used;
    std::size_t first = 0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (i + 1 < w.size() && w[i + 1].mode == w[i].mode) continue;
      const Mode m = w[i].mode;
      const bool travels = w[i].s > w[first].s;  // a mode only stood in (e.g. left at the start) is not listed
      if (travels && std::find(used.begin(), used.end(), m) == used.end()) used.push_back(m);
      const std::string colour(mode_colour(m));
      std::string d = m == Mode::spin ? spin_arc_d(f, w[first].pose.position(), w[first].pose.theta,
                                                    yaw_travelled(w, first, i), 0.45 * robot.inscribed_radius())
                                      : polyline_d(f, w, first, i);
      const double run_width = traj && m != Mode::spin ? kRawWidth : kPathWidth;
      svg.add("<path class=\"run mode-" + std::string(mode_name(m)) + "\" d=\"" + d + "\" fill=\"none\" stroke=\"" +
              colour + "\" stroke-width=\"" + num(run_width) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>");
      first = i + 1;
    }
    if (traj) draw_track(svg, f, robot, *traj);
    const std::vector<Vec2> cusps = cusps_of(w);
    draw_cusps(svg, f, cusps, kInk);
    any_cusp = any_cusp || !cusps.empty();
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      if (!is_switch(w, i)) continue;
      svg.add("<circle class=\"switch\" cx=\"" + num(f.px(w[i].pose.x)) + "\" cy=\"" + num(f.py(w[i].pose.y)) +
              "\" r=\"4.5\" fill=\"#ffffff\" stroke=\"" + kInk + "\" stroke-width=\"1.6\"/>");
    }
    if (run) draw_tracked(svg, f, robot, *run);
    legend.push_back({LegendItem::Kind::heading, kInk, options.multimodal_label + ":"});
    for (const Mode m : kAllModes)
      if (std::find(used.begin(), used.end(), m) != used.end())
        legend.push_back({LegendItem::Kind::line, std::string(mode_colour(m)), std::string(mode_name(m))});
    if (multimodal.path.metrics.switches > 0) legend.push_back({LegendItem::Kind::switch_marker, kInk, "mode switch"});
    legend.push_back({LegendItem::Kind::row_break, "", ""});
    if (traj) {
      svg.add(ramp_gradient("speed-ramp"));
      legend.push_back({LegendItem::Kind::ramp, "speed-ramp", "trajectory (outline: mode), speed |v|", "0",
                        fixed(traj->limits.v_max, 2) + " m/s"});
      legend.push_back({LegendItem::Kind::thin, "#777777", "raw path"});
      legend.push_back({LegendItem::Kind::row_break, "", ""});
    }
    if (run) {
      legend.push_back({LegendItem::Kind::line, kTrackedColour,
                        "tracked robot (seed " + std::to_string(run->options.seed) + ", noise " +
                            std::string(tracking::noise_name(run->options.noise)) + ")",
                        "", "1.8"});
      legend.push_back({LegendItem::Kind::footprint, kTrackedColour, "its footprint", "4 3"});
      if (run->metrics.collision) legend.push_back({LegendItem::Kind::cross, kInk, "collision"});
      legend.push_back({LegendItem::Kind::row_break, "", ""});
    }
  } else {
    const WheelStates start_wheels = robot.inverse_kinematics(scenario.start_mode, 0.0, 0.0);
    draw_footprint(svg, f, robot, scenario.start, start_wheels, kInk, 0.0);
  }
  const double arrow = 0.9 * robot.params().length;
  draw_arrow(svg, f, scenario.start, arrow, kInk, "start");
  draw_arrow(svg, f, scenario.goal, arrow, kInk, "goal");
  const double label_offset = 0.55 * robot.params().length * ppm + 8;
  draw_pose_label(svg, f, scenario.start, "start", label_offset);
  draw_pose_label(svg, f, scenario.goal, "goal", label_offset);
  svg.add("</g>");

  if (any_cusp) legend.push_back({LegendItem::Kind::cusp, kInk, "reversal"});
  legend.push_back({LegendItem::Kind::footprint, "#777777",
                    options.footprint_spacing > 0 ? "footprint (every " + metres_text(options.footprint_spacing) + ")"
                                                  : "footprint"});
  legend.push_back({LegendItem::Kind::arrow, kInk, "start / goal"});

  // Below the map: scale bar, then the legend.
  const double below = f.top + f.height() + 26;
  const double bar = draw_scale_bar(svg, kMargin, below + 20, ppm);
  const double legend_x = kMargin + bar + 24;
  const double legend_h = draw_legend(svg, legend_x, below + 2, width - legend_x - kMargin, legend);
  double height = below + std::max(legend_h, 24.0) + kMargin;
  if (traj) height += draw_trajectory_panel(svg, height, width, robot, *traj, traj_lines, run) + kMargin;
  return svg.finish(width, height);
}

// ---- The curve figure --------------------------------------------------------------------------------

namespace {

/// Sample poses along a piece: at most 2 cm of travel and 0.05 rad of turning apart.
std::vector<Pose> sample_piece(const MotionPiece& piece) {
  const double rate = std::max(std::abs(piece.yaw_rate), std::abs(piece.course_rate));
  double step = 0.02;
  if (rate > 0) step = std::min(step, 0.05 / rate);
  const int n = saturating_int(std::ceil(piece.length() / step), 1, 2000);
  std::vector<Pose> out;
  for (int k = 0; k <= n; ++k) out.push_back(piece.pose_at(piece.length() * k / n));
  return out;
}

WheelStates wheels_on(const Robot& robot, const MotionPiece& piece, double s) {
  const double v_ref = robot.params().v_ref;
  const double v = piece.motion.mode == Mode::spin ? (piece.yaw_rate >= 0 ? v_ref : -v_ref)
                                                   : piece.motion.direction * v_ref;
  return robot.inverse_kinematics(piece.motion.mode, v, piece.relative_course_at(s));
}

std::string curve_title(const ModalCurve& c) {
  std::string out(mode_name(c.mode));
  if (c.exists && !c.word.empty() && c.word != out) out += "  " + c.word;
  return out;
}

std::string curve_subtitle(const ModalCurve& c) {
  if (!c.exists) return "no curve";
  return "length " + fixed(c.length, 2) + " m, cost " + fixed(c.cost, 2);
}

std::string pose_text(const Pose& p) {
  return "(" + fixed(p.x, 2) + ", " + fixed(p.y, 2) + ", " + fixed(rad_to_deg(p.theta), 0) + "°)";
}

void draw_curve(Svg& svg, const Frame& f, const Robot& robot, const ModalCurve& c, double footprint_spacing) {
  if (!c.exists) return;
  const std::string colour(mode_colour(c.mode));
  // Footprints first, under the curve.
  double travelled = 0, last = 0;
  for (std::size_t i = 0; i < c.pieces.size(); ++i) {
    const MotionPiece& p = c.pieces[i];
    if (footprint_spacing > 0) {
      for (double s = std::max(0.0, last + footprint_spacing - travelled); s < p.length() - 1e-9; s += footprint_spacing) {
        if (travelled + s < 1e-9) continue;  // the start is drawn separately
        draw_footprint(svg, f, robot, p.pose_at(s), wheels_on(robot, p, s), colour, 0.06);
        last = travelled + s;
      }
    }
    travelled += p.length();
  }
  if (!c.pieces.empty()) {
    const MotionPiece& p0 = c.pieces.front();
    const MotionPiece& pn = c.pieces.back();
    draw_footprint(svg, f, robot, p0.start, wheels_on(robot, p0, 0.0), colour, 0.10);
    draw_footprint(svg, f, robot, pn.end(), wheels_on(robot, pn, pn.length()), colour, 0.10);
  }
  std::vector<Vec2> cusps;
  for (std::size_t i = 0; i < c.pieces.size(); ++i) {
    const MotionPiece& p = c.pieces[i];
    std::string d;
    if (!p.translates) {
      d = spin_arc_d(f, p.start.position(), p.start.theta, p.yaw_rate * p.length(), 0.45 * robot.inscribed_radius());
    } else {
      for (const Pose& q : sample_piece(p)) d += (d.empty() ? "M" : "L") + f.pt(q.x, q.y);
    }
    const bool reverse = p.motion.direction < 0 && p.motion.mode != Mode::spin;
    svg.add("<path class=\"piece mode-" + std::string(mode_name(p.motion.mode)) + "\" d=\"" + d +
            "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"" + num(kPathWidth) +
            "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"" + (reverse ? " stroke-dasharray=\"7 4\"" : "") + "/>");
    if (i > 0 && p.motion.mode != Mode::spin && p.motion.direction != c.pieces[i - 1].motion.direction)
      cusps.push_back(p.start.position());
  }
  draw_cusps(svg, f, cusps, kInk);
}

}  // namespace

std::string curves_svg(const std::vector<ModalCurve>& curves, const Pose& from, const Pose& to, const Robot& robot,
                       const CurveFigureOptions& options) {
  // Common extent: both poses and every curve, plus the footprint.
  double x0 = std::min(from.x, to.x), x1 = std::max(from.x, to.x);
  double y0 = std::min(from.y, to.y), y1 = std::max(from.y, to.y);
  for (const ModalCurve& c : curves) {
    if (!c.exists) continue;
    for (const MotionPiece& p : c.pieces)
      for (const Pose& q : sample_piece(p)) {
        x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
        y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
      }
  }
  const double pad = robot.circumscribed_radius() + 0.35;
  x0 -= pad, x1 += pad, y0 -= pad, y1 += pad;
  // At least 2 m each way, centred.
  auto widen = [](double& lo, double& hi, double min_size) {
    if (hi - lo >= min_size) return;
    const double mid = 0.5 * (lo + hi);
    lo = mid - min_size / 2, hi = mid + min_size / 2;
  };
  widen(x0, x1, 2.0);
  widen(y0, y1, 2.0);
  const double ppm = options.pixels_per_metre > 0 ? options.pixels_per_metre
                                                  : std::clamp(320.0 / std::max(x1 - x0, y1 - y0), 10.0, 250.0);

  const std::size_t panels = options.overlay ? 1 : std::max<std::size_t>(1, curves.size());
  const std::size_t per_row = std::min<std::size_t>(panels, 4);
  const std::size_t rows = (panels + per_row - 1) / per_row;
  const double panel_w = (x1 - x0) * ppm, panel_h = (y1 - y0) * ppm;
  const double gap = 34, header = 40;
  const double top = kMargin + kTitleSize + kTextSize + 16;

  const std::string title = "Multi-modal Reeds–Shepp curves";
  const std::string subtitle = "from " + pose_text(from) + " to " + pose_text(to);
  const double width = std::max({kMargin * 2 + 30 + per_row * panel_w + (per_row - 1) * gap,
                                 text_width(subtitle, kTextSize) + 2 * kMargin, 520.0});

  Svg svg;
  svg.text(kMargin, kMargin + kTitleSize - 2, title, kTitleSize, "font-weight=\"bold\"");
  svg.text(kMargin, kMargin + kTitleSize + kTextSize + 4, subtitle, kTextSize, "fill=\"#555555\"");

  bool any_reverse = false, any_cusp = false;
  std::vector<Mode> used;
  for (const ModalCurve& c : curves) {
    if (!c.exists) continue;
    if (std::find(used.begin(), used.end(), c.mode) == used.end()) used.push_back(c.mode);
    for (std::size_t i = 0; i < c.pieces.size(); ++i) {
      const MotionPiece& p = c.pieces[i];
      if (p.motion.mode != Mode::spin && p.motion.direction < 0) any_reverse = true;
      if (i > 0 && p.motion.mode != Mode::spin && p.motion.direction != c.pieces[i - 1].motion.direction)
        any_cusp = true;
    }
  }

  for (std::size_t k = 0; k < panels; ++k) {
    Frame f;
    f.x0 = x0, f.x1 = x1, f.y0 = y0, f.y1 = y1, f.ppm = ppm;
    f.left = kMargin + 30 + (k % per_row) * (panel_w + gap);
    f.top = top + header + (k / per_row) * (panel_h + header + 30);
    const std::string clip = "panel-clip-" + std::to_string(k);
    add_clip(svg, f, clip);

    // Panel header.
    if (options.overlay) {
      svg.text(f.left, f.top - 24, "all curves", kTextSize, "font-weight=\"bold\"");
      std::string sub;
      for (const ModalCurve& c : curves)
        sub += (sub.empty() ? "" : ",  ") + std::string(mode_name(c.mode)) + " " +
               (c.exists ? fixed(c.length, 2) + " m" : "none");
      svg.text(f.left, f.top - 8, sub, kSmallSize, "fill=\"#555555\"");
    } else if (!curves.empty()) {
      const ModalCurve& c = curves[k];
      svg.text(f.left, f.top - 24, curve_title(c), kTextSize,
               "font-weight=\"bold\" fill=\"" + std::string(mode_colour(c.mode)) + "\"");
      svg.text(f.left, f.top - 8, curve_subtitle(c), kSmallSize, "fill=\"#555555\"");
    }

    draw_grid(svg, f, ppm >= 8 ? (ppm >= 120 ? 0.5 : 1.0) : nice_step(8.0 / ppm));
    svg.add("<rect x=\"" + num(f.px(x0)) + "\" y=\"" + num(f.py(y1)) + "\" width=\"" + num(panel_w) + "\" height=\"" +
            num(panel_h) + "\" fill=\"none\" stroke=\"#9a9a9a\" stroke-width=\"1\"/>");
    draw_axis_labels(svg, f);
    svg.add("<g clip-path=\"url(#" + clip + ")\">");
    draw_footprint(svg, f, robot, to, robot.inverse_kinematics(Mode::ackermann, 0.0, 0.0), kInk, 0.0, true);
    if (options.overlay) {
      for (const ModalCurve& c : curves) draw_curve(svg, f, robot, c, options.footprint_spacing);
    } else if (!curves.empty()) {
      draw_curve(svg, f, robot, curves[k], options.footprint_spacing);
    }
    const double arrow = 0.9 * robot.params().length;
    draw_arrow(svg, f, from, arrow, kInk, "start");
    draw_arrow(svg, f, to, arrow, kInk, "goal");
    svg.add("</g>");
  }

  std::vector<LegendItem> legend;
  for (const Mode m : kAllModes)
    if (std::find(used.begin(), used.end(), m) != used.end())
      legend.push_back({LegendItem::Kind::line, std::string(mode_colour(m)), std::string(mode_name(m))});
  if (any_reverse) legend.push_back({LegendItem::Kind::dashed, kInk, "reverse"});
  if (any_cusp) legend.push_back({LegendItem::Kind::cusp, kInk, "cusp"});
  legend.push_back({LegendItem::Kind::footprint, "#777777",
                    options.footprint_spacing > 0 ? "footprint (every " + metres_text(options.footprint_spacing) + ")"
                                                  : "footprint"});
  legend.push_back({LegendItem::Kind::arrow, kInk, "start / goal"});

  const double below = top + header + rows * (panel_h + header + 30) - header - 30 + 30;
  const double bar = draw_scale_bar(svg, kMargin + 30, below + 20, ppm);
  const double legend_x = kMargin + 30 + bar + 24;
  const double legend_h = draw_legend(svg, legend_x, below + 2, width - legend_x - kMargin, legend);
  return svg.finish(width, below + std::max(legend_h, 24.0) + kMargin);
}

}  // namespace quadsteer::io
