// The portfolio: members on threads, the first answer on the virtual clock wins (contract in
// include/flax/portfolio.hpp).
#include "flax/portfolio.hpp"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>

#include "flax/work_meter.hpp"

namespace flax {

namespace {

std::string member_name(const MethodOptions& options) {
  return std::string(to_string(options.method)) + "/" + options.engine;
}

bool same_member(const MethodOptions& a, const MethodOptions& b) {
  if (a.method != b.method || a.engine != b.engine) return false;
  if (a.method == Method::kPure) return true;
  return a.initial_threshold == b.initial_threshold && a.threshold_decay == b.threshold_decay;
}

}  // namespace

int default_threads() {
  // The cores this process may run on (taskset, a Slurm or container cpuset), at most the
  // machine's; std::thread::hardware_concurrency() alone counts the machine's.
  unsigned cores = std::thread::hardware_concurrency();
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) == 0) {
    const int count = CPU_COUNT(&allowed);
    if (count > 0 && (cores == 0 || static_cast<unsigned>(count) < cores)) {
      cores = static_cast<unsigned>(count);
    }
  }
  return cores == 0 ? 1 : static_cast<int>(std::min(cores, 64u));
}

std::vector<PortfolioMember> portfolio_members(const MethodOptions& chosen, int threads) {
  std::vector<PortfolioMember> candidates;
  candidates.push_back({member_name(chosen), chosen});
  MethodOptions pure = chosen;
  pure.method = Method::kPure;
  candidates.push_back({member_name(pure), pure});
  // An optimal engine was asked for: no satisficing member may answer instead.
  const bool optimal = chosen.engine.rfind("astar-", 0) == 0;
  if (!optimal) {
    MethodOptions other_engine = pure;
    other_engine.engine = chosen.engine == "gbfs-ff" ? "lama-first" : "gbfs-ff";
    candidates.push_back({member_name(other_engine), other_engine});
  }
  if (chosen.method != Method::kPure) {
    MethodOptions schedule = chosen;
    schedule.initial_threshold = 0.5;
    schedule.threshold_decay = 0.7;
    candidates.push_back({member_name(schedule) + "/schedule-2", schedule});
  }
  std::vector<PortfolioMember> members;
  for (PortfolioMember& candidate : candidates) {
    if (static_cast<int>(members.size()) >= std::max(threads, 1)) break;
    const bool duplicate = std::any_of(members.begin(), members.end(), [&](const auto& m) {
      return same_member(m.options, candidate.options);
    });
    if (!duplicate) members.push_back(std::move(candidate));
  }
  // A pure member searches the full task from the start: flax's probe, and the full task
  // alongside the last pruned step, would only repeat it.
  const bool has_pure = std::any_of(members.begin(), members.end(), [](const auto& m) {
    return m.options.method == Method::kPure;
  });
  if (has_pure) {
    for (PortfolioMember& member : members) {
      member.options.probe_nodes = 0;
      member.options.full_task_alongside = false;
      member.options.full_task_alongside_above = 0;
    }
  }
  // The virtual clock needs each member's work to be the same on every run. The exhaustive
  // check's blind search and its projection proof stop at a share of the attempt's time left (a
  // wall-clock cap that binds on ordinary tasks, so the work a member counts, and with it the
  // winner, varied between runs: 6 of 219 MazeNamo tasks); in a portfolio they keep only their
  // node and state caps and the attempt's own deadline.
  if (members.size() > 1) {
    for (PortfolioMember& member : members) {
      member.options.exhaustive_check.share = 1.0;
      member.options.exhaustive_check.projection_share = 1.0;
    }
  }
  return members;
}

namespace {

// An answer ends the race on the virtual clock: a plan (valid on the full task), a proof that the
// full task is unsolvable, or an error. A pruned method's "unsolvable" without its fallback is no
// proof (its last step searched a subset), so it is no answer.
bool proves_unsolvable(const MethodResult& result) {
  if (result.status != SearchStatus::kUnsolvable || result.steps.empty()) return false;
  const StepReport& last = result.steps.back();
  return last.objects >= result.objects_total && last.step != StepKind::kRelax;
}

}  // namespace

PortfolioResult run_portfolio(const LiftedTask& task,
                              const std::vector<PortfolioMember>& members) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto since_start = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  PortfolioResult out;
  const size_t n = members.size();
  out.members.resize(n);
  // The virtual clock (flax/work_meter.hpp): the smallest work_key() of an answer so far.
  std::atomic<uint64_t> bound{std::numeric_limits<uint64_t>::max()};
  std::vector<std::unique_ptr<WorkMeter>> meters;
  for (size_t i = 0; i < n; ++i) {
    auto meter = std::make_unique<WorkMeter>();
    meter->member = i;
    if (n > 1) {
      meter->bound = &bound;
      meter->stop = std::stop_source();
    }
    meters.push_back(std::move(meter));
  }
  std::vector<std::exception_ptr> errors(n);
  std::vector<std::optional<uint64_t>> answered_at(n);  // the work_key() of each answer
  std::mutex mutex;
  auto run_member = [&](size_t i) {
    WorkMeter& meter = *meters[i];
    MethodOptions options = members[i].options;
    if (n > 1) options.stop = meter.stop.get_token();
    MethodResult result;
    std::exception_ptr error;
    {
      ScopedWorkMeter scoped(&meter);
      try {
        if (members[i].prepare) members[i].prepare(options);
        result = run_method(task, options);
      } catch (...) {
        error = std::current_exception();
      }
    }
    const uint64_t work = meter.count.load(std::memory_order_relaxed);
    const bool answer = error || result.plan || proves_unsolvable(result);
    std::lock_guard<std::mutex> lock(mutex);
    PortfolioMemberResult& slot = out.members[i];
    slot.name = members[i].name;
    slot.work = work;
    slot.finished_at = since_start();
    slot.stopped = !answer && meter.stop.stop_possible() && meter.stop.stop_requested();
    slot.result = std::move(result);
    errors[i] = error;
    if (!answer) return;
    const uint64_t key = work_key(work, i);
    answered_at[i] = key;
    if (key < bound.load(std::memory_order_acquire)) bound.store(key, std::memory_order_release);
    // The members already past the answer cannot win: they stop now, whatever they are doing;
    // the others run on until their own count passes it (WorkMeter::add) or they end.
    for (size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      if (work_key(meters[j]->count.load(std::memory_order_relaxed), j) >
          bound.load(std::memory_order_acquire)) {
        meters[j]->stop.request_stop();
      }
    }
  };
  if (n == 1) {
    run_member(0);
  } else {
    std::vector<std::thread> threads;
    threads.reserve(n);
    for (size_t i = 0; i < n; ++i) threads.emplace_back(run_member, i);
    for (std::thread& thread : threads) thread.join();
  }
  // The winner: the answer with the smallest (work, member index); the same on every run.
  std::optional<size_t> first;
  for (size_t i = 0; i < n; ++i) {
    if (answered_at[i] && (!first || *answered_at[i] < *answered_at[*first])) first = i;
  }
  if (first && errors[*first]) std::rethrow_exception(errors[*first]);
  if (first && out.members[*first].result.plan) {
    out.winner = first;
    out.result = out.members[*first].result;
  } else if (first) {
    out.result = out.members[*first].result;  // the proof that the full task is unsolvable
  } else {
    out.result = out.members[0].result;
  }
  out.seconds = since_start();
  return out;
}

}  // namespace flax
