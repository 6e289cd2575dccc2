// The cost view (CostType) and the one packing rule, pinned against what they replaced: a copy
// of the task with unit costs, and the grounder's own state size.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "flax/search.hpp"
#include "search/heuristic.hpp"
#include "search/packed_state.hpp"
#include "toy_tasks.hpp"

namespace flax::search {
namespace {

GroundTask unit_copy(const GroundTask& task) {
  GroundTask unit = task;
  for (GroundOperator& op : unit.operators) op.cost = 1;
  unit.unit_cost = true;
  return unit;
}

// Random reachable states of `task` (random walks from the initial state).
std::vector<std::vector<int32_t>> sample_states(const GroundTask& task, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::vector<int32_t>> states;
  for (int walk = 0; walk < 20; ++walk) {
    std::vector<int32_t> state = task.initial_state;
    for (int step = 0; step < 30; ++step) {
      states.push_back(state);
      std::vector<int32_t> applicable;
      for (int32_t op = 0; op < task.num_operators(); ++op) {
        bool ok = true;
        for (const FactPair& p : task.operators[op].preconditions) {
          ok = ok && state[p.var] == p.value;
        }
        if (ok) applicable.push_back(op);
      }
      if (applicable.empty()) break;
      const GroundOperator& op = task.operators[applicable[rng() % applicable.size()]];
      for (const FactPair& e : op.effects) state[e.var] = e.value;
    }
  }
  return states;
}

TEST(CostView, UnitCostsSeeWhatAUnitCopySaw) {
  const GroundTask task = testing::switches_task(5, 4, 4, 11);
  ASSERT_FALSE(task.unit_cost);
  const GroundTask unit = unit_copy(task);
  struct Pair {
    std::unique_ptr<Heuristic> view, copy;
  };
  std::vector<Pair> pairs;
  pairs.push_back({make_hff(task, CostType::kOne), make_hff(unit)});
  pairs.push_back({make_hadd(task, CostType::kOne), make_hadd(unit)});
  pairs.push_back({make_hmax(task, CostType::kOne), make_hmax(unit)});
  pairs.push_back({make_lmcut(task, CostType::kOne), make_lmcut(unit)});
  pairs.push_back({make_blind(task, CostType::kOne), make_blind(unit)});
  int differs_from_normal = 0;
  auto normal_ff = make_hff(task);
  StateId id = 0;
  for (const std::vector<int32_t>& state : sample_states(task, 3)) {
    for (Pair& p : pairs) {
      std::vector<int32_t> preferred_view, preferred_copy;
      ASSERT_EQ(p.view->evaluate(state, id, &preferred_view),
                p.copy->evaluate(state, id, &preferred_copy))
          << p.view->name();
      ASSERT_EQ(preferred_view, preferred_copy) << p.view->name();
    }
    differs_from_normal += normal_ff->evaluate(state, id, nullptr) !=
                           pairs[0].view->evaluate(state, id, nullptr);
    ++id;
  }
  EXPECT_GT(differs_from_normal, 0);  // the task's own costs do matter here
}

TEST(CostView, GreedyEnginesChargeTheTasksOwnCosts) {
  const GroundTask task = testing::switches_task(5, 4, 4, 11);
  for (const char* engine : {"lama-first", "gbfs-ff"}) {
    SearchOptions options;
    options.engine = engine;
    const SearchResult result = run_search(task, options);
    ASSERT_EQ(result.status, SearchStatus::kSolved) << engine;
    int64_t cost = 0;
    ASSERT_TRUE(testing::plan_is_valid(task, result.plan, &cost));
    EXPECT_EQ(result.plan_cost, cost) << engine;
  }
}

const char* kDomain = R"(
(define (domain rooms)
  (:requirements :strips :typing)
  (:types room ball)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (carry ?b - ball) (free))
  (:action move :parameters (?from ?to - room)
    :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?b - ball ?r - room)
    :precondition (and (at ?b ?r) (at-robby ?r) (free))
    :effect (and (carry ?b) (not (at ?b ?r)) (not (free))))
  (:action drop :parameters (?b - ball ?r - room)
    :precondition (and (carry ?b) (at-robby ?r))
    :effect (and (at ?b ?r) (free) (not (carry ?b)))))
)";

const char* kProblem = R"(
(define (problem rooms-3)
  (:domain rooms)
  (:objects a b c d e - room b1 b2 b3 - ball)
  (:init (at-robby a) (free) (at b1 a) (at b2 b) (at b3 c))
  (:goal (and (at b1 e) (at b2 e) (at b3 d))))
)";

TEST(StatePacking, GrounderAndSearchReportOneFigure) {
  const LiftedTask lifted = parse_problem(kProblem, "rooms.pddl", parse_domain(kDomain, "d.pddl"));
  const GroundingResult grounded = ground(lifted);
  ASSERT_EQ(grounded.status, GroundingStatus::kOk);
  const StatePacker packer(grounded.task);
  EXPECT_EQ(grounded.stats.state_bytes, packer.bytes_per_state());
  SearchOptions options;
  const SearchResult result = run_search(grounded.task, options);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  EXPECT_EQ(result.stats.state_bytes, grounded.stats.state_bytes);
  // A task with no variables still stores one word per state (base::pack_variables).
  GroundTask empty;
  EXPECT_EQ(StatePacker(empty).bytes_per_state(), 8);
}

}  // namespace
}  // namespace flax::search
