#include "quadsteer/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <queue>
#include <stdexcept>

#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/heuristic.hpp"
#include "quadsteer/search/cell_table.hpp"

namespace quadsteer {

std::string_view reason_name(FailureReason reason) {
  switch (reason) {
    case FailureReason::none: return "none";
    case FailureReason::start_in_collision: return "start_in_collision";
    case FailureReason::goal_in_collision: return "goal_in_collision";
    case FailureReason::out_of_map: return "out_of_map";
    case FailureReason::no_path: return "no_path";
    case FailureReason::budget_exhausted: return "budget_exhausted";
  }
  return "unknown";
}

namespace {

constexpr std::size_t kInitialNodes = 8192;

bool contains(const std::vector<Mode>& modes, Mode m) { return std::find(modes.begin(), modes.end(), m) != modes.end(); }

struct Node {
  Pose pose;
  Mode mode = Mode::ackermann;
  double g = 0.0;
  int parent = -1;
  bool via_switch = false;           ///< reached from its parent by a mode switch in place
  std::optional<Motion> last_motion; ///< the motion that arrived here in this mode; nullopt at rest
  MotionPiece piece;                 ///< the step from the parent (when not a switch and not the root)
  std::uint64_t key = 0;
  int trace_index = -1;
};

struct OpenEntry {
  double f, h;
  int node;
  bool operator>(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return node > o.node;  // first come, first served: deterministic
  }
};

struct Connection {
  ModalCurve curve;
  double cost = 0.0;
};

/// One run of the search: all per-plan state, so the planner object itself stays const and reusable.
class Search {
 public:
  Search(const World& world, const PlannerConfig& config, const CentreGrid& centres,
         const MotionPrimitives& primitives, const PlanRequest& request, std::chrono::steady_clock::time_point started)
      : world_(world),
        config_(config),
        request_(request),
        curves_(world.robot(), config.weights, config.parallel_heading_tolerance),
        primitives_(primitives),
        heuristic_(world, config, curves_, centres, request.goal, request.goal_mode),
        origin_(world.map().origin()),
        heuristic_weight_(config.heuristic == HeuristicKind::admissible ? 1.0 : config.heuristic_weight),
        bins_y_(static_cast<std::uint64_t>(std::ceil(world.map().height() / config.xy_resolution)) + 2),
        started_(started) {}

  PlanResult run() {
    if (auto failure = endpoint_failure()) return finish(*failure);
    // Growing these one reallocation at a time is a measurable share of a short plan (more so in WebAssembly).
    nodes_.reserve(kInitialNodes);
    std::vector<OpenEntry> heap_storage;
    heap_storage.reserve(kInitialNodes);
    open_ = decltype(open_)(std::greater<OpenEntry>(), std::move(heap_storage));
    push_start();
    while (!open_.empty()) {
      if (out_of_budget()) return finish(FailureReason::budget_exhausted);
      const int n = pop_best();
      if (n < 0) continue;
      if (should_try_connection(n))
        if (auto connection = connect_to_goal(n)) return succeed(n, *connection);
      close(n);
      expand_intra_modal(n);
      expand_inter_modal(n);
    }
    return finish(FailureReason::no_path);
  }

 private:
  // --- endpoints --------------------------------------------------------------------------------
  std::optional<FailureReason> endpoint_failure() const {
    const FootprintChecker& footprint = world_.footprint();
    if (!footprint.inside_map(request_.start) || !footprint.inside_map(request_.goal)) return FailureReason::out_of_map;
    if (!footprint.is_free(request_.start)) return FailureReason::start_in_collision;
    if (!footprint.is_free(request_.goal)) return FailureReason::goal_in_collision;
    return std::nullopt;
  }

  void push_start() {
    Node root;
    root.pose = request_.start;
    root.mode = request_.start_mode;
    push(std::move(root));
  }

  // --- open list and closed set -----------------------------------------------------------------
  std::uint64_t key_of(const Pose& p, Mode m) const {
    const auto ix = static_cast<std::uint64_t>(std::max(0.0, std::floor((p.x - origin_.x()) / config_.xy_resolution)) + 1);
    const auto iy = static_cast<std::uint64_t>(std::max(0.0, std::floor((p.y - origin_.y()) / config_.xy_resolution)) + 1);
    const double bin = kTwoPi / config_.theta_bins;
    double t = std::fmod(p.theta, kTwoPi);
    if (t < 0) t += kTwoPi;
    const auto it = static_cast<std::uint64_t>(std::lround(t / bin)) % static_cast<std::uint64_t>(config_.theta_bins);
    return ((ix * bins_y_ + iy) * static_cast<std::uint64_t>(config_.theta_bins) + it) * kModeCount +
           static_cast<std::uint64_t>(m);
  }

  /// Adds a node unless its cell is closed or already reached more cheaply. Returns whether it was added.
  bool push(Node node) {
    node.key = key_of(node.pose, node.mode);
    CellTable::Entry& cell = cells_.at(node.key);
    if (cell.closed || node.g >= cell.best_g) return false;
    const double h = heuristic_weight_ * heuristic_(node.pose, node.mode);
    if (!std::isfinite(h)) return false;
    cell.best_g = node.g;
    nodes_.push_back(std::move(node));
    open_.push({nodes_.back().g + h, h, static_cast<int>(nodes_.size()) - 1});
    return true;
  }

  /// The cheapest open node, or −1 when the top entry was stale (its cell closed or improved since).
  int pop_best() {
    const OpenEntry top = open_.top();
    open_.pop();
    const Node& n = nodes_[top.node];
    const CellTable::Entry& cell = cells_.at(n.key);
    if (cell.closed || n.g > cell.best_g) return -1;
    last_h_ = top.h;
    return top.node;
  }

  void close(int n) {
    cells_.at(nodes_[n].key).closed = true;
    ++expansions_;
    if (request_.record_trace && static_cast<int>(trace_.size()) < config_.trace_limit) {
      const int parent = nodes_[n].parent;
      nodes_[n].trace_index = static_cast<int>(trace_.size());
      trace_.push_back({nodes_[n].pose, nodes_[n].mode, parent >= 0 ? nodes_[parent].trace_index : -1});
    }
  }

  bool out_of_budget() {
    if (expansions_ >= config_.max_expansions) return true;
    if ((++budget_checks_ & 63) != 0) return false;
    return elapsed_ms() > config_.time_limit_ms;
  }

  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
  }

  // --- expansion --------------------------------------------------------------------------------
  void expand_intra_modal(int n) {
    const OrientedPose from = OrientedPose::of(nodes_[n].pose);
    primitives_.expand(nodes_[n].mode, nodes_[n].last_motion, steps_);
    for (const Primitive* step : steps_) {
      const Node& parent = nodes_[n];
      Node child;
      child.pose = step->end_from(from).pose;
      child.mode = parent.mode;
      child.piece = step->placed_at(from);
      child.g = parent.g + curves_.cost_model().piece_cost(child.piece, parent.last_motion);
      child.parent = n;
      child.last_motion = child.piece.motion;
      if (!worth_pushing(child)) continue;
      if (!step_is_free(world_.footprint(), *step, from)) continue;
      push(std::move(child));
    }
  }

  void expand_inter_modal(int n) {
    if (nodes_[n].via_switch) return;  // one switch at a time: a second one in place is never cheaper
    for (Mode target : config_.modes) {
      const Node& from = nodes_[n];
      if (target == from.mode) continue;
      if (config_.mode_selection == ModeSelection::heuristic && !switch_is_useful(from, target)) continue;
      Node child;
      child.pose = from.pose;
      child.mode = target;
      child.g = from.g + curves_.cost_model().switch_cost(is_start(n));
      child.parent = n;
      child.via_switch = true;
      push(std::move(child));
    }
  }

  /// Cheap pre-check before collision checking a step: its cell is open and this reaches it more cheaply.
  bool worth_pushing(const Node& child) {
    const CellTable::Entry& cell = cells_.at(key_of(child.pose, child.mode));
    return !cell.closed && child.g < cell.best_g;
  }

  bool is_start(int n) const { return nodes_[n].parent < 0; }

  /// The heuristic modal selection strategy (docs/planner.md): switch only toward a mode that the goal's
  /// relative pose or the local free space makes useful.
  bool switch_is_useful(const Node& node, Mode target) const {
    const Pose local = to_local(node.pose, request_.goal);
    const double heading_error = std::abs(local.theta);
    const bool sideways = std::abs(local.y) > std::abs(local.x);
    switch (target) {
      case Mode::parallel: return heading_error <= config_.parallel_heading_tolerance;
      case Mode::lateral: return sideways || is_narrow(node.pose);
      case Mode::ackermann: return !sideways || heading_error > config_.parallel_heading_tolerance;
      case Mode::spin: return heading_error > kPi / 8;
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
    const double distance = std::hypot(request_.goal.x - node.pose.x, request_.goal.y - node.pose.y);
    if (distance <= config_.analytic_expansion_distance) return true;
    // Farther out, every N expansions, N shrinking with the heuristic (as Nav2's analytic expansion ratio).
    const int interval = std::max(1, static_cast<int>(std::floor(last_h_ / config_.analytic_expansion_ratio)));
    if (++since_connection_attempt_ < interval) return false;
    since_connection_attempt_ = 0;
    return true;
  }

  std::optional<Connection> connect_to_goal(int n) {
    const Node& node = nodes_[n];
    std::vector<Connection> candidates;
    for (Mode m : config_.modes) {
      if (node.via_switch && m != node.mode) continue;
      const std::optional<Motion> previous = m == node.mode ? node.last_motion : std::nullopt;
      ModalCurve curve = curves_.connect(m, node.pose, request_.goal, previous);
      if (!curve.exists) continue;
      double cost = curve.cost;
      if (m != node.mode) cost += curves_.cost_model().switch_cost(is_start(n));
      if (request_.goal_mode && m != *request_.goal_mode)
        cost += curves_.cost_model().switch_cost(is_start(n) && m == node.mode && curve.length == 0.0);
      candidates.push_back({std::move(curve), cost});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Connection& a, const Connection& b) { return a.cost < b.cost; });
    for (Connection& c : candidates)
      if (curve_is_free(c.curve)) return std::move(c);
    return std::nullopt;
  }

  bool curve_is_free(const ModalCurve& curve) const {
    for (const MotionPiece& piece : curve.pieces)
      if (!piece_is_free(world_, piece)) return false;
    return true;
  }

  // --- result -----------------------------------------------------------------------------------
  PlanResult succeed(int n, const Connection& connection) {
    std::vector<PathElement> elements;
    for (int i = n; nodes_[i].parent >= 0; i = nodes_[i].parent) {
      const Node& node = nodes_[i];
      if (node.via_switch) elements.push_back(ModeSwitch{node.pose, nodes_[node.parent].mode, node.mode});
      else elements.push_back(node.piece);
    }
    std::reverse(elements.begin(), elements.end());
    const Node& last = nodes_[n];
    if (connection.curve.mode != last.mode) elements.push_back(ModeSwitch{last.pose, last.mode, connection.curve.mode});
    for (const MotionPiece& piece : connection.curve.pieces) elements.push_back(piece);
    if (request_.goal_mode && connection.curve.mode != *request_.goal_mode)
      elements.push_back(ModeSwitch{connection.curve.end(), connection.curve.mode, *request_.goal_mode});

    PlanResult result = finish(FailureReason::none);
    result.success = true;
    result.path = make_path(request_.start, request_.start_mode, std::move(elements), world_.robot(),
                            curves_.cost_model());
    return result;
  }

  PlanResult finish(FailureReason reason) {
    PlanResult result;
    result.reason = reason;
    result.expansions = expansions_;
    result.trace = std::move(trace_);
    return result;
  }

  const World& world_;
  const PlannerConfig& config_;
  const PlanRequest& request_;
  ModalConnector curves_;
  const MotionPrimitives& primitives_;
  Heuristic heuristic_;
  Vec2 origin_;
  double heuristic_weight_;
  std::uint64_t bins_y_;
  std::chrono::steady_clock::time_point started_;

  std::vector<Node> nodes_;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open_;
  CellTable cells_;
  std::vector<const Primitive*> steps_;
  std::vector<TraceNode> trace_;
  int expansions_ = 0;
  unsigned budget_checks_ = 0;
  int since_connection_attempt_ = 0;
  double last_h_ = 0.0;
};

}  // namespace

HybridAStar::HybridAStar(const World& world, const PlannerConfig& config)
    : world_(world), config_(valid(config)), centres_(world, config.xy_resolution), primitives_(world, config) {}

const PlannerConfig& HybridAStar::valid(const PlannerConfig& config) {
  if (config.modes.empty()) throw std::invalid_argument("planner.modes: must enable at least one mode");
  if (!(config.xy_resolution > 0) || config.theta_bins < 1 || config.steer_samples < 1 ||
      config.parallel_directions < 1 || !(config.spin_step > 0))
    throw std::invalid_argument("planner: discretization must be positive");
  return config;
}

PlanResult HybridAStar::plan(const PlanRequest& request) const {
  if (!contains(config_.modes, request.start_mode))
    throw std::invalid_argument("start.mode: '" + std::string(mode_name(request.start_mode)) + "' is not enabled");
  if (request.goal_mode && !contains(config_.modes, *request.goal_mode))
    throw std::invalid_argument("goal.mode: '" + std::string(mode_name(*request.goal_mode)) + "' is not enabled");
  const auto started = std::chrono::steady_clock::now();
  Search search(world_, config_, centres_, primitives_, request, started);
  PlanResult result = search.run();
  result.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace quadsteer
