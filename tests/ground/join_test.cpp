// The relaxed exploration's joins (planned as they run, from the index lists' sizes) against an
// independent brute force: every parameter tuple of every schema, iterated to a fixpoint, and the
// h^add costs (unit costs) by Bellman-Ford. The domain has the shapes a join order can get wrong:
// two literals of one predicate sharing a variable (MazeNamo's oAt/oAt/upon), a literal that only
// becomes matchable late (`on`), a repeated literal, a repeated parameter, a constant,
// equality and inequality, negative static literals, parameters in no positive literal, and a
// schema without preconditions. Nothing is deleted and every action adds an atom of its own, so
// the ground operators are exactly the relaxed-reachable instances less those whose adds are all
// initially true (no-ops): the brute force predicts them name for name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "ground/ground_checks.hpp"

namespace flax {
namespace {

const char* kJoinDomain = R"(
(define (domain joins)
  (:requirements :strips :typing :equality :negative-preconditions)
  (:types box cell)
  (:constants home - cell)
  (:predicates (at ?b - box ?c - cell) (on ?x ?y - box) (adj ?c ?d - cell) (heavy ?b - box)
               (blocked ?c - cell) (loop ?c ?d - cell) (stacked ?x ?y - box ?c - cell)
               (seen ?x - box) (twice ?x - box ?c - cell) (visited ?c - cell)
               (tagged ?x - box ?c - cell) (paired ?x ?y - box) (apart ?x ?y - box))
  (:action move
    :parameters (?b - box ?c ?d - cell)
    :precondition (and (at ?b ?c) (adj ?c ?d) (not (blocked ?d)) (not (heavy ?b)))
    :effect (at ?b ?d))
  (:action stack
    :parameters (?x ?y - box ?c - cell)
    :precondition (and (at ?x ?c) (at ?y ?c) (not (= ?x ?y)) (heavy ?y))
    :effect (on ?x ?y))
  (:action lift
    :parameters (?x ?y - box ?c ?d - cell)
    :precondition (and (at ?x ?c) (at ?y ?c) (on ?x ?y) (adj ?d ?c))
    :effect (stacked ?x ?y ?d))
  (:action self
    :parameters (?x - box ?c - cell)
    :precondition (and (at ?x ?c) (loop ?c ?c) (at ?x ?c))
    :effect (twice ?x ?c))
  (:action greet
    :parameters (?x - box)
    :precondition (at ?x home)
    :effect (seen ?x))
  (:action pair
    :parameters (?x ?y - box ?c - cell)
    :precondition (and (at ?y ?c) (= ?x ?y) (at ?x ?c))
    :effect (paired ?x ?y))
  (:action part
    :parameters (?x ?y - box)
    :precondition (and (seen ?x) (not (= ?x ?y)) (not (heavy ?y)))
    :effect (apart ?x ?y))
  (:action tag
    :parameters (?x - box ?c - cell)
    :precondition (and (seen ?x) (not (blocked ?c)))
    :effect (tagged ?x ?c))
  (:action visit
    :parameters (?c - cell)
    :precondition (and)
    :effect (visited ?c)))
)";

const char* kJoinProblem = R"(
(define (problem joins-1) (:domain joins)
  (:objects b1 b2 b3 b4 - box c1 c2 c3 c4 c5 - cell)
  (:init (at b1 c1) (at b2 c2) (at b3 c2) (at b4 c5) (heavy b3)
         (adj c1 c2) (adj c2 c1) (adj c2 c3) (adj c3 home) (adj home c1) (adj c2 c4)
         (blocked c4) (loop c1 c1) (loop c2 c3) (loop home home))
  (:goal (and (stacked b1 b3 c1) (seen b2))))
)";

struct Instance {
  ActionId action;
  std::vector<ObjectId> args;
};

// Every instance whose preconditions hold in the relaxation (positive literals among the reached
// atoms, negative ones on static predicates checked against the initial state, (in)equalities),
// with the h^add cost of each reached atom.
struct BruteForce {
  std::vector<Instance> instances;
  std::map<GroundAtom, int64_t> cost;
};

BruteForce brute_force(const LiftedTask& task) {
  const Domain& domain = *task.domain;
  std::vector<uint8_t> fluent(domain.predicates.size(), 0);
  for (const ActionSchema& a : domain.actions) {
    for (const Literal& l : a.add_effects) fluent[l.predicate] = 1;
  }
  auto instantiate = [](const Literal& l, const std::vector<ObjectId>& args) {
    GroundAtom atom{l.predicate, {}};
    for (const Term& t : l.args) {
      atom.args.push_back(t.is_parameter() ? args[t.parameter_index()] : t.object_id());
    }
    return atom;
  };
  const std::set<GroundAtom> init(task.init.begin(), task.init.end());
  BruteForce out;
  for (const GroundAtom& a : task.init) out.cost[a] = 0;
  constexpr int64_t kNone = std::numeric_limits<int64_t>::max();
  bool changed = true;
  std::set<std::pair<ActionId, std::vector<ObjectId>>> found;
  while (changed) {
    changed = false;
    for (ActionId id = 0; id < static_cast<ActionId>(domain.actions.size()); ++id) {
      const ActionSchema& schema = domain.actions[id];
      std::vector<ObjectId> args(schema.parameters.size(), 0);
      std::function<void(size_t)> each = [&](size_t p) {
        if (p < args.size()) {
          for (ObjectId o = 0; o < task.num_objects(); ++o) {
            if (!domain.matches(task.object_types[o], schema.parameters[p].type)) continue;
            args[p] = o;
            each(p + 1);
          }
          return;
        }
        int64_t cost = 1;
        for (const Literal& l : schema.precondition) {
          if (l.predicate == kEqualityPredicate) {
            const GroundAtom a = instantiate(l, args);
            if ((a.args[0] == a.args[1]) == l.negated) return;
            continue;
          }
          const GroundAtom a = instantiate(l, args);
          if (l.negated) {
            if (!fluent[l.predicate] && init.count(a)) return;
            continue;
          }
          auto it = out.cost.find(a);
          if (it == out.cost.end()) return;
          if (fluent[l.predicate]) cost += it->second;
        }
        if (found.insert({id, args}).second) {
          out.instances.push_back({id, args});
          changed = true;
        }
        for (const Literal& l : schema.add_effects) {
          const GroundAtom a = instantiate(l, args);
          auto [it, inserted] = out.cost.emplace(a, kNone);
          if (cost < it->second) {
            it->second = cost;
            changed = true;
          }
        }
      };
      each(0);
    }
  }
  return out;
}

std::string name_of(const LiftedTask& task, const Instance& instance) {
  GroundOperator op;
  op.action = instance.action;
  op.args = instance.args;
  return operator_name(op, task);
}

// The operators a grounding keeps of `instances`: those adding an atom not true initially.
std::set<std::string> expected_operators(const LiftedTask& task,
                                         const std::vector<Instance>& instances) {
  const std::set<GroundAtom> init(task.init.begin(), task.init.end());
  std::set<std::string> names;
  for (const Instance& instance : instances) {
    const ActionSchema& schema = task.domain->actions[instance.action];
    bool changes = false;
    for (const Literal& l : schema.add_effects) {
      GroundAtom a{l.predicate, {}};
      for (const Term& t : l.args) {
        a.args.push_back(t.is_parameter() ? instance.args[t.parameter_index()] : t.object_id());
      }
      changes = changes || !init.count(a);
    }
    if (changes) names.insert(name_of(task, instance));
  }
  return names;
}

std::set<std::string> operator_names(const GroundingResult& r, const LiftedTask& task) {
  std::set<std::string> names;
  for (const GroundOperator& op : r.task.operators) names.insert(operator_name(op, task));
  return names;
}

TEST(Joins, ExplorationEqualsBruteForce) {
  const LiftedTask task = testing::task_from_text(kJoinDomain, kJoinProblem);
  const BruteForce reference = brute_force(task);
  const std::set<std::string> expected = expected_operators(task, reference.instances);
  // The cases the domain is there for do occur.
  for (const char* name : {"(lift b1 b3 c2 c1)", "(pair b2 b2 c2)", "(self b1 c1)",
                           "(part b2 b1)", "(tag b2 c5)", "(visit c4)", "(greet b1)"}) {
    EXPECT_TRUE(expected.count(name)) << name;
  }
  EXPECT_FALSE(expected.count("(self b1 c2)"));   // (loop c2 c2) does not hold
  EXPECT_FALSE(expected.count("(move b1 c2 c4)"));  // c4 is blocked
  EXPECT_FALSE(expected.count("(pair b1 b2 c2)"));  // = fails
  EXPECT_FALSE(expected.count("(stack b3 b3 c2)"));  // not = fails

  const GroundingResult full = ground(task);
  ASSERT_EQ(full.status, GroundingStatus::kOk) << full.reason;
  EXPECT_EQ(operator_names(full, task), expected);

  // The same, with every schema's preconditions reversed: the order of the literals changes
  // the work the joins do, never what they find.
  auto reversed = std::make_shared<Domain>(*task.domain);
  for (ActionSchema& schema : reversed->actions) {
    std::reverse(schema.precondition.begin(), schema.precondition.end());
  }
  LiftedTask reordered = task;
  reordered.domain = reversed;
  const GroundingResult again = ground(reordered);
  ASSERT_EQ(again.status, GroundingStatus::kOk);
  EXPECT_EQ(testing::render(again.task, reordered), testing::render(full.task, task));
}

// Partial grounding keeps exactly the instances whose fluent preconditions all cost at most
// ceil(factor * max(D, 1)), D the goal's exact h^add (the sum of its atoms' costs).
TEST(Joins, CostBoundedExplorationKeepsExactlyTheCheapInstances) {
  const LiftedTask task = testing::task_from_text(kJoinDomain, kJoinProblem);
  const BruteForce reference = brute_force(task);
  int64_t goal_cost = 0;
  for (const GoalLiteral& g : task.goal) goal_cost += reference.cost.at(g.atom);
  ASSERT_GT(goal_cost, 2);
  std::vector<uint8_t> fluent(task.domain->predicates.size(), 0);
  for (const ActionSchema& a : task.domain->actions) {
    for (const Literal& l : a.add_effects) fluent[l.predicate] = 1;
  }
  for (double factor : {1.0, 1.5, 2.0}) {
    SCOPED_TRACE(factor);
    const int64_t bound = static_cast<int64_t>(std::ceil(factor * goal_cost));
    std::vector<Instance> cheap;
    for (const Instance& instance : reference.instances) {
      bool within = true;
      for (const Literal& l : task.domain->actions[instance.action].precondition) {
        if (l.negated || l.predicate == kEqualityPredicate || !fluent[l.predicate]) continue;
        GroundAtom a{l.predicate, {}};
        for (const Term& t : l.args) {
          a.args.push_back(t.is_parameter() ? instance.args[t.parameter_index()] : t.object_id());
        }
        within = within && reference.cost.at(a) <= bound;
      }
      if (within) cheap.push_back(instance);
    }
    const GroundingResult cut = ground_partial(task, {factor, 0});
    ASSERT_EQ(cut.status, GroundingStatus::kOk) << cut.reason;
    EXPECT_EQ(cut.stats.goal_cost, goal_cost);
    const bool everything = cheap.size() == reference.instances.size();
    EXPECT_EQ(cut.stats.partial, !everything);
    if (!everything) {
      EXPECT_EQ(cut.stats.cost_bound, bound);
    }
    EXPECT_EQ(operator_names(cut, task), expected_operators(task, cheap));
  }
}

}  // namespace
}  // namespace flax
