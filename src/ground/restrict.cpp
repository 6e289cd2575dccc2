// FullGrounding: one relaxed exploration of the full task, each restriction derived from it
// (contract in include/flax/ground_restrict.hpp and src/ground/restrict.hpp).
#include "ground/restrict.hpp"

#include <string>
#include <utility>

#include "flax/errors.hpp"
#include "flax/ground_restrict.hpp"
#include "flax/work_meter.hpp"

namespace flax {
namespace grounding {

ExplorationIndex index_exploration(const Exploration& full) {
  ExplorationIndex index;
  const size_t num_atoms = static_cast<size_t>(full.atoms.size());
  std::vector<uint32_t> count(num_atoms + 1, 0);
  for (int32_t atom : full.pre) ++count[static_cast<size_t>(atom) + 1];
  for (size_t a = 0; a < num_atoms; ++a) count[a + 1] += count[a];
  index.watch_begin = count;
  index.watchers.resize(full.pre.size());
  index.pre_count.resize(full.num_instances());
  for (int32_t i = 0; i < full.num_instances(); ++i) {
    index.pre_count[i] = full.pre_begin[i + 1] - full.pre_begin[i];
    if (index.pre_count[i] == 0) index.without_pre.push_back(i);
    for (uint32_t k = full.pre_begin[i]; k < full.pre_begin[i + 1]; ++k) {
      index.watchers[count[full.pre[k]]++] = i;
    }
  }
  return index;
}

Exploration restrict_exploration(const LiftedTask& full_task, const Exploration& full,
                                 const ExplorationIndex& index, const LiftedTask& subtask,
                                 const Deadline& deadline) {
  // Objects: subtask id -> full id by name, and back.
  std::vector<ObjectId> to_full(subtask.num_objects());
  std::vector<ObjectId> to_sub(full_task.num_objects(), -1);
  for (ObjectId o = 0; o < subtask.num_objects(); ++o) {
    auto id = full_task.find_object(subtask.object_names[o]);
    if (!id) {
      throw FlaxError(ExitCode::kInternal, "restrict: object '" + subtask.object_names[o] +
                                               "' is not an object of the full task");
    }
    to_full[o] = *id;
    to_sub[*id] = o;
  }

  const size_t num_atoms = static_cast<size_t>(full.atoms.size());
  std::vector<uint8_t> reached(num_atoms, 0);
  std::vector<int32_t> queue;
  std::vector<ObjectId> args;
  std::vector<int32_t> initial;  // full atom ids, in the subtask's init order
  for (const GroundAtom& atom : subtask.init) {
    args.clear();
    for (ObjectId o : atom.args) args.push_back(to_full[o]);
    const int32_t id = full.atoms.find(atom.predicate, args);
    if (id < 0) {
      throw FlaxError(ExitCode::kInternal,
                      "restrict: the subtask has an initial atom the full task does not have");
    }
    if (reached[id]) continue;
    reached[id] = 1;
    initial.push_back(id);
    queue.push_back(id);
  }

  // An instance fires once all its matched fluent preconditions are reached and every argument
  // survives; the arguments are checked only then, so the instances of a small restriction cost
  // nothing beyond one copy of the precondition counts.
  const int32_t num_instances = full.num_instances();
  std::vector<uint32_t> missing = index.pre_count;
  std::vector<uint8_t> fired(num_instances, 0);
  auto try_fire = [&](int32_t i) {
    for (uint32_t k = full.args_begin[i]; k < full.args_begin[i + 1]; ++k) {
      if (to_sub[full.args[k]] < 0) return;
    }
    fired[i] = 1;
    for (uint32_t k = full.add_begin[i]; k < full.add_begin[i + 1]; ++k) {
      const int32_t atom = full.add[k];
      if (!reached[atom]) {
        reached[atom] = 1;
        queue.push_back(atom);
      }
    }
  };
  for (int32_t i : index.without_pre) try_fire(i);
  for (size_t next = 0; next < queue.size(); ++next) {
    if ((next & 1023) == 0 && (count_work(1024), deadline.expired())) throw TimeUp{};
    const int32_t atom = queue[next];
    for (uint32_t k = index.watch_begin[atom]; k < index.watch_begin[atom + 1]; ++k) {
      const int32_t i = index.watchers[k];
      if (--missing[i] == 0) try_fire(i);
    }
  }

  // The subtask's exploration, in its own ids.
  Exploration sub;
  size_t num_fired = 0, num_args = 0, num_pre = 0, num_add = 0;
  for (int32_t i = 0; i < num_instances; ++i) {
    if (!fired[i]) continue;
    ++num_fired;
    num_args += full.args_begin[i + 1] - full.args_begin[i];
    num_pre += full.pre_begin[i + 1] - full.pre_begin[i];
    num_add += full.add_begin[i + 1] - full.add_begin[i];
  }
  sub.action.reserve(num_fired);
  sub.args_begin.reserve(num_fired + 1);
  sub.pre_begin.reserve(num_fired + 1);
  sub.add_begin.reserve(num_fired + 1);
  sub.args.reserve(num_args);
  sub.pre.reserve(num_pre);
  sub.add.reserve(num_add);
  sub.fluent_predicate = full.fluent_predicate;
  std::vector<int32_t> atom_to_sub(num_atoms, -1);
  auto intern = [&](int32_t atom, uint8_t initially) {
    args.clear();
    for (ObjectId o : full.atoms.args(atom)) args.push_back(to_sub[o]);
    atom_to_sub[atom] = sub.atoms.insert(full.atoms.predicate(atom), args).first;
    sub.initially_true.push_back(initially);
  };
  for (int32_t atom : initial) intern(atom, 1);
  for (size_t atom = 0; atom < num_atoms; ++atom) {
    if (reached[atom] && atom_to_sub[atom] < 0) intern(static_cast<int32_t>(atom), 0);
  }
  for (int32_t i = 0; i < num_instances; ++i) {
    if (!fired[i]) continue;
    sub.action.push_back(full.action[i]);
    for (uint32_t k = full.args_begin[i]; k < full.args_begin[i + 1]; ++k) {
      sub.args.push_back(to_sub[full.args[k]]);
    }
    sub.args_begin.push_back(static_cast<uint32_t>(sub.args.size()));
    for (uint32_t k = full.pre_begin[i]; k < full.pre_begin[i + 1]; ++k) {
      sub.pre.push_back(atom_to_sub[full.pre[k]]);
    }
    sub.pre_begin.push_back(static_cast<uint32_t>(sub.pre.size()));
    for (uint32_t k = full.add_begin[i]; k < full.add_begin[i + 1]; ++k) {
      sub.add.push_back(atom_to_sub[full.add[k]]);
    }
    sub.add_begin.push_back(static_cast<uint32_t>(sub.add.size()));
  }
  return sub;
}

}  // namespace grounding

struct FullGrounding::Impl {
  const LiftedTask& full;
  bool complete = false;
  double seconds = 0.0;
  grounding::Exploration explored;
  grounding::ExplorationIndex index;
};

FullGrounding::FullGrounding(const LiftedTask& full, const Deadline& deadline)
    : impl_(new Impl{full, false, 0.0, {}, {}}) {
  const auto start = std::chrono::steady_clock::now();
  try {
    if (deadline.expired()) throw grounding::TimeUp{};
    impl_->explored = grounding::explore(full, deadline);
    impl_->index = grounding::index_exploration(impl_->explored);
    impl_->complete = true;
  } catch (const grounding::TimeUp&) {
    impl_->explored = grounding::Exploration();
  }
  impl_->seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

FullGrounding::~FullGrounding() = default;

bool FullGrounding::complete() const { return impl_->complete; }
double FullGrounding::exploration_seconds() const { return impl_->seconds; }
const LiftedTask& FullGrounding::full() const { return impl_->full; }

namespace {

void require_complete(bool complete) {
  if (!complete) {
    throw FlaxError(ExitCode::kInternal,
                    "FullGrounding: the full task's exploration did not finish");
  }
}

}  // namespace

GroundingResult FullGrounding::ground_full(const Deadline& deadline) const {
  require_complete(impl_->complete);
  return grounding::ground_explored(
      impl_->full, std::chrono::steady_clock::now(),
      [&] { return impl_->explored; }, deadline);
}

GroundingResult FullGrounding::ground_restriction(const LiftedTask& subtask,
                                                  const Deadline& deadline) const {
  require_complete(impl_->complete);
  return grounding::ground_explored(
      subtask, std::chrono::steady_clock::now(),
      [&] {
        return grounding::restrict_exploration(impl_->full, impl_->explored, impl_->index,
                                               subtask, deadline);
      },
      deadline);
}

}  // namespace flax
