// LAMA's landmark-count heuristic with unit costs.
//
// Per state, a bitset of reached landmarks (flat, indexed by StateId): the initial state reaches
// the landmarks true in it; a transition adds the landmarks true in the child whose
// greedy-necessary parents were reached in the parent; a state reached again by another path
// keeps the intersection. Under sound greedy-necessary orderings a landmark counts as reached
// exactly when it held somewhere on every path seen so far, so
//   h = |not reached| + |reached but required again|,
// where "required again" means false in the state and either a goal or a greedy-necessary
// parent of a landmark not yet reached. Every such landmark must still be achieved.
//
// Each evaluation with h > 0 runs a relaxed exploration from the state (stopped as soon as every
// required landmark is reached). A required landmark that it never reaches proves a dead end:
// reliable, because the landmarks and greedy-necessary orderings are sound for every plan from
// the initial state (landmarks.hpp). The exploration's first achievers also give the fallback
// preferred operators.
//
// Preferred operators: applicable operators that achieve an "interesting" landmark (not reached,
// all its parents reached; when every landmark is reached, those required again). If none is
// applicable, the applicable operators of a relaxed plan, extracted through the exploration's
// first achievers, that achieves every required landmark false in the state.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "search/heuristic.hpp"
#include "search/landmarks.hpp"
#include "search/delete_relaxation.hpp"

namespace flax::search {
namespace {

class LandmarkCountHeuristic final : public Heuristic {
 public:
  explicit LandmarkCountHeuristic(const GroundTask& task)
      : task_(task),
        relaxed_(RelaxedTask::build(task, /*artificial=*/false, CostType::kOne)),
        graph_(compute_landmarks(task)) {
    const int32_t n = graph_.num_landmarks();
    words_ = std::max(1, (n + 63) / 64);
    gn_children_.resize(n);
    for (int32_t l = 0; l < n; ++l) {
      const Landmark& landmark = graph_.landmarks[l];
      for (int32_t p : landmark.greedy_necessary_parents) gn_children_[p].push_back(l);
      landmark_prop_.push_back(relaxed_.fact(landmark.fact));
    }
    pre_count_.resize(relaxed_.num_ops);
    for (int32_t o = 0; o < relaxed_.num_ops; ++o) {
      pre_count_[o] = relaxed_.pre_begin[o + 1] - relaxed_.pre_begin[o];
    }
    unsatisfied_.resize(relaxed_.num_ops);
    first_achiever_.resize(relaxed_.num_props);
    explored_.resize(relaxed_.num_props);
    in_state_.resize(relaxed_.num_props);
    op_mark_.resize(task.num_operators(), 0);
    prop_mark_.resize(relaxed_.num_props, 0);
    scratch_.resize(words_);
  }

  std::string name() const override { return "lmcount"; }
  bool path_dependent() const override { return true; }

  void notify_initial_state(StateView state, StateId id) override {
    uint64_t* row = ensure_row(id);
    std::fill(row, row + words_, 0);
    for (int32_t l = 0; l < graph_.num_landmarks(); ++l) {
      if (holds(l, state)) set(row, l);
    }
  }

  void notify_transition(StateView /*parent*/, StateId parent_id, int32_t /*op*/,
                         StateView child, StateId child_id) override {
    // The parent may be the child (a self-loop) and ensure_row may move the storage, so work
    // on a copy of the parent's row.
    if (known(parent_id)) {
      const uint64_t* parent_row = row(parent_id);
      std::copy(parent_row, parent_row + words_, scratch_.begin());
    } else {
      std::fill(scratch_.begin(), scratch_.end(), 0);
    }
    parent_copy_ = scratch_;
    for (int32_t l = 0; l < graph_.num_landmarks(); ++l) {
      if (test(parent_copy_.data(), l) || !holds(l, child)) continue;
      bool parents_reached = true;
      for (int32_t p : graph_.landmarks[l].greedy_necessary_parents) {
        if (!test(parent_copy_.data(), p)) {
          parents_reached = false;
          break;
        }
      }
      if (parents_reached) set(scratch_.data(), l);
    }
    const bool child_known = known(child_id);
    uint64_t* child_row = ensure_row(child_id);
    if (child_known) {
      for (int32_t w = 0; w < words_; ++w) child_row[w] &= scratch_[w];
    } else {
      std::copy(scratch_.begin(), scratch_.end(), child_row);
    }
  }

  int64_t evaluate(StateView state, StateId id, std::vector<int32_t>* preferred) override {
    const int32_t n = graph_.num_landmarks();
    if (!graph_.goal_reachable) return kDeadEnd;
    // A state the engine never announced is treated as if the search started in it.
    if (!known(id)) notify_initial_state(state, id);
    const uint64_t* reached = row(id);

    required_.clear();
    int64_t h = 0;
    for (int32_t l = 0; l < n; ++l) {
      if (!test(reached, l)) {
        ++h;
        required_.push_back(l);
      } else if (!holds(l, state) && required_again(l, reached)) {
        ++h;
        required_.push_back(l);
      }
    }
    if (h == 0) return 0;

    if (!explore(state)) return kDeadEnd;
    if (preferred != nullptr) collect_preferred(state, reached, preferred);
    return h;
  }

 private:
  bool holds(int32_t landmark, StateView state) const {
    const FactPair& f = graph_.landmarks[landmark].fact;
    return state[f.var] == f.value;
  }
  static bool test(const uint64_t* row, int32_t bit) { return (row[bit >> 6] >> (bit & 63)) & 1U; }
  static void set(uint64_t* row, int32_t bit) { row[bit >> 6] |= uint64_t{1} << (bit & 63); }

  bool known(StateId id) const {
    return id >= 0 && static_cast<size_t>(id) < known_.size() && known_[id];
  }
  const uint64_t* row(StateId id) const {
    return reached_.data() + static_cast<size_t>(id) * words_;
  }
  uint64_t* ensure_row(StateId id) {
    const auto index = static_cast<size_t>(id);
    if (index >= known_.size()) {
      size_t size = std::max<size_t>(index + 1, known_.size() * 2);
      known_.resize(size, 0);
      reached_.resize(size * words_, 0);
    }
    known_[index] = 1;
    return reached_.data() + index * words_;
  }

  bool required_again(int32_t landmark, const uint64_t* reached) const {
    if (graph_.landmarks[landmark].is_goal) return true;
    for (int32_t child : gn_children_[landmark]) {
      if (!test(reached, child)) return true;
    }
    return false;
  }

  // Relaxed reachability from the state in FIFO order, recording each proposition's first
  // achiever; stops once every required landmark is reached. False when one never is.
  bool explore(StateView state) {
    std::copy(pre_count_.begin(), pre_count_.end(), unsatisfied_.begin());
    std::fill(explored_.begin(), explored_.end(), 0);
    std::fill(in_state_.begin(), in_state_.end(), 0);
    queue_.clear();
    int32_t missing = 0;
    ++stamp_;
    for (int32_t l : required_) {
      if (prop_mark_[landmark_prop_[l]] != stamp_) {
        prop_mark_[landmark_prop_[l]] = stamp_;
        ++missing;
      }
    }
    auto reach = [&](int32_t prop, int32_t achiever) {
      if (explored_[prop]) return;
      explored_[prop] = 1;
      first_achiever_[prop] = achiever;
      queue_.push_back(prop);
      if (prop_mark_[prop] == stamp_) --missing;
    };
    for (size_t v = 0; v < state.size(); ++v) {
      int32_t p = relaxed_.fact(static_cast<int32_t>(v), state[v]);
      in_state_[p] = 1;
      reach(p, -1);
    }
    for (int32_t o = 0; o < relaxed_.num_ops && missing > 0; ++o) {
      if (unsatisfied_[o] != 0) continue;
      for (int32_t k = relaxed_.eff_begin[o]; k < relaxed_.eff_begin[o + 1]; ++k) {
        reach(relaxed_.eff[k], o);
      }
    }
    for (size_t head = 0; head < queue_.size() && missing > 0; ++head) {
      int32_t prop = queue_[head];
      for (int32_t i = relaxed_.pre_of_begin[prop]; i < relaxed_.pre_of_begin[prop + 1]; ++i) {
        int32_t op = relaxed_.pre_of[i];
        if (--unsatisfied_[op] != 0) continue;
        for (int32_t k = relaxed_.eff_begin[op]; k < relaxed_.eff_begin[op + 1]; ++k) {
          reach(relaxed_.eff[k], op);
        }
      }
    }
    return missing == 0;
  }

  bool applicable(int32_t op, StateView state) const {
    for (const FactPair& p : task_.operators[op].preconditions) {
      if (state[p.var] != p.value) return false;
    }
    return true;
  }

  void collect_preferred(StateView state, const uint64_t* reached, std::vector<int32_t>* out) {
    const int32_t n = graph_.num_landmarks();
    ++stamp_;
    std::vector<int32_t> found;
    auto consider = [&](int32_t op) {
      if (op_mark_[op] == stamp_) return;
      op_mark_[op] = stamp_;
      if (applicable(op, state)) found.push_back(op);
    };
    bool any_unreached = false;
    for (int32_t l = 0; l < n; ++l) {
      if (test(reached, l)) continue;
      any_unreached = true;
      const Landmark& landmark = graph_.landmarks[l];
      if (holds(l, state)) continue;
      bool parents_reached = true;
      for (int32_t p : landmark.greedy_necessary_parents) parents_reached &= test(reached, p);
      for (int32_t p : landmark.natural_parents) parents_reached &= test(reached, p);
      if (!parents_reached) continue;
      for (int32_t op : landmark.achievers) consider(op);
    }
    if (!any_unreached) {
      for (int32_t l : required_) {
        for (int32_t op : graph_.landmarks[l].achievers) consider(op);
      }
    }
    if (found.empty()) relaxed_plan_operators(state, found);
    std::sort(found.begin(), found.end());
    out->insert(out->end(), found.begin(), found.end());
  }

  // Back-chains from the required landmarks false in the state through first achievers; the
  // relaxed plan's operators that are applicable now are the fallback preferred operators.
  void relaxed_plan_operators(StateView state, std::vector<int32_t>& found) {
    ++stamp_;
    stack_.clear();
    for (int32_t l : required_) {
      int32_t p = landmark_prop_[l];
      if (!in_state_[p] && prop_mark_[p] != stamp_) {
        prop_mark_[p] = stamp_;
        stack_.push_back(p);
      }
    }
    while (!stack_.empty()) {
      int32_t prop = stack_.back();
      stack_.pop_back();
      int32_t op = first_achiever_[prop];
      if (op < 0 || op_mark_[op] == stamp_) continue;
      op_mark_[op] = stamp_;
      bool ready = true;
      for (int32_t k = relaxed_.pre_begin[op]; k < relaxed_.pre_begin[op + 1]; ++k) {
        int32_t pre = relaxed_.pre[k];
        if (in_state_[pre]) continue;
        ready = false;
        if (prop_mark_[pre] != stamp_) {
          prop_mark_[pre] = stamp_;
          stack_.push_back(pre);
        }
      }
      if (ready && applicable(op, state)) found.push_back(op);
    }
  }

  const GroundTask& task_;
  RelaxedTask relaxed_;
  LandmarkGraph graph_;
  int32_t words_ = 1;
  std::vector<std::vector<int32_t>> gn_children_;
  std::vector<int32_t> landmark_prop_;

  std::vector<uint64_t> reached_;  // words_ per StateId
  std::vector<uint8_t> known_;
  std::vector<uint64_t> scratch_, parent_copy_;

  std::vector<int32_t> required_;
  std::vector<int32_t> pre_count_, unsatisfied_, first_achiever_;
  std::vector<uint8_t> explored_, in_state_;
  std::vector<int32_t> queue_, stack_;
  std::vector<uint32_t> op_mark_, prop_mark_;
  uint32_t stamp_ = 0;
};

}  // namespace

std::unique_ptr<Heuristic> make_landmark_count(const GroundTask& task) {
  return std::make_unique<LandmarkCountHeuristic>(task);
}

}  // namespace flax::search
