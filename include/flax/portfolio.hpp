// Portfolio: several methods on one task at once, one thread each, under one deadline; the
// first answer on a virtual clock of counted work wins (deterministic), and the others stop.
//
// Members (portfolio_members(), for `flax plan --threads N`): the chosen method and engine
// first; then `pure` with the same engine (the full task: it wins where pruning only costs
// time); then `pure` with the other satisficing engine (gbfs-ff, or lama-first when the chosen
// engine is gbfs-ff; none when the chosen engine is optimal, astar-*); then, for a learned method, the same method with a second importance
// schedule (threshold 0.5, decay 0.7: larger sets sooner). N members at most, and never two
// alike, so N above the number of distinct members runs that many. With a pure member, no
// member probes (MethodOptions::probe_nodes = 0): the pure member is the probe. With several
// members, the exhaustive check keeps only its node and state caps (ExhaustiveCheck::share and
// projection_share 1: no wall-clock share, so that each member's work count is deterministic).
//
// Contract:
// - Every member is its prepare hook, if any, then run_method() (flax/methods.hpp) with a stop
//   token of its own added; the deadline, the memory limit and the node limit are each member's
//   own options (the memory limit is the process's: members share it). Every member polls its
//   stop where it polls its deadline (grounding, every engine).
// - The virtual clock (flax/work_meter.hpp): each member counts its work (grounding's loops,
//   engine set-up, expansions weighted by the task's size, GNN scoring) on a meter of its own.
//   An answer is a plan (valid on the full task: run_method's contract), a proof that the full
//   task is unsolvable, or an exception. A member that answers at work count w does not win at
//   once: every other member runs on until its own count passes w (then it stops: it can no
//   longer answer sooner) or it ends; members already past w stop at once. The winner is the
//   answer with the smallest (work count, member index). Work counts are deterministic, so the
//   winner, and with it the plan, does not depend on timing, the machine or its load: only
//   where a wall-clock limit ends a member (its budget, its slices) can it change, as with one
//   thread. The cost: the call returns when the last member has passed the winner's count, not
//   when the first plan arrives (docs/methods.md, "Determinism").
// - When no member answers: the status of member 0 (the chosen method) is the result's.
// - The winner's exception, if the winner is one, is rethrown after every member stopped; a
//   member's exception after the winner's answer is ignored (it could not have come first).
// - With one member this is run_method() itself, bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flax/lifted_task.hpp"
#include "flax/methods.hpp"

namespace flax {

struct PortfolioMember {
  std::string name;        // "flax/lama-first", "pure/gbfs-ff", "flax/lama-first/schedule-2"
  MethodOptions options;
  // Optional: run on the member's own thread just before run_method(), to fill in what only this
  // member needs (`flax plan` loads the importance model and the rule files here, so that a pure
  // member starts at once instead of waiting for them). Its exceptions are the member's.
  std::function<void(MethodOptions&)> prepare{};
};

// The members for `threads` threads (at least 1) around `chosen` (see above).
std::vector<PortfolioMember> portfolio_members(const MethodOptions& chosen, int threads);

struct PortfolioMemberResult {
  std::string name;
  MethodResult result;
  bool stopped = false;    // the clock stopped it: it could no longer answer first
  uint64_t work = 0;       // its work count when it returned (flax/work_meter.hpp)
  double finished_at = 0;  // seconds from the portfolio's start to its return
};

struct PortfolioResult {
  MethodResult result;     // the winner's (or, without a plan, as the contract says)
  std::optional<size_t> winner;               // index into members
  std::vector<PortfolioMemberResult> members;  // in member order
  double seconds = 0.0;
};

PortfolioResult run_portfolio(const LiftedTask& task, const std::vector<PortfolioMember>& members);

// The cores this process may run on: std::thread::hardware_concurrency(), or fewer where its CPU
// affinity allows fewer (taskset, a cpuset); at least 1, at most 64. The default of
// `flax plan --threads`.
int default_threads();

}  // namespace flax
