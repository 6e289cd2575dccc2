// Fact landmarks and their orderings for a GroundTask, from the delete relaxation of its initial
// state (private to src/search; used by the landmark-count heuristic and its tests).
//
// Method (Zhu & Givan's propagation, in the and/or-graph form of Keyder, Richter & Helmert
// 2010): label(p) = {p} ∪ ⋂ over reachable achievers a of label(a), label(a) = ⋃ over
// preconditions q of label(q), initial facts labelled {p}; the greatest fixpoint is exactly the
// set of facts every relaxed plan for p achieves. The landmarks are the union of the goal facts'
// labels: every RHW back-chained landmark (shared preconditions of all possible first achievers)
// is among them, so this finds at least what RHW's fact landmarks find, without disjunctive
// landmarks. Memory is one bit per fact pair of labels (num_facts^2 / 8 bytes); tasks with more
// than kMaxLabelledFacts facts keep only the goal facts and their greedy-necessary parents.
//
// Orderings, all sound for plans that start in the initial state:
// - natural l -> f: l is in label(f), so l is true at some point before f first becomes true;
// - greedy-necessary l -> f: l is a precondition of every possible first achiever of f (an
//   achiever a with f not in label(a): one that can be applied before f ever held). Landmarks
//   true in the initial state get no incoming orderings.
// Reasonable orderings are not computed. Landmark ids are dense and in increasing fact order.
#pragma once

#include <cstdint>
#include <vector>

#include "flax/ground_task.hpp"

namespace flax::search {

struct Landmark {
  FactPair fact;
  bool is_goal = false;
  bool initially_true = false;
  std::vector<int32_t> achievers;        // operator ids adding the fact, reachable ones only
  std::vector<int32_t> first_achievers;  // subset of achievers applicable before the fact held
  std::vector<int32_t> greedy_necessary_parents;  // landmark ids
  std::vector<int32_t> natural_parents;           // landmark ids, excluding gn parents
};

struct LandmarkGraph {
  std::vector<Landmark> landmarks;
  bool goal_reachable = true;  // false: some goal fact is unreachable even when relaxed

  int num_landmarks() const { return static_cast<int>(landmarks.size()); }
  // The id of the landmark for `fact`, or -1.
  int32_t find(const FactPair& fact) const;
  int64_t num_orderings() const;
};

inline constexpr int32_t kMaxLabelledFacts = 40000;

LandmarkGraph compute_landmarks(const GroundTask& task);

}  // namespace flax::search
