// The defaults per domain and the one resolution of a method's inputs (flax/methods.hpp).
//
// Every front end (flax plan, the Python module, the scene planner) used to repeat this; the
// differences between them were only in how they spell their options, which MethodCaller carries.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "flax/errors.hpp"
#include "flax/methods.hpp"

namespace flax {

namespace {

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

const std::vector<DomainDefaults>& shipped_domains() {
  static const std::vector<DomainDefaults> domains = {
      // The full task alongside the last pruned step on a maze of 1,001-2,000 objects (30x30):
      // there the complement missed plans that the full task found in seconds
      // (MethodOptions::full_task_alongside_above; docs/methods.md, eleventh session).
      {"mazenamo", "MazeNamo", "rules/mazenamo_relaxation_rules_1.json",
       "rules/mazenamo_complementary_rules.json", false, false, 1.0, 1.0, 1000, 2000},
      // The full task alongside the pipeline from step 1 on: a pruned grid where a clutter box
      // became a wall on a goal box's way is unsolvable without a proof in reach, and PLOI's last
      // attempt (until B/6) and step 3 (until 3B/4) would search it while the full task often
      // needs a few seconds (docs/methods.md, "The full task alongside";
      // docs/results/domains-calibrated.md, eighth session). Once step 1 has ended without a
      // plan the pipeline's steps get four turns to the full task's one (MethodOptions::
      // full_task_weight 0.25): the full task has then had half of B/6 in vain, and on the
      // idle machine the one calibrated task solved after step 1 is solved by step 3 (18x18
      // task 7: 1.77 million expansions of the complement, which equal turns or the full task's
      // four, the ninth session's default, left short of 3B/4; twelfth session). The turns are
      // counted in search work, not expansions (turns_in_work): a full task's expansion costs
      // about five of a pruned one's there, so equal expansions gave the pipeline an eighth of the
      // core in step 1; in work the split is even (thirteenth session, docs/methods.md).
      {"sokomindplus", "SokomindPlus", "rules/sokomindplus_relaxation_rules_1.json",
       "rules/sokomindplus_complementary_rules.json", true, true, 0.25, 1.0, 0, 0, true},
      // The reference relaxation file names `loc-empty`, which the domain does not declare, and
      // is refused; the corrected file marks `ground-free` instead (docs/rules.md).
      {"difficultlogistics", "DifficultLogistics",
       "rules/difficultlogistics_relaxation_rules_1_corrected.json",
       "rules/difficultlogistics_complementary_rules.json", false, false},
  };
  return domains;
}

DomainDefaults domain_defaults(const std::string& domain_name) {
  const std::string name = lower(domain_name);
  for (const DomainDefaults& known : shipped_domains()) {
    if (known.domain == name) return known;
  }
  return {name, domain_name, "rules/" + name + "_relaxation_rules_1.json",
          "rules/" + name + "_complementary_rules.json", false, false};
}

std::optional<std::string> default_model_path(const std::string& domain_name, int seed) {
  return find_data_file(default_model_name(domain_name, seed));
}

std::string default_model_name(const std::string& domain_name, int seed) {
  if (seed == 0) return "models/" + lower(domain_name) + ".json";
  return "models/" + lower(domain_name) + "_seed" + std::to_string(seed) + ".json";
}

std::optional<std::string> default_relaxation_rules_path(const std::string& domain_name) {
  return find_data_file(domain_defaults(domain_name).relaxation_rules);
}

std::optional<std::string> default_complementary_rules_path(const std::string& domain_name) {
  return find_data_file(domain_defaults(domain_name).complementary_rules);
}

MethodInputs resolve_method_inputs(const MethodRequest& request, const Domain& domain,
                                   const MethodCaller& caller) {
  MethodInputs inputs = locate_method_inputs(request, domain, caller);
  load_method_inputs(inputs, domain);
  return inputs;
}

void load_method_inputs(MethodInputs& inputs, const Domain& domain) {
  if (!inputs.model_path.empty() && !inputs.model) {
    inputs.model = ImportanceModel::load(inputs.model_path, domain.name);
  }
  if (!inputs.relax_path.empty() && !inputs.relaxation) {
    inputs.relaxation = RelaxationRules::load(inputs.relax_path, domain);
  }
  if (!inputs.comp_path.empty() && !inputs.complementary) {
    inputs.complementary = ComplementaryRules::load(inputs.comp_path, domain);
  }
}

MethodInputs locate_method_inputs(const MethodRequest& request, const Domain& domain,
                                  const MethodCaller& caller) {
  MethodInputs inputs;
  const std::string& name = domain.name;
  const DomainDefaults defaults = domain_defaults(name);
  const bool has_options = !caller.model_option.empty();
  std::string model_path = request.model;
  std::string relax_path = request.relax_rules;
  std::string comp_path = request.comp_rules;
  if (model_path.empty()) model_path = default_model_path(name, request.seed).value_or("");
  if (model_path.empty() && request.seed != 0 && request.method != "pure") {
    throw FlaxError(
        ExitCode::kUsage,
        fmt::format("{}: no model of seed {} for domain '{}': expected data/{} (flax "
                    "train --seed {} makes one){}",
                    caller.name, request.seed, name, default_model_name(name, request.seed),
                    request.seed, has_options ? ", or give " + caller.model_option : ""));
  }
  if (relax_path.empty()) relax_path = find_data_file(defaults.relaxation_rules).value_or("");
  if (comp_path.empty()) comp_path = find_data_file(defaults.complementary_rules).value_or("");
  if (request.method.empty()) {
    const bool shipped = !model_path.empty() && !relax_path.empty() && !comp_path.empty();
    inputs.method = shipped ? Method::kFlax : Method::kPure;
    if (!shipped) {
      std::vector<std::string> missing;
      if (model_path.empty()) missing.push_back("model (data/" + default_model_name(name, 0) + ")");
      if (relax_path.empty()) missing.push_back("relaxation rules");
      if (comp_path.empty()) missing.push_back("complementary rules");
      inputs.defaulted_to_pure =
          fmt::format("domain '{}' has no {}, so not flax", name, fmt::join(missing, " and no "));
    }
  } else {
    inputs.method = parse_method(request.method);
  }
  const Method method = inputs.method;
  inputs.full_task_alongside = method == Method::kFlax && defaults.full_task_alongside;
  inputs.full_task_from_step1 = inputs.full_task_alongside && defaults.full_task_from_step1;
  inputs.full_task_alongside_above =
      method == Method::kFlax ? defaults.full_task_alongside_above : 0;
  inputs.full_task_alongside_up_to =
      method == Method::kFlax ? defaults.full_task_alongside_up_to : 0;
  inputs.full_task_weight = inputs.full_task_from_step1 ? defaults.full_task_weight : 1.0;
  inputs.full_task_weight_step1 =
      inputs.full_task_from_step1 ? defaults.full_task_weight_step1 : 1.0;
  inputs.turns_in_work = method == Method::kFlax && defaults.turns_in_work;
  auto require = [&](const std::string& path, const char* what, const std::string& option,
                     const std::string& shipped_file) {
    if (!path.empty()) return;
    if (has_options) {
      throw FlaxError(ExitCode::kUsage,
                      fmt::format("{}: method {} needs {} and domain '{}' ships none; give {}",
                                  caller.name, to_string(method), what, name, option));
    }
    throw FlaxError(
        ExitCode::kBadInput,
        fmt::format("{}: method {} needs {} and the shipped {} file data/{} was not "
                    "found",
                    caller.name, to_string(method), what, defaults.display_name, shipped_file));
  };
  if (method != Method::kPure) {
    require(model_path, "an importance model", caller.model_option, default_model_name(name, 0));
    inputs.model_path = model_path;
  }
  if (method == Method::kPloiRelax || method == Method::kFlax) {
    require(relax_path, "relaxation rules", caller.relax_option, defaults.relaxation_rules);
    inputs.relax_path = relax_path;
  }
  if (method == Method::kPloiComp || method == Method::kFlax) {
    require(comp_path, "complementary rules", caller.comp_option, defaults.complementary_rules);
    inputs.comp_path = comp_path;
  }
  return inputs;
}

void apply_full_task_choice(MethodOptions& options, const MethodInputs& inputs,
                            const std::string& full_task) {
  const bool domain_default = full_task.empty();
  options.full_task_alongside = domain_default ? inputs.full_task_alongside : full_task != "after";
  options.full_task_from_step1 =
      domain_default ? inputs.full_task_from_step1 : full_task == "throughout";
  options.full_task_alongside_above = domain_default ? inputs.full_task_alongside_above : 0;
  options.full_task_alongside_up_to = inputs.full_task_alongside_up_to;
  options.full_task_weight = inputs.full_task_weight;
  options.full_task_weight_step1 = inputs.full_task_weight_step1;
  options.alongside_turns = inputs.turns_in_work ? MethodOptions::TurnMeasure::kWork
                                                 : MethodOptions::TurnMeasure::kExpansions;
}

}  // namespace flax
