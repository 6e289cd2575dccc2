#include <gtest/gtest.h>

#include "search/heuristic.hpp"
#include "toy_tasks.hpp"

namespace flax::search {
namespace {

int64_t eval(Heuristic& h, const std::vector<int32_t>& state, std::vector<int32_t>* pref = nullptr) {
  return h.evaluate(state, 0, pref);
}

TEST(Heuristics, KeyDoorValuesComputedByHand) {
  GroundTask task = testing::key_door_task();
  auto hmax = make_hmax(task);
  auto hadd = make_hadd(task);
  auto hff = make_hff(task);
  auto blind = make_blind(task);
  const std::vector<int32_t> init = {0, 0, 0};
  EXPECT_EQ(eval(*hmax, init), 3);
  EXPECT_EQ(eval(*hadd, init), 5);
  std::vector<int32_t> preferred;
  EXPECT_EQ(eval(*hff, init, &preferred), 4);
  std::sort(preferred.begin(), preferred.end());
  EXPECT_EQ(preferred, (std::vector<int32_t>{0, 1}));
  EXPECT_EQ(eval(*blind, init), 1);

  // Key held, robot at B: open then move: every heuristic says 2; only "open" is preferred.
  const std::vector<int32_t> at_b = {1, 1, 0};
  EXPECT_EQ(eval(*hmax, at_b), 2);
  EXPECT_EQ(eval(*hadd, at_b), 2);
  preferred.clear();
  EXPECT_EQ(eval(*hff, at_b, &preferred), 2);
  EXPECT_EQ(preferred, (std::vector<int32_t>{3}));

  // Goal state: all zero.
  const std::vector<int32_t> goal = {2, 1, 1};
  EXPECT_EQ(eval(*hmax, goal), 0);
  EXPECT_EQ(eval(*hadd, goal), 0);
  EXPECT_EQ(eval(*hff, goal), 0);
  EXPECT_EQ(eval(*blind, goal), 0);
}

TEST(Heuristics, RepeatedEvaluationGivesSameValues) {
  // Scratch arrays are reused; interleaving states must not leak between evaluations.
  GroundTask task = testing::key_door_task();
  auto hff = make_hff(task);
  for (int round = 0; round < 3; ++round) {
    std::vector<int32_t> pref;
    EXPECT_EQ(eval(*hff, {0, 0, 0}, &pref), 4);
    EXPECT_EQ(pref.size(), 2u);
    EXPECT_EQ(eval(*hff, {1, 1, 1}), 1);
  }
}

TEST(Heuristics, SharedPreconditionsCountedOnceInAddTwiceInSum) {
  // Goal g1, g2 both need p (cost 3 chain); h^add counts p twice, h^max once, h^FF once.
  GroundTask task;
  task.variables = {testing::variable(4), testing::variable(2), testing::variable(2)};
  testing::add_op(task, {{0, 0}}, {{0, 1}});
  testing::add_op(task, {{0, 1}}, {{0, 2}});
  testing::add_op(task, {{0, 2}}, {{0, 3}});
  testing::add_op(task, {{0, 3}}, {{1, 1}});
  testing::add_op(task, {{0, 3}}, {{2, 1}});
  task.initial_state = {0, 0, 0};
  task.goal = {{1, 1}, {2, 1}};
  const std::vector<int32_t> init = {0, 0, 0};
  EXPECT_EQ(eval(*make_hmax(task), init), 4);
  EXPECT_EQ(eval(*make_hadd(task), init), 8);
  EXPECT_EQ(eval(*make_hff(task), init), 5);
}

TEST(Heuristics, OperatorCostsAndOperatorsWithoutPreconditions) {
  GroundTask task;
  task.variables = {testing::variable(2), testing::variable(2)};
  testing::add_op(task, {}, {{0, 1}}, 5);                 // no preconditions, expensive
  testing::add_op(task, {{1, 0}}, {{0, 1}, {1, 1}}, 2);   // cheaper, two effects
  task.initial_state = {0, 0};
  task.goal = {{0, 1}};
  std::vector<int32_t> pref;
  EXPECT_EQ(eval(*make_hadd(task), {0, 0}), 2);
  EXPECT_EQ(eval(*make_hmax(task), {0, 0}), 2);
  EXPECT_EQ(eval(*make_hff(task), {0, 0}, &pref), 2);
  EXPECT_EQ(pref, (std::vector<int32_t>{1}));
  // With var 1 = 1 only the precondition-free operator remains.
  pref.clear();
  EXPECT_EQ(eval(*make_hff(task), {0, 1}, &pref), 5);
  EXPECT_EQ(pref, (std::vector<int32_t>{0}));
  EXPECT_EQ(eval(*make_blind(task), {0, 1}), 2);
}

TEST(Heuristics, RelaxedUnreachableGoalIsDeadEnd) {
  GroundTask task = testing::relaxed_unsolvable_task();
  std::vector<std::unique_ptr<Heuristic>> all;
  all.push_back(make_hmax(task));
  all.push_back(make_hadd(task));
  all.push_back(make_hff(task));
  for (auto& h : all) {
    EXPECT_EQ(eval(*h, {0}), kDeadEnd) << h->name();
    EXPECT_TRUE(h->dead_ends_are_reliable());
    EXPECT_EQ(eval(*h, {2}), 1) << h->name();
  }
}

TEST(Heuristics, AdmissibleOnLineTask) {
  GroundTask task = testing::line_task(30);
  auto hmax = make_hmax(task);
  auto hff = make_hff(task);
  for (int pos = 0; pos < 30; ++pos) {
    EXPECT_EQ(eval(*hmax, {pos}), 29 - pos);
    EXPECT_EQ(eval(*hff, {pos}), 29 - pos);
  }
}

}  // namespace
}  // namespace flax::search
