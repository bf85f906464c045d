// Importers for public planning benchmarks (docs/benchmarks.md): TPCAP parking cases, Bench-MR polygon worlds,
// BARN cylinder worlds and MovingAI grid queries, each turned into a Scenario in our conventions (body-centre
// poses, headings in (−π, π], metres, a bounded map). They live at the edge: the planner never sees a benchmark
// format, only the Scenario. Every reader reports bad input as InputError naming the file and the place in it
// ("V[12]" for the 1-based entry of a TPCAP vector, "line 3" for a line).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadsteer/io/errors.hpp"
#include "quadsteer/kinematics/geometry.hpp"
#include "quadsteer/plan/scenario.hpp"
#include "quadsteer/world/obstacle.hpp"

namespace quadsteer::io {

enum class BenchmarkSet { tpcap, benchmr, barn, movingai };

std::string_view benchmark_set_name(BenchmarkSet set);
std::optional<BenchmarkSet> benchmark_set_from_name(std::string_view name);

/// Which robot plans in an imported scene.
enum class ImportRobot {
  benchmark,  ///< the benchmark's own vehicle (its size; our 4WIS modes given to it), the scene unscaled
  quadsteer,  ///< our Table I robot, the scene scaled by `scale`
};

std::string_view import_robot_name(ImportRobot robot);
std::optional<ImportRobot> import_robot_from_name(std::string_view name);

/// The robot a set is imported with when none is asked for: the benchmark's vehicle for TPCAP (the car its
/// scenes were made for); our robot for Bench-MR (its rounded car is not a rectangle), BARN (unscaled: the
/// Jackal's world as it is) and MovingAI (a point agent's grid has no vehicle).
ImportRobot default_import_robot(BenchmarkSet set);

struct ImportOptions {
  std::optional<ImportRobot> robot;  ///< default: default_import_robot(set)
  /// Scene scale for ImportRobot::quadsteer (MovingAI: metres per grid cell). Default: TPCAP and Bench-MR the
  /// ratio of our robot's width to the benchmark vehicle's, BARN 1, MovingAI the map's entry in
  /// docs/benchmarks.md. Must be 1 (or unset) with ImportRobot::benchmark.
  std::optional<double> scale;
  std::optional<int> index;  ///< MovingAI: which query of the .scen file (0-based, default 0); other sets: unset
  /// The occupancy raster's cell [m] for the exact shapes of TPCAP, Bench-MR and BARN (default: 1/25 of the robot's
  /// width, rounded down to a millimetre); MovingAI's grid is its own raster and refuses it.
  std::optional<double> raster;
};

/// An imported scene and what was chosen on the way.
struct ImportedScenario {
  Scenario scenario;
  ImportRobot robot = ImportRobot::quadsteer;
  double scale = 1.0;
  Vec2 shift{0.0, 0.0};  ///< subtracted from every source coordinate before scaling (TPCAP's far-away cases)
  std::vector<InputIssue> warnings;
};

/// Reads `path` (TPCAP: CaseN.csv; Bench-MR: ENV_K.csv with robot_*.csv beside it; BARN: world_N_cylinders.csv;
/// MovingAI: a .scen file with its .map beside it) and builds the scenario. Throws InputError on bad input or
/// options that do not apply to the set.
ImportedScenario import_benchmark(BenchmarkSet set, const std::string& path, const ImportOptions& options);

// ---- The source formats, exposed for tests and other tools ----------------------------------------------------

/// A case in the TPCAP vector format (also Bench-MR's converted files): two poses as stored, and the polygons.
struct PolygonCase {
  Pose start;  ///< as stored: TPCAP rear axle, Bench-MR robot centroid; heading not wrapped
  Pose goal;
  std::vector<std::vector<Vec2>> polygons;
};

/// Parses the flat comma-separated vector x0,y0,θ0,xf,yf,θf,m,n_1..n_m,vertices (docs/benchmarks.md). Checks that
/// its length is exactly 7 + m + 2·Σn_i and that every polygon has at least 3 vertices.
PolygonCase parse_polygon_case(std::string_view text, const std::string& label);

/// A robot outline in its body frame about the benchmark's reference point (Bench-MR's robot_*.csv: "x,y" rows).
std::vector<Vec2> parse_outline_csv(std::string_view text, const std::string& label);

/// BARN's world_N_cylinders.csv: header "x_m,y_m,radius_m", one cylinder per row.
std::vector<CircleObstacle> parse_barn_cylinders(std::string_view text, const std::string& label);

/// A MovingAI .map grid; row 0 is the file's top row.
struct CharGrid {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> blocked;  ///< width·height, row-major from the top-left; 1 = not passable

  bool is_blocked(int col, int row) const { return blocked[static_cast<std::size_t>(row) * width + col] != 0; }
};

/// '.', 'G' and 'S' are passable; every other character ('@', 'O', 'T', 'W') is not.
CharGrid parse_movingai_map(std::string_view text, const std::string& label);

/// One line of a MovingAI .scen file; x is the column and y the row, (0, 0) the top-left cell.
struct GridQuery {
  int bucket = 0;
  std::string map;  ///< as written (may carry a folder prefix; match on the basename)
  int map_width = 0, map_height = 0;
  int start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;
  double optimal_length = 0.0;  ///< octile length for a point agent [cells]
};

std::vector<GridQuery> parse_movingai_scen(std::string_view text, const std::string& label);

/// The start heading of a MovingAI query: the direction of the first step of an octile-optimal grid path from the
/// start cell to the goal cell (8-connected, no corner cutting; ties go to the first of E, NE, N, NW, W, SW, S, SE),
/// or 0 when the goal is the start or unreachable. Counter-clockwise from +x with +y up (the file's rows point down).
double movingai_first_step_heading(const CharGrid& grid, const GridQuery& query);

// ---- Sets --------------------------------------------------------------------------------------------------------

/// One case of a set as bench-external runs it.
struct BenchmarkCase {
  std::string file;
  std::optional<int> index;  ///< MovingAI: the query
  std::string label;         ///< "Case7", "parking1_0", "world_15", "Berlin_0_256 #3"
};

/// The cases of a set found in `dir`, in order: TPCAP Case1…Case20 by number, Bench-MR's ENV_K.csv by name, BARN's
/// worlds by number, and the first `queries_per_map` queries of every .scen file (by name). Throws InputError when
/// the folder has none.
std::vector<BenchmarkCase> benchmark_cases(BenchmarkSet set, const std::string& dir, int queries_per_map = 20);

}  // namespace quadsteer::io
