// The five methods as policies over restrict / relax / complement / solve.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <numeric>
#include <thread>

#include <fmt/format.h>

#include "flax/errors.hpp"
#include "flax/expansion_hook.hpp"
#include "flax/ground_restrict.hpp"
#include "flax/methods.hpp"

namespace flax {

const char* to_string(Method method) {
  switch (method) {
    case Method::kPure: return "pure";
    case Method::kPloi: return "ploi";
    case Method::kPloiComp: return "ploi+comp";
    case Method::kPloiRelax: return "ploi+relax";
    case Method::kFlax: return "flax";
  }
  return "?";
}

const std::vector<Method>& all_methods() {
  static const std::vector<Method> methods = {Method::kPure, Method::kPloi, Method::kPloiComp,
                                              Method::kPloiRelax, Method::kFlax};
  return methods;
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (Method m : all_methods()) names.push_back(to_string(m));
  return names;
}

std::string method_list_text() {
  std::string text;
  const std::vector<Method>& methods = all_methods();
  for (size_t i = 0; i < methods.size(); ++i) {
    if (i > 0) text += i + 1 == methods.size() ? " or " : ", ";
    text += to_string(methods[i]);
  }
  return text;
}

Method parse_method(const std::string& name) {
  for (Method m : all_methods()) {
    if (name == to_string(m)) return m;
  }
  throw FlaxError(ExitCode::kUsage,
                  fmt::format("unknown method '{}', expected {}", name, method_list_text()));
}

namespace {

using Clock = std::chrono::steady_clock;

// Without a budget the intermediate steps still need boundaries; they are placed as if the budget
// were this long, and the last step runs unbounded.
constexpr double kNominalBudgetSeconds = 60.0;
constexpr double kThresholdFloor = 1e-6;

bool is_budget_status(SearchStatus status) {
  return status == SearchStatus::kTimeLimit || status == SearchStatus::kMemoryLimit;
}

// Two attempts taking turns on one core (MethodOptions::full_task_alongside): side 0 and side 1
// each run on their own thread, and only the side whose turn it is runs; through its expansion
// hook a side hands the turn over every `quantum` expansions and waits for it to come back. A
// side that ends hands the turn over for good, and the other then runs alone. Side 0 starts.
// The hand-overs are counted in expansions or in search work (MethodOptions::alongside_turns),
// both deterministic, so which side finishes first does not depend on time.
class Turns {
 public:
  Turns(int64_t quantum, bool by_work) : by_work_(by_work) {
    quantum_[0] = quantum_[1] = std::max<int64_t>(quantum, 1);
  }

  // `side`'s thread counts its work from here (by_work; called by that thread before its
  // search starts, so work it did before does not count).
  void start(int side) { last_[side] = search_work_done(); }

  // `side`'s turns from its next one on. Called by the other side during its own turn (so
  // `side` is waiting and the change falls at the same expansion on every run).
  void set_quantum(int side, int64_t quantum) {
    std::lock_guard lock(mutex_);
    quantum_[side] = std::max<int64_t>(quantum, 1);
  }

  // Blocks until it is `side`'s turn (or the other side has ended).
  void wait_for(int side) {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return turn_ == side || ended_[1 - side]; });
  }

  // `side`'s expansion hook. count_[side] is only touched by its own thread.
  void tick(int side) {
    uint64_t units = 1;
    if (by_work_) {
      const uint64_t now = search_work_done();
      units = now - last_[side];
      last_[side] = now;
    }
    count_[side] += static_cast<int64_t>(units);
    if (count_[side] < quantum_[side].load(std::memory_order_relaxed)) return;
    count_[side] = 0;
    std::unique_lock lock(mutex_);
    if (ended_[1 - side]) return;
    turn_ = 1 - side;
    ready_.notify_all();
    ready_.wait(lock, [&] { return turn_ == side || ended_[1 - side]; });
  }

  // `side` is done: the other runs alone from now on.
  void end(int side) {
    std::lock_guard lock(mutex_);
    ended_[side] = true;
    turn_ = 1 - side;
    ready_.notify_all();
  }

 private:
  std::atomic<int64_t> quantum_[2];
  std::mutex mutex_;
  std::condition_variable ready_;
  int turn_ = 0;
  bool ended_[2] = {false, false};
  const bool by_work_;
  int64_t count_[2] = {0, 0};    // each touched by its own side's thread only
  uint64_t last_[2] = {0, 0};    // search_work_done() at the side's last tick (by_work)
};

bool turns_by_work(const MethodOptions& options) {
  return options.alongside_turns == MethodOptions::TurnMeasure::kWork;
}

// One turn's length: expansions or work units (MethodOptions::alongside_turns).
int64_t turn_quantum(const MethodOptions& options) {
  return std::max<int64_t>(
      turns_by_work(options) ? options.alongside_work_quantum : options.alongside_quantum, 1);
}

class MethodRun {
 public:
  MethodRun(const LiftedTask& task, const MethodOptions& options)
      : task_(task), options_(options), start_(Clock::now()),
        in_set_(task.num_objects(), 0) {
    result_.objects_total = task.num_objects();
    budget_ = (options.time_limit > 0 ? Deadline::in_seconds(options.time_limit) : Deadline())
                  .with_stop(options.stop);
  }

  MethodResult run() {
    check_inputs();
    if (options_.method == Method::kFlax && probe()) {
      result_.seconds = elapsed();
      if (!result_.plan && !done_) result_.status = last_status_;
      return std::move(result_);
    }
    // The full task beside the whole pipeline (full_task_from_step1): on its own thread, taking
    // turns with this one; `beside` ends it (stops it, waits for it) on every way out.
    BesideGuard beside(*this);
    pipeline();
    beside.finish();
    result_.seconds = elapsed();
    if (!result_.plan && !done_) result_.status = last_status_;
    return std::move(result_);
  }

 private:
  void pipeline() {
    switch (options_.method) {
      case Method::kPure:
        attempt_full(StepKind::kFull);
        break;
      case Method::kPloi:
        ploi_phase(budget_);
        break;
      case Method::kPloiComp:
        if (!ploi_phase(boundary(options_.step2_fraction)) && !finished()) {
          weigh_full_side();
          complement_phase();
        }
        break;
      case Method::kPloiRelax:
        if (!ploi_phase(boundary(step1_end_fraction(options_.step1_fraction))) && !finished()) {
          weigh_full_side();
          if (relax_phase(boundary(options_.step2_fraction)) || finished()) break;
          if (rough_plan_failed_ && !options_.fallback) break;
          final_attempt(StepKind::kEnhanced, set_ids(), {});
        }
        break;
      case Method::kFlax:
        if (!ploi_phase(step1_deadline(), cut_step1()) && !finished()) {
          weigh_full_side();
          if (relax_phase(boundary(options_.step2_fraction)) || finished()) break;
          if (rough_plan_failed_ && !options_.fallback) break;
          complement_phase();
        }
        break;
    }
  }

  // Step 1 ended without a plan: the full side beside the pipeline gets its bigger turns
  // (MethodOptions::full_task_weight). This thread holds the turn here.
  void weigh_full_side() { weigh_full_side(options_.full_task_weight); }
  void weigh_full_side(double weight) {
    if (!beside_) return;
    const double quantum = static_cast<double>(turn_quantum(options_)) * weight;
    beside_->turns.set_quantum(1, static_cast<int64_t>(std::clamp(quantum, 1.0, 1e15)));
  }

  // The full side beside the whole pipeline (MethodOptions::full_task_from_step1).
  struct Beside {
    explicit Beside(const MethodOptions& options)
        : turns(turn_quantum(options), turns_by_work(options)) {}
    Turns turns;               // side 0: the pipeline (this thread), side 1: the full task
    std::stop_source stop;     // either side's plan (or the full task's proof) ends the other
    StepReport report;
    SolveResult outcome;
    bool ran = false;
    double ended_at = 0.0;
    std::exception_ptr error;
    std::thread thread;
  };

  class BesideGuard {
   public:
    explicit BesideGuard(MethodRun& run) : run_(run) {
      const MethodOptions& o = run.options_;
      if (!o.fallback || !o.full_task_alongside || !o.full_task_from_step1 ||
          o.method == Method::kPure || run.finished()) {
        return;
      }
      run.beside_ = std::make_unique<Beside>(o);
      Beside& side = *run.beside_;
      run.weigh_full_side(o.full_task_weight_step1);
      forward_.emplace(o.stop, Forward{&side.stop});
      run.budget_ = run.budget_.with_stop(side.stop.get_token());
      side.report.step = StepKind::kFallback;
      side.thread = std::thread([&run, &side] { run.run_beside(side); });
      side.turns.start(0);
      hook_.emplace([&side] { side.turns.tick(0); });
    }
    ~BesideGuard() { finish(); }
    BesideGuard(const BesideGuard&) = delete;
    BesideGuard& operator=(const BesideGuard&) = delete;

    // The pipeline is done: the full side runs alone (or stops, if the pipeline has a plan);
    // waits for it and records its attempt.
    void finish() {
      if (!run_.beside_ || finished_) return;
      finished_ = true;
      Beside& side = *run_.beside_;
      hook_.reset();
      if (run_.result_.plan || run_.done_ || std::uncaught_exceptions() > 0) side.stop.request_stop();
      side.turns.end(0);
      side.thread.join();
      if (std::uncaught_exceptions() > 0) return;
      if (side.error) std::rethrow_exception(side.error);
      if (!side.ran) return;
      if (side.outcome.grounding.partial || side.outcome.grounding.rounds > 1) {
        std::vector<ObjectId> all(run_.task_.num_objects());
        std::iota(all.begin(), all.end(), ObjectId{0});
        run_.too_big_.push_back(all);
      }
      if (run_.result_.plan) {
        side.outcome.plan_on_full.reset();
      } else {
        std::fill(run_.in_set_.begin(), run_.in_set_.end(), 1);
      }
      run_.record(std::move(side.report), side.outcome, side.ended_at);
    }

   private:
    struct Forward {
      std::stop_source* stop;
      void operator()() const { stop->request_stop(); }
    };
    MethodRun& run_;
    std::optional<std::stop_callback<Forward>> forward_;
    std::optional<ScopedExpansionHook> hook_;
    bool finished_ = false;
  };

  // The full side's thread: waits for its first turn, then the full task until the budget.
  void run_beside(Beside& side) {
    try {
      side.turns.wait_for(1);
      const Deadline deadline = budget_;
      if (!deadline.expired()) {
        side.ran = true;
        side.report.started_at = elapsed();
        side.turns.start(1);
        ScopedExpansionHook hook([&side] { side.turns.tick(1); });
        std::vector<ObjectId> all(task_.num_objects());
        std::iota(all.begin(), all.end(), ObjectId{0});
        side.outcome = solve_set(all, deadline, side.report);
        side.ended_at = elapsed();
        if (side.outcome.plan_on_full || side.outcome.status == SearchStatus::kUnsolvable) {
          side.stop.request_stop();
        }
      }
    } catch (...) {
      side.error = std::current_exception();
      side.stop.request_stop();
    }
    side.turns.end(1);
  }

  void check_inputs() const {
    Method m = options_.method;
    if (!(options_.threshold_decay > 0 && options_.threshold_decay < 1)) {
      throw FlaxError(ExitCode::kUsage, "the threshold decay must lie strictly between 0 and 1");
    }
    if (m != Method::kPure && !options_.model && !options_.scorer) {
      throw FlaxError(ExitCode::kUsage,
                      fmt::format("method {} needs an importance model (--model)", to_string(m)));
    }
    if ((m == Method::kPloiRelax || m == Method::kFlax) && !options_.relaxation_rules) {
      throw FlaxError(ExitCode::kUsage, fmt::format("method {} needs relaxation rules "
                                                    "(--relax-rules)", to_string(m)));
    }
    if ((m == Method::kPloiComp || m == Method::kFlax) && !options_.complementary_rules) {
      throw FlaxError(ExitCode::kUsage, fmt::format("method {} needs complementary rules "
                                                    "(--comp-rules)", to_string(m)));
    }
  }

  // `pruned`: the attempt searches the subtask of a pruned object set (not the full task or its
  // rule-relaxed version), where MethodOptions::goal_dead_ends kPrunedSets applies.
  SearchOptions search_options(const Deadline& deadline, bool pruned = false) const {
    SearchOptions search;
    search.deadline = deadline;
    search.engine = options_.engine;
    search.prune_goal_dead_ends =
        options_.goal_dead_ends == MethodOptions::GoalDeadEnds::kAll ||
        (pruned && options_.goal_dead_ends == MethodOptions::GoalDeadEnds::kPrunedSets);
    search.memory_limit_mb = options_.memory_limit_mb;
    search.node_limit = options_.node_limit;
    if (probing_) {
      search.node_limit = search.node_limit > 0 ? std::min(search.node_limit, options_.probe_nodes)
                                                : options_.probe_nodes;
    }
    return search;
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  // The deadline `fraction` of the budget after the start (never later than the budget).
  Deadline boundary(double fraction) const {
    double budget = options_.time_limit > 0 ? options_.time_limit : kNominalBudgetSeconds;
    auto end = start_ + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(budget * fraction));
    Deadline step = budget_.at(end);
    return budget_.unlimited() || step.end() < budget_.end() ? step : budget_;
  }

  std::vector<ObjectId> set_ids() const {
    std::vector<ObjectId> ids;
    for (ObjectId o = 0; o < task_.num_objects(); ++o) {
      if (in_set_[o]) ids.push_back(o);
    }
    return ids;
  }

  bool set_is_full() const {
    return std::all_of(in_set_.begin(), in_set_.end(), [](char c) { return c != 0; });
  }

  // Adds `object` to the working set; records why when it is new.
  void add(ObjectId object, std::string reason, std::vector<AddedObject>* added) {
    if (in_set_[object]) return;
    in_set_[object] = 1;
    if (added) added->push_back({task_.object_names[object], std::move(reason)});
  }

  // Runs one attempt on `objects` (ids of the full task). Returns true when it produced a plan
  // valid on the full task (which then becomes the result).
  bool attempt(StepKind step, const std::vector<ObjectId>& objects,
               const Deadline& deadline, std::vector<AddedObject> added,
               std::optional<double> threshold) {
    StepReport report;
    report.step = step;
    report.started_at = elapsed();
    report.threshold = threshold;
    report.added = std::move(added);
    SolveResult outcome;
    if (static_cast<int>(objects.size()) >= task_.num_objects()) {
      report.objects = task_.num_objects();
      if (full_grounding_ && full_grounding_->complete()) {
        report.derived_grounding = true;
        outcome = solve(full_grounding_->ground_full(deadline), task_, task_,
                        search_options(deadline), {});
      } else {
        outcome = solve(task_, task_, search_options(deadline), grounding_for(objects));
      }
    } else {
      LiftedTask subtask = task_.restrict(objects);
      report.objects = subtask.num_objects();
      if (reuses_grounding()) {
        GroundingResult grounded = ground_restriction(subtask, deadline, report);
        outcome = solve(std::move(grounded), subtask, task_, search_options(deadline, true),
                        options_.exhaustive_check);
      } else {
        outcome = solve(subtask, task_, search_options(deadline, true), grounding_for(objects),
                        options_.exhaustive_check);
      }
    }
    // A round that cut means the exploration passed auto's threshold (grounding.rounds counts a
    // timed-out later round too; a timed-out first round proves nothing).
    if (outcome.grounding.partial || outcome.grounding.rounds > 1) too_big_.push_back(objects);
    report.decided_by_check = outcome.decided_by_check;
    return record(std::move(report), outcome);
  }

  // The policy of an attempt on `objects` (sorted ids of the full task): auto's capped
  // whole-task attempt is skipped where the set contains one whose exploration already passed
  // the threshold (relaxed reachability only grows with objects; issue 19: at 50x50 each PLOI,
  // complement and fallback step paid the capped 600,000-instance exploration again).
  GroundingPolicy grounding_for(const std::vector<ObjectId>& objects) const {
    GroundingPolicy policy = options_.grounding;
    for (const std::vector<ObjectId>& known : too_big_) {
      if (std::includes(objects.begin(), objects.end(), known.begin(), known.end())) {
        policy.known_too_big = true;
      }
    }
    if (cut_deadline_) {
      policy.cut_deadline = *cut_deadline_;
      policy.cut_deadline_now = !too_big_.empty();
    }
    if (focus_steps_ && policy.focus_objects.empty()) policy.focus_objects = focus_names();
    if (focus_steps_ && policy.cut_search_memory_mb <= 0) {
      policy.cut_search_memory_mb = options_.last_step_search_memory_mb;
    }
    if (focus_steps_) policy.round_share = options_.last_step_round_share;
    return policy;
  }

  // The focus objects of the last steps' cut rounds (GroundingPolicy::focus_objects; issue 19):
  // what the pipeline already knows is relevant: the goal's objects, the rough plan's and those
  // the complementary rules added for it. (The GNN's best objects are not among them: at 50x50
  // the ~600 objects it scores above 0.81 are cells all over the maze, and with them a first,
  // additive version of the focused order no longer reached maze 16's goal within the cap;
  // docs/grounding.md.)
  std::vector<std::string> focus_names() const {
    std::vector<char> focus(task_.num_objects(), 0);
    for (ObjectId o : task_.goal_objects()) focus[o] = 1;
    for (ObjectId o : rough_plan_objects_) focus[o] = 1;
    for (ObjectId o : rule_objects_) focus[o] = 1;
    std::vector<std::string> names;
    for (ObjectId o = 0; o < task_.num_objects(); ++o) {
      if (focus[o]) names.push_back(task_.object_names[o]);
    }
    return names;
  }

  // The first restriction is grounded on its own (a task solved at once never pays for the full
  // exploration); from the second on, the full task is explored once and each restriction
  // derived from it. The exploration's time is counted in the attempt that ran it.
  // Deriving restrictions works on a complete full grounding only, so partial grounding (forced,
  // or chosen by auto for a large task) grounds each restriction on its own.
  bool reuses_grounding() const {
    return options_.reuse_grounding && options_.grounding.mode == GroundingMode::kFull;
  }

  GroundingResult ground_restriction(const LiftedTask& subtask, const Deadline& deadline,
                                     StepReport& report) {
    ++restricted_attempts_;
    double exploration_seconds = 0.0;
    if (options_.reuse_grounding && restricted_attempts_ >= 2 && !full_grounding_) {
      full_grounding_ = std::make_unique<FullGrounding>(task_, deadline);
      exploration_seconds = full_grounding_->exploration_seconds();
    }
    if (!full_grounding_ || !full_grounding_->complete()) return ground(subtask, deadline);
    report.derived_grounding = true;
    GroundingResult grounded = full_grounding_->ground_restriction(subtask, deadline);
    grounded.stats.seconds += exploration_seconds;
    return grounded;
  }

  // Nothing left to do: a plan or a proof ended the call, or its budget is spent (its deadline
  // passed, or a portfolio's stop arrived: the later steps would only set up work they cannot
  // start, which a stopped member must not make the winner wait for).
  bool finished() const { return done_ || budget_.expired(); }

  bool record(StepReport report, SolveResult& outcome,
              std::optional<double> ended_at = std::nullopt) {
    report.seconds = ended_at.value_or(elapsed()) - report.started_at;
    report.ground_seconds = outcome.grounding.seconds;
    report.status = outcome.status;
    report.detail = outcome.detail;
    report.grounding = outcome.grounding;
    report.search = outcome.search;
    report.plan_valid_on_full = outcome.plan_on_full.has_value();
    last_status_ = outcome.status;
    bool full = report.objects >= task_.num_objects() && report.step != StepKind::kRelax;
    result_.steps.push_back(std::move(report));
    if (options_.on_step) options_.on_step(result_.steps.back());
    if (outcome.plan_on_full) {
      result_.plan = std::move(outcome.plan_on_full);
      result_.status = SearchStatus::kSolved;
      result_.plan_cost = outcome.cost;
      result_.final_objects = set_ids();
      done_ = true;
      return true;
    }
    // The full task itself proved unsolvable: nothing any method can do.
    if (full && outcome.status == SearchStatus::kUnsolvable) {
      result_.status = SearchStatus::kUnsolvable;
      done_ = true;
    }
    return false;
  }

  void attempt_full(StepKind step) {
    std::fill(in_set_.begin(), in_set_.end(), 1);
    attempt(step, set_ids(), probing_ ? boundary(options_.probe_share) : budget_, {},
            std::nullopt);
  }

  // The probe (MethodOptions::probe_nodes): the full task, few expansions, before any scoring.
  // Returns true when it ended the call (a plan, or the full task proved unsolvable).
  bool probe() {
    if (finished()) return true;
    if (options_.probe_nodes <= 0 || task_.num_objects() > options_.probe_max_objects) {
      return false;
    }
    probing_ = true;
    attempt_full(StepKind::kFull);
    probing_ = false;
    std::fill(in_set_.begin(), in_set_.end(), 0);
    return finished();
  }

  // Step 1's end once one of its attempts was cut (MethodOptions::cut_step1_fraction): none
  // when the fraction is not below step1_fraction.
  std::optional<Deadline> cut_step1() const {
    double f = options_.cut_step1_fraction;
    if (!(f > 0) || f >= options_.step1_fraction) return std::nullopt;
    return boundary(step1_end_fraction(f));
  }

  // Step 1's end: step1_fraction of B, or cut_step1_fraction on a task of more than
  // large_task_objects objects.
  Deadline step1_deadline() const {
    auto cut = cut_step1();
    if (cut && options_.large_task_objects > 0 &&
        task_.num_objects() > options_.large_task_objects) {
      return *cut;
    }
    return boundary(step1_end_fraction(options_.step1_fraction));
  }

  // Step 1's end as a fraction of B: `fraction`, or, with the full task beside from step 1 and
  // MethodOptions::step1_on_pipeline_share, the point where the pipeline has had `fraction` x B
  // of the core at its share 1 / (1 + full_task_weight_step1); never past step 2's boundary.
  double step1_end_fraction(double fraction) const {
    if (!beside_ || !options_.step1_on_pipeline_share) return fraction;
    const double stretched = fraction * (1.0 + std::max(options_.full_task_weight_step1, 0.0));
    return std::max(fraction, std::min(stretched, options_.step2_fraction));
  }

  // PLOI: goal objects plus scores above a falling threshold, until `deadline`, or until
  // `cut_deadline` once an attempt was cut (its cut rounds' searches end by it too). Returns true
  // when solved. Leaves the last set in in_set_.
  bool ploi_phase(const Deadline& deadline, std::optional<Deadline> cut_deadline = std::nullopt) {
    cut_deadline_ = cut_deadline;
    const bool solved = ploi_rounds(deadline);
    cut_deadline_.reset();
    return solved;
  }

  bool ploi_rounds(const Deadline& deadline) {
    if (scores_.empty()) {
      scores_ = options_.scorer ? options_.scorer(task_) : options_.model->score(task_);
      if (static_cast<int>(scores_.size()) != task_.num_objects()) {
        throw FlaxError(ExitCode::kInternal, "object scorer returned the wrong number of scores");
      }
    }
    std::vector<AddedObject> added;
    for (ObjectId o : task_.goal_objects()) add(o, "goal", &added);
    threshold_ = options_.initial_threshold;
    for (ObjectId o = 0; o < task_.num_objects(); ++o) {
      if (scores_[o] > threshold_) add(o, fmt::format("score {:.3f}", scores_[o]), &added);
    }
    auto cut_ended = [this] {
      return cut_deadline_ && !too_big_.empty() && cut_deadline_->expired();
    };
    while (!deadline.expired() && !cut_ended()) {
      if (attempt(StepKind::kPloi, set_ids(), deadline, std::move(added), threshold_)) return true;
      if (done_ || is_budget_status(last_status_) || set_is_full()) return false;
      // Unsolvable, or its plan fails on the full task: lower the threshold until some object
      // not yet in the set passes it.
      added.clear();
      double best_outside = -1.0;
      for (ObjectId o = 0; o < task_.num_objects(); ++o) {
        if (!in_set_[o]) best_outside = std::max(best_outside, scores_[o]);
      }
      while (threshold_ >= best_outside) {
        threshold_ *= options_.threshold_decay;
        // Far below any meaningful score (and before floating point stops shrinking it):
        // admit everything left.
        if (threshold_ < kThresholdFloor) {
          threshold_ = -1.0;
          break;
        }
      }
      for (ObjectId o = 0; o < task_.num_objects(); ++o) {
        if (scores_[o] > threshold_) add(o, fmt::format("score {:.3f}", scores_[o]), &added);
      }
    }
    return false;
  }

  // Step 2: the rough plan of the rule-relaxed full task; its objects join the set.
  bool relax_phase(const Deadline& deadline) {
    StepReport report;
    report.step = StepKind::kRelax;
    report.started_at = elapsed();
    LiftedTask relaxed = options_.relaxation_rules->apply(task_);
    report.objects = relaxed.num_objects();
    // Auto's capped whole-task attempt is skipped once an attempt on the full task's objects was
    // cut: the relaxed task keeps the full task's cells and all but the removed objects, so its
    // exploration passes the threshold too (issue 19: at 50x50 the capped 600,000-instance attempt
    // cost the relax step about 1 s of CPU for a first round of 6,000-11,000 operators). Only a
    // choice of path: a cut round is a sub-task, and the rounds grow to the whole task.
    GroundingPolicy policy = options_.grounding;
    if (!too_big_.empty()) policy.known_too_big = true;
    policy.cut_engine = options_.rough_plan_cut_engine;
    SolveResult outcome = solve(relaxed, task_, search_options(deadline), policy);
    bool have_rough_plan = outcome.plan.has_value();
    std::vector<AddedObject> added;
    if (have_rough_plan) {
      for (const PlanStep& step : outcome.plan->steps) {
        for (ObjectId arg : step.args) {
          auto full_id = task_.find_object(relaxed.object_names[arg]);
          if (full_id) {
            add(*full_id, "rough plan", &added);
            rough_plan_objects_.push_back(*full_id);
          }
        }
      }
    }
    rough_plan_failed_ = !have_rough_plan;
    // Objects the rough plan brings are reported with the next attempt, which searches them.
    pending_added_ = std::move(added);
    // A rough plan that already holds on the full task is a plan.
    return record(std::move(report), outcome);
  }

  void complement_phase() {
    std::vector<AddedObject> added = std::move(pending_added_);
    pending_added_.clear();
    std::vector<ObjectId> before = set_ids();
    for (const auto& [object, rule] : options_.complementary_rules->additions(task_, before)) {
      add(object, "rule " + rule, &added);
      rule_objects_.push_back(object);
    }
    final_attempt(StepKind::kComplement, set_ids(), std::move(added));
  }

  // The last step: the rest of the budget on `objects`; with fallback, the full task after it.
  void final_attempt(StepKind step, const std::vector<ObjectId>& objects,
                     std::vector<AddedObject> added) {
    focus_steps_ = true;
    if (!pending_added_.empty()) {
      added.insert(added.end(), pending_added_.begin(), pending_added_.end());
      pending_added_.clear();
    }
    // With fallback, a pruned last step leaves the full task a reserve (final_fraction).
    const bool pruned = static_cast<int>(objects.size()) < task_.num_objects();
    const bool reserve = options_.fallback && pruned && options_.final_fraction < 1.0;
    const Deadline deadline = reserve ? boundary(options_.final_fraction) : budget_;
    if (beside_) {
      // The full task has been running beside the pipeline since step 1: this step runs until
      // its boundary, and the full task alone after it.
      attempt(step, objects, deadline, std::move(added), std::nullopt);
      return;
    }
    const bool alongside_here =
        options_.full_task_alongside ||
        (options_.full_task_alongside_above > 0 &&
         task_.num_objects() > options_.full_task_alongside_above &&
         task_.num_objects() <= options_.full_task_alongside_up_to);
    if (options_.fallback && pruned && alongside_here) {
      alongside(step, objects, deadline, std::move(added));
      return;
    }
    if (options_.fallback && pruned && options_.full_probe_fraction > 0) {
      // The probe: the full task for full_probe_fraction x B, ending no later than the last step's
      // own boundary.
      const double budget = options_.time_limit > 0 ? options_.time_limit : kNominalBudgetSeconds;
      Deadline probe = boundary(elapsed() / budget + options_.full_probe_fraction);
      if (probe.end() > deadline.end()) probe = deadline;
      std::vector<char> kept = in_set_;
      std::fill(in_set_.begin(), in_set_.end(), 1);
      const bool solved = attempt(StepKind::kFallback, set_ids(), probe, {}, std::nullopt);
      if (solved || done_) return;
      in_set_ = std::move(kept);
      if (last_status_ == SearchStatus::kMemoryLimit || budget_.expired()) return;
    }
    if (attempt(step, objects, deadline, std::move(added), std::nullopt) || done_) return;
    if (!options_.fallback || !pruned || budget_.expired()) return;
    // The pruned step's own time limit (its reserve boundary) hands over to the full task; a
    // memory limit, or the budget itself, ends the call. The memory cap of a cut round is not
    // the memory running out: the full task's rounds keep other instances (its other objects,
    // the focused order), so it gets the time left (issue 19: 50x50 runs ended at 11 s).
    if (last_status_ == SearchStatus::kMemoryLimit && !last_attempt_capped()) return;
    if (is_budget_status(last_status_) && !reserve) return;
    attempt_full(StepKind::kFallback);
  }

  // The last pruned step and the full task taking turns (MethodOptions::full_task_alongside):
  // the pruned attempt on this thread until `pruned_deadline`, the full task on a second thread
  // until the budget, one running at a time. Both attempts are recorded here afterwards, the
  // pruned one first; the full task's as a fallback step (absent when it never got a turn).
  void alongside(StepKind step, const std::vector<ObjectId>& objects,
                 const Deadline& pruned_deadline, std::vector<AddedObject> added) {
    struct Side {
      StepReport report;
      SolveResult outcome;
      bool ran = false;
      double ended_at = 0.0;
      std::exception_ptr error;
    };
    Side sides[2];
    sides[0].report.step = step;
    sides[0].report.added = std::move(added);
    sides[1].report.step = StepKind::kFallback;
    std::vector<ObjectId> all(task_.num_objects());
    std::iota(all.begin(), all.end(), ObjectId{0});
    // Either side's plan (or the full task's proof) stops the other; so does the caller's stop.
    std::stop_source stop;
    std::stop_callback forward(options_.stop, [&stop] { stop.request_stop(); });
    Turns turns(turn_quantum(options_), turns_by_work(options_));
    auto run_side = [&](int i, const std::vector<ObjectId>& set, const Deadline& until) {
      Side& side = sides[i];
      try {
        turns.wait_for(i);
        const Deadline deadline = until.with_stop(stop.get_token());
        if (!deadline.expired()) {
          side.ran = true;
          side.report.started_at = elapsed();
          turns.start(i);
          ScopedExpansionHook hook([&turns, i] { turns.tick(i); });
          side.outcome = solve_set(set, deadline, side.report);
          side.ended_at = elapsed();
          const bool full_proof = i == 1 && side.outcome.status == SearchStatus::kUnsolvable;
          if (side.outcome.plan_on_full || full_proof) stop.request_stop();
        }
      } catch (...) {
        side.error = std::current_exception();
        stop.request_stop();
      }
      turns.end(i);
    };
    std::thread full_side(run_side, 1, std::cref(all), std::cref(budget_));
    run_side(0, objects, pruned_deadline);
    full_side.join();
    for (Side& side : sides) {
      if (side.error) std::rethrow_exception(side.error);
    }
    for (int i = 0; i < 2; ++i) {
      Side& side = sides[i];
      if (!side.ran) continue;
      const std::vector<ObjectId>& set = i == 0 ? objects : all;
      if (side.outcome.grounding.partial || side.outcome.grounding.rounds > 1) {
        too_big_.push_back(set);
      }
      side.report.decided_by_check = side.outcome.decided_by_check;
      if (!result_.plan) {
        if (i == 0) {
          in_set_.assign(task_.num_objects(), 0);
          for (ObjectId o : objects) in_set_[o] = 1;
        } else {
          std::fill(in_set_.begin(), in_set_.end(), 1);
        }
      }
      // A plan already taken (the other side's) is kept: record() ends the call on the first.
      if (result_.plan) side.outcome.plan_on_full.reset();
      record(std::move(side.report), side.outcome, side.ended_at);
    }
  }

  // One attempt's solve() on `objects`, touching nothing of this object but `report` (the
  // alongside sides run on two threads). No derived grounding.
  SolveResult solve_set(const std::vector<ObjectId>& objects, const Deadline& deadline,
                        StepReport& report) const {
    if (static_cast<int>(objects.size()) >= task_.num_objects()) {
      report.objects = task_.num_objects();
      return solve(task_, task_, search_options(deadline), grounding_for(objects));
    }
    LiftedTask subtask = task_.restrict(objects);
    report.objects = subtask.num_objects();
    return solve(subtask, task_, search_options(deadline, true), grounding_for(objects),
                 options_.exhaustive_check);
  }

  // The last attempt ended at the memory cap of a cut round (not at the memory itself).
  bool last_attempt_capped() const {
    return !result_.steps.empty() && result_.steps.back().grounding.capped &&
           result_.steps.back().grounding.partial;
  }

  const LiftedTask& task_;
  const MethodOptions& options_;
  Clock::time_point start_;
  Deadline budget_;
  std::vector<char> in_set_;
  std::vector<double> scores_;
  double threshold_ = 0.0;
  bool done_ = false;
  bool probing_ = false;  // the probe's attempt is running (its node limit applies)
  bool rough_plan_failed_ = false;
  std::vector<AddedObject> pending_added_;
  std::vector<ObjectId> rough_plan_objects_;  // of the full task
  std::vector<ObjectId> rule_objects_;        // the complementary rules' additions
  std::optional<Deadline> cut_deadline_;  // step 1's end once an attempt was cut, while it runs
  bool focus_steps_ = false;  // the last steps run: their cut rounds get the focus objects
  int restricted_attempts_ = 0;
  std::unique_ptr<FullGrounding> full_grounding_;
  std::vector<std::vector<ObjectId>> too_big_;  // object sets whose exploration passed auto's cap
  std::unique_ptr<Beside> beside_;  // the full task beside the whole pipeline, when running
  SearchStatus last_status_ = SearchStatus::kTimeLimit;
  MethodResult result_;
};

}  // namespace

StepRecord to_record(const StepReport& step) {
  StepRecord record;
  record.step = step.step;
  record.objects = step.objects;
  record.threshold = step.threshold;
  record.started_at = step.started_at;
  record.seconds = step.seconds;
  record.ground_seconds = step.ground_seconds;
  record.status = step.status;
  record.plan_valid_on_full = step.plan_valid_on_full;
  record.operators = step.grounding.operators;
  record.expansions = step.search.expansions;
  record.work = step.search.work;
  if (step.search.goal_dead_ends > 0) record.goal_dead_ends = step.search.goal_dead_ends;
  record.added = step.added;
  if (step.decided_by_check) record.decided_by_check = true;
  if (step.derived_grounding) record.derived_grounding = true;
  return record;
}

MethodResult run_method(const LiftedTask& task, const MethodOptions& options) {
  return MethodRun(task, options).run();
}

}  // namespace flax
