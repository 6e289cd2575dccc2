// SuccessorGenerator: the operators applicable in a state, without scanning every operator.
//
// A decision tree over precondition variables (as in Fast Downward): each node holds the
// operators whose preconditions are all tested on the path to it, then switches on one variable
// (a child per value) and has a "don't care" child for operators that do not mention that
// variable. Lookup visits only the branches consistent with the state.
//
// Contract: the constructor polls `deadline` (every few thousand steps of its loops and of the
// sort's comparisons that read precondition lists) and throws SetupTimeUp
// (search/setup_poller.hpp) once it has passed.
// applicable_operators() appends the applicable operator ids in increasing id order,
// so successor order (and hence every tie-break downstream) is independent of the tree's shape.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/ground_task.hpp"
#include "search/setup_poller.hpp"

namespace flax::search {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const GroundTask& task, const Deadline& deadline = Deadline());

  void applicable_operators(std::span<const int32_t> state, std::vector<int32_t>& out) const;

  int num_nodes() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    int32_t ops_begin = 0;  // into ops_: operators decided at this node
    int32_t ops_end = 0;
    int32_t var = -1;          // switch variable, -1 if none
    int32_t children = 0;      // into children_ (and child_values_ when sparse)
    int32_t num_children = 0;  // dense: domain_size(var) node ids (-1: none); sparse: the
                               // children that exist, with their values in child_values_
    bool dense = true;
    int32_t dont_care = -1;  // child for operators not mentioning var
  };
  int32_t build(int32_t begin, int32_t end, int32_t depth, SetupPoller& poll);

  const GroundTask& task_;
  std::vector<Node> nodes_;
  std::vector<int32_t> ops_;
  std::vector<int32_t> children_;
  std::vector<int32_t> child_values_;  // parallel to children_; used by sparse nodes only
  // While building: the operators by precondition list, and those lists copied in that order
  // into one array (list i is sorted_pre_[sorted_begin_[i], sorted_begin_[i + 1])), so that the
  // recursion reads contiguous memory instead of one heap block per operator.
  std::vector<int32_t> order_;
  std::vector<int32_t> sorted_begin_;
  std::vector<FactPair> sorted_pre_;
};

}  // namespace flax::search
