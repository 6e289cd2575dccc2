#include "ground/invariants.hpp"

#include <algorithm>
#include <deque>
#include <set>

#include "flax/work_meter.hpp"

namespace flax::grounding {
namespace {

// Candidates examined at most; real domains need a few hundred at most.
constexpr size_t kMaxCandidates = 5000;

Invariant canonical(Invariant invariant) {
  std::sort(
      invariant.parts.begin(), invariant.parts.end(),
      [](const InvariantPart& a, const InvariantPart& b) { return a.predicate < b.predicate; });
  if (invariant.num_parameters > 0 && !invariant.parts.empty()) {
    // Rename parameters so that the first part fixes its positions in ascending order.
    const std::vector<int>& first = invariant.parts.front().fixed;
    std::vector<int> order(invariant.num_parameters);
    for (int i = 0; i < invariant.num_parameters; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return first[a] < first[b]; });
    for (InvariantPart& part : invariant.parts) {
      std::vector<int> renamed(invariant.num_parameters);
      for (int i = 0; i < invariant.num_parameters; ++i) renamed[i] = part.fixed[order[i]];
      part.fixed = std::move(renamed);
    }
  }
  return invariant;
}

const InvariantPart* part_for(const Invariant& invariant, PredicateId predicate) {
  for (const InvariantPart& part : invariant.parts) {
    if (part.predicate == predicate) return &part;
  }
  return nullptr;
}

std::vector<Term> key_of(const InvariantPart& part, const Literal& literal) {
  std::vector<Term> key;
  key.reserve(part.fixed.size());
  for (int position : part.fixed) key.push_back(literal.args[position]);
  return key;
}

bool same_atom(const Literal& a, const Literal& b) {
  return a.predicate == b.predicate && a.args == b.args;
}

bool contains_atom(const std::vector<Literal>& literals, const Literal& atom, bool negated) {
  return std::any_of(literals.begin(), literals.end(),
                     [&](const Literal& l) { return l.negated == negated && same_atom(l, atom); });
}

enum class Verdict { kBalanced, kTooHeavy, kUnbalanced };

class Synthesizer {
 public:
  Synthesizer(const Domain& domain, const std::vector<uint8_t>& fluent, const Deadline& deadline)
      : domain_(domain), fluent_(fluent), deadline_(deadline) {}

  std::vector<Invariant> run() {
    for (PredicateId p = 0; p < static_cast<PredicateId>(domain_.predicates.size()); ++p) {
      if (!fluent_[p]) continue;
      const int arity = domain_.predicates[p].arity();
      for (int counted = -1; counted < arity; ++counted) {
        InvariantPart part{p, {}};
        for (int k = 0; k < arity; ++k) {
          if (k != counted) part.fixed.push_back(k);
        }
        enqueue(Invariant{static_cast<int>(part.fixed.size()), {part}});
      }
    }
    std::vector<Invariant> proven;
    while (!queue_.empty() && examined_ < kMaxCandidates) {
      if ((examined_ & 63) == 0 && (count_work(64), deadline_.expired())) break;
      Invariant candidate = std::move(queue_.front());
      queue_.pop_front();
      ++examined_;
      if (check(candidate)) proven.push_back(std::move(candidate));
    }
    // Single-part invariants that count nothing only ever have one atom per instance.
    std::erase_if(proven, [&](const Invariant& inv) {
      return inv.parts.size() == 1 && static_cast<int>(inv.parts[0].fixed.size()) ==
                                          domain_.predicates[inv.parts[0].predicate].arity();
    });
    std::sort(proven.begin(), proven.end());
    return proven;
  }

 private:
  void enqueue(const Invariant& invariant) {
    Invariant c = canonical(invariant);
    if (seen_.insert(c).second) queue_.push_back(std::move(c));
  }

  // Like Fast Downward, refines only at the first unbalanced add effect: refining at every one
  // multiplies candidates without finding more invariants in practice.
  bool check(const Invariant& candidate) {
    for (const ActionSchema& action : domain_.actions) {
      if (check_action(candidate, action) != Verdict::kBalanced) return false;
    }
    return true;
  }

  Verdict check_action(const Invariant& candidate, const ActionSchema& action) {
    const auto& adds = action.add_effects;
    const auto& deletes = action.delete_effects;
    for (size_t i = 0; i < adds.size(); ++i) {
      const InvariantPart* part = part_for(candidate, adds[i].predicate);
      if (part == nullptr) continue;
      if (contains_atom(action.precondition, adds[i], false)) continue;  // already true
      const std::vector<Term> key = key_of(*part, adds[i]);
      for (size_t j = i + 1; j < adds.size(); ++j) {
        const InvariantPart* other = part_for(candidate, adds[j].predicate);
        if (other == nullptr || same_atom(adds[i], adds[j])) continue;
        if (contains_atom(action.precondition, adds[j], false)) continue;
        if (key_of(*other, adds[j]) == key) return Verdict::kTooHeavy;
      }
      bool balanced = false;
      for (const Literal& deleted : deletes) {
        const InvariantPart* other = part_for(candidate, deleted.predicate);
        if (other == nullptr || key_of(*other, deleted) != key) continue;
        if (!contains_atom(action.precondition, deleted, false)) continue;
        if (contains_atom(adds, deleted, false)) continue;
        balanced = true;
        break;
      }
      if (balanced) continue;
      refine(candidate, action, key);
      return Verdict::kUnbalanced;
    }
    return Verdict::kBalanced;
  }

  // Adds, for each deleted precondition of a predicate not yet in the candidate, the part that
  // would make it balance an add effect with instance key `key`.
  void refine(const Invariant& candidate, const ActionSchema& action,
              const std::vector<Term>& key) {
    for (const Literal& deleted : action.delete_effects) {
      if (!fluent_[deleted.predicate]) continue;
      if (part_for(candidate, deleted.predicate) != nullptr) continue;
      if (!contains_atom(action.precondition, deleted, false)) continue;
      if (contains_atom(action.add_effects, deleted, false)) continue;
      std::vector<int> fixed(key.size(), -1);
      assign(candidate, deleted, key, 0, fixed);
    }
  }

  void assign(const Invariant& candidate, const Literal& deleted, const std::vector<Term>& key,
              size_t i, std::vector<int>& fixed) {
    if (i == key.size()) {
      Invariant refined = candidate;
      refined.parts.push_back(InvariantPart{deleted.predicate, fixed});
      enqueue(refined);
      return;
    }
    for (size_t position = 0; position < deleted.args.size(); ++position) {
      if (deleted.args[position] != key[i]) continue;
      if (std::find(fixed.begin(), fixed.begin() + i, static_cast<int>(position)) !=
          fixed.begin() + i) {
        continue;
      }
      fixed[i] = static_cast<int>(position);
      assign(candidate, deleted, key, i + 1, fixed);
    }
  }

  const Domain& domain_;
  const std::vector<uint8_t>& fluent_;
  const Deadline& deadline_;
  std::deque<Invariant> queue_;
  std::set<Invariant> seen_;
  size_t examined_ = 0;
};

}  // namespace

std::vector<Invariant> synthesize_invariants(const Domain& domain,
                                             const std::vector<uint8_t>& fluent_predicate,
                                             const Deadline& deadline) {
  return Synthesizer(domain, fluent_predicate, deadline).run();
}

}  // namespace flax::grounding
