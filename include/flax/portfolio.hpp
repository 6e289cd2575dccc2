// Portfolio: several methods on one task at once, one thread each, under one deadline; the first
// plan valid on the full task wins and the others stop at once.
//
// Members (portfolio_members(), for `flax plan --threads N`): the chosen method and engine
// first; then `pure` with the same engine (the full task: it wins where pruning only costs
// time); then `pure` with the other satisficing engine (gbfs-ff, or lama-first when the chosen
// engine is gbfs-ff; none when the chosen engine is optimal, astar-*); then, for a learned method, the same method with a second importance
// schedule (threshold 0.5, decay 0.7: larger sets sooner). N members at most, and never two
// alike, so N above the number of distinct members runs that many. With a pure member, no
// member probes (MethodOptions::probe_nodes = 0): the pure member is the probe.
//
// Contract:
// - Every member is its prepare hook, if any, then run_method() (flax/methods.hpp) with the stop
//   token of one std::stop_source added; the deadline, the memory limit and the node limit are each member's own options (the
//   memory limit is the process's: members share it). A member whose result carries a plan (valid
//   on the full task: run_method's contract) requests the stop; every member polls it where it
//   polls its deadline (grounding, every engine), so the others return within milliseconds.
// - The winner is the member whose valid plan came first in time; when several members return a
//   plan before they see the stop, the lowest member index among them wins (a deterministic tie
//   rule). So the output is deterministic whenever one member alone can finish first (e.g. all
//   but one stop by proof or limit, or one is much faster); which member wins a close race, and so
//   the plan, can depend on timing. With one member this is run_method() itself, bit for bit.
// - When no member finds a plan: the first member that proved the full task unsolvable gives
//   kUnsolvable; else the status of member 0 (the chosen method) is the result's.
// - Exceptions of a member (bad input, internal errors) are rethrown after every member stopped.
#pragma once

#include <cstddef>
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
  bool stopped = false;    // it was still running when the winner was found
};

struct PortfolioResult {
  MethodResult result;     // the winner's (or, without a plan, as the contract says)
  std::optional<size_t> winner;               // index into members
  std::vector<PortfolioMemberResult> members;  // in member order
  double seconds = 0.0;
};

PortfolioResult run_portfolio(const LiftedTask& task, const std::vector<PortfolioMember>& members);

// std::thread::hardware_concurrency(), at least 1: the default of `flax plan --threads`.
int default_threads();

}  // namespace flax
