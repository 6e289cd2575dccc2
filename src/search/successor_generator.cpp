#include "search/successor_generator.hpp"

#include <algorithm>
#include <compare>
#include <limits>

namespace flax::search {

SuccessorGenerator::SuccessorGenerator(const GroundTask& task, const Deadline& deadline)
    : task_(task) {
  SetupPoller poll(deadline);
  poll.check();
  // Operators sorted by their precondition lists (each sorted by variable), ties by id (the
  // order of a stable sort): every node of the tree is then a contiguous range of this order.
  // The sort compares 64-bit keys holding the first two preconditions ((var + 1) << 16 | value
  // each, 0 where the list is shorter, so a shorter list sorts first) and reads the lists only
  // where two keys are equal: on 321k operators (15x15) comparing the lists themselves was the
  // largest part of the search's set-up.
  const int32_t n = task.num_operators();
  bool packable = true;
  for (const GroundVariable& v : task.variables) packable = packable && v.domain_size() <= 0xFFFF;
  packable = packable && task.variables.size() < 0xFFFF;
  struct Key {
    uint64_t prefix;
    int32_t op;
  };
  std::vector<Key> keys(n);
  for (int32_t op = 0; op < n; ++op) {
    poll();
    const auto& pre = task.operators[op].preconditions;
    uint64_t prefix = 0;
    for (size_t k = 0; k < 2; ++k) {
      prefix <<= 32;
      if (packable && k < pre.size()) {
        prefix |=
            (static_cast<uint64_t>(pre[k].var) + 1) << 16 | static_cast<uint64_t>(pre[k].value);
      }
    }
    keys[op] = {prefix, op};
  }
  // In two passes, the same order as one sort by (prefix, lists, id): first by (prefix, id), a
  // comparison of two integers; then each run of equal prefixes by (lists, id). The deadline is
  // polled between runs (a run is the operators sharing their first two preconditions: at most a
  // few thousand), so no comparison pays for a poll (one per comparison made the sort 29 %
  // dearer, callgrind on 10x10 hard 0).
  poll.check();
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return a.prefix != b.prefix ? a.prefix < b.prefix : a.op < b.op;
  });
  poll.check();
  auto by_lists = [&](const Key& a, const Key& b) {
    const auto& x = task.operators[a.op].preconditions;
    const auto& y = task.operators[b.op].preconditions;
    const size_t skip = packable ? std::min<size_t>({2, x.size(), y.size()}) : 0;
    const auto c = std::lexicographical_compare_three_way(x.begin() + skip, x.end(),
                                                          y.begin() + skip, y.end());
    if (c != 0) return c < 0;
    return a.op < b.op;
  };
  for (auto run = keys.begin(); run != keys.end();) {
    auto run_end = run + 1;
    while (run_end != keys.end() && run_end->prefix == run->prefix) ++run_end;
    if (run_end - run > 1) std::sort(run, run_end, by_lists);
    for (auto k = run; k != run_end; ++k) poll();
    run = run_end;
  }
  size_t total = 0;
  for (const GroundOperator& op : task.operators) total += op.preconditions.size();
  sorted_pre_.reserve(total);
  ops_.reserve(static_cast<size_t>(n));
  order_.resize(n);
  sorted_begin_.resize(static_cast<size_t>(n) + 1);
  for (int32_t i = 0; i < n; ++i) {
    poll();
    order_[i] = keys[i].op;
    sorted_begin_[i] = static_cast<int32_t>(sorted_pre_.size());
    const auto& pre = task.operators[keys[i].op].preconditions;
    sorted_pre_.insert(sorted_pre_.end(), pre.begin(), pre.end());
  }
  sorted_begin_[n] = static_cast<int32_t>(sorted_pre_.size());
  keys = {};
  build(0, n, 0, poll);
  order_ = {};
  sorted_begin_ = {};
  sorted_pre_ = {};
}

// The operators in order_[begin, end) share their first `depth` preconditions, all tested on the
// path here. Those with no more preconditions are decided at this node; the rest come sorted by
// their next precondition, so the smallest next variable is the switch: its operators form one
// run, grouped by value (a child per value), and the others, still at `depth`, the don't-care
// child.
int32_t SuccessorGenerator::build(int32_t begin, int32_t end, int32_t depth, SetupPoller& poll) {
  if (begin == end) return -1;
  poll();
  const int32_t id = static_cast<int32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.ops_begin = static_cast<int32_t>(ops_.size());
  auto pre = [&](int32_t i) -> std::span<const FactPair> {
    return {sorted_pre_.data() + sorted_begin_[i], sorted_pre_.data() + sorted_begin_[i + 1]};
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
      kids.emplace_back(value, build(first, last, depth + 1, poll));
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
    node.dont_care = build(run_end, end, depth, poll);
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
