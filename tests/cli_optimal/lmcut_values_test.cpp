// LM-cut's value of the initial state and A*'s expansions, pinned on tasks of tests/data where
// A* with LM-cut should do exactly the work Fast Downward's astar(lmcut()) does.
//
// Fast Downward counts the goal state it takes from the open list as expanded; Flax stops before
// expanding it. So where both search the same states in the same order, Fast Downward's figure
// (ipc/optimal_costs.tsv) is Flax's plus one; the test checks that relation from the table and
// pins the initial value. The initial values are Flax's: each is at most the optimal cost (it
// equals it on woodworking p02, so there it is also Fast Downward's). Woodworking p03 is the task
// where LM-cut's operator order mattered (docs/search.md): 260 and 1,858 expansions in the task's
// order, 265 and 18 (Fast Downward: 19) in the reverse order LM-cut now uses. A change in LM-cut's cut
// selection, its tie-breaking, how action costs are read, or A*'s tie-breaking moves one of
// these numbers; it should move only on purpose.
#include <gtest/gtest.h>

#include <cctype>
#include <ostream>

#include <string>
#include <vector>

#include "flax/pddl.hpp"
#include "flax/search.hpp"
#include "flax/solve.hpp"
#include "test_data.hpp"

namespace flax {
namespace {

struct Pinned {
  std::string problem;  // as in ipc/optimal_costs.tsv
  int64_t initial_h;
};

void PrintTo(const Pinned& p, std::ostream* os) { *os << p.problem; }

class LmCutValues : public ::testing::TestWithParam<Pinned> {};

TEST_P(LmCutValues, InitialValueAndExpansionsMatchFastDownward) {
  const Pinned& pinned = GetParam();
  const std::vector<testing::IpcTask> table = testing::data_ipc_tasks();
  const testing::IpcTask* entry = nullptr;
  for (const testing::IpcTask& task : table) {
    if (task.problem_file == pinned.problem) entry = &task;
  }
  ASSERT_NE(entry, nullptr) << pinned.problem << " is not in tests/data/ipc/optimal_costs.tsv";
  const LiftedTask task = load_task(entry->domain_path(), entry->problem_path());
  SearchOptions options;
  options.engine = "astar-lmcut";
  options.node_limit = 100000;  // far above the few expansions expected: a failure, not a hang
  const SolveResult result = solve(task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved) << pinned.problem;
  ASSERT_TRUE(result.plan_on_full.has_value()) << result.invalid_reason;
  EXPECT_EQ(result.cost, entry->optimal_cost);
  EXPECT_LE(result.search.initial_h, entry->optimal_cost);
  EXPECT_EQ(result.search.initial_h, pinned.initial_h);
  EXPECT_EQ(result.search.expansions + 1, entry->fd_expansions)
      << "Fast Downward expands " << entry->fd_expansions << " states, counting the goal";
}

// Action costs (woodworking, transport), unit costs with ties (blocks, storage, satellite, tpp,
// visitall).
INSTANTIATE_TEST_SUITE_P(
    Data, LmCutValues,
    ::testing::Values(Pinned{"blocks/probBLOCKS-4-0.pddl", 6},
                      Pinned{"woodworking-opt08-strips/p01.pddl", 160},
                      Pinned{"woodworking-opt08-strips/p02.pddl", 185},
                      Pinned{"woodworking-opt08-strips/p03.pddl", 265},
                      Pinned{"storage/p04.pddl", 6}, Pinned{"satellite/p01-pfile1.pddl", 8},
                      Pinned{"transport-opt08-strips/p01.pddl", 53}, Pinned{"tpp/p02.pddl", 7},
                      Pinned{"visitall-opt11-strips/problem02-full.pddl", 2}),
    [](const ::testing::TestParamInfo<Pinned>& info) {
      std::string name = info.param.problem;
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

}  // namespace
}  // namespace flax
