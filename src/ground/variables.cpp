#include "ground/variables.hpp"

#include <algorithm>
#include <queue>
#include <utility>

namespace flax::grounding {
namespace {

// Drops from `members` (in place) every atom whose deletion could not be expressed without a
// conditional effect: an operator deletes it without requiring it, and neither requires nor
// adds another member.
void keep_expressible(const Instances& instances, const Rows& deleters,
                      std::vector<int32_t>& members, std::vector<uint32_t>& mark,
                      uint32_t& stamp, Poller& poll) {
  bool changed = true;
  while (changed && members.size() >= 2) {
    changed = false;
    ++stamp;
    for (int32_t a : members) mark[a] = stamp;
    for (size_t i = 0; i < members.size();) {
      const int32_t d = members[i];
      bool expressible = true;
      for (int32_t op : deleters.row(d)) {
        poll();
        if (!instances.alive[op] || contains(instances.pre.row(op), d)) continue;
        bool determined = false;
        for (int32_t b : instances.adds.row(op)) determined = determined || mark[b] == stamp;
        for (int32_t b : instances.pre.row(op)) determined = determined || mark[b] == stamp;
        if (!determined) {
          expressible = false;
          break;
        }
      }
      if (expressible) {
        ++i;
        continue;
      }
      mark[d] = 0;
      members.erase(members.begin() + static_cast<std::ptrdiff_t>(i));
      changed = true;
    }
  }
}

}  // namespace

std::vector<std::vector<int32_t>> choose_variables(size_t num_atoms, const Instances& instances,
                                                   const Rows& deleters, const GoalAtoms& goal,
                                                   const RelevantAtoms& relevant,
                                                   const MutexGroups& mutexes,
                                                   const Deadline& deadline) {
  Poller poll(deadline);
  std::vector<uint8_t> binary_only(num_atoms, 0);
  for (size_t op = 0; op < instances.alive.size(); ++op) {
    if (!instances.alive[op]) continue;
    for (int32_t a : instances.negative.row(op)) binary_only[a] = 1;
  }
  for (int32_t a : goal.negative) binary_only[a] = 1;
  std::vector<uint8_t> covered(num_atoms, 0);
  std::vector<uint32_t> mark(num_atoms, 0);
  uint32_t stamp = 0;
  std::vector<std::vector<int32_t>> current = mutexes.groups;
  std::vector<std::vector<int32_t>> variable_atoms;
  // (uncovered size, -index): larger groups first, earlier (canonical) groups on ties.
  std::priority_queue<std::pair<size_t, int64_t>> queue;
  for (size_t m = 0; m < current.size(); ++m) {
    queue.emplace(current[m].size(), -static_cast<int64_t>(m));
  }
  while (!queue.empty()) {
    auto [size, negative_index] = queue.top();
    queue.pop();
    std::vector<int32_t>& members = current[static_cast<size_t>(-negative_index)];
    std::erase_if(members, [&](int32_t a) { return covered[a] || binary_only[a]; });
    keep_expressible(instances, deleters, members, mark, stamp, poll);
    if (members.size() < 2) continue;
    if (members.size() < size) {
      queue.emplace(members.size(), negative_index);
      continue;
    }
    for (int32_t a : members) covered[a] = 1;
    variable_atoms.push_back(members);
  }
  for (int32_t a : relevant.atoms) {
    if (!covered[a]) variable_atoms.push_back({a});
  }
  const std::vector<int32_t>& canonical = relevant.position;
  std::sort(variable_atoms.begin(), variable_atoms.end(),
            [&](const auto& x, const auto& y) { return canonical[x[0]] < canonical[y[0]]; });
  return variable_atoms;
}

}  // namespace flax::grounding
