#include <gtest/gtest.h>

#include <chrono>
#include <stop_token>
#include <string>

#include "flax/errors.hpp"
#include "flax/expansion_hook.hpp"
#include "flax/search.hpp"
#include "search/engines.hpp"
#include "search/heuristic.hpp"
#include "toy_tasks.hpp"

namespace flax::search {
namespace {

using testing::plan_is_valid;

// Engines runnable without landmark heuristics, each given fresh heuristics per run.
enum class Kind { kLazyFF, kEagerFF, kAstarBlind, kAstarHmax, kAstarHadd };

SearchResult run(Kind kind, const GroundTask& task, const Limits& limits = {}) {
  switch (kind) {
    case Kind::kLazyFF:
    case Kind::kEagerFF: {
      auto ff = make_hff(task);
      GreedyConfig config;
      config.heuristics = {ff.get()};
      return kind == Kind::kLazyFF ? lazy_greedy_search(task, config, limits)
                                   : eager_greedy_search(task, config, limits);
    }
    case Kind::kAstarBlind: return astar_search(task, *make_blind(task), limits);
    case Kind::kAstarHmax: return astar_search(task, *make_hmax(task), limits);
    case Kind::kAstarHadd: return astar_search(task, *make_hadd(task), limits);
  }
  return {};
}

const Kind kAllKinds[] = {Kind::kLazyFF, Kind::kEagerFF, Kind::kAstarBlind, Kind::kAstarHmax,
                          Kind::kAstarHadd};

TEST(Engines, SolveKeyDoorWithValidPlans) {
  GroundTask task = testing::key_door_task();
  for (Kind kind : kAllKinds) {
    SearchResult result = run(kind, task);
    ASSERT_EQ(result.status, SearchStatus::kSolved) << static_cast<int>(kind);
    int64_t cost = 0;
    EXPECT_TRUE(plan_is_valid(task, result.plan, &cost));
    EXPECT_EQ(cost, result.plan_cost);
    EXPECT_EQ(cost, 4);  // the only sensible plan here is also the optimal one
    EXPECT_GT(result.stats.expansions, 0);
    EXPECT_GT(result.stats.evaluations, 0);
    EXPECT_EQ(result.stats.state_bytes, 8);
  }
}

TEST(Engines, InitialStateGoalGivesEmptyPlan) {
  GroundTask task = testing::line_task(3);
  task.goal = {{0, 0}};
  for (Kind kind : kAllKinds) {
    SearchResult result = run(kind, task);
    ASSERT_EQ(result.status, SearchStatus::kSolved);
    EXPECT_TRUE(result.plan.empty());
  }
}

TEST(Engines, OptimalEnginesAgreeOnCostsOnRandomSwitchTasks) {
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    GroundTask task = testing::switches_task(4, 3, 4, seed);
    SearchResult blind = run(Kind::kAstarBlind, task);
    SearchResult hmax = run(Kind::kAstarHmax, task);
    ASSERT_EQ(blind.status, SearchStatus::kSolved);
    ASSERT_EQ(hmax.status, SearchStatus::kSolved);
    EXPECT_TRUE(plan_is_valid(task, blind.plan));
    EXPECT_TRUE(plan_is_valid(task, hmax.plan));
    EXPECT_EQ(blind.plan_cost, hmax.plan_cost) << "seed " << seed;
    // h^max is informative here: it must not expand more than blind search.
    EXPECT_LE(hmax.stats.expansions, blind.stats.expansions);
    for (Kind kind : {Kind::kLazyFF, Kind::kEagerFF, Kind::kAstarHadd}) {
      SearchResult r = run(kind, task);
      ASSERT_EQ(r.status, SearchStatus::kSolved);
      int64_t cost = 0;
      EXPECT_TRUE(plan_is_valid(task, r.plan, &cost));
      EXPECT_GE(cost, blind.plan_cost);
    }
  }
}

TEST(Engines, AstarIsOptimalWithActionCosts) {
  // Two routes to the goal: three cheap steps (cost 3) or one expensive step (cost 10).
  GroundTask task;
  task.variables = {testing::variable(5)};
  testing::add_op(task, {{0, 0}}, {{0, 4}}, 10);
  testing::add_op(task, {{0, 0}}, {{0, 1}}, 1);
  testing::add_op(task, {{0, 1}}, {{0, 2}}, 1);
  testing::add_op(task, {{0, 2}}, {{0, 4}}, 1);
  task.initial_state = {0};
  task.goal = {{0, 4}};
  for (Kind kind : {Kind::kAstarBlind, Kind::kAstarHmax}) {
    SearchResult result = run(kind, task);
    ASSERT_EQ(result.status, SearchStatus::kSolved);
    EXPECT_EQ(result.plan_cost, 3);
    EXPECT_EQ(result.plan, (std::vector<int32_t>{1, 2, 3}));
  }
}

TEST(Engines, AstarReopensStatesReachedMoreCheaply) {
  // h^add is inadmissible; with it A* first closes s2 via the expensive edge. Reopening must
  // still let the cheaper path through and the plan must be valid.
  GroundTask task;
  task.variables = {testing::variable(4), testing::variable(2), testing::variable(2)};
  testing::add_op(task, {{0, 0}}, {{0, 2}}, 5);
  testing::add_op(task, {{0, 0}}, {{0, 1}}, 1);
  testing::add_op(task, {{0, 1}}, {{0, 2}}, 1);
  testing::add_op(task, {{0, 2}}, {{0, 3}}, 1);
  task.initial_state = {0, 0, 0};
  task.goal = {{0, 3}};
  SearchResult result = run(Kind::kAstarHmax, task);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  EXPECT_EQ(result.plan_cost, 3);
  SearchResult hadd = run(Kind::kAstarHadd, task);
  ASSERT_EQ(hadd.status, SearchStatus::kSolved);
  EXPECT_TRUE(plan_is_valid(task, hadd.plan));
}

TEST(Engines, ProveUnsolvable) {
  for (GroundTask task : {testing::trap_task(0), testing::trap_task(3),
                          testing::relaxed_unsolvable_task()}) {
    for (Kind kind : kAllKinds) {
      SearchResult result = run(kind, task);
      EXPECT_EQ(result.status, SearchStatus::kUnsolvable) << static_cast<int>(kind);
      EXPECT_TRUE(result.plan.empty());
    }
  }
}

TEST(Engines, UnsolvableTrapExploresWholeReachableSpace) {
  // Reachable states: a in {0,1}, b only after a = 1, toggles free: 3 * 2^4.
  GroundTask task = testing::trap_task(4);
  SearchResult result = run(Kind::kAstarBlind, task);
  EXPECT_EQ(result.status, SearchStatus::kUnsolvable);
  EXPECT_EQ(result.stats.registered_states, 3 * 16);
  EXPECT_EQ(result.stats.expansions, 3 * 16);
}

TEST(Engines, NodeLimitHonoured) {
  GroundTask task = testing::trap_task(12);
  Limits limits;
  limits.node_limit = 100;
  for (Kind kind : kAllKinds) {
    SearchResult result = run(kind, task, limits);
    EXPECT_EQ(result.status, SearchStatus::kNodeLimit);
    EXPECT_LE(result.stats.expansions, 101);
  }
}

TEST(Engines, TimeLimitHonoured) {
  GroundTask task = testing::trap_task(22);  // 3 * 4M states: far more than 50 ms of search
  for (Kind kind : {Kind::kLazyFF, Kind::kAstarBlind}) {
    Limits limits;
    limits.deadline = Deadline::in_seconds(0.05);
    const auto start = std::chrono::steady_clock::now();
    SearchResult result = run(kind, task, limits);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(result.status, SearchStatus::kTimeLimit);
    EXPECT_LT(seconds, 1.0);  // generous for sanitizer builds; overshoot is milliseconds
  }
  Limits expired;
  expired.deadline = Deadline::in_seconds(0);
  EXPECT_EQ(run(Kind::kEagerFF, task, expired).status, SearchStatus::kTimeLimit);
}

TEST(Engines, MemoryLimitHonoured) {
  GroundTask task = testing::trap_task(22);
  Limits limits;
  limits.memory_limit_mb = 1;  // below any process's resident size
  SearchResult result = run(Kind::kAstarBlind, task, limits);
  EXPECT_EQ(result.status, SearchStatus::kMemoryLimit);
}

TEST(Engines, Deterministic) {
  GroundTask task = testing::switches_task(6, 5, 6, 99);
  for (Kind kind : kAllKinds) {
    SearchResult a = run(kind, task);
    SearchResult b = run(kind, task);
    ASSERT_EQ(a.status, SearchStatus::kSolved);
    EXPECT_EQ(a.plan, b.plan);
    EXPECT_EQ(a.stats.expansions, b.stats.expansions);
    EXPECT_EQ(a.stats.generated, b.stats.generated);
  }
}

TEST(RunSearch, LamaFirstSolvesProvesAndIsDeterministic) {
  SearchOptions options;
  options.engine = "lama-first";
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    GroundTask task = testing::switches_task(6, 5, 6, seed);
    SearchResult a = run_search(task, options);
    SearchResult b = run_search(task, options);
    ASSERT_EQ(a.status, SearchStatus::kSolved);
    int64_t cost = 0;
    EXPECT_TRUE(plan_is_valid(task, a.plan, &cost));
    EXPECT_EQ(cost, a.plan_cost);
    EXPECT_EQ(a.plan, b.plan);
    EXPECT_EQ(a.stats.expansions, b.stats.expansions);
  }
  EXPECT_EQ(run_search(testing::trap_task(3), options).status, SearchStatus::kUnsolvable);
  SearchOptions limited;
  limited.engine = "lama-first";
  limited.node_limit = 50;
  EXPECT_EQ(run_search(testing::trap_task(12), limited).status, SearchStatus::kNodeLimit);
}

// Issue 19: on a ground task of millions of operators an engine's set-up (successor generator,
// relaxed task) took seconds, and it ran after the deadline. Now no engine starts once the
// deadline has passed, and each set-up polls it: nothing is expanded or evaluated.
TEST(RunSearch, NoEngineWorksPastAnExpiredDeadline) {
  const GroundTask task = testing::switches_task(6, 5, 6, 1);
  for (const std::string& engine : search_engines()) {
    SearchOptions options;
    options.engine = engine;
    options.deadline = Deadline::in_seconds(0);
    const SearchResult result = run_search(task, options);
    EXPECT_EQ(result.status, SearchStatus::kTimeLimit) << engine;
    EXPECT_EQ(result.stats.expansions, 0) << engine;
    EXPECT_EQ(result.stats.evaluations, 0) << engine;
    EXPECT_TRUE(result.plan.empty()) << engine;
  }
  // The engines called directly stop in their set-up (SetupTimeUp becomes the time limit).
  Limits expired;
  expired.deadline = Deadline::in_seconds(0);
  for (Kind kind : kAllKinds) {
    const SearchResult result = run(kind, task, expired);
    EXPECT_EQ(result.status, SearchStatus::kTimeLimit);
    EXPECT_EQ(result.stats.expansions, 0);
  }
  const SearchResult bfws = bfws_search(task, BfwsConfig{}, expired);
  EXPECT_EQ(bfws.status, SearchStatus::kTimeLimit);
  EXPECT_EQ(bfws.stats.expansions, 0);
  // A stop request (the portfolio's cancellation) is the same.
  std::stop_source stop;
  stop.request_stop();
  SearchOptions stopped;
  stopped.deadline = Deadline().with_stop(stop.get_token());
  EXPECT_EQ(run_search(task, stopped).status, SearchStatus::kTimeLimit);
  // Without a deadline the same task is solved.
  EXPECT_EQ(run_search(task, SearchOptions{}).status, SearchStatus::kSolved);
}

TEST(RunSearch, DefaultEngineIsBfws) {
  EXPECT_EQ(SearchOptions{}.engine, "bfws");
  EXPECT_EQ(search_engines().front(), "bfws");
}

// BFWS on the toy tasks: valid plans, the same plan twice, proofs of unsolvability both by
// exhausting the space (the trap: relaxed-solvable) and from the relaxation (at the root).
TEST(Bfws, SolvesProvesAndIsDeterministic) {
  SearchOptions options;
  options.engine = "bfws";
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    GroundTask task = testing::switches_task(6, 5, 6, seed);
    SearchResult a = run_search(task, options);
    SearchResult b = run_search(task, options);
    ASSERT_EQ(a.status, SearchStatus::kSolved) << seed;
    int64_t cost = 0;
    EXPECT_TRUE(plan_is_valid(task, a.plan, &cost));
    EXPECT_EQ(cost, a.plan_cost);
    EXPECT_EQ(a.plan, b.plan);
    EXPECT_EQ(a.stats.expansions, b.stats.expansions);
    EXPECT_EQ(a.stats.generated, b.stats.generated);
    EXPECT_EQ(a.stats.registered_states, b.stats.registered_states);
  }
  GroundTask key_door = testing::key_door_task();
  SearchResult kd = run_search(key_door, options);
  ASSERT_EQ(kd.status, SearchStatus::kSolved);
  EXPECT_TRUE(plan_is_valid(key_door, kd.plan, nullptr));
  EXPECT_EQ(kd.plan.size(), 4u);

  // The trap needs the whole reachable space searched: 2 * 2^8 states at most.
  SearchResult trap = run_search(testing::trap_task(8), options);
  EXPECT_EQ(trap.status, SearchStatus::kUnsolvable);
  EXPECT_GT(trap.stats.registered_states, 256);
  SearchResult relaxed = run_search(testing::relaxed_unsolvable_task(), options);
  EXPECT_EQ(relaxed.status, SearchStatus::kUnsolvable);
  EXPECT_EQ(relaxed.stats.expansions, 0);

  GroundTask at_goal = testing::line_task(3);
  at_goal.goal = {{0, 0}};
  SearchResult empty = run_search(at_goal, options);
  ASSERT_EQ(empty.status, SearchStatus::kSolved);
  EXPECT_TRUE(empty.plan.empty());

  SearchOptions limited = options;
  limited.node_limit = 50;
  EXPECT_EQ(run_search(testing::trap_task(12), limited).status, SearchStatus::kNodeLimit);
}

// Width 1 only (as when the pair tables are over budget) is still complete: novelty orders the
// search, it prunes nothing.
TEST(Bfws, WidthOneAndNoPairBudgetStayComplete) {
  for (int variant = 0; variant < 3; ++variant) {
    BfwsConfig config;
    if (variant == 0) config.max_width = 1;
    if (variant == 1) config.novelty_budget_bytes = 0;
    if (variant == 2) config.relaxed_plan_subgoals = false;
    for (uint32_t seed = 1; seed <= 3; ++seed) {
      GroundTask task = testing::switches_task(5, 4, 4, seed);
      SearchResult result = bfws_search(task, config, Limits{});
      ASSERT_EQ(result.status, SearchStatus::kSolved) << variant << " " << seed;
      EXPECT_TRUE(plan_is_valid(task, result.plan, nullptr));
    }
    EXPECT_EQ(bfws_search(testing::trap_task(4), config, Limits{}).status,
              SearchStatus::kUnsolvable);
  }
}

// A token that moves one way (0 -> 1 -> 3, or 0 -> 2, from which it never reaches its goal 3),
// and `toggles` free switches that 1 -> 3 needs all on. Without the goal-DTG pruning BFWS explores
// the switches under token 2 too (its fact is new, so its states come early); with it no state of
// token 2 is kept. `solvable` false: 1 -> 3 also needs a latch still at 0 while the first switch
// can only be set once the latch is at 1, for good (solvable in the delete relaxation, not
// otherwise), so the whole space must be searched for the proof.
GroundTask one_way_task(int toggles, bool solvable) {
  GroundTask task;
  task.variables = {testing::variable(4), testing::variable(2)};  // token, latch
  testing::add_op(task, {{0, 0}}, {{0, 2}});  // first, so that FIFO ties would prefer it
  testing::add_op(task, {{0, 0}}, {{0, 1}});
  testing::add_op(task, {{1, 0}}, {{1, 1}});
  std::vector<FactPair> finish{{0, 1}};
  if (!solvable) finish.push_back({1, 0});
  for (int t = 0; t < toggles; ++t) {
    const int var = task.num_variables();
    task.variables.push_back(testing::variable(2));
    std::vector<FactPair> set_on{{var, 0}};
    if (!solvable && t == 0) set_on.insert(set_on.begin(), {1, 1});
    testing::add_op(task, set_on, {{var, 1}});
    testing::add_op(task, {{var, 1}}, {{var, 0}});
    finish.push_back({var, 1});
  }
  testing::add_op(task, finish, {{0, 3}});
  task.initial_state.assign(task.num_variables(), 0);
  task.goal = {{0, 3}};
  return task;
}

TEST(Bfws, PrunesGoalValuesTheirDomainTransitionGraphCannotLeadBackFrom) {
  const int toggles = 8;
  BfwsConfig with, without;
  with.goal_dtg_pruning = true;
  GroundTask task = one_way_task(toggles, true);
  SearchResult pruned = bfws_search(task, with, Limits{});
  SearchResult full = bfws_search(task, without, Limits{});
  ASSERT_EQ(pruned.status, SearchStatus::kSolved);
  ASSERT_EQ(full.status, SearchStatus::kSolved);
  EXPECT_TRUE(plan_is_valid(task, pruned.plan, nullptr));
  EXPECT_TRUE(plan_is_valid(task, full.plan, nullptr));
  EXPECT_LT(pruned.stats.expansions, full.stats.expansions);
  // The dropped successors are counted, and only with the pruning.
  EXPECT_GT(pruned.stats.goal_dead_ends, 0);
  EXPECT_EQ(full.stats.goal_dead_ends, 0);

  // The proof: every state of tokens 0 and 1 (2 x 2 latch x 2^8 switch states at most) with the
  // pruning, token 2's as well without it; both are proofs (kUnsolvable, not kExhausted).
  GroundTask trap = one_way_task(toggles, false);
  SearchResult pruned_proof = bfws_search(trap, with, Limits{});
  SearchResult full_proof = bfws_search(trap, without, Limits{});
  EXPECT_EQ(pruned_proof.status, SearchStatus::kUnsolvable);
  EXPECT_EQ(full_proof.status, SearchStatus::kUnsolvable);
  EXPECT_LE(pruned_proof.stats.expansions, 2 * 2 * 256);
  EXPECT_GT(full_proof.stats.expansions, 2 * 2 * 256);
  // Each live state's move into the dead value is dropped once (a state is generated fresh once).
  EXPECT_GT(pruned_proof.stats.goal_dead_ends, 0);
  EXPECT_LE(pruned_proof.stats.goal_dead_ends, pruned_proof.stats.generated);
  EXPECT_EQ(full_proof.stats.goal_dead_ends, 0);

  // run_search passes SearchOptions::prune_goal_dead_ends on; off by default.
  SearchOptions options;
  EXPECT_FALSE(options.prune_goal_dead_ends);
  EXPECT_EQ(run_search(trap, options).stats.expansions, full_proof.stats.expansions);
  options.prune_goal_dead_ends = true;
  EXPECT_EQ(run_search(trap, options).stats.expansions, pruned_proof.stats.expansions);
}

// The live counters that flax plan's budget guard reads from another thread: every engine
// publishes them while they are enabled, during its search (every 256 expansions) and, through
// run_search, at its end. Until the fourteenth session only A* did.
TEST(RunSearch, EveryEnginePublishesItsLiveCounters) {
  LiveSearchCounters& live = live_search_counters();
  live.enabled.store(true);
  for (const char* engine : {"bfws", "lama-first", "gbfs-ff", "astar-blind", "astar-lmcut"}) {
    live.expansions.store(0);
    live.evaluations.store(0);
    live.generated.store(0);
    int64_t calls = 0, seen_during = 0;
    ScopedExpansionHook hook([&] {
      if (++calls == 600) seen_during = live.expansions.load();
    });
    SearchOptions options;
    options.engine = engine;
    // Unsolvable in full, solvable relaxed: every engine searches all 2 x 2^10 states or more.
    const SearchResult result = run_search(testing::trap_task(10), options);
    EXPECT_EQ(result.status, SearchStatus::kUnsolvable) << engine;
    EXPECT_GE(result.stats.expansions, 600) << engine;
    EXPECT_GE(seen_during, 256) << engine;
    EXPECT_EQ(live.expansions.load(), result.stats.expansions) << engine;
    EXPECT_EQ(live.evaluations.load(), result.stats.evaluations) << engine;
    EXPECT_EQ(live.generated.load(), result.stats.generated) << engine;
  }
  live.enabled.store(false);
}

TEST(RunSearch, DispatchesAndRejectsUnknownEngines) {
  GroundTask task = testing::key_door_task();
  for (const char* engine :
       {"bfws", "lama-first", "gbfs-ff", "astar-blind", "astar-hmax", "astar-lmcut",
        "astar-lmcut-pdb", "astar-cegar-pdb", "astar-auto"}) {
    SearchOptions options;
    options.engine = engine;
    SearchResult result = run_search(task, options);
    ASSERT_EQ(result.status, SearchStatus::kSolved) << engine;
    EXPECT_TRUE(plan_is_valid(task, result.plan)) << engine;
  }
  SearchOptions bad;
  bad.engine = "astar-magic";
  try {
    run_search(task, bad);
    FAIL() << "expected a usage error";
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kUsage);
    EXPECT_NE(std::string(e.what()).find("astar-magic"), std::string::npos);
  }
  EXPECT_EQ(search_engines().size(), 9u);
  EXPECT_STREQ(to_string(SearchStatus::kTimeLimit), "time-limit");
}

}  // namespace
}  // namespace flax::search
