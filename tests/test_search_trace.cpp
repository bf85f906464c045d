// The search trace as the teaching view replays it (docs/result-format.md, "trace_generated"): step k is the search
// after k expansions, its closed set trace[0 … k−1], its open set the generated nodes with by < k and left unset or
// above k. Checked against what the search's definition says each step must hold.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "budgeted_scenario.hpp"
#include "planner_checks.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"

using namespace quadsteer;
using namespace quadsteer::testing;

namespace {

/// The closed-set cell of a pose in a mode, as the search bins it (planner_config.hpp: xy_resolution, theta_bins).
struct Cell {
  long long ix, iy, it;
  int mode;
  bool operator<(const Cell& o) const {
    return std::tie(ix, iy, it, mode) < std::tie(o.ix, o.iy, o.it, o.mode);
  }
};

Cell cell_of(const Pose& p, Mode m, const PlannerConfig& cfg, Vec2 origin) {
  const double bin = 2 * M_PI / cfg.theta_bins;
  double t = std::fmod(p.theta, 2 * M_PI);
  if (t < 0) t += 2 * M_PI;
  return {static_cast<long long>(std::floor((p.x - origin.x()) / cfg.xy_resolution)),
          static_cast<long long>(std::floor((p.y - origin.y()) / cfg.xy_resolution)),
          static_cast<long long>(std::llround(t / bin)) % cfg.theta_bins, static_cast<int>(m)};
}

bool open_at(const TraceGenerated& g, int k) { return g.by < k && (g.left < 0 || g.left > k); }

/// Every invariant of a recorded trace of a plan of `expansions` expansions in the main search.
void expect_trace_invariants(const PlanResult& r, const PlannerConfig& cfg, Vec2 origin) {
  const auto& trace = r.trace;
  const auto& gen = r.trace_generated;
  const int K = static_cast<int>(trace.size());
  ASSERT_GT(K, 0);
  EXPECT_EQ(K, std::min(cfg.trace_limit, r.search.expansions));  // every expansion, up to the limit
  ASSERT_FALSE(gen.empty());
  EXPECT_EQ(gen.front().by, -1);  // the start, open before the first expansion
  EXPECT_EQ(gen.front().expanded, 0);
  EXPECT_EQ(gen.front().pose.x, trace.front().pose.x);

  // Each expansion is exactly one generated node's, with the same pose, mode and parent expansion.
  std::vector<int> of_expansion(K, -1);
  for (int i = 0; i < static_cast<int>(gen.size()); ++i) {
    const TraceGenerated& g = gen[i];
    EXPECT_LT(g.by, K);
    if (i > 0) {
      EXPECT_GE(g.by, gen[i - 1].by) << "generated in expansion order, node " << i;
    }
    if (g.left >= 0) {
      EXPECT_GE(g.left, g.by + 1) << "leaves no earlier than it joins, node " << i;
    }
    if (g.expanded < 0) continue;
    ASSERT_LT(g.expanded, K);
    EXPECT_EQ(of_expansion[g.expanded], -1) << "expansion " << g.expanded << " recorded twice";
    of_expansion[g.expanded] = i;
    EXPECT_GT(g.expanded, g.by);  // expanded after the expansion that generated it
    EXPECT_EQ(g.left, g.expanded + 1);  // closed from the step that expands it
  }
  for (int k = 0; k < K; ++k) {
    ASSERT_GE(of_expansion[k], 0) << "expansion " << k << " has no generated node";
    const TraceGenerated& g = gen[of_expansion[k]];
    EXPECT_EQ(g.pose.x, trace[k].pose.x);
    EXPECT_EQ(g.pose.y, trace[k].pose.y);
    EXPECT_EQ(g.pose.theta, trace[k].pose.theta);
    EXPECT_EQ(g.mode, trace[k].mode);
    EXPECT_EQ(g.by, trace[k].parent);          // the parent is the expansion that generated it
    EXPECT_LT(trace[k].parent, k);             // so it was expanded earlier
    EXPECT_TRUE(open_at(g, k)) << "the node expanded at step " << k + 1 << " was open at step " << k;
  }

  // Step by step: the open set holds at most one node a cell, never in a closed cell (closed cells are final, a
  // cheaper node replaces the one in its cell), and the node expanded next is open (checked above).
  std::map<Cell, int> open_cells;
  std::set<Cell> closed_cells;
  std::vector<std::vector<int>> joins(K + 1), leaves(K + 2);
  for (int i = 0; i < static_cast<int>(gen.size()); ++i) {
    joins[gen[i].by + 1].push_back(i);
    if (gen[i].left >= 0 && gen[i].left <= K) leaves[gen[i].left].push_back(i);
  }
  std::vector<bool> is_open(gen.size(), false);
  for (int k = 0; k <= K; ++k) {
    for (int i : leaves[k])
      if (is_open[i]) {
        is_open[i] = false;
        --open_cells[cell_of(gen[i].pose, gen[i].mode, cfg, origin)];
      }
    if (k > 0) {
      const Cell closing = cell_of(trace[k - 1].pose, trace[k - 1].mode, cfg, origin);
      closed_cells.insert(closing);
      ASSERT_EQ(open_cells[closing], 0) << "an open node in the cell closed at step " << k;
    }
    for (int i : joins[k]) {
      if (!open_at(gen[i], k)) continue;  // replaced within the expansion that generated it
      is_open[i] = true;
      const Cell cell = cell_of(gen[i].pose, gen[i].mode, cfg, origin);
      ASSERT_EQ(closed_cells.count(cell), 0u) << "node " << i << " opens in a closed cell at step " << k;
      ASSERT_EQ(++open_cells[cell], 1) << "two open nodes in one cell at step " << k;
    }
    const bool sampled = k % std::max(1, K / 40) == 0 || k == K;  // the sweep against the definition, at 40 steps
    for (int i = 0; sampled && i < static_cast<int>(gen.size()); ++i) {
      if (is_open[i] != open_at(gen[i], k)) {
        ADD_FAILURE() << "node " << i << " at step " << k;
        return;
      }
    }
    if (sampled) {  // open ∩ closed = ∅: none of the first k expansions is open
      for (int j = 0; j < k; ++j) ASSERT_FALSE(is_open[of_expansion[j]]) << "expansion " << j << " at step " << k;
    }
  }

  // The terminal connections: each a new cheapest path, the first at the report's first path.
  if (r.search.found && r.search.expansions <= cfg.trace_limit) {
    ASSERT_FALSE(r.trace_connections.empty());
    EXPECT_EQ(r.trace_connections.front().expansion + 1, r.search.first_expansions);
    if (cfg.objective == Objective::cost) {  // under the time objective the report's costs are seconds
      EXPECT_EQ(r.trace_connections.front().cost, r.search.first_cost);
      EXPECT_EQ(r.trace_connections.back().cost, r.search.best_cost);
    }
  }
  for (std::size_t i = 0; i < r.trace_connections.size(); ++i) {
    const TraceConnection& c = r.trace_connections[i];
    ASSERT_GE(c.expansion, 0);
    ASSERT_LT(c.expansion, K);
    if (i > 0) {
      EXPECT_GE(c.expansion, r.trace_connections[i - 1].expansion);
      EXPECT_LT(c.cost, r.trace_connections[i - 1].cost);
    }
    if (c.word.empty()) {
      EXPECT_TRUE(c.points.empty());  // the node itself lies in the goal region
      continue;
    }
    ASSERT_GE(c.points.size(), 2u);
    EXPECT_NEAR(c.points.front().x, trace[c.expansion].pose.x, 1e-9);  // from the expanded node
    EXPECT_NEAR(c.points.front().y, trace[c.expansion].pose.y, 1e-9);
  }
}

PlanResult traced_plan(const std::string& name, int trace_limit, PlannerConfig* cfg_out, Vec2* origin_out) {
  Scenario s = load_budgeted_scenario(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios/" + name + ".json");
  s.planner.trace_limit = trace_limit;
  *cfg_out = s.planner;
  *origin_out = World(s.map, s.robot).map().origin();
  return plan_scenario(s, true);
}

}  // namespace

class SearchTraceOnScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(SearchTraceOnScenario, StepsReplayTheSearchsOpenAndClosedSets) {
  PlannerConfig cfg;
  Vec2 origin;
  const PlanResult r = traced_plan(GetParam(), 20000, &cfg, &origin);
  ASSERT_TRUE(r.success);
  expect_trace_invariants(r, cfg, origin);
  // the last connection is the returned path's end when the main search's path is the one returned
  const TraceConnection& last = r.trace_connections.back();
  if (!last.points.empty() && r.search.best_cost <= r.path.metrics.cost + 1e-6) {
    EXPECT_NEAR(last.points.back().x, r.path.waypoints.back().pose.x, 1e-6);
    EXPECT_NEAR(last.points.back().y, r.path.waypoints.back().pose.y, 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, SearchTraceOnScenario,
                         ::testing::Values("demo-corridor", "demo-sideways", "demo-spin", "env2-s2"));

TEST(SearchTrace, ACappedTraceKeepsItsInvariantsUpToTheLimit) {
  PlannerConfig cfg;
  Vec2 origin;
  const PlanResult r = traced_plan("env2-s2", 40, &cfg, &origin);
  ASSERT_TRUE(r.success);
  ASSERT_EQ(r.trace.size(), 40u);
  expect_trace_invariants(r, cfg, origin);
  for (const TraceGenerated& g : r.trace_generated) EXPECT_LT(g.by, 40);  // children of recorded expansions only
}

TEST(SearchTrace, AnUntracedPlanRecordsNothingAndSearchesTheSame) {
  Scenario s = load_budgeted_scenario(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios/demo-corridor.json");
  const PlanResult plain = plan_scenario(s, false), traced = plan_scenario(s, true);
  EXPECT_TRUE(plain.trace.empty());
  EXPECT_TRUE(plain.trace_generated.empty());
  EXPECT_TRUE(plain.trace_connections.empty());
  EXPECT_EQ(plain.search.expansions, traced.search.expansions);
  EXPECT_EQ(plain.path.metrics.cost, traced.path.metrics.cost);
}
