// LM-cut: exact values on tasks small enough to work out by hand, admissibility against an
// explicit-state Dijkstra on random tasks.
#include <gtest/gtest.h>

#include <random>

#include "search/engines.hpp"
#include "search/heuristic.hpp"
#include "search/projection.hpp"
#include "search/setup_poller.hpp"
#include "search_heuristics/task_builders.hpp"

namespace flax::search {
namespace {

using namespace heuristics_testing;

int64_t lmcut_value(const GroundTask& task, const State& state) {
  auto h = make_lmcut(task);
  return h->evaluate(state, 0, nullptr);
}

TEST(LmCut, ChainIsExact) {
  // x: 0 -> 1 -> 2 -> 3 with costs 2, 3, 4.
  GroundTask task = make_task({4});
  add_op(task, {{0, 0}}, {{0, 1}}, 2);
  add_op(task, {{0, 1}}, {{0, 2}}, 3);
  add_op(task, {{0, 2}}, {{0, 3}}, 4);
  task.goal = {{0, 3}};
  EXPECT_EQ(lmcut_value(task, {0}), 9);
  EXPECT_EQ(lmcut_value(task, {2}), 4);
  EXPECT_EQ(lmcut_value(task, {3}), 0);
}

TEST(LmCut, SharedOperatorCountsOnce) {
  // Goal {a, b}: op0 adds a (3), op1 adds b (4), op2 adds both (5). h* = 5; h^max = 4.
  // Cut 1 = {op1, op2} (4); then a is cheapest by op2 (1): cut 2 = {op0, op2} (1). h = 5.
  GroundTask task = make_task({2, 2});
  add_op(task, {}, {{0, 1}}, 3);
  add_op(task, {}, {{1, 1}}, 4);
  add_op(task, {}, {{0, 1}, {1, 1}}, 5);
  task.goal = {{0, 1}, {1, 1}};
  EXPECT_EQ(lmcut_value(task, {0, 0}), 5);
  EXPECT_EQ(optimal_cost(task, {0, 0}), 5);
}

TEST(LmCut, IndependentGoalsAdd) {
  // Three goals with their own achievers of costs 1, 2, 3: h^max = 3, LM-cut = h* = 6.
  GroundTask task = make_task({2, 2, 2});
  add_op(task, {}, {{0, 1}}, 1);
  add_op(task, {}, {{1, 1}}, 2);
  add_op(task, {}, {{2, 1}}, 3);
  task.goal = {{0, 1}, {1, 1}, {2, 1}};
  EXPECT_EQ(lmcut_value(task, {0, 0, 0}), 6);
}

TEST(LmCut, KeyAndDoor) {
  GroundTask task = key_door_task();
  EXPECT_EQ(optimal_cost(task, {0, 0, 0}), 4);
  EXPECT_EQ(lmcut_value(task, {0, 0, 0}), 4);
  EXPECT_EQ(lmcut_value(task, {1, 1, 0}), 2);
}

TEST(LmCut, ZeroCostOperatorsAndDeadEnds) {
  GroundTask task = make_task({3, 2});
  add_op(task, {{0, 0}}, {{0, 1}}, 0);
  add_op(task, {{0, 1}, {1, 1}}, {{0, 2}}, 7);
  task.goal = {{0, 2}};
  // y = 1 can never be achieved: dead end unless it already holds.
  EXPECT_EQ(lmcut_value(task, {0, 0}), kDeadEnd);
  EXPECT_EQ(lmcut_value(task, {0, 1}), 7);
  EXPECT_EQ(lmcut_value(task, {2, 0}), 0);
}

TEST(LmCut, EmptyGoalIsZero) {
  GroundTask task = make_task({2});
  add_op(task, {}, {{0, 1}});
  EXPECT_EQ(lmcut_value(task, {0}), 0);
}

TEST(LmCut, ReusedHeuristicGivesSameValues) {
  // The per-evaluation arrays must be reset: evaluate a sequence of states twice.
  std::mt19937 rng(7);
  GroundTask task = random_task(rng, 5, 14, false);
  auto h = make_lmcut(task);
  std::vector<State> states = reachable_states(task);
  std::vector<int64_t> first;
  for (const State& s : states) first.push_back(h->evaluate(s, 0, nullptr));
  for (size_t i = states.size(); i-- > 0;) EXPECT_EQ(h->evaluate(states[i], 0, nullptr), first[i]);
}

TEST(LmCut, AdmissibleOnRandomTasks) {
  std::mt19937 rng(2024);
  int exact = 0, checked = 0, dead_ends = 0;
  for (int round = 0; round < 150; ++round) {
    bool unit = round % 3 == 0;
    GroundTask task = random_task(rng, 3 + round % 3, 6 + round % 9, unit);
    auto h = make_lmcut(task);
    for (const State& s : reachable_states(task)) {
      int64_t value = h->evaluate(s, 0, nullptr);
      int64_t star = optimal_cost(task, s);
      ++checked;
      if (value == kDeadEnd) {
        EXPECT_EQ(star, kUnreachable) << "round " << round << ": LM-cut dead end on solvable state";
        ++dead_ends;
        continue;
      }
      ASSERT_GE(value, 0);
      if (star == kUnreachable) continue;
      EXPECT_LE(value, star) << "round " << round << ": LM-cut inadmissible";
      if (value == star) ++exact;
      if (is_goal(task, s)) {
        EXPECT_EQ(value, 0);
      }
    }
  }
  // The random tasks are easy enough that LM-cut is mostly exact; a collapse to h = 0 (e.g. a
  // broken cut) would show here.
  EXPECT_GT(exact, checked / 2) << exact << " exact of " << checked;
  EXPECT_GT(dead_ends, 0);
}

// The projection plus LM-cut on the costs it leaves (a cost partitioning) stays admissible, is 0
// on goal states, proves only true dead ends, and with patterns of every size budget.
TEST(LmCutPdb, AdmissibleOnRandomTasks) {
  std::mt19937 rng(77);
  int checked = 0, at_least_lmcut = 0, dead_ends = 0;
  for (int round = 0; round < 120; ++round) {
    const bool unit = round % 2 == 0;
    GroundTask task = random_task(rng, 3 + round % 3, 6 + round % 9, unit);
    auto lmcut = make_lmcut(task);
    for (int64_t budget : {1, 4, 1000}) {
      auto h = make_lmcut_pdb(task, CostType::kNormal, budget);
      for (const State& s : reachable_states(task)) {
        const int64_t value = h->evaluate(s, 0, nullptr);
        const int64_t star = optimal_cost(task, s);
        ++checked;
        if (value == kDeadEnd) {
          EXPECT_EQ(star, kUnreachable) << "round " << round << ": dead end on a solvable state";
          ++dead_ends;
          continue;
        }
        ASSERT_GE(value, 0);
        if (star == kUnreachable) continue;
        EXPECT_LE(value, star) << "round " << round << " budget " << budget << ": inadmissible";
        if (value >= lmcut->evaluate(s, 0, nullptr)) ++at_least_lmcut;
        if (is_goal(task, s)) {
          EXPECT_EQ(value, 0);
        }
      }
    }
  }
  EXPECT_GT(dead_ends, 0);
  EXPECT_GT(at_least_lmcut, checked / 2) << at_least_lmcut << " of " << checked;
}


// The counterexample-refined pattern on the key-and-door task of LmCut.KeyAndDoor: the goal
// variable alone walks through the closed door; the replay fails there, so the door joins; the
// abstract plan then opens it without the key, so the key joins; that plan is a concrete one.
TEST(RefinedPdb, KeyAndDoorGrowsTheDoorThenTheKey) {
  GroundTask task = key_door_task();
  ASSERT_EQ(select_pattern(task, 3), (std::vector<int32_t>{0}));
  EXPECT_EQ(refine_pattern(task, {0}, 3, 20), (std::vector<int32_t>{0}));
  EXPECT_EQ(refine_pattern(task, {0}, 6, 20), (std::vector<int32_t>{0, 2}));
  EXPECT_EQ(refine_pattern(task, {0}, 12, 20), (std::vector<int32_t>{0, 1, 2}));
  EXPECT_EQ(refine_pattern(task, {0}, 12, 1), (std::vector<int32_t>{0, 2}));
  // Initial values: 2 (walk), 3 (walk, open), 4 = h* (fetch the key too).
  EXPECT_EQ(make_refined_pdb(task, CostType::kNormal, 3, 3)->evaluate(task.initial_state, 0, nullptr), 2);
  EXPECT_EQ(make_refined_pdb(task, CostType::kNormal, 3, 6)->evaluate(task.initial_state, 0, nullptr), 3);
  EXPECT_EQ(make_refined_pdb(task, CostType::kNormal, 3, 12)->evaluate(task.initial_state, 0, nullptr), 4);
  EXPECT_EQ(optimal_cost(task, task.initial_state), 4);
}

// The refinement polls its deadline: a passed one stops it (SetupTimeUp, which run_search()
// reports as a time limit), one that never expires changes nothing.
TEST(RefinedPdb, PassedDeadlineStopsTheRefinement) {
  GroundTask task = key_door_task();
  const Deadline passed = Deadline::in_seconds(0);
  const Deadline never = Deadline::never();
  EXPECT_THROW(refine_pattern(task, {0}, 12, 20, &passed), SetupTimeUp);
  EXPECT_THROW(make_refined_pdb(task, CostType::kNormal, 3, 12, 20, &passed), SetupTimeUp);
  EXPECT_THROW(Projection(task, {0, 1, 2}, &passed), SetupTimeUp);
  EXPECT_EQ(refine_pattern(task, {0}, 12, 20, &never), refine_pattern(task, {0}, 12, 20));
  EXPECT_EQ(make_refined_pdb(task, CostType::kNormal, 3, 12, 20, &never)
                ->evaluate(task.initial_state, 0, nullptr),
            4);
}

// The projection on a refined pattern is admissible and consistent on random tasks, 0 on goals,
// a dead end only where no goal is reachable, and at least the value of the projection on the
// pattern it grew from (a superset of variables never loses information).
TEST(RefinedPdb, AdmissibleAndConsistentOnRandomTasks) {
  std::mt19937 rng(4242);
  int checked = 0, dead_ends = 0, grown = 0, stronger = 0;
  for (int round = 0; round < 150; ++round) {
    const bool unit = round % 2 == 0;
    GroundTask task = random_task(rng, 3 + round % 4, 6 + round % 9, unit);
    for (int64_t base : {1, 4}) {
      for (int64_t budget : {1, 8, 50000}) {
        const std::vector<int32_t> start = select_pattern(task, base);
        const std::vector<int32_t> refined = refine_pattern(task, start, budget, 20);
        ASSERT_TRUE(std::includes(refined.begin(), refined.end(), start.begin(), start.end()));
        ASSERT_TRUE(std::is_sorted(refined.begin(), refined.end()));
        int64_t states = 1;
        for (int32_t v : refined) states *= task.variables[v].domain_size();
        if (refined.size() > start.size()) {
          ++grown;
          EXPECT_LE(states, budget);
        }
        const Projection base_projection(task, start);
        std::vector<int64_t> costs;
        for (const GroundOperator& op : task.operators) costs.push_back(op.cost);
        const std::vector<int64_t> base_distance = base_projection.goal_distances(costs);
        auto h = make_refined_pdb(task, CostType::kNormal, base, budget);
        for (const State& s : reachable_states(task)) {
          const int64_t value = h->evaluate(s, 0, nullptr);
          const int64_t star = optimal_cost(task, s);
          ++checked;
          if (value == kDeadEnd) {
            EXPECT_EQ(star, kUnreachable) << "round " << round << ": dead end on a solvable state";
            ++dead_ends;
            continue;
          }
          ASSERT_GE(value, 0);
          const int64_t weaker = base_distance[base_projection.abstract_state(s)];
          ASSERT_NE(weaker, kNoPath) << "the base projection proves a dead end the refined one misses";
          EXPECT_GE(value, weaker);
          if (value > weaker) ++stronger;
          if (is_goal(task, s)) {
            EXPECT_EQ(value, 0);
          }
          if (star != kUnreachable) {
            EXPECT_LE(value, star) << "round " << round << " budget " << budget << ": inadmissible";
          }
          for (const GroundOperator& op : task.operators) {
            if (!applicable(op, s)) continue;
            const int64_t next = h->evaluate(apply_op(op, s), 0, nullptr);
            if (next == kDeadEnd) continue;
            EXPECT_LE(value, op.cost + next) << "round " << round << ": inconsistent";
          }
        }
      }
    }
  }
  EXPECT_GT(dead_ends, 0);
  EXPECT_GT(grown, 50) << "the refinement should grow many patterns";
  EXPECT_GT(stronger, 0);
  EXPECT_GT(checked, 1000);
}

// A* with the refined projection finds plans of the same (optimal) cost as A* with LM-cut and as
// the explicit-state oracle, on random solvable tasks.
TEST(RefinedPdb, AStarCostEqualsLmCutOnRandomTasks) {
  std::mt19937 rng(99);
  int solved = 0;
  for (int round = 0; round < 200; ++round) {
    GroundTask task = random_task(rng, 3 + round % 5, 6 + round % 11, round % 3 == 0);
    const int64_t star = optimal_cost(task, task.initial_state);
    auto lmcut = make_lmcut(task);
    auto pdb = make_refined_pdb(task);
    const SearchResult a = astar_search(task, *lmcut, Limits{});
    const SearchResult b = astar_search(task, *pdb, Limits{});
    if (star == kUnreachable) {
      EXPECT_NE(b.status, SearchStatus::kSolved) << "round " << round;
      continue;
    }
    ASSERT_EQ(a.status, SearchStatus::kSolved) << "round " << round;
    ASSERT_EQ(b.status, SearchStatus::kSolved) << "round " << round;
    EXPECT_EQ(a.plan_cost, star) << "round " << round;
    EXPECT_EQ(b.plan_cost, star) << "round " << round;
    ++solved;
  }
  EXPECT_GT(solved, 40);
}

}  // namespace
}  // namespace flax::search
