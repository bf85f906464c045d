// quadsteer curve: analytic curves — Reeds–Shepp lengths in batch, or every mode's curve between two poses.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/curves/reeds_shepp.hpp"
#include "quadsteer/io/curve_json.hpp"
#include "quadsteer/io/svg.hpp"

namespace quadsteer::cli {

namespace {

/// One batch line "x0 y0 th0 x1 y1 th1 R" → "LENGTH WORD"; an empty path prints the word "-".
bool answer_batch_line(const std::string& line, std::string& out, std::string& error) {
  std::istringstream in(line);
  double v[7];
  for (int i = 0; i < 7; ++i) {
    std::string token;
    if (!(in >> token)) {
      error = "expected 7 numbers 'x0 y0 th0 x1 y1 th1 R', got " + std::to_string(i);
      return false;
    }
    char* end = nullptr;
    v[i] = std::strtod(token.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v[i])) {
      error = "field " + std::to_string(i + 1) + ": not a finite number: '" + token + "'";
      return false;
    }
  }
  std::string extra;
  if (in >> extra) {
    error = "expected 7 numbers, found more: '" + extra + "'";
    return false;
  }
  if (!(v[6] > 0)) {
    error = "R: must be > 0";
    return false;
  }
  const rs::Path path = rs::ReedsShepp(v[6]).shortest({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9f ", path.length);
  const std::string word = path.word();
  out = buf + (word.empty() ? std::string("-") : word);
  return true;
}

int run_batch() {
  std::string line;
  int line_number = 0;
  bool failed = false;
  while (std::getline(std::cin, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string answer, error;
    if (answer_batch_line(line, answer, error)) {
      std::cout << answer << '\n';
    } else {
      std::cout.flush();
      std::cerr << "error: line " << line_number << ": " << error << "\n";
      failed = true;
    }
  }
  std::cout.flush();
  return failed ? kExitBadInput : kExitOk;
}

Pose parse_pose(const Args& args, const std::string& option) {
  const auto text = args.value(option);
  if (!text) throw UsageError("--" + option + " x,y,theta is required");
  std::istringstream in(*text);
  double v[3];
  char comma = 0;
  for (int i = 0; i < 3; ++i) {
    if (!(in >> v[i]) || !std::isfinite(v[i]) || (i < 2 && (!(in >> comma) || comma != ',')))
      throw UsageError("--" + option + ": expected x,y,theta (three finite numbers), got '" + *text + "'");
  }
  std::string rest;
  if (in >> rest) throw UsageError("--" + option + ": unexpected '" + rest + "'");
  return {v[0], v[1], v[2]};
}

void print_curve_text(const ModalCurve& c) {
  const std::string name(mode_name(c.mode));
  if (!c.exists) {
    std::printf("%-10s no curve (%s)\n", name.c_str(),
                c.mode == Mode::parallel ? "headings differ: parallel keeps the heading"
                                         : "positions differ: spin turns in place only");
    return;
  }
  std::printf("%-10s length %.6f m  cost %.6f  %s\n", name.c_str(), c.length, c.cost,
              c.word.empty() ? "(empty)" : c.word.c_str());
}

int run_modal(const Args& args) {
  RobotParams robot_params;
  PlannerConfig planner;
  if (auto file = args.value("scenario")) {
    const io::ScenarioLoad load = load_scenario_reporting_warnings(*file);
    robot_params = load.scenario.robot;
    planner = load.scenario.planner;
  }
  const std::string mode_text = args.value("mode").value_or("all");
  std::vector<Mode> modes;
  if (mode_text == "all") {
    modes.assign(kAllModes.begin(), kAllModes.end());
  } else if (auto m = mode_from_name(mode_text)) {
    modes.push_back(*m);
  } else {
    throw UsageError("--mode: unknown mode '" + mode_text + "' (ackermann, lateral, parallel, spin or all)");
  }
  const Pose from = parse_pose(args, "from"), to = parse_pose(args, "to");
  const Robot robot(robot_params);
  const ModalConnector connector(robot, planner.weights);
  std::vector<ModalCurve> curves;
  const CurveChoice choice = args.flag("cheapest") ? CurveChoice::cheapest : CurveChoice::shortest;
  for (Mode m : modes) curves.push_back(connector.connect(m, from, to, std::nullopt, choice));

  if (args.flag("json")) {
    nlohmann::json out = nlohmann::json::array();
    for (const ModalCurve& c : curves) out.push_back(io::modal_curve_to_json(c, from, connector));
    std::cout << (modes.size() == 1 ? out[0] : out).dump(2) << "\n";
  } else {
    for (const ModalCurve& c : curves) print_curve_text(c);
  }
  if (auto svg = args.value("svg")) {
    std::ofstream file(*svg);
    if (!file) throw UsageError("--svg: cannot write '" + *svg + "'");
    file << io::curves_svg(curves, from, to, robot);
  }
  return kExitOk;
}

int run_curve(const Args& args) {
  if (args.flag("batch")) {
    if (args.value("mode") || args.value("from") || args.value("to"))
      throw UsageError("--batch reads poses from stdin; it takes no --mode/--from/--to");
    return run_batch();
  }
  return run_modal(args);
}

}  // namespace

Command curve_command() {
  return {{"curve",
           "quadsteer curve --batch < lines | quadsteer curve --from x,y,th --to x,y,th [--mode MODE] [options]",
           "Analytic curves. With --batch, read lines 'x0 y0 th0 x1 y1 th1 R' from stdin and print one\n"
           "'LENGTH WORD' line each (the shortest Reeds–Shepp path for turning radius R; LENGTH in metres with\n"
           "9 decimals, WORD like L+S+R-, '-' for an empty path); blank lines are skipped, a malformed line\n"
           "prints 'error: line N: …' on stderr and the exit code is 2 after the rest are done. Otherwise\n"
           "print the curve of one mode (or of every mode with --mode all, the paper's Fig. 3) between two\n"
           "poses, for the robot of --scenario or the Table I defaults: the shortest, or with --cheapest the\n"
           "cheapest under the cost model. A parallel curve needs equal headings (parallel never turns).",
           {{"batch", "", "Reeds–Shepp lengths for lines read from stdin"},
            {"mode", "MODE", "ackermann, lateral, parallel, spin, or all (default all)"},
            {"from", "x,y,th", "start pose (metres, radians)"},
            {"to", "x,y,th", "goal pose (metres, radians)"},
            {"scenario", "FILE", "take the robot and planner weights from this scenario"},
            {"cheapest", "", "the cheapest curve under the cost model (what the planner connects with), not the shortest"},
            {"json", "", "print the curves as JSON (summary, pieces, waypoints with wheel states)"},
            {"svg", "FILE", "draw the curves side by side into an SVG file"}},
           0,
           0},
          run_curve};
}

}  // namespace quadsteer::cli
