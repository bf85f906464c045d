// SVG figures: the plan figure of the paper's Fig. 4/5 (map, baseline Hybrid A* path, multi-modal path
// coloured by mode, footprints, switches) and the curve figure of its Fig. 3 (multi-modal Reeds–Shepp
// curves between two poses). World x right / y up is drawn with y up; 1 m grid, scale bar, legend.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/plan/scenario.hpp"
#include "quadsteer/tracking/tracker.hpp"

namespace quadsteer::io {

/// The colour of a mode in every figure: ackermann #1f77b4, lateral #d62728, parallel #2ca02c, spin #9467bd.
std::string_view mode_colour(Mode mode);

struct PlanFigureOptions {
  double pixels_per_metre = 0.0;   ///< 0: the map's longer side gets about 800 px
  double footprint_spacing = 1.0;  ///< footprint every this much travel [m]; ≤ 0: only at switches and ends
  std::string baseline_label = "Hybrid A*";
  std::string multimodal_label = "Multi-modal Hybrid A*";
  bool trajectory = true;  ///< draw the multi-modal result's trajectory when it has one
  /// A closed-loop run of that trajectory (tracking::track) to draw over it, or null.
  const tracking::TrackingResult* tracking = nullptr;
};

/// The plan figure for `scenario`: obstacles (exact shapes, and raster cells merged into rectangles), map
/// border, 1 m grid with axis labels and a scale bar, the baseline path (grey, dashed; omitted when
/// `baseline` is null or failed), the multi-modal path as one <path class="run mode-NAME"> per mode run,
/// footprints with wheels, a marker at each mode switch, start and goal arrows, a legend and a title with
/// both planners' length and cost (or failure reason).
/// When `multimodal` carries a trajectory (PlanResult::trajectory) the figure shows it too: on the map its driven
/// path outlined in each segment's mode colour and filled by speed (a ramp 0 … v_max, <path
/// class="trajectory-speed">), the raw path thin beneath it, footprints on the trajectory; below the map a panel with
/// both planners' execution times (smoothed and raw path; the baseline's from `baseline->trajectory`), |v| over time
/// with the v_max line and mode bands, and the four wheels' steering rates with the ±max_steer_rate lines.
/// With `options.tracking` the figure also shows the tracked run: on the map the robot's true path (<path
/// class="tracked">, magenta) with a few footprints, the wheels as they pointed, and a cross where it first touched
/// an obstacle (class="tracked-collision"); a header line with its errors; below the plots, its lateral and
/// longitudinal errors over time (class="error-plot"). Without a baseline the header gives the run in its place.
std::string plan_svg(const Scenario& scenario, const PlanResult& multimodal, const PlanResult* baseline,
                     const PlanFigureOptions& options = {});

struct CurveFigureOptions {
  bool overlay = false;            ///< all curves in one panel instead of one panel each, side by side
  double footprint_spacing = 1.0;  ///< footprint every this much arc length [m]; ≤ 0: only at the ends
  double pixels_per_metre = 0.0;   ///< 0: each panel about 320 px on its longer side
};

/// The curve figure: every curve of `curves` from `from` to `to` (one panel each, same scale, or overlaid),
/// forward pieces solid and reverse pieces dashed in the mode's colour, footprints with wheel angles,
/// cusps marked, each panel titled with mode, word, length and cost ("no curve" when it does not exist).
std::string curves_svg(const std::vector<ModalCurve>& curves, const Pose& from, const Pose& to, const Robot& robot,
                       const CurveFigureOptions& options = {});

}  // namespace quadsteer::io
