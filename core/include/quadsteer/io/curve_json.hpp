// JSON form of analytic curves (`quadsteer curve --json`, the JS API's curve()): schema in docs/curves.md.
#pragma once

#include <nlohmann/json.hpp>

#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/path/path.hpp"

namespace quadsteer::io {

/// The curve's summary, pieces, and its waypoints with wheel states (sampled like a planned path).
nlohmann::json modal_curve_to_json(const ModalCurve& curve, const Pose& from, const ModalConnector& connector);

/// The curve as a path (waypoints with per-wheel states), for drawing and animation.
Path modal_curve_path(const ModalCurve& curve, const Pose& from, const ModalConnector& connector);

}  // namespace quadsteer::io
