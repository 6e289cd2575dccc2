// `flax score DOMAIN PROBLEM [--model MODEL]`: the importance score of every object.
//
// Prints "name score" per object, in the problem's object order (domain constants first), the
// score in [0, 1] with six decimals. Without --model, the shipped default for the domain name:
// data/models/<domain>.json, looked up in $FLAX_DATA_DIR, then the source tree's data/ (compiled
// in as FLAX_SOURCE_DIR), then <executable>/../share/flax/data (flax::default_model_path).
#include <fmt/format.h>

#include <memory>
#include <string>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "flax/errors.hpp"
#include "flax/learn.hpp"
#include "flax/methods.hpp"
#include "flax/pddl.hpp"

namespace flax::cli {
namespace {

struct ScoreOptions {
  std::string domain;
  std::string problem;
  std::string model;
};

int run_score(const ScoreOptions& options) {
  const LiftedTask task = load_task_arg("flax score", options.domain, options.problem);
  std::string model_path = options.model;
  if (model_path.empty()) {
    const auto found = default_model_path(task.domain->name);
    if (!found) {
      throw FlaxError(ExitCode::kBadInput,
                      "no shipped importance model for domain '" + task.domain->name +
                          "' (looked for data/models/" + task.domain->name +
                          ".json in $FLAX_DATA_DIR, the source tree and <prefix>/share/flax); "
                          "train one with `flax train` and pass --model");
    }
    model_path = *found;
  }
  const ImportanceModel model = ImportanceModel::load(model_path, task.domain->name);
  const std::vector<double> scores = model.score(task);
  std::string out;
  for (ObjectId o = 0; o < task.num_objects(); ++o)
    out += fmt::format("{} {:.6f}\n", task.object_names[o], scores[o]);
  fmt::print("{}", out);
  return 0;
}

std::function<int()> setup(CLI::App& app) {
  auto options = std::make_shared<ScoreOptions>();
  app.add_option("domain", options->domain, "PDDL domain file (- reads standard input)")
      ->required();
  app.add_option("problem", options->problem, "PDDL problem file (- reads standard input)")
      ->required();
  app.add_option("--model", options->model,
                 "importance model (JSON); default: the shipped data/models/<domain>.json");
  app.footer("Prints one line per object: its name and its importance score in [0, 1].");
  return [options] { return run_score(*options); };
}

const bool registered = register_command(
    {"score", "print the GNN importance score of every object of a task", setup});

}  // namespace
}  // namespace flax::cli
