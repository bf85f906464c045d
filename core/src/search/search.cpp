#include "quadsteer/search/search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/search/cell_table.hpp"

namespace quadsteer::search {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kInitialNodes = 8192;
/// A candidate must beat the incumbent by more than rounding to replace it, and a node whose bound comes
/// within rounding of the incumbent is pruned: equal-cost alternatives are not worth expanding.
constexpr double kImprovementEpsilon = 1e-9;

struct Node {
  Pose pose;
  Mode mode = Mode::ackermann;
  double g = 0.0;
  int parent = -1;
  bool via_switch = false;           ///< reached from its parent by a mode switch in place
  std::optional<Motion> last_motion; ///< the motion that arrived here in this mode; nullopt at rest
  const Primitive* step = nullptr;   ///< the step from the parent (when not a switch and not the root)
  std::uint64_t key = 0;
  int trace_index = -1;
};

/// The time objective's clock at a node, in a table beside the nodes (none is kept under the cost objective): the
/// time at rest at the node (kinematics/drive_time.hpp) and the run it is in — when that left its last stop and
/// how far it has gone since (0: at rest) — with the bound on the time of any path through the node.
struct NodeClock {
  enum State : std::uint8_t { open, expanded, dropped };
  double seconds = 0.0;
  double run_start = 0.0;
  double run_length = 0.0;
  double bound = std::numeric_limits<double>::infinity();  ///< seconds + the heuristic's time bound
  State state = open;  ///< dropped: taken off the open list unexpanded (its bound went into the time floor)
};

/// A node's bound, for the least bound over the open nodes (peer_outbids_every_open_node).
struct BoundEntry {
  double bound;
  int node;
  bool operator>(const BoundEntry& o) const { return bound != o.bound ? bound > o.bound : node > o.node; }
};

struct OpenEntry {
  double f;      ///< g + w·order: the search order
  double h;      ///< w·order, the tie-break
  double bound;  ///< g + admissible bound: what any path through the node costs at least
  int node;
  /// The heap's "less urgent than": larger f first, then larger h, then later nodes (deterministic).
  bool operator>(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return node > o.node;
  }
};

/// A curve to the goal from a node, with every switch it needs priced in.
struct Connection {
  ModalCurve curve;
  double cost = 0.0;
};

/// The cheapest path found so far: the node it leaves the search graph at and the curve from there.
struct Incumbent {
  double cost = kInf;
  int node = -1;
  ModalCurve curve;  ///< exists == false: the node itself ends in the goal region
};

/// What a search knows of the plan's other search.
struct Peer {
  double cost = kInf;        ///< its cheapest path's cost so far (in the search's own measure)
  int first_expansions = 0;  ///< the expansions it took to find its first path (when it has one)
  double seconds = kInf;     ///< its fastest path's driving time (the time objective, searched by cost)
};

/// The connector that offers the time objective's connections their quickest words; none under the cost objective.
std::optional<ModalConnector> quickest_curves_for(const Robot& robot, const PlannerConfig& config) {
  if (config.objective != Objective::time) return std::nullopt;
  return ModalConnector(robot, config.weights, drive_limits(robot, config.drive_speed));
}

class Search {
 public:
  explicit Search(const SearchSetup& setup)
      : setup_(setup),
        world_(setup.world),
        config_(setup.config),
        goal_(setup.request.goal),
        curves_(world_.robot(), config_.weights),
        quickest_curves_(quickest_curves_for(world_.robot(), config_)),
        timer_(world_.robot(), drive_limits(world_.robot(), config_.drive_speed)),
        tracks_time_(config_.objective == Objective::time),
        in_seconds_(searches_in_seconds(config_)),
        keeps_fastest_(tracks_time_ && !in_seconds_),
        heuristic_(world_, config_, setup_.modes, curves_, setup.distances, goal_),
        origin_(world_.map().origin()),
        heuristic_weight_(config_.heuristic == HeuristicKind::admissible ? 1.0 : config_.heuristic_weight),
        bins_y_(static_cast<std::uint64_t>(std::ceil(world_.map().height() / config_.xy_resolution)) + 2) {
  }

  /// Pushes the start. Its heuristic may settle most of the map's distances, so the time limit can end the
  /// search right here.
  void begin() {
    nodes_.reserve(kInitialNodes);
    open_.reserve(kInitialNodes);
    report_.modes = setup_.modes;
    try {
      push_start();
    } catch (const TimeLimitReached&) {
      stop_for_time();
    }
  }

  /// One turn of the loop; false once the search has ended (call finish() then).
  bool step(const Peer& peer) {
    if (ended_) return false;
    peer_ = peer;
    if (setup_.role == Role::main && !report_.found && !improvement_deadline_ && std::isfinite(peer_.cost))
      improvement_deadline_ = deadline_beside_peer_path();
    if (open_.empty()) return end();
    if (const auto cause = budget_spent()) {
      report_.stopped_by = *cause;
      return end();
    }
    if (setup_.role == Role::single_mode && peer_outbids_every_open_node() && peer_outpaces_every_open_node()) {
      peer_won_ = true;
      return end();
    }
    if (gap_proved()) {
      report_.stopped_by = StopCause::gap;
      return end();
    }
    const int n = pop_best();
    if (n < 0) return true;
    try {
      if (should_try_connection(n)) try_connections(n);
      expand_intra_modal(n);
      expand_inter_modal(n);
    } catch (const TimeLimitReached&) {  // from the heuristic's distances, settling a large region
      return stop_for_time();
    }
    popped_ = -1;  // expanded in full
    return true;
  }

  /// Ends the search as the time limit does: the incumbent stands, the node being expanded is dropped.
  bool stop_for_time() {
    report_.stopped_by = StopCause::time;
    if (popped_ >= 0) dropped_bound_ = std::min(dropped_bound_, popped_bound_);  // its subtree is unexplored
    return end();
  }

  Peer as_peer() const { return {best_.cost, report_.first_expansions, fastest_.cost}; }

  SearchOutcome finish() {
    SearchOutcome out;
    report_.expansions = expansions_;
    report_.converged = report_.stopped_by == StopCause::none && (std::isfinite(best_.cost) || peer_won_);
    report_.best_cost = report_.found ? best_.cost : 0.0;
    if (keeps_fastest_) {
      report_.lower_bound = final_time_floor();
      report_.best_cost = report_.found ? fastest_.cost : 0.0;
      report_.first_cost = first_seconds_;
      // Converged in cost is not in time: only a floor that meets the fastest path proves nothing faster is left.
      report_.converged = report_.converged && report_.lower_bound >= report_.best_cost - kImprovementEpsilon;
    } else {
      report_.lower_bound = open_bound_floor();
      if (report_.stopped_by != StopCause::none) {
        for (const OpenEntry& e : open_)
          if (!is_stale(nodes_[e.node])) report_.lower_bound = std::min(report_.lower_bound, e.bound);
      }
    }
    if (nodes_.empty()) report_.lower_bound = 0.0;  // stopped before the start was even pushed: nothing known
    out.report = report_;
    if (report_.found) out.elements = path_elements(best_);
    if (report_.found && keeps_fastest_) out.fastest_elements = path_elements(fastest_);
    out.trace = std::move(trace_);
    out.trace_generated = std::move(generated_);
    out.trace_connections = std::move(connections_);
    return out;
  }

 private:
  // --- open list and closed set -----------------------------------------------------------------
  std::uint64_t key_of(const Pose& p, Mode m) const {
    // Saturated: a pose outside the map (a successor about to be refused) still gets a defined key.
    const auto ix = static_cast<std::uint64_t>(saturating_int(std::floor((p.x - origin_.x()) / config_.xy_resolution), 0)) + 1;
    const auto iy = static_cast<std::uint64_t>(saturating_int(std::floor((p.y - origin_.y()) / config_.xy_resolution), 0)) + 1;
    const double bin = kTwoPi / config_.theta_bins;
    double t = std::fmod(p.theta, kTwoPi);
    if (t < 0) t += kTwoPi;
    const auto it = static_cast<std::uint64_t>(saturating_int(std::round(t / bin), 0)) %
                    static_cast<std::uint64_t>(config_.theta_bins);
    return ((ix * bins_y_ + iy) * static_cast<std::uint64_t>(config_.theta_bins) + it) * kModeCount +
           static_cast<std::uint64_t>(m);
  }

  void push_start() {
    Node root;
    root.pose = setup_.request.start;
    root.mode = setup_.request.start_mode;
    root.key = key_of(root.pose, root.mode);
    push(std::move(root), NodeClock{});
  }

  /// Whether a node reaching a cell with cost-so-far g improves on it: the cell is new, or open and reached
  /// only more dearly so far.
  static bool improves(const CellTable::Entry* cell, double g) {
    return !cell || (!cell->closed && g < cell->best_g);
  }

  /// Adds a node (its key set) unless its cell is closed or already reached more cheaply, or it cannot lead to
  /// a path cheaper than the incumbent. Returns whether it was added. The order is computed only for a node the
  /// bound keeps, and the cell is entered only for a node that is added.
  bool push(Node&& node, NodeClock clock) {
    if (!improves(cells_.find(node.key), node.g)) return refuse(node);
    const bool at_start = node.parent < 0;
    const double to_goal = heuristic_.bound(node.pose, node.mode, at_start);
    const double bound = node.g + to_goal;
    if (!std::isfinite(bound)) return false;  // no path from here, in any measure
    if (bound >= prune_above() - kImprovementEpsilon) return refuse(node);
    const double h = heuristic_weight_ * heuristic_.order(node.pose, node.mode, at_start, to_goal);
    if (setup_.record_trace) record_generated(node);
    cells_.at(node.key).best_g = node.g;
    nodes_.push_back(std::move(node));
    const int index = static_cast<int>(nodes_.size()) - 1;
    open_.push_back({nodes_.back().g + h, h, bound, index});
    std::push_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
    if (setup_.role == Role::single_mode || config_.max_gap > 0.0) {
      bounds_.push_back({bound, index});
      std::push_heap(bounds_.begin(), bounds_.end(), std::greater<BoundEntry>());
    }
    if (tracks_time_) keep_clock(index, clock, in_seconds_ ? bound : kInf);
    return true;
  }

  // --- the trace (only when recorded) --------------------------------------------------------------
  /// Records a node about to be added, when the expansion generating it is in the trace (the start always is, unless
  /// trace_limit is 0). A node reaching an open cell more cheaply replaces the one there: that one leaves the open
  /// list at the step this one joins it.
  void record_generated(const Node& node) {
    const int by = node.parent >= 0 ? nodes_[node.parent].trace_index : -1;
    int& in_cell = generated_in_cell_.try_emplace(node.key, -1).first->second;  // push() only adds to an open cell
    if (in_cell >= 0 && generated_[in_cell].left < 0) generated_[in_cell].left = expansions_;  // = by + 1
    generated_of_node_.resize(nodes_.size() + 1, -1);
    in_cell = -1;
    if (node.parent >= 0 ? by < 0 : config_.trace_limit <= 0) return;
    in_cell = static_cast<int>(generated_.size());
    generated_of_node_.back() = in_cell;
    generated_.push_back({node.pose, node.mode, by, -1, -1});
  }

  /// A recorded node taken off the open list: expanded (as expansion number expansions_, so gone from that step on)
  /// or dropped unexpanded after expansions_ expansions (so still listed at that step).
  void record_left(int n, bool expanded) {
    if (generated_of_node_[n] < 0) return;
    TraceGenerated& g = generated_[generated_of_node_[n]];
    if (g.left >= 0) return;  // replaced in its cell before
    g.expanded = nodes_[n].trace_index;
    g.left = expanded ? expansions_ : expansions_ + 1;
  }

  /// Records a new cheapest path found by connecting node n, when its expansion is in the trace.
  void record_connection(int n, const ModalCurve& curve, double cost) {
    const Node& node = nodes_[n];
    if (node.trace_index < 0) return;
    TraceConnection c;
    c.expansion = node.trace_index;
    c.mode = curve.exists ? curve.mode : node.mode;
    c.cost = cost;
    if (curve.exists) {
      c.word = curve.word;
      c.points.push_back(curve.start);
      for (const MotionPiece& piece : curve.pieces) {
        constexpr double kSpacing = 0.1;  // [m] of the piece's length between points
        const int count = piece.translates ? saturating_int(std::ceil(piece.length() / kSpacing), 1) : 1;
        for (int i = 1; i <= count; ++i) c.points.push_back(piece.pose_at(piece.length() * i / count));
      }
    }
    connections_.push_back(std::move(c));
  }

  /// Enters the clock of the node just added, with its time bound (computed here unless given), and that bound in
  /// the heap the single-mode search's end and the gap read.
  void keep_clock(int index, NodeClock clock, double bound) {
    const Node& node = nodes_[index];
    clock.bound = std::isfinite(bound) ? bound
                                       : clock.seconds + heuristic_.time_bound(node.pose, node.mode, node.parent < 0);
    clocks_.push_back(clock);
    if (keeps_fastest_ && (setup_.role == Role::single_mode || config_.max_gap > 0.0)) {
      time_bounds_.push_back({clock.bound, index});
      std::push_heap(time_bounds_.begin(), time_bounds_.end(), std::greater<BoundEntry>());
    }
  }

  /// A node left out by the cost — its cell reached more cheaply, or no cheaper path through it — while the search
  /// keeps the fastest path too: a faster path could pass it, so a bound on its time enters the time floor. Returns
  /// false (not added).
  bool refuse(const Node& node) {
    // Any path through the node passes its parent, expanded: the parent's bound holds for it, and costs nothing.
    if (keeps_fastest_ && node.parent >= 0) time_floor_ = std::min(time_floor_, clocks_[node.parent].bound);
    return false;
  }

  /// An open node taken off the list unexpanded, by the cost (stale or pruned): as refuse().
  void drop(int n) {
    if (setup_.record_trace) record_left(n, false);
    if (!keeps_fastest_) return;
    clocks_[n].state = NodeClock::dropped;
    time_floor_ = std::min(time_floor_, clocks_[n].bound);
  }

  /// Takes the cheapest open node off the list and closes its cell; −1 when the top entry was stale (its cell
  /// closed or improved since) or can no longer lead to a path cheaper than the incumbent.
  int pop_best() {
    std::pop_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
    const OpenEntry top = open_.back();
    open_.pop_back();
    if (top.bound >= prune_above() - kImprovementEpsilon) {
      drop(top.node);
      return -1;
    }
    Node& n = nodes_[top.node];
    CellTable::Entry* cell = cells_.find(n.key);  // entered when the node was pushed
    if (cell->closed || n.g > cell->best_g) {
      drop(top.node);
      return -1;
    }
    cell->closed = true;
    if (tracks_time_) clocks_[top.node].state = NodeClock::expanded;
    ++expansions_;
    if (setup_.record_trace && static_cast<int>(trace_.size()) < config_.trace_limit) {
      n.trace_index = static_cast<int>(trace_.size());
      trace_.push_back({n.pose, n.mode, n.parent >= 0 ? nodes_[n.parent].trace_index : -1});
    }
    if (setup_.record_trace) record_left(top.node, true);
    last_h_ = top.h;
    popped_ = top.node;
    popped_bound_ = keeps_fastest_ ? clocks_[top.node].bound : top.bound;
    return top.node;
  }

  /// What bounds every path besides the open nodes: this search's incumbent, the other search's path for a
  /// search that pruned against it, and the bound of a node dropped unexpanded at the time limit.
  double open_bound_floor() const {
    double floor = std::min(best_.cost, dropped_bound_);
    if (setup_.role == Role::main || peer_won_) floor = std::min(floor, peer_.cost);
    return floor;
  }

  /// Whether the cheapest path known (this search's, or the other's for the main search, which returns the
  /// cheaper) is proved within max_gap of every path the search could still find: the least g + bound over
  /// the open nodes, from the heap of their bounds with stale entries dropped lazily.
  bool gap_proved() {
    if (!(config_.max_gap > 0.0)) return false;
    if (keeps_fastest_) {
      const double fastest = setup_.role == Role::main ? std::min(fastest_.cost, peer_.seconds) : fastest_.cost;
      return std::isfinite(fastest) && fastest - time_floor() <= config_.max_gap * fastest;
    }
    const double known = setup_.role == Role::main ? std::min(best_.cost, peer_.cost) : best_.cost;
    if (!std::isfinite(known)) return false;
    double least = open_bound_floor();
    while (!bounds_.empty()) {
      if (!is_stale(nodes_[bounds_.front().node])) {
        least = std::min(least, bounds_.front().bound);
        break;
      }
      std::pop_heap(bounds_.begin(), bounds_.end(), std::greater<BoundEntry>());
      bounds_.pop_back();
    }
    return known - least <= config_.max_gap * known;
  }

  /// The cost a path must beat to matter: this search's incumbent, and for the main search the other's path too
  /// (the plan returns the cheaper one). The single-mode search never prunes with the other's path: it must run
  /// exactly as it would alone.
  double prune_above() const { return setup_.role == Role::main ? std::min(best_.cost, peer_.cost) : best_.cost; }

  /// Whether no open node can lead to a path cheaper than the other search's (or this one's, if cheaper): the
  /// least g + bound over the open nodes, from a heap of them with stale entries dropped lazily.
  bool peer_outbids_every_open_node() {
    if (!std::isfinite(peer_.cost)) return false;
    const double target = std::min(peer_.cost, best_.cost) - kImprovementEpsilon;
    while (!bounds_.empty()) {
      const BoundEntry& top = bounds_.front();
      if (!is_stale(nodes_[top.node])) return top.bound >= target;
      std::pop_heap(bounds_.begin(), bounds_.end(), std::greater<BoundEntry>());
      bounds_.pop_back();
    }
    return true;
  }

  /// The single-mode search keeping the fastest path too ends only once no open node can lead to a path faster than
  /// the other's either (or its own, if faster): alone, it would find no path faster than that after this point.
  bool peer_outpaces_every_open_node() {
    if (!keeps_fastest_) return true;
    return least_open_time_bound(true) >= std::min(peer_.seconds, fastest_.cost) - kImprovementEpsilon;
  }

  /// The least time bound in the heap of open nodes, expanded and dropped ones taken off lazily — and stale ones
  /// too with `skip_stale` (for the single-mode search's end: alone it would never expand them); +inf when none.
  double least_open_time_bound(bool skip_stale) {
    while (!time_bounds_.empty()) {
      const BoundEntry& top = time_bounds_.front();
      if (clocks_[top.node].state == NodeClock::open && !(skip_stale && is_stale(nodes_[top.node]))) return top.bound;
      std::pop_heap(time_bounds_.begin(), time_bounds_.end(), std::greater<BoundEntry>());
      time_bounds_.pop_back();
    }
    return kInf;
  }

  /// What every path's driving time is at least besides the open nodes, while the search keeps the fastest path:
  /// the time floor of every node the cost left out, the fastest paths known (this search's, the other's for the
  /// main search, which pruned against it) and a node dropped unexpanded at the time limit.
  double time_floor_besides_open() const {
    double least = std::min({time_floor_, dropped_bound_, fastest_.cost});
    if (setup_.role == Role::main || peer_won_) least = std::min(least, peer_.seconds);
    return least;
  }

  /// The time floor with the open nodes, from their heap (kept for the gap and the single-mode search).
  double time_floor() { return std::min(time_floor_besides_open(), least_open_time_bound(false)); }

  /// The same at the end, over every open node.
  double final_time_floor() const {
    double least = time_floor_besides_open();
    for (const OpenEntry& e : open_)
      if (clocks_[e.node].state == NodeClock::open) least = std::min(least, clocks_[e.node].bound);
    return least;
  }

  /// A node is stale once its cell is closed or reached more cheaply: its entries are skipped.
  bool is_stale(const Node& n) const {
    const CellTable::Entry* cell = cells_.find(n.key);
    return cell->closed || n.g > cell->best_g;
  }

  // --- budgets ----------------------------------------------------------------------------------
  /// How many expansions the improvement budget allows after an incumbent that took `found_at` to find.
  int improvement_budget(int found_at) const {
    const double more = std::max(config_.improvement_ratio * found_at,
                                 static_cast<double>(config_.improvement_min_expansions));
    return static_cast<int>(std::min<double>(more, std::numeric_limits<int>::max() / 2));
  }

  /// While the search has no path, its weight rises with the work spent (docs/planner.md, "Heuristic weight"):
  /// to the mean of heuristic_weight and heuristic_weight_max at 10 % of max_expansions, to the maximum at 25 %
  /// (checked every 1024 expansions). The main search also counts the other search's first path: once that took
  /// E expansions, its steps come at E and 2.5·E if sooner. Rebuilding the heap for the new f is O(open nodes),
  /// and happens at most twice.
  void escalate_weight() {
    if (std::isfinite(best_.cost) || config_.heuristic == HeuristicKind::admissible) return;
    const double w0 = config_.heuristic_weight, w_max = std::max(w0, config_.heuristic_weight_max);
    double first_step = 0.1 * config_.max_expansions, second_step = 0.25 * config_.max_expansions;
    if (setup_.role == Role::main && std::isfinite(peer_.cost)) {
      first_step = std::min(first_step, static_cast<double>(peer_.first_expansions));
      second_step = std::min(second_step, 2.5 * peer_.first_expansions);
    }
    const double target = expansions_ >= second_step ? w_max : expansions_ >= first_step ? 0.5 * (w0 + w_max) : w0;
    if (!(target > heuristic_weight_)) return;
    const double scale = target / heuristic_weight_;
    for (OpenEntry& e : open_) {
      const double g = e.f - e.h;
      e.h *= scale;
      e.f = g + e.h;
    }
    std::make_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
    heuristic_weight_ = target;
    weight_changed_at_ = expansions_;
  }

  /// The main search without a path of its own, once the single-mode search has one found at E expansions:
  /// it stops at S + max(improvement_ratio·S, improvement_min_expansions), S = min(2.5·E, 25 % of
  /// max_expansions) being where its weight steps end (escalate_weight) — the improvement budget of a path
  /// found there. Without it, a multi-modal search that finds nothing cheaper than the single-mode path would
  /// flood to max_expansions while the answer is already known (docs/planner.md, "Never costlier than one mode").
  /// A path of its own replaces this deadline with its own (improve()).
  int deadline_beside_peer_path() const {
    const double at_max_weight = std::min(0.25 * config_.max_expansions, 2.5 * peer_.first_expansions);
    return static_cast<int>(std::min<double>(at_max_weight + improvement_budget(static_cast<int>(at_max_weight)),
                                             std::numeric_limits<int>::max() / 2));
  }

  std::optional<StopCause> budget_spent() {
    if ((expansions_ & 1023) == 0) escalate_weight();
    if (expansions_ >= config_.max_expansions) return StopCause::expansions;
    if (improvement_deadline_ && expansions_ >= *improvement_deadline_) return StopCause::improvement;
    if ((++budget_checks_ & 15) == 0) {
      if (setup_.request.cancel && setup_.request.cancel()) throw PlanCancelled();
      if (std::chrono::steady_clock::now() > setup_.deadline) return StopCause::time;
    }
    return std::nullopt;
  }

  // --- expansion --------------------------------------------------------------------------------
  void expand_intra_modal(int n) {
    const OrientedPose from = OrientedPose::of(nodes_[n].pose);
    const double clearance = world_.footprint().clearance_lower_bound(from);
    setup_.primitives.expand(nodes_[n].mode, nodes_[n].last_motion, steps_);
    std::optional<DriveState> at_node;  // the time objective's clock; nothing to build under the cost's
    if (tracks_time_) at_node = drive_state(n);
    for (const Primitive* step : steps_) {
      const Node& parent = nodes_[n];
      Node child;
      child.pose = step->end_from(from).pose;
      child.mode = parent.mode;
      child.step = step;
      NodeClock clock;
      if (tracks_time_) {
        DriveState after = *at_node;
        timer_.add_piece(after, step->local.length(), step->drive_input);
        clock.seconds = after.time;
        clock.run_start = after.run_start;
        clock.run_length = after.run_length();
      }
      child.g = in_seconds_ ? clock.seconds
                            : parent.g + curves_.cost_model().piece_cost(step->placed_at(from), parent.last_motion);
      child.parent = n;
      child.last_motion = step->local.motion;
      child.key = key_of(child.pose, child.mode);
      if (!worth_pushing(child)) {
        refuse(child);
        continue;
      }
      if (!step_is_free(world_.footprint(), *step, from, clearance)) continue;
      push(std::move(child), clock);
    }
  }

  void expand_inter_modal(int n) {
    if (nodes_[n].via_switch) return;  // one switch at a time: a second one in place is never cheaper
    for (Mode target : setup_.modes) {
      const Node& from = nodes_[n];
      if (target == from.mode) continue;
      if (config_.mode_selection == ModeSelection::heuristic && !switch_is_useful(from, target)) continue;
      Node child;
      child.pose = from.pose;
      child.mode = target;
      child.g = from.g + switch_price(is_start(n));
      NodeClock clock;
      if (tracks_time_) {
        // The wheels' turn beyond t_switch is added with the next piece, once its angles are known.
        clock.seconds = clocks_[n].seconds + world_.robot().params().t_switch;
        clock.run_start = clock.seconds;
      }
      child.parent = n;
      child.via_switch = true;
      child.key = key_of(child.pose, child.mode);
      push(std::move(child), clock);
    }
  }

  /// Cheap pre-check before collision checking a step: its cell is open, this reaches it more cheaply, and
  /// its cost so far is below the incumbent's. Looks the cell up without inserting it.
  bool worth_pushing(const Node& child) const {
    if (child.g >= prune_above() - kImprovementEpsilon) return false;
    return improves(cells_.find(child.key), child.g);
  }

  bool is_start(int n) const { return nodes_[n].parent < 0; }

  /// What a mode switch adds to g: C_switch, or t_switch when the search is in seconds.
  double switch_price(bool at_start) const {
    return in_seconds_ ? world_.robot().params().t_switch : curves_.cost_model().switch_cost(at_start);
  }

  /// The input of the last piece driven on the way to node n (nullptr: none since the start).
  const PieceInput* last_input(int n) const {
    for (int i = n; i >= 0; i = nodes_[i].parent)
      if (nodes_[i].step) return &nodes_[i].step->drive_input;
    return nullptr;
  }

  /// The time objective's clock at node n.
  DriveState drive_state(int n) const {
    const Node& node = nodes_[n];
    const NodeClock& clock = clocks_[n];
    return timer_.resume(last_input(n), setup_.request.start_mode, node.mode, clock.seconds, clock.run_start,
                         clock.run_length, node.via_switch ? 1 : 0);
  }

  /// Under the time objective, the time at the goal after `curve` (in its mode, after a switch into it when that is
  /// another mode) from node n and the switch to the goal's mode if it asks for one, less the time at node n.
  double timed_connection(int n, const DriveState& at_node, const ModalCurve* curve, Mode curve_mode) const {
    DriveState s = at_node;
    if (curve_mode != nodes_[n].mode) timer_.add_switch(s, curve_mode);
    if (curve)
      for (const MotionPiece& piece : curve->pieces) timer_.add_piece(s, piece);
    if (goal_.mode && curve_mode != *goal_.mode) timer_.add_switch(s, *goal_.mode);
    return timer_.finish(s) - clocks_[n].seconds;
  }

  /// The heuristic modal selection strategy (docs/planner.md): switch only toward a mode that the goal's
  /// relative pose or the local free space makes useful.
  bool switch_is_useful(const Node& node, Mode target) const {
    const Pose local = to_local(node.pose, goal_.pose);
    const bool heading_reached = goal_.heading_residual(node.pose.theta) <= kGoalHeadingSlack;
    const bool sideways = std::abs(local.y) > std::abs(local.x);
    switch (target) {
      case Mode::parallel: return heading_reached;
      case Mode::lateral: return sideways || is_narrow(node.pose);
      case Mode::ackermann: return !sideways || !heading_reached;
      case Mode::spin: return goal_.heading_residual(node.pose.theta) > kPi / 8;
    }
    return false;
  }

  /// Whether the free space around the pose is too tight to turn in Ackermann mode.
  bool is_narrow(const Pose& p) const {
    const Robot& robot = world_.robot();
    const double turn_room = 1.0 / robot.max_curvature(Mode::ackermann) + robot.circumscribed_radius();
    return world_.footprint().distance_field().clearance(p.x, p.y) < turn_room;
  }

  // --- terminal connection ----------------------------------------------------------------------
  bool should_try_connection(int n) {
    const Node& node = nodes_[n];
    const double distance = portable::hypot(goal_.pose.x - node.pose.x, goal_.pose.y - node.pose.y);
    if (distance <= config_.analytic_expansion_distance + goal_.tolerance.xy) return true;
    // Farther out, every N expansions, N shrinking with the heuristic (as Nav2's analytic expansion ratio).
    const int interval = saturating_int(std::floor(last_h_ / config_.analytic_expansion_ratio), 1);
    if (++since_connection_attempt_ < interval) return false;
    since_connection_attempt_ = 0;
    return true;
  }

  /// The switch needed after arriving in `mode` to end in the goal's mode, if it asks for one.
  double goal_mode_switch(Mode mode, bool at_rest_at_start) const {
    if (!goal_.mode || mode == *goal_.mode) return 0.0;
    return curves_.cost_model().switch_cost(at_rest_at_start);
  }

  /// Every way to end in the goal from `n` — the node itself when it lies in the goal region, each enabled
  /// mode's cheapest curves to the goal's target poses — tried cheapest first while they could still beat the
  /// incumbent; the first collision-free one becomes the incumbent.
  void try_connections(int n) {
    const Node& node = nodes_[n];
    std::optional<DriveState> at_node;  // the time objective's clock; nothing to build under the cost's
    if (tracks_time_) at_node = drive_state(n);
    if (goal_.reached_by(node.pose)) {
      const double cost = node.g + (in_seconds_ ? timed_connection(n, *at_node, nullptr, node.mode)
                                                : goal_mode_switch(node.mode, is_start(n)));
      if (keeps_fastest_)
        offer_fastest(n, ModalCurve{}, clocks_[n].seconds + timed_connection(n, *at_node, nullptr, node.mode));
      if (cost < prune_above() - kImprovementEpsilon) improve(n, ModalCurve{}, cost);
      return;  // any curve from here only adds cost
    }
    std::array<Pose, 3> targets;
    const int target_count = goal_targets(goal_, node.pose, targets);
    gather_connections(n, at_node, targets, target_count, in_seconds_ ? *quickest_curves_ : curves_, in_seconds_);
    for (Connection& c : candidates_) {
      const double total = node.g + c.cost;
      if (!(total < prune_above() - kImprovementEpsilon)) break;  // sorted: none after it can beat the incumbent
      const Pose end = c.curve.pieces.empty() ? node.pose : c.curve.end();
      if (!goal_.reached_by(end) || !curve_is_free(c.curve)) continue;
      if (keeps_fastest_)
        offer_fastest(n, c.curve, clocks_[n].seconds + timed_connection(n, *at_node, &c.curve, c.curve.mode));
      improve(n, std::move(c.curve), total);
      break;
    }
    if (keeps_fastest_ && clocks_[n].bound < fastest_.cost - kImprovementEpsilon)
      try_fastest_connections(n, *at_node, targets, target_count);
  }

  /// Fills candidates_ with each enabled mode's curves to the goal's targets from node n by `connector`, priced
  /// with every switch they need — in seconds when `timed` — cheapest first.
  void gather_connections(int n, const std::optional<DriveState>& at_node, const std::array<Pose, 3>& targets,
                          int target_count, const ModalConnector& connector, bool timed) {
    const Node& node = nodes_[n];
    candidates_.clear();
    for (Mode m : setup_.modes) {
      if (node.via_switch && m != node.mode) continue;
      const std::optional<Motion> previous = m == node.mode ? node.last_motion : std::nullopt;
      curves_of_mode_.clear();
      for (int t = 0; t < target_count; ++t)
        connector.cheapest(m, node.pose, targets[t], previous, goal_.tolerance.heading, config_.connection_curves,
                           curves_of_mode_);
      const double switch_in = m != node.mode ? curves_.cost_model().switch_cost(is_start(n)) : 0.0;
      for (ModalCurve& curve : curves_of_mode_) {
        const bool still_at_start = is_start(n) && m == node.mode && curve.length == 0.0;
        const double cost = timed ? timed_connection(n, *at_node, &curve, m)
                                  : curve.cost + switch_in + goal_mode_switch(m, still_at_start);
        candidates_.push_back({std::move(curve), cost});
      }
    }
    std::stable_sort(candidates_.begin(), candidates_.end(),
                     [](const Connection& a, const Connection& b) { return a.cost < b.cost; });
  }

  /// While the search keeps the fastest path: the modes' quickest curves from node n, timed exactly, quickest first;
  /// the first free one that is faster than the fastest path so far replaces it.
  void try_fastest_connections(int n, const DriveState& at_node, const std::array<Pose, 3>& targets, int target_count) {
    gather_connections(n, at_node, targets, target_count, *quickest_curves_, true);
    for (Connection& c : candidates_) {
      const double total = clocks_[n].seconds + c.cost;
      if (!(total < fastest_.cost - kImprovementEpsilon)) break;
      const Pose end = c.curve.pieces.empty() ? nodes_[n].pose : c.curve.end();
      if (!goal_.reached_by(end) || !curve_is_free(c.curve)) continue;
      offer_fastest(n, std::move(c.curve), total);
      break;
    }
  }

  /// A path to the goal (node n, then `curve`) of driving time `seconds`, kept when it is the fastest so far.
  void offer_fastest(int n, ModalCurve curve, double seconds) {
    if (!std::isfinite(first_seconds_)) first_seconds_ = seconds;
    if (seconds < fastest_.cost - kImprovementEpsilon) fastest_ = {seconds, n, std::move(curve)};
  }

  bool curve_is_free(const ModalCurve& curve) const {
    for (const MotionPiece& piece : curve.pieces)
      if (!piece_is_free(world_, piece)) return false;
    return true;
  }

  void improve(int n, ModalCurve curve, double cost) {
    if (setup_.record_trace) record_connection(n, curve, cost);
    if (!report_.found) {
      report_.found = true;
      report_.first_expansions = expansions_;
      report_.first_cost = cost;
      // The budget scales with the work at the weight that found the path: expansions spent before a rise
      // of the weight found nothing, and doubling them would buy little (docs/planner.md).
      improvement_deadline_ = expansions_ + improvement_budget(expansions_ - weight_changed_at_);
    }
    best_ = {cost, n, std::move(curve)};
  }

  // --- result -----------------------------------------------------------------------------------
  bool end() {
    ended_ = true;
    return false;
  }

  std::vector<PathElement> path_elements(const Incumbent& best) const {
    std::vector<PathElement> elements;
    for (int i = best.node; nodes_[i].parent >= 0; i = nodes_[i].parent) {
      const Node& node = nodes_[i];
      if (node.via_switch) elements.push_back(ModeSwitch{node.pose, nodes_[node.parent].mode, node.mode});
      else elements.push_back(node.step->placed_at(OrientedPose::of(nodes_[node.parent].pose)));
    }
    std::reverse(elements.begin(), elements.end());
    const Node& last = nodes_[best.node];
    Mode mode = last.mode;
    Pose end = last.pose;
    if (best.curve.exists) {
      if (best.curve.mode != mode) elements.push_back(ModeSwitch{end, mode, best.curve.mode});
      for (const MotionPiece& piece : best.curve.pieces) elements.push_back(piece);
      mode = best.curve.mode;
      if (!best.curve.pieces.empty()) end = best.curve.end();
    }
    if (goal_.mode && mode != *goal_.mode) elements.push_back(ModeSwitch{end, mode, *goal_.mode});
    return elements;
  }

  const SearchSetup& setup_;
  const World& world_;
  const PlannerConfig& config_;
  const Goal& goal_;
  ModalConnector curves_;
  /// The connections' candidates under the time objective (its quickest words); none under the cost's.
  std::optional<ModalConnector> quickest_curves_;
  DriveTimer timer_;
  bool tracks_time_;    ///< the time objective: every node's clock is kept (clocks_)
  bool in_seconds_;     ///< g, bounds, dominance and the incumbent in seconds (searches_in_seconds)
  bool keeps_fastest_;  ///< the time objective searched by cost: the fastest path found is kept beside the cheapest
  Heuristic heuristic_;
  Vec2 origin_;
  double heuristic_weight_;
  std::uint64_t bins_y_;

  std::vector<Node> nodes_;
  std::vector<NodeClock> clocks_;  ///< one per node under the time objective, none under the cost's
  std::vector<OpenEntry> open_;  ///< a binary heap (std::push_heap / pop_heap), scanned for the final bound
  /// A min-heap of the open nodes' bounds (the single-mode search, and any search with max_gap).
  std::vector<BoundEntry> bounds_;
  /// The open nodes' time bounds, while the search keeps the fastest path (the single-mode search, and with max_gap).
  std::vector<BoundEntry> time_bounds_;
  double time_floor_ = kInf;  ///< the least time bound of a node the cost left out (refuse(), drop())
  int popped_ = -1;              ///< the node being expanded
  double popped_bound_ = kInf;   ///< its g + bound
  double dropped_bound_ = kInf;  ///< g + bound of a node the time limit left half expanded
  Peer peer_;                        ///< the other search, as of this turn
  bool peer_won_ = false;            ///< ended because no open node could beat the other search's path
  bool ended_ = false;
  CellTable cells_;
  std::vector<const Primitive*> steps_;
  std::vector<Connection> candidates_;
  std::vector<ModalCurve> curves_of_mode_;
  std::vector<TraceNode> trace_;
  std::vector<TraceGenerated> generated_;
  std::vector<TraceConnection> connections_;
  std::vector<int> generated_of_node_;                       ///< node → its index in generated_ (−1: not recorded)
  std::unordered_map<std::uint64_t, int> generated_in_cell_;  ///< cell → the open node recorded there (−1: none)
  Incumbent best_;
  Incumbent fastest_;  ///< while the search keeps the fastest path: its cost is the driving time [s]
  double first_seconds_ = kInf;  ///< the driving time of the first path found
  SearchReport report_;
  std::optional<int> improvement_deadline_;  ///< stop at this many expansions (an incumbent, or the peer's, exists)
  int expansions_ = 0;
  int weight_changed_at_ = 0;  ///< expansions when escalate_weight() last raised the weight
  unsigned budget_checks_ = 0;
  int since_connection_attempt_ = 0;
  double last_h_ = 0.0;
};

}  // namespace

SearchOutcome run_search(const SearchSetup& setup) {
  Search search(setup);
  search.begin();
  while (search.step(Peer{})) {
  }
  return search.finish();
}

SearchPair run_searches(const SearchSetup& main_setup, const SearchSetup& single_setup) {
  Search main(main_setup), single(single_setup);
  main.begin();
  single.begin();
  // One turn each, in a fixed order: deterministic whatever the machine.
  bool main_going = true, single_going = true;
  while (main_going || single_going) {
    if (main_going) main_going = main.step(single.as_peer());
    if (single_going) single_going = single.step(main.as_peer());
  }
  return {main.finish(), single.finish()};
}

}  // namespace quadsteer::search
