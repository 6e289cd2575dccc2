// flax_consumer DOMAIN PROBLEM: plans a task with the Flax library as a program linking the
// installed package would (the default method, flax, with the domain's shipped model and rules,
// found by flax::find_data_file), validates the plan and prints one line per fact:
//   data <path of the model used>
//   plan <steps> cost <cost> valid
// Exit 0 when a validated plan was found, 1 otherwise, 2 on bad usage.
#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include "flax/errors.hpp"
#include "flax/learn.hpp"
#include "flax/methods.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "flax/rules.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: flax_consumer DOMAIN PROBLEM\n");
    return 2;
  }
  try {
    const flax::LiftedTask task = flax::load_task(argv[1], argv[2]);
    const std::string& domain = task.domain->name;
    const std::optional<std::string> model_path = flax::default_model_path(domain);
    const std::optional<std::string> relax_path = flax::default_relaxation_rules_path(domain);
    const std::optional<std::string> comp_path = flax::default_complementary_rules_path(domain);
    if (!model_path || !relax_path || !comp_path) {
      std::fprintf(stderr, "flax_consumer: no shipped model and rules found for '%s'\n",
                   domain.c_str());
      return 1;
    }
    std::printf("data %s\n", model_path->c_str());
    const flax::ImportanceModel model = flax::ImportanceModel::load(*model_path, domain);
    const flax::RelaxationRules relax = flax::RelaxationRules::load(*relax_path, *task.domain);
    const flax::ComplementaryRules comp = flax::ComplementaryRules::load(*comp_path, *task.domain);

    flax::MethodOptions options;  // the default method, flax
    options.time_limit = 60.0;
    options.model = &model;
    options.relaxation_rules = &relax;
    options.complementary_rules = &comp;
    const flax::MethodResult result = flax::run_method(task, options);
    if (result.status != flax::SearchStatus::kSolved || !result.plan) {
      std::fprintf(stderr, "flax_consumer: %s\n", flax::to_string(result.status));
      return 1;
    }
    const flax::ValidationResult validation = flax::validate(task, *result.plan);
    if (!validation.valid) {
      std::fprintf(stderr, "flax_consumer: invalid plan: %s\n", validation.message.c_str());
      return 1;
    }
    std::printf("plan %zu cost %lld valid\n", result.plan->steps.size(),
                static_cast<long long>(validation.cost));
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "flax_consumer: %s\n", error.what());
    return 1;
  }
}
