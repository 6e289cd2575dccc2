#include "search/successor_generator.hpp"

#include <algorithm>
#include <limits>

namespace flax::search {

SuccessorGenerator::SuccessorGenerator(const GroundTask& task) : task_(task) {
  std::vector<Pending> all;
  all.reserve(task.operators.size());
  for (int op = 0; op < task.num_operators(); ++op) all.push_back({op, 0});
  build(all);
}

int32_t SuccessorGenerator::build(std::vector<Pending>& items) {
  if (items.empty()) return -1;
  const int32_t id = static_cast<int32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.ops_begin = static_cast<int32_t>(ops_.size());

  int32_t switch_var = std::numeric_limits<int32_t>::max();
  for (const Pending& p : items) {
    const auto& pre = task_.operators[p.op].preconditions;
    if (p.cursor == static_cast<int32_t>(pre.size())) {
      ops_.push_back(p.op);
    } else {
      switch_var = std::min(switch_var, pre[p.cursor].var);
    }
  }
  node.ops_end = static_cast<int32_t>(ops_.size());
  if (switch_var != std::numeric_limits<int32_t>::max()) {
    node.var = switch_var;
    const int domain = task_.variables[switch_var].domain_size();
    std::vector<std::vector<Pending>> by_value(domain);
    std::vector<Pending> rest;
    for (const Pending& p : items) {
      const auto& pre = task_.operators[p.op].preconditions;
      if (p.cursor == static_cast<int32_t>(pre.size())) continue;
      const FactPair& next = pre[p.cursor];
      if (next.var == switch_var) {
        by_value[next.value].push_back({p.op, p.cursor + 1});
      } else {
        rest.push_back(p);
      }
    }
    items.clear();
    items.shrink_to_fit();
    std::vector<int32_t> child_ids(domain, -1);
    for (int value = 0; value < domain; ++value) child_ids[value] = build(by_value[value]);
    node.children = static_cast<int32_t>(children_.size());
    children_.insert(children_.end(), child_ids.begin(), child_ids.end());
    node.dont_care = build(rest);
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
    const int32_t child = children_[node.children + state[node.var]];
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
