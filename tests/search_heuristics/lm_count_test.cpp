// Landmark count: values along hand-traced paths, the intersection of reached sets over paths,
// preferred operators, and reliable dead ends on random walks.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "search/heuristic.hpp"
#include "search/landmarks.hpp"
#include "search_heuristics/task_builders.hpp"

namespace flax::search {
namespace {

using namespace heuristics_testing;

TEST(LandmarkCount, KeyAndDoorAlongThePlan) {
  GroundTask task = key_door_task();
  auto h = make_landmark_count(task);
  EXPECT_TRUE(h->path_dependent());
  State s = task.initial_state;
  h->notify_initial_state(s, 0);
  std::vector<int32_t> preferred;
  EXPECT_EQ(h->evaluate(s, 0, &preferred), 4);  // key held, at B, door open, at C
  EXPECT_EQ(preferred, (std::vector<int32_t>{0, 1}));
  const std::vector<int> plan = {0, 1, 3, 4};
  const std::vector<int64_t> expected = {3, 2, 1, 0};
  for (size_t i = 0; i < plan.size(); ++i) {
    State t = apply_op(task.operators[plan[i]], s);
    auto child = static_cast<StateId>(i + 1);
    h->notify_transition(s, child - 1, plan[i], t, child);
    preferred.clear();
    EXPECT_EQ(h->evaluate(t, child, &preferred), expected[i]) << "after step " << i;
    for (int32_t op : preferred) EXPECT_TRUE(applicable(task.operators[op], t));
    s = t;
  }
}

TEST(LandmarkCount, OutOfOrderLandmarkIsNotReached) {
  // Walking to B before picking the key reaches "at B", but "at A" is then required again: it is
  // the gn parent of the unreached "key held". Coming back to A by another path, the initial
  // state keeps its own (smaller) reached set.
  GroundTask task = key_door_task();
  auto h = make_landmark_count(task);
  State init = task.initial_state;
  h->notify_initial_state(init, 0);
  State at_b = apply_op(task.operators[1], init);
  h->notify_transition(init, 0, 1, at_b, 1);
  EXPECT_EQ(h->evaluate(at_b, 1, nullptr), 4);  // held, open, at C; at A again
  State back = apply_op(task.operators[2], at_b);  // the initial state again, by another path
  h->notify_transition(at_b, 1, 2, back, 0);
  EXPECT_EQ(h->evaluate(back, 0, nullptr), 4);  // intersection with the initial reached set
  State held = apply_op(task.operators[0], back);
  h->notify_transition(back, 0, 0, held, 2);
  EXPECT_EQ(h->evaluate(held, 2, nullptr), 3);
}

TEST(LandmarkCount, ReachedSetsIntersectAcrossPaths) {
  // y = 1 is a landmark that only natural orderings tie to the goal g = 1 (g by G1 needing y, or
  // by G2 needing u, which needs y). c is a counter that lets two paths meet in one state.
  GroundTask task = make_task({2, 2, 2, 2});
  add_op(task, {}, {{0, 1}});                // 0 Y
  add_op(task, {{0, 1}}, {{0, 0}});          // 1 Yoff
  add_op(task, {{0, 1}}, {{1, 1}});          // 2 U
  add_op(task, {{0, 1}}, {{2, 1}});          // 3 G1
  add_op(task, {{1, 1}}, {{2, 1}});          // 4 G2
  add_op(task, {}, {{3, 1}});                // 5 C
  task.goal = {{2, 1}};
  LandmarkGraph graph = compute_landmarks(task);
  ASSERT_EQ(graph.num_landmarks(), 2);
  const Landmark& goal = graph.landmarks[graph.find({2, 1})];
  EXPECT_TRUE(goal.greedy_necessary_parents.empty());
  EXPECT_EQ(goal.natural_parents, std::vector<int32_t>{graph.find({0, 1})});

  auto h = make_landmark_count(task);
  State s0 = task.initial_state;
  h->notify_initial_state(s0, 0);
  std::vector<int32_t> preferred;
  EXPECT_EQ(h->evaluate(s0, 0, &preferred), 2);
  EXPECT_EQ(preferred, std::vector<int32_t>{0});
  State s1 = apply_op(task.operators[0], s0);
  h->notify_transition(s0, 0, 0, s1, 1);
  State s2 = apply_op(task.operators[5], s1);
  h->notify_transition(s1, 1, 5, s2, 2);
  State s3 = apply_op(task.operators[1], s2);
  h->notify_transition(s2, 2, 1, s3, 3);
  preferred.clear();
  EXPECT_EQ(h->evaluate(s3, 3, &preferred), 1);  // y was reached on this path
  // The goal is interesting but no achiever applies: the relaxed-plan fallback proposes Y.
  EXPECT_EQ(preferred, std::vector<int32_t>{0});
  h->notify_transition(s0, 0, 5, s3, 3);  // the same state straight from the start
  EXPECT_EQ(h->evaluate(s3, 3, nullptr), 2);
}

TEST(LandmarkCount, RequiredLandmarkWithoutAchieverIsDeadEnd) {
  // x: 0 -> 1 -> 2 irreversibly; the goal needs x = 1 at the moment g is achieved.
  GroundTask task = make_task({3, 2});
  add_op(task, {{0, 0}}, {{0, 1}});
  add_op(task, {{0, 1}}, {{0, 2}});
  add_op(task, {{0, 1}}, {{1, 1}});
  task.goal = {{1, 1}};
  auto h = make_landmark_count(task);
  EXPECT_TRUE(h->dead_ends_are_reliable());
  State s0 = task.initial_state, s1 = apply_op(task.operators[0], s0);
  State s2 = apply_op(task.operators[1], s1);
  h->notify_initial_state(s0, 0);
  h->notify_transition(s0, 0, 0, s1, 1);
  h->notify_transition(s1, 1, 1, s2, 2);
  EXPECT_EQ(h->evaluate(s1, 1, nullptr), 1);
  EXPECT_EQ(h->evaluate(s2, 2, nullptr), kDeadEnd);
}

TEST(LandmarkCount, UnsolvableTaskIsDeadEndAtOnce) {
  GroundTask task = make_task({2, 2});
  add_op(task, {{1, 1}}, {{0, 1}});
  task.goal = {{0, 1}};
  auto h = make_landmark_count(task);
  h->notify_initial_state(task.initial_state, 0);
  EXPECT_EQ(h->evaluate(task.initial_state, 0, nullptr), kDeadEnd);
}

// Random walks over random tasks, with a registry of their own: h is 0 exactly on goal states,
// dead ends are real, preferred operators apply, and the same history gives the same values.
TEST(LandmarkCount, ConsistentOnRandomWalks) {
  std::mt19937 rng(5);
  int dead_ends = 0, goals = 0, evaluations = 0;
  for (int round = 0; round < 80; ++round) {
    GroundTask task = random_task(rng, 3 + round % 3, 6 + round % 8, true);
    std::vector<int64_t> values[2];
    for (int repeat = 0; repeat < 2; ++repeat) {
      std::mt19937 walk_rng(round);
      auto h = make_landmark_count(task);
      std::map<State, StateId> ids;
      ids[task.initial_state] = 0;
      h->notify_initial_state(task.initial_state, 0);
      for (int walk = 0; walk < 6; ++walk) {
        State s = task.initial_state;
        for (int step = 0; step < 12; ++step) {
          StateId id = ids[s];
          std::vector<int32_t> preferred;
          int64_t value = h->evaluate(s, id, &preferred);
          values[repeat].push_back(value);
          ++evaluations;
          bool solvable = optimal_cost(task, s) != kUnreachable;
          if (value == kDeadEnd) {
            EXPECT_FALSE(solvable) << "round " << round << ": false dead end";
            if (repeat == 0) ++dead_ends;
            break;
          }
          EXPECT_EQ(value == 0, is_goal(task, s)) << "round " << round;
          if (is_goal(task, s) && repeat == 0) ++goals;
          for (int32_t op : preferred) EXPECT_TRUE(applicable(task.operators[op], s));
          std::vector<int32_t> moves;
          for (int32_t o = 0; o < task.num_operators(); ++o) {
            if (applicable(task.operators[o], s)) moves.push_back(o);
          }
          if (moves.empty()) break;
          int32_t op = moves[walk_rng() % moves.size()];
          State t = apply_op(task.operators[op], s);
          auto [it, added] = ids.emplace(t, static_cast<StateId>(ids.size()));
          h->notify_transition(s, id, op, t, it->second);
          s = t;
        }
      }
    }
    EXPECT_EQ(values[0], values[1]) << "round " << round << ": not deterministic";
  }
  EXPECT_GT(goals, 5);
  EXPECT_GT(dead_ends, 0);
  EXPECT_GT(evaluations, 1000);
}

}  // namespace
}  // namespace flax::search
