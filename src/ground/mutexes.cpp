#include "ground/mutexes.hpp"

#include <algorithm>
#include <utility>

#include "ground/atom_table.hpp"
#include "ground/invariants.hpp"

namespace flax::grounding {
namespace {

// The induction step of prove_mutexes for one instance `id` of an invariant, whose atoms are
// `members` (instance_of[a] == id exactly for them).
bool instance_holds(const Exploration& explored, const Instances& instances, const Rows& adders,
                    const std::vector<int32_t>& members, int32_t id,
                    const std::vector<int32_t>& instance_of, Poller& poll) {
  int initially = 0;
  for (int32_t a : members) initially += explored.initially_true[a];
  if (initially > 1) return false;
  for (int32_t a : members) {
    for (int32_t op : adders.row(a)) {
      poll();
      std::span<const int32_t> pre = instances.pre.row(op);
      int fresh = 0;
      for (int32_t b : instances.adds.row(op)) {
        if (instance_of[b] == id && !contains(pre, b)) ++fresh;
      }
      if (fresh == 0) continue;
      if (fresh > 1) return false;
      bool balanced = false;
      for (int32_t d : instances.deletes.row(op)) {
        if (instance_of[d] == id && contains(pre, d)) {
          balanced = true;
          break;
        }
      }
      if (!balanced) return false;
    }
  }
  return true;
}

}  // namespace

MutexGroups prove_mutexes(const LiftedTask& task, const Exploration& explored,
                          const RelevantAtoms& relevant, const Instances& instances,
                          const Rows& adders, const Deadline& deadline) {
  const std::vector<Invariant> invariants =
      synthesize_invariants(*task.domain, explored.fluent_predicate, deadline);
  const AtomTable& atoms = explored.atoms;
  const std::vector<int32_t>& canonical = relevant.position;
  std::vector<int32_t> instance_of(atoms.size(), -1);
  std::vector<std::vector<int32_t>> found;
  std::vector<ObjectId> key;
  Poller poll(deadline);
  for (size_t i = 0; i < invariants.size(); ++i) {
    const Invariant& invariant = invariants[i];
    AtomTable keys;
    std::vector<std::vector<int32_t>> members;
    std::vector<int32_t> touched;
    for (int32_t a : relevant.atoms) {
      poll();
      const PredicateId p = atoms.predicate(a);
      const InvariantPart* part = nullptr;
      for (const auto& candidate : invariant.parts) {
        if (candidate.predicate == p) part = &candidate;
      }
      if (part == nullptr) continue;
      key.clear();
      auto args = atoms.args(a);
      for (int position : part->fixed) key.push_back(args[position]);
      auto [id, inserted] = keys.insert(0, key);
      if (inserted) members.emplace_back();
      members[id].push_back(a);
      instance_of[a] = id;
      touched.push_back(a);
    }
    for (size_t id = 0; id < members.size(); ++id) {
      if (members[id].size() < 2) continue;
      if (instance_holds(explored, instances, adders, members[id], static_cast<int32_t>(id),
                         instance_of, poll)) {
        found.push_back(std::move(members[id]));
      }
    }
    for (int32_t a : touched) instance_of[a] = -1;
    if (deadline.expired()) throw TimeUp{};
  }
  for (auto& members : found) {
    std::sort(members.begin(), members.end(),
              [&](int32_t x, int32_t y) { return canonical[x] < canonical[y]; });
  }
  std::sort(found.begin(), found.end(), [&](const auto& x, const auto& y) {
    return std::lexicographical_compare(
        x.begin(), x.end(), y.begin(), y.end(),
        [&](int32_t a, int32_t b) { return canonical[a] < canonical[b]; });
  });
  found.erase(std::unique(found.begin(), found.end()), found.end());
  MutexGroups out;
  out.groups = std::move(found);
  out.of_atom.assign(atoms.size(), {});
  for (size_t m = 0; m < out.groups.size(); ++m) {
    for (int32_t a : out.groups[m]) out.of_atom[a].push_back(static_cast<int32_t>(m));
  }
  return out;
}

void prune_contradictions(const MutexGroups& mutexes, Instances& instances) {
  std::vector<int32_t> seen_by(mutexes.groups.size(), -1);
  for (size_t op = 0; op < instances.alive.size(); ++op) {
    if (!instances.alive[op]) continue;
    std::span<const int32_t> pre = instances.pre.row(op);
    if (pre.size() < 2) continue;
    for (int32_t a : pre) {
      for (int32_t m : mutexes.of_atom[a]) {
        if (seen_by[m] == static_cast<int32_t>(op)) instances.alive[op] = 0;
        seen_by[m] = static_cast<int32_t>(op);
      }
    }
  }
}

}  // namespace flax::grounding
