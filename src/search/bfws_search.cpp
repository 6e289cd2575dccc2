// Best-first width search (Lipovetzky & Geffner 2017, BFWS(f5)): eager best-first search on
// <novelty w_{#g,#r}, #g>, FIFO among ties. #g counts the goal facts a state misses; #r
// counts the subgoals of a relaxed plan (the facts its operators add) reached on the path since
// the last state that lowered #g, where that plan was computed. Novelty is measured within the
// partition of states with the same (#g, #r), so every step of progress opens a fresh region to
// explore by width. Ties stay FIFO on purpose: breaking them towards more subgoals (-#r) was
// tried and lost two of the 40 reference tasks (docs/search.md), since it turns each plateau into
// a depth-first dive along a relaxed plan that may be blocked.
//
// Why it is fast on big tasks: a relaxed plan is computed only when #g drops (once, for a task
// with a single goal fact), not once per state as in GBFS with h^FF; the work per generated
// state is a few table look-ups per changed fact.
//
// So a state whose goal is unreachable is found only when #g drops; with goal_dtg_pruning a
// successor that puts a goal variable where its domain transition graph cannot lead back to the
// goal value is dropped at once (build_goal_dtgs; on by default for pruned subtasks only,
// docs/search.md "Goal dead ends").
#include <algorithm>
#include <chrono>
#include <new>
#include <unordered_map>

#include "search/engines.hpp"
#include "search/novelty.hpp"
#include "search/open_list.hpp"
#include "search/relaxed_plan.hpp"

namespace flax::search {

namespace {

using Clock = std::chrono::steady_clock;

// The relaxed-plan subgoals reached along each state's path: a persistent linked list shared by
// prefixes (a child's list is its parent's plus the subgoals its operator reached), so a state
// costs one index, not a set.
class SubgoalChains {
 public:
  static constexpr int32_t kEmpty = -1;
  bool contains(int32_t head, int32_t fact) const {
    for (int32_t at = head; at != kEmpty; at = links_[at].prev) {
      if (links_[at].fact == fact) return true;
    }
    return false;
  }
  int32_t push(int32_t head, int32_t fact) {
    links_.push_back({fact, head});
    return static_cast<int32_t>(links_.size()) - 1;
  }
  int64_t memory_bytes() const { return static_cast<int64_t>(links_.capacity() * sizeof(Link)); }

 private:
  struct Link {
    int32_t fact;
    int32_t prev;
  };
  std::vector<Link> links_;
};

struct StateData {
  int32_t goals_left = 0;  // #g
  int32_t reached = 0;     // #r
  int32_t chain = SubgoalChains::kEmpty;
  int32_t context = 0;  // index of the relaxed plan #r refers to
  int32_t partition = 0;
};

class Bfws {
 public:
  Bfws(const GroundTask& task, const BfwsConfig& config, const Limits& limits)
      : task_(task),
        config_(config),
        space_(task, limits.deadline),
        checker_(limits),
        planner_(task, CostType::kOne, limits.deadline),
        novelty_(planner_.num_facts(), config.max_width, config.novelty_budget_bytes) {
    if (config.goal_dtg_pruning) build_goal_dtgs();
  }

  SearchResult run();

 private:
  int32_t goals_left(std::span<const int32_t> values) const {
    int32_t missing = 0;
    for (const FactPair& g : task_.goal) missing += values[g.var] != g.value;
    return missing;
  }
  int32_t partition_id(int32_t goals, int32_t reached) {
    const uint64_t key = (static_cast<uint64_t>(goals) << 32) | static_cast<uint32_t>(reached);
    auto [it, inserted] = partitions_.try_emplace(key, static_cast<int32_t>(partitions_.size()));
    return it->second;
  }
  // A relaxed plan from `values` becomes the context of a state that lowered #g; false: the
  // state is a dead end in the delete relaxation.
  bool new_context(std::span<const int32_t> values, StateData& data) {
    ++result_.stats.evaluations;
    if (!planner_.compute(values)) return false;
    contexts_.emplace_back();
    planner_.added_facts(values, contexts_.back());
    data.context = static_cast<int32_t>(contexts_.size()) - 1;
    data.reached = 0;
    data.chain = SubgoalChains::kEmpty;
    return true;
  }
  // For each goal variable, the values from which its goal value can be reached in its domain
  // transition graph: an edge a -> b for every operator that sets b with precondition a, and from
  // every value to b for an operator that sets b without a precondition on the variable. Every
  // other precondition is ignored, so a value outside the set is a dead end (and one in the delete
  // relaxation too: its relaxed exploration would need the same path).
  void build_goal_dtgs() {
    goal_of_var_.assign(task_.num_variables(), -1);
    alive_.resize(task_.goal.size());
    std::vector<std::vector<std::vector<int32_t>>> sources(task_.goal.size());
    std::vector<std::vector<char>> from_anywhere(task_.goal.size());
    for (size_t k = 0; k < task_.goal.size(); ++k) {
      const int32_t var = task_.goal[k].var;
      goal_of_var_[var] = static_cast<int32_t>(k);
      const int32_t size = task_.variables[var].domain_size();
      sources[k].resize(size);
      from_anywhere[k].assign(size, 0);
    }
    for (const GroundOperator& op : task_.operators) {
      for (const FactPair& e : op.effects) {
        const int32_t k = goal_of_var_[e.var];
        if (k < 0) continue;
        auto pre = std::lower_bound(op.preconditions.begin(), op.preconditions.end(), e.var,
                                    [](const FactPair& f, int32_t v) { return f.var < v; });
        if (pre != op.preconditions.end() && pre->var == e.var) {
          if (pre->value != e.value) sources[k][e.value].push_back(pre->value);
        } else {
          from_anywhere[k][e.value] = 1;
        }
      }
    }
    for (size_t k = 0; k < task_.goal.size(); ++k) {
      std::vector<char>& alive = alive_[k];
      alive.assign(sources[k].size(), 0);
      std::vector<int32_t> queue{task_.goal[k].value};
      alive[task_.goal[k].value] = 1;
      for (size_t i = 0; i < queue.size(); ++i) {
        const int32_t b = queue[i];
        if (from_anywhere[k][b]) {
          std::fill(alive.begin(), alive.end(), 1);
          break;
        }
        for (int32_t a : sources[k][b]) {
          if (!alive[a]) {
            alive[a] = 1;
            queue.push_back(a);
          }
        }
      }
    }
  }
  // The operator's effects put a goal variable on a value its goal cannot be reached from.
  bool dtg_dead_end(const GroundOperator& op) const {
    for (const FactPair& e : op.effects) {
      const int32_t k = goal_of_var_[e.var];
      if (k >= 0 && !alive_[k][e.value]) return true;
    }
    return false;
  }
  void push(StateId id, int novelty) {
    const StateData& d = data_[id];
    const int64_t goals = static_cast<int64_t>(task_.goal.size()) + 1;
    open_.push(novelty * goals + d.goals_left, id);
  }
  SearchResult finish(SearchStatus status) {
    result_.status = status;
    result_.stats.registered_states = space_.num_states();
    result_.stats.state_bytes = space_.state_bytes();
    result_.stats.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    result_.stats.peak_memory_kb = peak_rss_kb();
    return std::move(result_);
  }
  SearchResult solved(StateId goal) {
    result_.plan = space_.extract_plan(goal);
    result_.plan_cost = plan_cost(task_, result_.plan);
    return finish(SearchStatus::kSolved);
  }
  void facts_of(std::span<const int32_t> values, std::vector<int32_t>& facts) const {
    facts.resize(values.size());
    for (size_t v = 0; v < values.size(); ++v) {
      facts[v] = planner_.fact_id(static_cast<int>(v), values[v]);
    }
  }

  const GroundTask& task_;
  const BfwsConfig& config_;
  const Clock::time_point start_ = Clock::now();
  SearchResult result_;
  StateSpace space_;
  LimitChecker checker_;
  RelaxedPlanner planner_;
  NoveltyTables novelty_;
  SubgoalChains chains_;
  std::vector<std::vector<int32_t>> contexts_;  // sorted subgoal facts of each relaxed plan
  std::unordered_map<uint64_t, int32_t> partitions_;
  std::vector<StateData> data_;
  BucketOpenList<StateId> open_;
  std::vector<int32_t> goal_of_var_;      // per variable: its goal's index, or -1
  std::vector<std::vector<char>> alive_;  // per goal: the values its goal value is reachable from
};

SearchResult Bfws::run() {
  checker_.publish_from(&result_.stats);
  std::vector<int32_t> values, child, facts, child_facts, new_facts, applicable;
  const StateId initial = space_.register_initial();
  space_.g[initial] = 0;
  space_.unpack(initial, values);
  data_.resize(1);
  data_[initial].goals_left = goals_left(values);
  if (data_[initial].goals_left == 0) return solved(initial);
  if (!new_context(values, data_[initial])) return finish(SearchStatus::kUnsolvable);
  data_[initial].partition = partition_id(data_[initial].goals_left, 0);
  facts_of(values, facts);
  push(initial, novelty_.evaluate(data_[initial].partition, facts, nullptr));
  space_.status[initial] = NodeStatus::kOpen;

  while (!open_.empty()) {
    const StateId id = open_.pop();
    if (space_.status[id] != NodeStatus::kOpen) continue;
    space_.status[id] = NodeStatus::kClosed;
    ++result_.stats.expansions;
    if (auto stop = checker_.check(result_.stats.expansions)) return finish(*stop);
    space_.unpack(id, values);
    facts_of(values, facts);
    space_.applicable(values, applicable);
    for (int32_t op : applicable) {
      auto [succ, fresh] = space_.successor(id, op);
      ++result_.stats.generated;
      if (!fresh) continue;
      if (config_.goal_dtg_pruning && dtg_dead_end(task_.operators[op])) {
        space_.status[succ] = NodeStatus::kDeadEnd;
        ++result_.stats.goal_dead_ends;
        continue;
      }
      space_.g[succ] = space_.g[id] + task_.operators[op].cost;
      space_.parent[succ] = id;
      space_.creating_op[succ] = op;
      child = values;
      child_facts = facts;
      new_facts.clear();
      for (const FactPair& e : task_.operators[op].effects) {
        if (child[e.var] == e.value) continue;
        child[e.var] = e.value;
        child_facts[e.var] = planner_.fact_id(e.var, e.value);
        new_facts.push_back(child_facts[e.var]);
      }
      if (data_.size() <= static_cast<size_t>(succ)) data_.resize(succ + 1);
      const StateData parent = data_[id];  // a copy: resize may move data_
      StateData d = parent;
      d.goals_left = goals_left(child);
      if (d.goals_left == 0) {
        data_[succ] = d;
        return solved(succ);
      }
      if (d.goals_left < parent.goals_left && config_.relaxed_plan_subgoals) {
        if (!new_context(child, d)) {
          space_.status[succ] = NodeStatus::kDeadEnd;
          continue;
        }
      } else if (config_.relaxed_plan_subgoals) {
        const std::vector<int32_t>& subgoals = contexts_[d.context];
        for (int32_t f : new_facts) {
          if (std::binary_search(subgoals.begin(), subgoals.end(), f) &&
              !chains_.contains(d.chain, f)) {
            d.chain = chains_.push(d.chain, f);
            ++d.reached;
          }
        }
      }
      d.partition = d.goals_left == parent.goals_left && d.reached == parent.reached
                        ? parent.partition
                        : partition_id(d.goals_left, d.reached);
      data_[succ] = d;
      ++result_.stats.evaluations;
      const int w = novelty_.evaluate(d.partition, child_facts,
                                      d.partition == parent.partition ? &new_facts : nullptr);
      space_.status[succ] = NodeStatus::kOpen;
      push(succ, w);
    }
  }
  // Only relaxed dead ends (proofs) were pruned: the whole reachable space was searched.
  return finish(SearchStatus::kUnsolvable);
}

}  // namespace

SearchResult bfws_search(const GroundTask& task, const BfwsConfig& config, const Limits& limits) {
  try {
    return guard_setup([&] {
      Bfws search(task, config, limits);
      return search.run();
    });
  } catch (const std::bad_alloc&) {
    SearchResult result;
    result.status = SearchStatus::kMemoryLimit;
    result.stats.peak_memory_kb = peak_rss_kb();
    return result;
  }
}

}  // namespace flax::search
