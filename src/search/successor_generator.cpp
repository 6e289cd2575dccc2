#include "search/successor_generator.hpp"

#include <algorithm>
#include <limits>

namespace flax::search {

SuccessorGenerator::SuccessorGenerator(const GroundTask& task) : task_(task) {
  // Operators sorted by their precondition lists (each sorted by variable): every node of the
  // tree is then a contiguous range of this order, built without copying operator lists.
  order_.resize(task.operators.size());
  for (int32_t op = 0; op < task.num_operators(); ++op) order_[op] = op;
  std::stable_sort(order_.begin(), order_.end(), [&](int32_t a, int32_t b) {
    const auto& x = task.operators[a].preconditions;
    const auto& y = task.operators[b].preconditions;
    return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end());
  });
  build(0, static_cast<int32_t>(order_.size()), 0);
  order_.clear();
  order_.shrink_to_fit();
}

// The operators in order_[begin, end) share their first `depth` preconditions, all tested on the
// path here. Those with no more preconditions are decided at this node; the rest come sorted by
// their next precondition, so the smallest next variable is the switch: its operators form one
// run, grouped by value (a child per value), and the others, still at `depth`, the don't-care
// child.
int32_t SuccessorGenerator::build(int32_t begin, int32_t end, int32_t depth) {
  if (begin == end) return -1;
  const int32_t id = static_cast<int32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.ops_begin = static_cast<int32_t>(ops_.size());
  auto pre = [&](int32_t i) -> const std::vector<FactPair>& {
    return task_.operators[order_[i]].preconditions;
  };
  int32_t i = begin;
  for (; i < end && static_cast<int32_t>(pre(i).size()) == depth; ++i) ops_.push_back(order_[i]);
  node.ops_end = static_cast<int32_t>(ops_.size());
  if (i < end) {
    const int32_t var = pre(i)[depth].var;
    int32_t run_end = i;
    while (run_end < end && pre(run_end)[depth].var == var) ++run_end;
    node.var = var;
    // Children by value, in increasing value order (the operators are sorted by it).
    std::vector<std::pair<int32_t, int32_t>> kids;
    for (int32_t first = i; first < run_end;) {
      const int32_t value = pre(first)[depth].value;
      int32_t last = first;
      while (last < run_end && pre(last)[depth].value == value) ++last;
      kids.emplace_back(value, build(first, last, depth + 1));
      first = last;
    }
    // A table indexed by value where it is dense enough, else the present values, searched:
    // positions and boxes have a value per cell, and a table per node would cost gigabytes on
    // large grids.
    const int domain = task_.variables[var].domain_size();
    node.children = static_cast<int32_t>(children_.size());
    node.dense = kids.size() * 4 >= static_cast<size_t>(domain);
    if (node.dense) {
      node.num_children = domain;
      children_.resize(children_.size() + domain, -1);
      child_values_.resize(children_.size(), -1);
      for (const auto& [value, child] : kids) children_[node.children + value] = child;
    } else {
      node.num_children = static_cast<int32_t>(kids.size());
      for (const auto& [value, child] : kids) {
        child_values_.push_back(value);
        children_.push_back(child);
      }
    }
    node.dont_care = build(run_end, end, depth);
  }
  nodes_[id] = node;
  return id;
}

void SuccessorGenerator::applicable_operators(std::span<const int32_t> state,
                                              std::vector<int32_t>& out) const {
  if (nodes_.empty()) return;
  const size_t first = out.size();
  // An explicit stack: the tree can be as deep as the number of precondition variables.
  int32_t stack[256];
  std::vector<int32_t> overflow;
  int top = 0;
  stack[top++] = 0;
  while (top > 0 || !overflow.empty()) {
    int32_t id;
    if (!overflow.empty()) {
      id = overflow.back();
      overflow.pop_back();
    } else {
      id = stack[--top];
    }
    const Node& node = nodes_[id];
    out.insert(out.end(), ops_.begin() + node.ops_begin, ops_.begin() + node.ops_end);
    if (node.var < 0) continue;
    int32_t child = -1;
    const int32_t value = state[node.var];
    if (node.dense) {
      child = children_[node.children + value];
    } else {
      const auto first = child_values_.begin() + node.children;
      const auto last = first + node.num_children;
      const auto it = std::lower_bound(first, last, value);
      if (it != last && *it == value) child = children_[it - child_values_.begin()];
    }
    for (int32_t next : {child, node.dont_care}) {
      if (next < 0) continue;
      if (top < 256) {
        stack[top++] = next;
      } else {
        overflow.push_back(next);
      }
    }
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace flax::search
