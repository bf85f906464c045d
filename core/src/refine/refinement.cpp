#include "quadsteer/refine/refinement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "quadsteer/search/primitives.hpp"

namespace quadsteer {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// A refined path must be cheaper than this, relative, to replace the path: rounding is no improvement.
constexpr double kImprovement = 1e-9;
/// A curve must end this close to the anchor it aims at, so that the path's next piece continues it without a
/// visible kink (the planner's own check allows 1e-6 at a join; the analytic curves end within ~1e-13).
constexpr double kJoin = 1e-9;
/// Travel between the anchors curves may start and end at, within a segment [m] (anchors_of).
constexpr double kAnchorSpacing = 1.0;

/// Where the path is between two elements.
struct Anchor {
  Pose pose;
  double travelled = 0.0;  ///< path length from the start [m]
  bool ends_curves = false;  ///< a curve may start or end here (anchors_of)
};

/// The cheapest known way to reach an anchor in one mode.
struct Label {
  double cost = kInf;
  std::optional<Motion> last;  ///< the last motion in this mode (nullopt: at rest after a switch, or at the start)
  bool moved = false;          ///< some piece moved the robot before (a switch at the start costs less)
  int from = -1;               ///< the anchor it came from
  Mode from_mode = Mode::ackermann;
  bool by_curve = false;       ///< by curves from `from` (else by the path's element `from`)
  std::vector<PathElement> elements;  ///< what it appends to the path from `from` (switches included)
  /// It ends with a switch: no second one may follow in place (two switches in a row are never a manoeuvre, only a
  /// way to reset the cost model's junction terms).
  bool just_switched = false;
  DriveState drive;  ///< the time objective's clock here (cost == drive.time then)
};

/// A candidate jump from one anchor to another: one curve, or (spin enabled) a curve and a spin in place.
struct Jump {
  std::vector<PathElement> elements;
  double cost = 0.0;  ///< of the elements, the junction with the label it leaves included
  std::optional<Motion> last;
  Mode mode = Mode::ackermann;  ///< the mode it arrives in
  DriveState drive;             ///< the clock after it (the time objective)
};

using Labels = std::array<Label, kModeCount>;

bool same_pose(const Pose& a, const Pose& b) { return poses_within(a, b, kJoin); }

/// What the robot does during an element, for where segments of the path begin and end.
struct Activity {
  bool switching;
  Mode mode;
  int direction;
  bool operator!=(const Activity& o) const { return switching != o.switching || mode != o.mode || direction != o.direction; }
};

/// Whether two pieces in a row drive different inputs (a steer step, or parallel's travel direction jumping).
bool input_changes(const PathElement& a, const PathElement& b) {
  const auto* first = std::get_if<MotionPiece>(&a);
  const auto* second = std::get_if<MotionPiece>(&b);
  return first && second && first->motion.steer != second->motion.steer;
}

Activity activity_of(const PathElement& element) {
  if (const auto* sw = std::get_if<ModeSwitch>(&element)) return {true, sw->to, 0};
  const Motion& m = std::get<MotionPiece>(element).motion;
  return {false, m.mode, m.direction};
}

/// The path's element ends. Curves start and end only at some of them: the path's ends, every end where the
/// robot starts doing something else (a switch, a cusp, another mode: where a segment begins), with `at_every_stop`
/// every end where the input changes (refining for time: the robot stops there, and a curve from or to that stop
/// can remove it), and between those, anchors at least `spacing` metres of travel apart. Every 0.2 m step an anchor
/// checked 13 times the curves on env1-s3 for no cheaper path: a curve that can replace a stretch can mostly
/// replace it from a neighbouring step.
std::vector<Anchor> anchors_of(const Path& path, double spacing, bool at_every_stop) {
  // An anchor is where the next element starts, to the bit: a curve that ends there is continued by that element
  // exactly (a piece's computed end can differ from its successor's start in the last bit).
  auto start_of = [](const PathElement& e) {
    if (const auto* sw = std::get_if<ModeSwitch>(&e)) return sw->pose;
    return std::get<MotionPiece>(e).start;
  };
  std::vector<Anchor> anchors{{path.start, 0.0, true}};
  double last_key = 0.0;
  for (std::size_t i = 0; i < path.elements.size(); ++i) {
    const PathElement& element = path.elements[i];
    const bool last = i + 1 == path.elements.size();
    Anchor next = anchors.back();  // a switch moves nothing: its end is where it starts
    if (const auto* piece = std::get_if<MotionPiece>(&element)) {
      next.travelled += piece->length();
      next.pose = piece->end();
    }
    if (!last) next.pose = start_of(path.elements[i + 1]);
    const bool boundary = last || activity_of(element) != activity_of(path.elements[i + 1]) ||
                          (at_every_stop && input_changes(element, path.elements[i + 1]));
    next.ends_curves = boundary || next.travelled - last_key >= spacing;
    if (next.ends_curves) last_key = next.travelled;
    anchors.push_back(next);
  }
  return anchors;
}

class Refiner {
 public:
  Refiner(const World& world, const ModalConnector& curves, const CostModel& cost, const RefinementOptions& options,
          const Deadline& deadline)
      : world_(world),
        curves_(curves),
        cost_(cost),
        options_(options),
        deadline_(deadline),
        timer_(world.robot(), cost.drive_limits()) {}

  /// What the refinement lowers, on a whole path.
  double objective_of(const Path& path) const { return options_.for_time ? path.metrics.drive_time : path.metrics.cost; }

  /// One round over `path`: the cheapest chain of its elements and curves, as elements (nullopt when nothing is
  /// cheaper than the path itself).
  struct Round {
    std::vector<PathElement> elements;
    int replaced = 0;  ///< stretches a curve replaced
  };

  std::optional<Round> round(const Path& path, const std::optional<Mode>& end_mode, RefinementReport& report) {
    anchors_ = anchors_of(path, kAnchorSpacing, options_.for_time);
    elements_ = &path.elements;
    labels_.assign(anchors_.size(), Labels{});
    Label& start = labels_[0][static_cast<int>(path.start_mode)];
    start.cost = 0.0;
    start.drive = timer_.start(path.start_mode);
    for (std::size_t j = 0; j + 1 < anchors_.size(); ++j) {
      deadline_.enforce("refining the path");
      for (Mode m : all_modes()) {
        if (!std::isfinite(labels_[j][static_cast<int>(m)].cost)) continue;
        follow_element(static_cast<int>(j), m);
        if (anchors_[j].ends_curves) try_curves(static_cast<int>(j), m, report);
      }
    }
    const int last = static_cast<int>(anchors_.size()) - 1;
    Mode best_mode = path.start_mode;
    double best = kInf;
    for (Mode m : all_modes()) {
      const Label& l = labels_[static_cast<std::size_t>(last)][static_cast<int>(m)];
      const bool needs_switch = end_mode && m != *end_mode;
      if (needs_switch && l.just_switched) continue;  // no second switch in place
      double total = l.cost + (needs_switch ? cost_.switch_cost(!l.moved) : 0.0);
      if (options_.for_time && std::isfinite(l.cost)) {
        DriveState end = l.drive;
        if (needs_switch) timer_.add_switch(end, *end_mode);
        total = timer_.finish(end);
      }
      if (total < best) best = total, best_mode = m;
    }
    if (!(best < objective_of(path) * (1.0 - kImprovement))) return std::nullopt;
    return elements_to(last, best_mode, end_mode);
  }

 private:
  static std::array<Mode, kModeCount> all_modes() {
    return {Mode::ackermann, Mode::lateral, Mode::parallel, Mode::spin};
  }

  Label& label(int anchor, Mode m) { return labels_[static_cast<std::size_t>(anchor)][static_cast<int>(m)]; }

  void offer(int anchor, Mode m, Label candidate) {
    Label& l = label(anchor, m);
    if (candidate.cost < l.cost) l = std::move(candidate);
  }

  /// Take the path's element j from anchor j in mode m: a switch into its mode first when m is another.
  void follow_element(int j, Mode m) {
    const Label& here = label(j, m);
    Label next{here.cost, here.last, here.moved, j, m, false, {}, here.just_switched, here.drive};
    const Pose& at = anchors_[static_cast<std::size_t>(j)].pose;
    const PathElement& element = (*elements_)[static_cast<std::size_t>(j)];
    if (const auto* sw = std::get_if<ModeSwitch>(&element)) {
      // Arrived by a curve in another mode than the switch leaves, the robot may keep that mode (a curve from the
      // next anchor goes on in it) or take the switch's target mode, in one switch.
      if (m != sw->to) {
        offer(j + 1, m, Label{here.cost, here.last, here.moved, j, m, false, {}, here.just_switched, here.drive});
        if (here.just_switched) return;
        add_switch(next, sw->to);
        next.last.reset();
        next.elements.push_back(ModeSwitch{at, m, sw->to});
        next.just_switched = true;
      }
      offer(j + 1, sw->to, std::move(next));
      return;
    }
    const MotionPiece& piece = std::get<MotionPiece>(element);
    if (m != piece.motion.mode) {
      if (here.just_switched) return;
      add_switch(next, piece.motion.mode);
      next.last.reset();
      next.elements.push_back(ModeSwitch{at, m, piece.motion.mode});
    }
    add_piece(next, piece);
    next.last = piece.motion;
    next.moved = next.moved || piece.length() > 0;
    next.elements.push_back(piece);
    next.just_switched = false;
    offer(j + 1, piece.motion.mode, std::move(next));
  }

  /// A switch into `to` at the end of `l`: its cost, or its time.
  void add_switch(Label& l, Mode to) const {
    if (!options_.for_time) {
      l.cost += cost_.switch_cost(!l.moved);
      return;
    }
    timer_.add_switch(l.drive, to);
    l.cost = l.drive.time;
  }

  /// `piece` after `l` (its `last` still the motion before the piece).
  void add_piece(Label& l, const MotionPiece& piece) const {
    if (!options_.for_time) {
      l.cost += cost_.piece_cost(piece, l.last);
      return;
    }
    timer_.add_piece(l.drive, piece);
    l.cost = l.drive.time;
  }

  double switch_price() const {
    return options_.for_time ? world_.robot().params().t_switch : cost_.switch_cost(false);
  }

  /// The least a label of anchor k in mode m must cost to matter: less than the one it has, and less than the
  /// cheapest label of k switched into m.
  double worth_below(int k, Mode m) {
    double cheapest = kInf;
    for (const Label& l : labels_[static_cast<std::size_t>(k)]) cheapest = std::min(cheapest, l.cost);
    return std::min(label(k, m).cost, cheapest + switch_price());
  }

  /// Jump from anchor j (in mode m) to each later anchor within reach by the cheapest curve of each mode — and,
  /// with spin enabled, by a curve to the later anchor's position followed by a spin to its heading, or a spin
  /// first — where that is cheaper than what reaches the anchor so far and collision-free.
  void try_curves(int j, Mode m, RefinementReport& report) {
    const Label& here = label(j, m);  // labels of later anchors change below, never this one
    const Anchor& from = anchors_[static_cast<std::size_t>(j)];
    const bool spin = std::find(options_.modes.begin(), options_.modes.end(), Mode::spin) != options_.modes.end();
    for (std::size_t k = static_cast<std::size_t>(j) + 2; k < anchors_.size(); ++k) {
      const Anchor& to = anchors_[k];
      if (to.travelled - from.travelled > options_.reach) break;
      if (!to.ends_curves || same_pose(from.pose, to.pose)) continue;
      const int target = static_cast<int>(k);
      for (Mode c : options_.modes) {
        if (std::optional<Jump> jump = one_curve(here, m, from.pose, to.pose, c, worth_below(target, c)))
          take(j, m, target, std::move(*jump), report);
      }
      if (!spin || portable::hypot(to.pose.x - from.pose.x, to.pose.y - from.pose.y) <= kJoin) continue;
      const Pose turn_last{to.pose.x, to.pose.y, from.pose.theta}, turn_first{from.pose.x, from.pose.y, to.pose.theta};
      const double below = worth_below(target, Mode::spin);
      for (Mode c : options_.modes) {
        if (c == Mode::spin) continue;
        if (std::optional<Jump> jump = two_curves(here, m, from.pose, turn_last, c, to.pose, Mode::spin, below))
          take(j, m, target, std::move(*jump), report);
        if (std::optional<Jump> jump = two_curves(here, m, from.pose, turn_first, Mode::spin, to.pose, c, worth_below(target, c)))
          take(j, m, target, std::move(*jump), report);
      }
    }
  }

  /// The cheapest curve of mode c from `a` to `b` after `here` (in mode m), when it may cost less than `below`.
  std::optional<Jump> one_curve(const Label& here, Mode m, const Pose& a, const Pose& b, Mode c, double below) {
    // Parallel keeps its heading: only between poses whose headings are the same number, so that a parallel piece
    // after the anchor continues at exactly the heading the curve keeps.
    if (c == Mode::parallel && a.theta != b.theta) return std::nullopt;
    if (c != m && here.just_switched) return std::nullopt;
    const double switch_in = c != m ? (options_.for_time ? world_.robot().params().t_switch
                                                         : cost_.switch_cost(!here.moved))
                                    : 0.0;
    const double limit = below - kImprovement - here.cost - switch_in;
    // Every curve is at least as long as the straight line (and takes at least its length at v_max) and costs at
    // least its cheapest word from rest.
    const double per_metre = options_.for_time ? 1.0 / timer_.limits().v_max : 1.0;
    if (per_metre * portable::hypot(b.x - a.x, b.y - a.y) >= limit) return std::nullopt;
    if (!options_.for_time && curves_.cheapest_cost(c, a, b) >= limit) return std::nullopt;
    found_.clear();
    curves_.cheapest(c, a, b, c == m ? here.last : std::nullopt, 0.0, 1, found_);
    if (found_.empty() || !found_.front().exists || found_.front().pieces.empty()) return std::nullopt;
    ModalCurve& curve = found_.front();
    if (!same_pose(curve.end(), b)) return std::nullopt;
    Jump jump;
    if (options_.for_time) {
      jump.drive = here.drive;
      if (c != m) timer_.add_switch(jump.drive, c);
      for (const MotionPiece& piece : curve.pieces) timer_.add_piece(jump.drive, piece);
      jump.cost = jump.drive.time - here.cost;
      if (!(jump.cost < below - kImprovement - here.cost)) return std::nullopt;
    } else {
      if (!(curve.cost < limit)) return std::nullopt;
      jump.cost = switch_in + curve.cost;
    }
    if (c != m) jump.elements.push_back(ModeSwitch{a, m, c});
    for (MotionPiece& piece : curve.pieces) jump.elements.push_back(std::move(piece));
    jump.last = std::get<MotionPiece>(jump.elements.back()).motion;
    jump.mode = c;
    return jump;
  }

  /// Mode c1 from `a` to `via`, a switch, and mode c2 from where that ends to `b`, when that may cost less than
  /// `below`. (From where it ends, not from `via`: a parallel curve keeps the heading it starts with exactly.)
  std::optional<Jump> two_curves(const Label& here, Mode m, const Pose& a, const Pose& via, Mode c1, const Pose& b,
                                 Mode c2, double below) {
    std::optional<Jump> first = one_curve(here, m, a, via, c1, below - switch_price());
    if (!first) return std::nullopt;
    const Pose reached = std::get<MotionPiece>(first->elements.back()).end();
    const Label after{here.cost + first->cost, first->last, true, -1, c1, true, {}, false, first->drive};
    std::optional<Jump> second = one_curve(after, c1, reached, b, c2, below);
    if (!second) return std::nullopt;
    Jump jump = std::move(*first);
    for (PathElement& element : second->elements) jump.elements.push_back(std::move(element));
    jump.cost += second->cost;
    jump.last = second->last;
    jump.drive = second->drive;
    jump.mode = c2;
    return jump;
  }

  /// Makes `jump` from anchor j the label of anchor k when it is collision-free.
  void take(int j, Mode m, int k, Jump jump, RefinementReport& report) {
    ++report.curves_checked;
    for (const PathElement& element : jump.elements)
      if (const auto* piece = std::get_if<MotionPiece>(&element); piece && !piece_is_free(world_, *piece)) return;
    const Label& here = label(j, m);
    offer(k, jump.mode,
          Label{here.cost + jump.cost, jump.last, true, j, m, true, std::move(jump.elements), false, jump.drive});
  }

  /// The chain of labels that ends at anchor `last` in `mode`, as path elements.
  Round elements_to(int last, Mode mode, const std::optional<Mode>& end_mode) {
    std::vector<const Label*> chain;  // from the end back
    Round out;
    for (int k = last, m = static_cast<int>(mode); k > 0;) {
      const Label& l = labels_[static_cast<std::size_t>(k)][m];
      chain.push_back(&l);
      out.replaced += l.by_curve;
      m = static_cast<int>(l.from_mode);
      k = l.from;
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      out.elements.insert(out.elements.end(), (*it)->elements.begin(), (*it)->elements.end());
    if (end_mode && mode != *end_mode) out.elements.push_back(ModeSwitch{anchors_.back().pose, mode, *end_mode});
    return out;
  }

  const World& world_;
  const ModalConnector& curves_;
  const CostModel& cost_;
  const RefinementOptions& options_;
  const Deadline& deadline_;
  DriveTimer timer_;
  std::vector<Anchor> anchors_;
  const std::vector<PathElement>* elements_ = nullptr;
  std::vector<Labels> labels_;
  std::vector<ModalCurve> found_;
};

}  // namespace

Path refine_path(const Path& path, const World& world, const ModalConnector& curves, const CostModel& cost,
                 const std::optional<Mode>& end_mode, const RefinementOptions& options, RefinementReport& report,
                 const Deadline& deadline) {
  const Clock::time_point started = Clock::now();
  report = {};
  report.ran = true;
  report.cost_before = path.metrics.cost;
  report.drive_time_before = path.metrics.drive_time;
  report.switches_before = path.metrics.switches;
  report.reversals_before = path.metrics.reversals;
  Refiner refiner(world, curves, cost, options, deadline);
  Path best = path;
  while (report.passes < options.passes) {
    ++report.passes;
    std::optional<Refiner::Round> round = refiner.round(best, end_mode, report);
    if (!round) break;
    Path refined = make_path(best.start, best.start_mode, std::move(round->elements), world.robot(), cost);
    // The labels price each junction as make_path does; the whole path's cost (or driving time) decides.
    if (!(refiner.objective_of(refined) < refiner.objective_of(best) * (1.0 - kImprovement))) break;
    best = std::move(refined);
    report.replaced += round->replaced;
  }
  report.cost_after = best.metrics.cost;
  report.drive_time_after = best.metrics.drive_time;
  report.switches_after = best.metrics.switches;
  report.reversals_after = best.metrics.reversals;
  report.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
  return best;
}

}  // namespace quadsteer
