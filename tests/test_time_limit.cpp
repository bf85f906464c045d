// planner.time_limit_ms is honoured in every phase of a one-shot plan on a large map: building the map, the
// distance field and the checker's tables, the heuristic's grid and Dijkstra, the search (issue 11, finding 4:
// the lazy Dijkstra ran 500 ms past a 100 ms limit between two checks). What a call takes is measured as the CPU
// time of its thread: within 10 % + 25 ms (kSlackMs) of the limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>

#include <time.h>

#include "budgeted_scenario.hpp"
#include "quadsteer/plan/planner.hpp"

namespace quadsteer {
namespace {

/// 200 m × 200 m at 0.05 m (4000 × 4000 cells, the largest map accepted) with 400 random blocks, start and goal
/// at opposite corners: set-up alone takes several hundred milliseconds on this machine.
Scenario large_map() {
  Scenario s;
  s.name = "large";
  s.map.width = s.map.height = 200.0;
  s.map.resolution = 0.05;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> at(5.0, 190.0), side(0.5, 6.0);
  for (int i = 0; i < 400; ++i) s.map.obstacles.emplace_back(RectObstacle{at(rng), at(rng), side(rng), side(rng)});
  s.start = {2.0, 2.0, 0.0};
  s.goal = {198.0, 198.0, 0.0};
  return s;
}

/// How far past the limit a plan may return: 10 % + 25 ms. The limit is checked between chunks of work of well under
/// a millisecond, so an honoured limit overshoots by far less. What this catches is a phase that does not check the
/// limit: hundreds of milliseconds. Under AddressSanitizer
/// every large allocation and release also poisons its shadow memory in one go, which adds tens of milliseconds on
/// a 4000 × 4000 map: there the slack is 10 % + 75 ms.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kSlackMs = 75.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr double kSlackMs = 75.0;
#else
constexpr double kSlackMs = 25.0;
#endif
#else
constexpr double kSlackMs = 25.0;
#endif

/// The CPU time this thread has used, in ms. The limit is a wall-clock one, so a call that honours it spends at most
/// the limit on the CPU, plus a chunk of work, however loaded the machine is; the wall clock around the call also
/// counts the time the process waited for a core (134 ms around a 20 ms limit, under the sanitizers beside two
/// browser-test runs at load average 30 on 2 cores). The planner runs on the calling thread alone.
double thread_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

double call_ms(const Scenario& s, PlanResult& result) {
  const double started = thread_cpu_ms();
  result = plan_scenario(s);
  return thread_cpu_ms() - started;
}

TEST(TimeLimit, IsHonouredInEveryPhaseOfAPlanOnTheLargestMap) {
  // From a limit that ends in building the map to ones that end in the heuristic's Dijkstra and the search: each
  // stops within 10 % + kSlackMs.
  Scenario s = large_map();
  // The set-up's own time on this machine now, so that the later limits end in the heuristic and the search
  // however loaded the machine is.
  const auto setup_started = std::chrono::steady_clock::now();
  {
    const World world(s.map, s.robot);
    const HybridAStar planner(world, s.planner);
  }
  const double setup_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - setup_started).count();
  // And the map's rasterization alone, so that the first limit ends in it on a fast machine too (a fixed 20 ms did
  // not on one that rasterizes this map in 15 ms).
  (void)GridMap::build(s.map);  // warm: the timed build below runs as the plan's does, after the set-up above
  const auto map_started = std::chrono::steady_clock::now();
  (void)GridMap::build(s.map);
  const double map_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - map_started).count();
  std::string phases;
  for (double limit : {std::max(1.0, 0.5 * map_ms), 0.5 * setup_ms, setup_ms + 20.0, setup_ms + 100.0, setup_ms + 400.0}) {
    s.planner.time_limit_ms = limit;
    PlanResult result;
    const double took = call_ms(s, result);
    EXPECT_LE(took, 1.1 * limit + kSlackMs) << "time_limit_ms " << limit << ": " << result.message;
    EXPECT_EQ(result.stopped_by(), StopCause::time) << "time_limit_ms " << limit;
    if (!result.success) {
      EXPECT_EQ(result.reason, FailureReason::budget_exhausted);
    }
    phases += result.message + "\n";
    std::printf("time_limit_ms %5.0f: returned after %6.1f ms of CPU time, %s\n", limit, took,
                result.message.empty() ? ("in the search, " + std::to_string(result.expansions) + " expansions").c_str()
                                       : result.message.c_str());
  }
  // A limit that ends in the set-up names its phase (which one depends on this machine's speed: the map's
  // rasterization takes 1–20 ms; PhasesAreNamed below pins the names down).
  EXPECT_NE(phases.find("reached while building the"), std::string::npos) << phases;
}

TEST(TimeLimit, APassedDeadlineStopsEachSetUpPhaseUnderItsName) {
  const Scenario s = large_map();
  const Deadline passed = Deadline::after(Clock::now() - std::chrono::hours(1), 1.0);
  try {
    (void)GridMap::build(s.map, passed);
    FAIL() << "the map was built past its deadline";
  } catch (const TimeLimitReached& e) {
    EXPECT_STREQ(e.what(), "building the map");
  }
  const GridMap map = GridMap::build(s.map);
  try {
    const FootprintChecker checker(map, s.robot.length, s.robot.width, passed);
    FAIL() << "the checker was built past its deadline";
  } catch (const TimeLimitReached& e) {
    EXPECT_NE(std::string(e.what()).find("distance field"), std::string::npos) << e.what();
  }
}

TEST(TimeLimit, AReusedPlannerStopsInItsPerPlanSetUpWithoutThrowing) {
  // A planner built once (no limit on its construction) and asked with a limit shorter than the per-plan set-up
  // (the heuristic's two distance tables over 2000 × 2000 closed-set cells).
  Scenario s = large_map();
  const World world(s.map, s.robot);
  s.planner.time_limit_ms = 20.0;
  const HybridAStar planner(world, s.planner);
  const double started = thread_cpu_ms();
  PlanResult r;
  ASSERT_NO_THROW(r = planner.plan(plan_request(s)));
  const double took = thread_cpu_ms() - started;
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.stopped_by(), StopCause::time);
  EXPECT_LE(took, 1.1 * 20.0 + kSlackMs) << r.message;
}

TEST(TimeLimit, ExpansionBudgetsAreReportedAsSuchAndRepeatExactly) {
  // A run made reproducible with max_expansions says so, and gives the same result twice.
  Scenario s = large_map();
  s.planner.time_limit_ms = testing::kNoTimeLimitMs;
  s.planner.max_expansions = 300;
  PlanResult a, b;
  call_ms(s, a);
  call_ms(s, b);
  EXPECT_EQ(a.search.stopped_by, StopCause::expansions);
  EXPECT_EQ(a.expansions, b.expansions);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.path.metrics.cost, b.path.metrics.cost);
}

}  // namespace
}  // namespace quadsteer
