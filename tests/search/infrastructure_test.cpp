#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "search/open_list.hpp"
#include "search/packed_state.hpp"
#include "search/state_registry.hpp"
#include "search/delete_relaxation.hpp"
#include "search/search_space.hpp"
#include "search/successor_generator.hpp"
#include "toy_tasks.hpp"

namespace flax::search {
namespace {

using testing::variable;

GroundTask random_task(uint32_t seed, int num_vars, int num_ops) {
  std::mt19937 rng(seed);
  GroundTask task;
  for (int v = 0; v < num_vars; ++v) task.variables.push_back(variable(1 + rng() % 9));
  for (int o = 0; o < num_ops; ++o) {
    std::vector<FactPair> pre, eff;
    for (int v = 0; v < num_vars; ++v) {
      const int d = task.variables[v].domain_size();
      if (rng() % 3 == 0) pre.push_back({v, static_cast<int32_t>(rng() % d)});
      if (rng() % 4 == 0) eff.push_back({v, static_cast<int32_t>(rng() % d)});
    }
    testing::add_op(task, pre, eff);
  }
  task.initial_state.assign(num_vars, 0);
  return task;
}

TEST(StatePacker, RoundTripsAndNeverSpansWords) {
  GroundTask task;
  for (int i = 0; i < 13; ++i) task.variables.push_back(variable((1 << 17) + 1));  // 18 bits
  for (int i = 0; i < 10; ++i) task.variables.push_back(variable(2));
  task.variables.push_back(variable(1));
  StatePacker packer(task);
  // 13 * 18 bits need 5 words (3 per word); the 11 one-bit variables fit in the gaps.
  EXPECT_EQ(packer.num_words(), 5);
  EXPECT_EQ(packer.bytes_per_state(), 40);
  std::mt19937 rng(7);
  std::vector<int32_t> values(task.num_variables()), back(task.num_variables());
  std::vector<PackedWord> packed(packer.num_words());
  for (int round = 0; round < 100; ++round) {
    for (int v = 0; v < task.num_variables(); ++v) {
      values[v] = static_cast<int32_t>(rng() % task.variables[v].domain_size());
    }
    packer.pack(values, packed.data());
    packer.unpack(packed.data(), back);
    ASSERT_EQ(values, back);
  }
}

TEST(StatePacker, SmallTaskFitsOneWord) {
  GroundTask task = testing::key_door_task();
  StatePacker packer(task);
  EXPECT_EQ(packer.num_words(), 1);
}

TEST(StateRegistry, DeduplicatesAndKeepsDenseIds) {
  GroundTask task;
  for (int i = 0; i < 5; ++i) task.variables.push_back(variable(1000));
  StatePacker packer(task);
  StateRegistry registry(packer);
  std::vector<PackedWord> packed(packer.num_words());
  std::vector<int32_t> values(5);
  // Many more states than the initial table, to exercise growth.
  for (int i = 0; i < 5000; ++i) {
    for (int v = 0; v < 5; ++v) values[v] = v == 1 ? i / 1000 : (i * (v + 3) + v) % 1000;
    packer.pack(values, packed.data());
    auto [id, fresh] = registry.insert(packed.data());
    ASSERT_TRUE(fresh);
    ASSERT_EQ(id, i);
  }
  for (int i = 0; i < 5000; ++i) {
    for (int v = 0; v < 5; ++v) values[v] = v == 1 ? i / 1000 : (i * (v + 3) + v) % 1000;
    packer.pack(values, packed.data());
    auto [id, fresh] = registry.insert(packed.data());
    ASSERT_FALSE(fresh);
    ASSERT_EQ(id, i);
    std::vector<int32_t> back(5);
    registry.unpack(id, back);
    ASSERT_EQ(back, values);
  }
  EXPECT_EQ(registry.size(), 5000);
  // A state re-inserted from the registry's own buffer is found, not duplicated.
  auto [id, fresh] = registry.insert(registry.packed(42));
  EXPECT_EQ(id, 42);
  EXPECT_FALSE(fresh);
}

// The set-up of successor generation and of the relaxed task polls the deadline (issue 19).
TEST(SuccessorGenerator, SetUpStopsAtAnExpiredDeadline) {
  const GroundTask task = random_task(7, 12, 5000);
  const Deadline expired = Deadline::in_seconds(0);
  EXPECT_THROW(SuccessorGenerator(task, expired), SetupTimeUp);
  EXPECT_THROW(RelaxedTask::build(task, false, CostType::kOne, RelaxedTask::Achievers::kIndexed,
                                  expired),
               SetupTimeUp);
  EXPECT_THROW(StateSpace(task, expired), SetupTimeUp);
  // Without one (the default) they build as before.
  EXPECT_GT(SuccessorGenerator(task).num_nodes(), 0);
  EXPECT_EQ(RelaxedTask::build(task, false, CostType::kOne).num_ops, 5000);
}

TEST(SuccessorGenerator, MatchesBruteForceOnRandomTasks) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    GroundTask task = random_task(seed, 8, 200);
    SuccessorGenerator generator(task);
    std::mt19937 rng(seed * 31);
    for (int round = 0; round < 50; ++round) {
      std::vector<int32_t> state(task.num_variables());
      for (int v = 0; v < task.num_variables(); ++v) {
        state[v] = static_cast<int32_t>(rng() % task.variables[v].domain_size());
      }
      std::vector<int32_t> expected;
      for (int op = 0; op < task.num_operators(); ++op) {
        bool ok = true;
        for (const FactPair& pre : task.operators[op].preconditions) {
          ok = ok && state[pre.var] == pre.value;
        }
        if (ok) expected.push_back(op);
      }
      std::vector<int32_t> got;
      generator.applicable_operators(state, got);
      ASSERT_EQ(got, expected) << "seed " << seed;
    }
  }
}

TEST(KeyedOpenList, OrdersByKeysThenInsertion) {
  KeyedOpenList<int> open;
  open.push(2, 0, 10);
  open.push(1, 5, 11);
  open.push(1, 3, 12);
  open.push(1, 3, 13);
  open.push(0, 9, 14);
  std::vector<int> order;
  while (!open.empty()) order.push_back(open.pop());
  EXPECT_EQ(order, (std::vector<int>{14, 12, 13, 11, 10}));
}

TEST(BucketOpenList, FifoWithinKeyAndAcceptsLowerKeysLater) {
  BucketOpenList<int> open;
  open.push(3, 1);
  open.push(3, 2);
  open.push(5, 3);
  EXPECT_EQ(open.pop(), 1);
  open.push(1, 4);
  open.push(3, 5);
  std::vector<int> order;
  while (!open.empty()) order.push_back(open.pop());
  EXPECT_EQ(order, (std::vector<int>{4, 2, 5, 3}));
}

TEST(AlternationOpenList, AlternatesAndBoostsPreferred) {
  AlternationOpenList<int> open;
  const int regular = open.add_list(false);
  const int preferred = open.add_list(true);
  for (int i = 0; i < 6; ++i) open.push(regular, 0, 100 + i);
  for (int i = 0; i < 6; ++i) open.push(preferred, 0, 200 + i);
  // Equal priorities: the lower index goes first, then they alternate.
  EXPECT_EQ(open.pop(), 100);
  EXPECT_EQ(open.pop(), 200);
  EXPECT_EQ(open.pop(), 101);
  EXPECT_EQ(open.pop(), 201);
  open.boost(3);
  // The preferred list now has three turns in hand.
  EXPECT_EQ(open.pop(), 202);
  EXPECT_EQ(open.pop(), 203);
  EXPECT_EQ(open.pop(), 204);
  EXPECT_EQ(open.pop(), 102);
  // An empty list is skipped whatever its priority.
  EXPECT_EQ(open.pop(), 205);
  EXPECT_EQ(open.pop(), 103);
  EXPECT_EQ(open.pop(), 104);
  EXPECT_EQ(open.pop(), 105);
  EXPECT_TRUE(open.empty());
}

}  // namespace
}  // namespace flax::search
