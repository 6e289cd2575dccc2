// Landmark generation: the expected landmarks and orderings on tiny tasks, and soundness of every
// landmark and ordering on random tasks, checked by explicit state-space search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>

#include "search/landmarks.hpp"
#include "search_heuristics/task_builders.hpp"

namespace flax::search {
namespace {

using namespace heuristics_testing;

bool contains(const std::vector<int32_t>& list, int32_t x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

bool holds(const State& s, const FactPair& f) { return s[f.var] == f.value; }

// States reachable from the initial state along paths on which `forbidden` never holds, and
// every edge leaving that region into a state where `target` holds.
struct Region {
  std::vector<State> states;
  std::vector<std::pair<State, State>> exits;  // (s, t): target false in s, true in t
};

Region explore_until(const GroundTask& task, const FactPair& target,
                     const std::vector<FactPair>& forbidden) {
  Region region;
  std::map<State, bool> seen;
  auto allowed = [&](const State& s) {
    if (holds(s, target)) return false;
    for (const FactPair& f : forbidden) {
      if (holds(s, f)) return false;
    }
    return true;
  };
  if (!allowed(task.initial_state)) return region;
  region.states.push_back(task.initial_state);
  seen[task.initial_state] = true;
  for (size_t i = 0; i < region.states.size(); ++i) {
    const State s = region.states[i];
    for (const GroundOperator& op : task.operators) {
      if (!applicable(op, s)) continue;
      State t = apply_op(op, s);
      if (holds(t, target)) {
        region.exits.emplace_back(s, t);
      } else if (allowed(t) && seen.emplace(t, true).second) {
        region.states.push_back(t);
      }
    }
  }
  return region;
}

bool goal_reachable_from(const GroundTask& task, const State& s) {
  return optimal_cost(task, s) != kUnreachable;
}

TEST(Landmarks, ChainFindsIntermediateFacts) {
  GroundTask task = make_task({4});
  add_op(task, {{0, 0}}, {{0, 1}});
  add_op(task, {{0, 1}}, {{0, 2}});
  add_op(task, {{0, 2}}, {{0, 3}});
  add_op(task, {{0, 2}}, {{0, 0}});
  task.goal = {{0, 3}};
  LandmarkGraph graph = compute_landmarks(task);
  ASSERT_EQ(graph.num_landmarks(), 4);
  for (int d = 0; d < 4; ++d) ASSERT_GE(graph.find({0, d}), 0) << d;
  EXPECT_TRUE(graph.landmarks[graph.find({0, 3})].is_goal);
  EXPECT_TRUE(graph.landmarks[graph.find({0, 0})].initially_true);
  const Landmark& three = graph.landmarks[graph.find({0, 3})];
  EXPECT_EQ(three.greedy_necessary_parents, std::vector<int32_t>{graph.find({0, 2})});
  EXPECT_TRUE(contains(three.natural_parents, graph.find({0, 1})));
  EXPECT_EQ(three.first_achievers, std::vector<int32_t>{2});
}

TEST(Landmarks, AlternativesAreNotLandmarks) {
  // 0 -> 1 -> 3 and 0 -> 2 -> 3: neither 1 nor 2 is needed.
  GroundTask task = make_task({4});
  add_op(task, {{0, 0}}, {{0, 1}});
  add_op(task, {{0, 0}}, {{0, 2}});
  add_op(task, {{0, 1}}, {{0, 3}});
  add_op(task, {{0, 2}}, {{0, 3}});
  task.goal = {{0, 3}};
  LandmarkGraph graph = compute_landmarks(task);
  EXPECT_EQ(graph.find({0, 1}), -1);
  EXPECT_EQ(graph.find({0, 2}), -1);
  EXPECT_GE(graph.find({0, 3}), 0);
  EXPECT_TRUE(graph.landmarks[graph.find({0, 3})].greedy_necessary_parents.empty());
}

TEST(Landmarks, KeyAndDoor) {
  GroundTask task = make_task({3, 2, 2});
  add_op(task, {{0, 0}, {1, 0}}, {{1, 1}});        // pick key at A
  add_op(task, {{0, 0}}, {{0, 1}});                // A -> B
  add_op(task, {{0, 1}}, {{0, 0}});                // B -> A
  add_op(task, {{0, 1}, {1, 1}, {2, 0}}, {{2, 1}});  // open door at B with the key
  add_op(task, {{0, 1}, {2, 1}}, {{0, 2}});        // B -> C through the open door
  add_op(task, {{0, 2}}, {{0, 1}});                // C -> B
  task.goal = {{0, 2}};
  LandmarkGraph graph = compute_landmarks(task);
  const int32_t at_b = graph.find({0, 1}), at_c = graph.find({0, 2});
  const int32_t held = graph.find({1, 1}), open = graph.find({2, 1});
  ASSERT_GE(at_b, 0);
  ASSERT_GE(at_c, 0);
  ASSERT_GE(held, 0);
  ASSERT_GE(open, 0);
  EXPECT_EQ(graph.num_landmarks(), 7);  // plus the three initial facts at A, on floor, closed
  auto gn = [&](int32_t l) {
    std::vector<int32_t> parents = graph.landmarks[l].greedy_necessary_parents;
    std::sort(parents.begin(), parents.end());
    return parents;
  };
  std::vector<int32_t> open_parents = {at_b, held, graph.find({2, 0})};
  std::sort(open_parents.begin(), open_parents.end());
  EXPECT_EQ(gn(open), open_parents);
  std::vector<int32_t> goal_parents = {at_b, open};
  std::sort(goal_parents.begin(), goal_parents.end());
  EXPECT_EQ(gn(at_c), goal_parents);
}

TEST(Landmarks, UnreachableGoal) {
  GroundTask task = make_task({2, 2});
  add_op(task, {{1, 1}}, {{0, 1}});
  task.goal = {{0, 1}};
  LandmarkGraph graph = compute_landmarks(task);
  EXPECT_FALSE(graph.goal_reachable);
}

TEST(Landmarks, SoundOnRandomTasks) {
  std::mt19937 rng(99);
  int tasks_with_landmarks = 0, checked_orderings = 0;
  for (int round = 0; round < 500; ++round) {
    GroundTask task = random_task(rng, 3 + round % 3, 5 + round % 8, true);
    if (!goal_reachable_from(task, task.initial_state)) continue;
    LandmarkGraph graph = compute_landmarks(task);
    ASSERT_TRUE(graph.goal_reachable);
    for (const FactPair& g : task.goal) EXPECT_GE(graph.find(g), 0) << "goal not a landmark";
    int non_initial = 0;
    for (const Landmark& l : graph.landmarks) {
      if (l.initially_true) continue;
      ++non_initial;
      // A landmark: no plan avoids it.
      Region avoid = explore_until(task, l.fact, {});
      for (const State& s : avoid.states) {
        EXPECT_FALSE(is_goal(task, s)) << "round " << round << ": not a landmark";
      }
      // Greedy-necessary: whenever it first becomes true on the way to a goal, the parent held.
      for (int32_t p : l.greedy_necessary_parents) {
        ++checked_orderings;
        for (const auto& [s, t] : avoid.exits) {
          if (holds(s, graph.landmarks[p].fact)) continue;
          EXPECT_FALSE(goal_reachable_from(task, t)) << "round " << round << ": bad gn ordering";
        }
      }
      // Natural: the parent held at some point before.
      for (int32_t p : l.natural_parents) {
        ++checked_orderings;
        const FactPair& parent = graph.landmarks[p].fact;
        if (holds(task.initial_state, parent)) continue;
        Region before = explore_until(task, l.fact, {parent});
        for (const auto& [s, t] : before.exits) {
          EXPECT_FALSE(goal_reachable_from(task, t)) << "round " << round << ": bad natural";
        }
      }
    }
    if (non_initial > 1) ++tasks_with_landmarks;
  }
  std::printf("%d tasks with landmarks, %d orderings checked\n", tasks_with_landmarks,
              checked_orderings);
  EXPECT_GT(tasks_with_landmarks, 30);
  EXPECT_GT(checked_orderings, 60);
}

}  // namespace
}  // namespace flax::search
