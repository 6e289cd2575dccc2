#include "search/landmarks.hpp"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <vector>

#include "search/delete_relaxation.hpp"

namespace flax::search {
namespace {

// Per-proposition label bitsets in one flat array, over a universe of candidate facts: the
// label equations commute with intersecting every label with a fixed set, so labels restricted to
// the candidates are exact there. Only facts that can be landmarks are ever asked about, and
// every landmark lies in the candidates (see relaxed_plan_facts), so a 15 x 15 maze's labels
// are a few words wide instead of thousands of bits.
class Labels {
 public:
  Labels(int32_t num_props, const std::vector<int32_t>& universe)
      : bit_of_(static_cast<size_t>(num_props), -1),
        words_((static_cast<int32_t>(universe.size()) + 63) / 64),
        bits_(static_cast<size_t>(num_props) * words_, 0) {
    for (size_t i = 0; i < universe.size(); ++i) bit_of_[universe[i]] = static_cast<int32_t>(i);
  }

  uint64_t* row(int32_t prop) { return bits_.data() + static_cast<size_t>(prop) * words_; }
  const uint64_t* row(int32_t prop) const {
    return bits_.data() + static_cast<size_t>(prop) * words_;
  }
  int32_t bit_of(int32_t fact) const { return bit_of_[fact]; }
  bool test(int32_t prop, int32_t fact) const {
    const int32_t bit = bit_of_[fact];
    return bit >= 0 && ((row(prop)[bit >> 6] >> (bit & 63)) & 1U);
  }
  int32_t words() const { return words_; }

 private:
  std::vector<int32_t> bit_of_;  // per proposition: its bit, -1 outside the universe
  int32_t words_;
  std::vector<uint64_t> bits_;
};

inline void set_bit(uint64_t* row, int32_t bit) { row[bit >> 6] |= uint64_t{1} << (bit & 63); }

// The initial facts and every fact added by one relaxed plan (first achievers, extracted back
// from the goal). A landmark holds at some point of every relaxed plan, this one included, so it
// is among these facts.
std::vector<int32_t> relaxed_plan_facts(const RelaxedTask& r,
                                        const std::vector<int32_t>& initial_props) {
  std::vector<int32_t> achiever(r.num_props, -1);
  std::vector<uint8_t> reached(r.num_props, 0);
  std::vector<int32_t> unsatisfied(r.num_ops);
  std::vector<int32_t> queue;
  auto fire = [&](int32_t op) {
    for (int32_t i = r.eff_begin[op]; i < r.eff_begin[op + 1]; ++i) {
      const int32_t p = r.eff[i];
      if (!reached[p]) {
        reached[p] = 1;
        achiever[p] = op;
        queue.push_back(p);
      }
    }
  };
  for (int32_t p : initial_props) {
    if (!reached[p]) {
      reached[p] = 1;
      queue.push_back(p);
    }
  }
  for (int32_t o = 0; o < r.num_ops; ++o) {
    unsatisfied[o] = r.pre_begin[o + 1] - r.pre_begin[o];
    if (unsatisfied[o] == 0) fire(o);
  }
  for (size_t next = 0; next < queue.size(); ++next) {
    const int32_t prop = queue[next];
    for (int32_t i = r.pre_of_begin[prop]; i < r.pre_of_begin[prop + 1]; ++i) {
      if (--unsatisfied[r.pre_of[i]] == 0) fire(r.pre_of[i]);
    }
  }
  std::vector<uint8_t> in_universe(r.num_props, 0), needed(r.num_props, 0), used(r.num_ops, 0);
  for (int32_t p : initial_props) in_universe[p] = 1;
  std::vector<int32_t> stack;
  for (int32_t g : r.goal_facts) {
    if (!needed[g]) {
      needed[g] = 1;
      stack.push_back(g);
    }
  }
  while (!stack.empty()) {
    const int32_t p = stack.back();
    stack.pop_back();
    const int32_t op = achiever[p];
    if (op < 0 || used[op]) continue;  // initially true, unreachable, or already extracted
    used[op] = 1;
    for (int32_t i = r.eff_begin[op]; i < r.eff_begin[op + 1]; ++i) in_universe[r.eff[i]] = 1;
    for (int32_t i = r.pre_begin[op]; i < r.pre_begin[op + 1]; ++i) {
      if (!needed[r.pre[i]]) {
        needed[r.pre[i]] = 1;
        stack.push_back(r.pre[i]);
      }
    }
  }
  std::vector<int32_t> universe;
  for (int32_t p = 0; p < r.num_facts; ++p) {
    if (in_universe[p]) universe.push_back(p);
  }
  return universe;
}

// The greatest fixpoint of the label equations, by a FIFO worklist: a proposition gets its first
// label from the first achiever to fire and is re-queued whenever an intersection shrinks it.
// Returns, through `reachable_op`, which operators became applicable in the relaxation.
void propagate_labels(const RelaxedTask& r, const std::vector<int32_t>& initial_props,
                      Labels& labels, std::vector<uint8_t>& defined,
                      std::vector<uint8_t>& reachable_op) {
  const int32_t words = labels.words();
  std::vector<int32_t> unsatisfied(r.num_ops);
  for (int32_t o = 0; o < r.num_ops; ++o) unsatisfied[o] = r.pre_begin[o + 1] - r.pre_begin[o];
  defined.assign(r.num_props, 0);
  reachable_op.assign(r.num_ops, 0);
  std::vector<uint8_t> queued(r.num_props, 0);
  std::vector<uint8_t> counted(r.num_props, 0);
  std::deque<int32_t> queue;
  std::vector<uint64_t> op_label(words);

  auto fire = [&](int32_t op) {
    reachable_op[op] = 1;
    std::fill(op_label.begin(), op_label.end(), 0);
    for (int32_t i = r.pre_begin[op]; i < r.pre_begin[op + 1]; ++i) {
      const uint64_t* pre = labels.row(r.pre[i]);
      for (int32_t w = 0; w < words; ++w) op_label[w] |= pre[w];
    }
    for (int32_t i = r.eff_begin[op]; i < r.eff_begin[op + 1]; ++i) {
      int32_t effect = r.eff[i];
      uint64_t* label = labels.row(effect);
      const int32_t own_bit = labels.bit_of(effect);
      bool changed = false;
      if (!defined[effect]) {
        defined[effect] = 1;
        std::copy(op_label.begin(), op_label.end(), label);
        if (own_bit >= 0) set_bit(label, own_bit);
        changed = true;
      } else {
        const uint64_t own = own_bit >= 0 ? uint64_t{1} << (own_bit & 63) : 0;
        for (int32_t w = 0; w < words; ++w) {
          uint64_t offered = op_label[w] | (w == (own_bit >> 6) ? own : 0);
          uint64_t next = label[w] & offered;
          if (next != label[w]) {
            label[w] = next;
            changed = true;
          }
        }
      }
      if (changed && !queued[effect]) {
        queued[effect] = 1;
        queue.push_back(effect);
      }
    }
  };

  for (int32_t p : initial_props) {
    defined[p] = 1;
    if (labels.bit_of(p) >= 0) set_bit(labels.row(p), labels.bit_of(p));
    queued[p] = 1;
    queue.push_back(p);
  }
  for (int32_t o = 0; o < r.num_ops; ++o) {
    if (unsatisfied[o] == 0) fire(o);
  }
  while (!queue.empty()) {
    int32_t prop = queue.front();
    queue.pop_front();
    queued[prop] = 0;
    const bool first_time = !counted[prop];
    counted[prop] = 1;
    for (int32_t i = r.pre_of_begin[prop]; i < r.pre_of_begin[prop + 1]; ++i) {
      int32_t op = r.pre_of[i];
      if (first_time) --unsatisfied[op];
      if (unsatisfied[op] == 0) fire(op);
    }
  }
}

// Plain relaxed reachability, for tasks too large to label.
void relaxed_reachability(const RelaxedTask& r, const std::vector<int32_t>& initial_props,
                          std::vector<uint8_t>& defined, std::vector<uint8_t>& reachable_op) {
  std::vector<int32_t> unsatisfied(r.num_ops);
  defined.assign(r.num_props, 0);
  reachable_op.assign(r.num_ops, 0);
  std::vector<int32_t> stack;
  auto reach = [&](int32_t p) {
    if (!defined[p]) {
      defined[p] = 1;
      stack.push_back(p);
    }
  };
  auto fire = [&](int32_t op) {
    reachable_op[op] = 1;
    for (int32_t i = r.eff_begin[op]; i < r.eff_begin[op + 1]; ++i) reach(r.eff[i]);
  };
  for (int32_t p : initial_props) reach(p);
  for (int32_t o = 0; o < r.num_ops; ++o) {
    unsatisfied[o] = r.pre_begin[o + 1] - r.pre_begin[o];
    if (unsatisfied[o] == 0) fire(o);
  }
  while (!stack.empty()) {
    int32_t prop = stack.back();
    stack.pop_back();
    for (int32_t i = r.pre_of_begin[prop]; i < r.pre_of_begin[prop + 1]; ++i) {
      if (--unsatisfied[r.pre_of[i]] == 0) fire(r.pre_of[i]);
    }
  }
}

}  // namespace

int32_t LandmarkGraph::find(const FactPair& fact) const {
  for (size_t i = 0; i < landmarks.size(); ++i) {
    if (landmarks[i].fact == fact) return static_cast<int32_t>(i);
  }
  return -1;
}

int64_t LandmarkGraph::num_orderings() const {
  int64_t count = 0;
  for (const Landmark& l : landmarks) {
    count += static_cast<int64_t>(l.greedy_necessary_parents.size() + l.natural_parents.size());
  }
  return count;
}

LandmarkGraph compute_landmarks(const GroundTask& task) {
  // Landmarks and orderings are found from the graph alone; no cost is read.
  const RelaxedTask r = RelaxedTask::build(task, /*artificial=*/false, CostType::kNormal);
  std::vector<int32_t> initial_props;
  std::vector<uint8_t> initially_true(r.num_props, 0);
  for (size_t v = 0; v < task.initial_state.size(); ++v) {
    int32_t p = r.fact(static_cast<int32_t>(v), task.initial_state[v]);
    initial_props.push_back(p);
    initially_true[p] = 1;
  }
  std::vector<int32_t> fact_var(r.num_facts), fact_value(r.num_facts);
  for (int32_t v = 0; v < task.num_variables(); ++v) {
    for (int32_t d = 0; d < task.variables[v].domain_size(); ++d) {
      fact_var[r.fact(v, d)] = v;
      fact_value[r.fact(v, d)] = d;
    }
  }

  const bool labelled = r.num_facts <= kMaxLabelledFacts;
  Labels labels(labelled ? r.num_props : 0,
                labelled ? relaxed_plan_facts(r, initial_props) : std::vector<int32_t>{});
  std::vector<uint8_t> defined, reachable_op;
  if (labelled) {
    propagate_labels(r, initial_props, labels, defined, reachable_op);
  } else {
    relaxed_reachability(r, initial_props, defined, reachable_op);
  }

  LandmarkGraph graph;
  std::vector<uint8_t> is_goal(r.num_props, 0);
  for (int32_t g : r.goal_facts) {
    is_goal[g] = 1;
    if (!defined[g]) graph.goal_reachable = false;
  }

  // Candidate landmarks: the goal facts' labels, then greedy-necessary parents back-chained from
  // every landmark (already inside the labels when labelled, but cheap to make sure of).
  std::vector<uint8_t> in_set(r.num_props, 0);
  std::vector<int32_t> worklist;
  auto add = [&](int32_t p) {
    if (!in_set[p]) {
      in_set[p] = 1;
      worklist.push_back(p);
    }
  };
  for (int32_t g : r.goal_facts) {
    add(g);
    if (labelled && defined[g]) {
      for (int32_t p = 0; p < r.num_facts; ++p) {
        if (labels.test(g, p)) add(p);
      }
    }
  }
  if (!graph.goal_reachable) {
    for (int32_t g : r.goal_facts) {
      Landmark l;
      l.fact = {fact_var[g], fact_value[g]};
      l.is_goal = true;
      l.initially_true = initially_true[g];
      graph.landmarks.push_back(l);
    }
    std::sort(graph.landmarks.begin(), graph.landmarks.end(),
              [](const Landmark& a, const Landmark& b) { return a.fact < b.fact; });
    return graph;
  }

  std::vector<std::vector<int32_t>> first_achievers(r.num_props);
  std::vector<std::vector<int32_t>> gn_parent_props(r.num_props);
  std::vector<int32_t> shared_count(r.num_props, 0);
  std::vector<int32_t> touched;
  for (size_t next = 0; next < worklist.size(); ++next) {
    const int32_t f = worklist[next];
    if (initially_true[f]) continue;
    for (int32_t i = r.ach_begin[f]; i < r.ach_begin[f + 1]; ++i) {
      int32_t op = r.ach[i];
      if (!reachable_op[op]) continue;
      bool needs_f = false;
      for (int32_t k = r.pre_begin[op]; k < r.pre_begin[op + 1] && !needs_f; ++k) {
        needs_f = labelled ? labels.test(r.pre[k], f) : r.pre[k] == f;
      }
      if (!needs_f) first_achievers[f].push_back(op);
    }
    // Shared preconditions: count, per proposition, the first achievers requiring it.
    touched.clear();
    for (int32_t op : first_achievers[f]) {
      for (int32_t k = r.pre_begin[op]; k < r.pre_begin[op + 1]; ++k) {
        int32_t p = r.pre[k];
        if (shared_count[p]++ == 0) touched.push_back(p);
      }
    }
    const auto needed = static_cast<int32_t>(first_achievers[f].size());
    std::sort(touched.begin(), touched.end());
    for (int32_t p : touched) {
      if (needed > 0 && shared_count[p] == needed && p != f) {
        gn_parent_props[f].push_back(p);
        add(p);
      }
      shared_count[p] = 0;
    }
  }

  std::vector<int32_t> props;
  for (int32_t p = 0; p < r.num_facts; ++p) {
    if (in_set[p]) props.push_back(p);
  }
  std::vector<int32_t> landmark_of(r.num_props, -1);
  for (size_t i = 0; i < props.size(); ++i) landmark_of[props[i]] = static_cast<int32_t>(i);
  graph.landmarks.resize(props.size());
  for (size_t i = 0; i < props.size(); ++i) {
    const int32_t f = props[i];
    Landmark& l = graph.landmarks[i];
    l.fact = {fact_var[f], fact_value[f]};
    l.is_goal = is_goal[f];
    l.initially_true = initially_true[f];
    for (int32_t k = r.ach_begin[f]; k < r.ach_begin[f + 1]; ++k) {
      if (reachable_op[r.ach[k]]) l.achievers.push_back(r.ach[k]);
    }
    l.first_achievers = first_achievers[f];
    if (l.initially_true) continue;
    for (int32_t p : gn_parent_props[f]) l.greedy_necessary_parents.push_back(landmark_of[p]);
    if (labelled) {
      for (int32_t p : props) {
        if (p == f || !labels.test(f, p)) continue;
        if (std::find(gn_parent_props[f].begin(), gn_parent_props[f].end(), p) !=
            gn_parent_props[f].end()) {
          continue;
        }
        l.natural_parents.push_back(landmark_of[p]);
      }
    }
  }
  return graph;
}

}  // namespace flax::search
