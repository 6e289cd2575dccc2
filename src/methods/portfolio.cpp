// The portfolio: members on threads, the first valid plan wins (contract in
// include/flax/portfolio.hpp).
#include "flax/portfolio.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <stop_token>
#include <thread>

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
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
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
    }
  }
  return members;
}

PortfolioResult run_portfolio(const LiftedTask& task,
                              const std::vector<PortfolioMember>& members) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  PortfolioResult out;
  out.members.resize(members.size());
  if (members.size() == 1) {
    out.members[0].name = members[0].name;
    MethodOptions options = members[0].options;
    if (members[0].prepare) members[0].prepare(options);
    out.members[0].result = run_method(task, options);
  } else {
    std::stop_source stop;
    std::mutex mutex;
    std::vector<std::exception_ptr> errors(members.size());
    std::vector<std::thread> threads;
    threads.reserve(members.size());
    for (size_t i = 0; i < members.size(); ++i) {
      threads.emplace_back([&, i] {
        MethodOptions options = members[i].options;
        options.stop = stop.get_token();
        try {
          if (members[i].prepare) members[i].prepare(options);
          MethodResult result = run_method(task, options);
          std::lock_guard<std::mutex> lock(mutex);
          out.members[i].stopped = stop.stop_requested() && !result.plan &&
                                   result.status == SearchStatus::kTimeLimit;
          out.members[i].result = std::move(result);
        } catch (...) {
          errors[i] = std::current_exception();
        }
        if (errors[i] || out.members[i].result.plan) stop.request_stop();
      });
    }
    for (std::thread& thread : threads) thread.join();
    for (const std::exception_ptr& error : errors) {
      if (error) std::rethrow_exception(error);
    }
    for (size_t i = 0; i < members.size(); ++i) out.members[i].name = members[i].name;
  }
  // The tie rule: the lowest index among the members that returned a plan.
  for (size_t i = 0; i < out.members.size(); ++i) {
    if (out.members[i].result.plan) {
      out.winner = i;
      break;
    }
  }
  if (out.winner) {
    out.result = out.members[*out.winner].result;
  } else {
    out.result = out.members[0].result;
    for (const PortfolioMemberResult& member : out.members) {
      if (member.result.status == SearchStatus::kUnsolvable) {
        out.result = member.result;
        break;
      }
    }
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace flax
