// `flax train`: label problems with optimal plans, train the importance network, save the model;
// `flax train --evaluate`: measure a model against optimal-plan labels.
//
//   flax train --domain D --problems DIR... --out MODEL [--seed S] [--epochs 301]
//              [--time-cap 120] [--label-cache DIR | --no-label-cache] [--threads 2]
//   flax train --evaluate --domain D --problems DIR... [--model MODEL] [--limit 30]
//              [--time-cap 10]
//
// Labels come from --label-engine (astar-auto by default) under the per-task time cap, on --threads threads; tasks that time
// out (or are unsolvable) are skipped and counted. Labels are cached per problem (keyed by a
// hash of the domain and problem texts) in --label-cache, by default $XDG_CACHE_HOME/flax/labels
// (~/.cache/flax/labels). Progress (labels, then one line per epoch with the train and
// validation loss) goes to stderr; the evaluation table goes to stdout.
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/sweep_commands.hpp"
#include "flax/errors.hpp"
#include "flax/learn.hpp"
#include "flax/methods.hpp"
#include "flax/pddl.hpp"
#include "flax/training.hpp"

namespace flax::cli {
namespace {

using training::LabelOptions;
using training::LabelSet;
using training::LabelStatus;
using training::TaskLabel;
using training::label_problems;
using training::problem_files;

struct TrainCliOptions {
  std::string domain;
  std::vector<std::string> problems;
  std::string out;
  std::string model;
  uint64_t seed = 0;
  int epochs = 301;
  int batch_size = 16;
  double learning_rate = 1e-3;
  double time_cap = -1;  // < 0: 120 s for training, 10 s for evaluation
  std::string label_engine = "astar-auto";
  std::string label_cache;
  bool no_label_cache = false;
  int threads = 2;
  bool evaluate = false;
  int limit = 30;
  bool quiet = false;
  // Labelling on a cluster (docs/cluster.md).
  bool labels_only = false, resume = false;
  std::string shard, sweep, collect;
  SlurmArgs slurm;
};

std::string default_label_cache() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return (std::filesystem::path(xdg) / "flax" / "labels").string();
  if (const char* home = std::getenv("HOME"); home && *home)
    return (std::filesystem::path(home) / ".cache" / "flax" / "labels").string();
  return ".flax-cache/labels";
}

LabelOptions label_options(const TrainCliOptions& options, double default_cap) {
  LabelOptions labels;
  labels.time_cap_seconds = options.time_cap >= 0 ? options.time_cap : default_cap;
  labels.engine = options.label_engine;
  labels.threads = options.threads;
  if (!options.no_label_cache)
    labels.cache_dir = options.label_cache.empty() ? default_label_cache() : options.label_cache;
  return labels;
}

LabelSet compute_labels(const TrainCliOptions& options, const std::vector<std::string>& files,
                        const LabelOptions& labels) {
  size_t done = 0;
  auto progress = [&](const std::string& file, const TaskLabel& label) {
    ++done;
    if (options.quiet) return;
    // Where the time of a computed label went, so a slow set shows whether grounding, the
    // heuristic or the rest of the search is the part to improve.
    const std::string split =
        label.from_cache
            ? std::string(", cached")
            : fmt::format(": ground {:.2f} s ({} operators), search {:.2f} s (heuristic{} {:.2f} s, "
                          "{} expansions), validate {:.2f} s",
                          label.ground_seconds, label.operators, label.search_seconds,
                          label.heuristic.empty() ? std::string() : " " + label.heuristic,
                          label.heuristic_seconds, label.expansions, label.validate_seconds);
    fmt::print(stderr, "label {}/{} {}: {}{} ({:.2f} s{})\n", done, files.size(),
               std::filesystem::path(file).filename().string(), to_string(label.status),
               label.status == LabelStatus::kLabeled
                   ? fmt::format(", {} important", label.important.size())
                   : std::string(),
               label.seconds, split);
  };
  LabelSet set = label_problems(options.domain, files, labels, progress);
  if (!options.quiet) {
    fmt::print(stderr, "labels: {} of {} tasks labelled ({} from the cache), {} timed out, "
               "{} unsolvable\n",
               set.examples.size(), files.size(), set.from_cache, set.timed_out, set.unsolvable);
  }
  return set;
}

int run_train(const TrainCliOptions& options) {
  if (options.out.empty()) throw FlaxError(ExitCode::kUsage, "flax train: --out MODEL is required");
  const std::vector<std::string> files = problem_files(options.problems);
  if (files.empty()) throw FlaxError(ExitCode::kBadInput, "flax train: no problem files found");
  const LabelOptions labels = label_options(options, 120.0);
  LabelSet set = compute_labels(options, files, labels);
  if (set.examples.empty())
    throw FlaxError(ExitCode::kOutOfTime, "flax train: no task could be labelled in time");

  TrainingOptions training;
  training.seed = options.seed;
  training.epochs = options.epochs;
  training.batch_size = options.batch_size;
  training.learning_rate = options.learning_rate;
  const int num_examples = static_cast<int>(set.examples.size());
  const bool validated =
      validation_set_size(num_examples, training.validation_fraction) > 0;
  if (!options.quiet) {
    if (!validated) {
      fmt::print(stderr,
                 "flax train: {} labelled task{} too few to hold out a validation set "
                 "({:.0f}% of them rounds to none); training on all of them and keeping the "
                 "last epoch\n",
                 num_examples, num_examples == 1 ? " is" : "s are", training.validation_fraction * 100);
    }
    training.on_epoch = [&](const EpochReport& report) {
      if (validated) {
        fmt::print(stderr, "epoch {}/{} train loss {:.5f} validation loss {:.5f}\n",
                   report.epoch + 1, options.epochs, report.train_loss, report.validation_loss);
      } else {
        fmt::print(stderr, "epoch {}/{} train loss {:.5f}\n", report.epoch + 1, options.epochs,
                   report.train_loss);
      }
    };
  }
  ImportanceModel model = train_importance_model(set.examples, training);
  TrainingProvenance& provenance = model.provenance();
  provenance.problem_sources = options.problems;
  provenance.num_skipped = set.timed_out + set.unsolvable;
  provenance.label_engine = labels.engine;
  provenance.label_time_cap_seconds = labels.time_cap_seconds;
  model.save(options.out);
  if (!options.quiet) {
    if (validated) {
      fmt::print(stderr, "saved {} (kept epoch {}, validation loss {:.5f})\n", options.out,
                 provenance.best_epoch + 1, provenance.final_validation_loss);
    } else {
      fmt::print(stderr, "saved {} (kept epoch {}, the last; no validation set)\n",
                 options.out, provenance.best_epoch + 1);
    }
  }
  return 0;
}

// --labels-only: the labels of (a shard of) the problems into the cache, no model.
int run_labels_only(const TrainCliOptions& options) {
  if (!options.sweep.empty()) {
    LabelShard shard = label_shard(options.sweep, options.shard);
    TrainCliOptions with_domain = options;
    with_domain.domain = shard.domain;
    compute_labels(with_domain, shard.files, shard.labels);
    return 0;
  }
  std::vector<std::string> files = problem_files(options.problems);
  if (files.empty()) throw FlaxError(ExitCode::kBadInput, "flax train: no problem files found");
  LabelOptions labels = label_options(options, 120.0);
  if (options.slurm.enabled) {
    if (!options.shard.empty()) {
      throw FlaxError(ExitCode::kUsage, "flax train: --slurm makes the shards itself; leave out "
                                        "--shard");
    }
    if (options.out.empty()) {
      throw FlaxError(ExitCode::kUsage, "flax train --slurm: --out DIR (the sweep folder) is "
                                        "required");
    }
    // Only an explicit --label-cache is kept: the default one is on the submitting machine.
    labels.cache_dir = options.no_label_cache ? "" : options.label_cache;
    if (options.no_label_cache) {
      throw FlaxError(ExitCode::kUsage, "flax train --slurm: the labels travel through the "
                                        "cache; drop --no-label-cache");
    }
    return write_label_sweep(options.slurm, {options.out, options.domain, files, labels});
  }
  if (labels.cache_dir.empty()) {
    throw FlaxError(ExitCode::kUsage,
                    "flax train --labels-only: the labels go to the cache; drop --no-label-cache");
  }
  if (!options.shard.empty()) {
    auto [index, count] = harness::parse_shard(options.shard);
    std::vector<std::string> mine;
    for (size_t i = static_cast<size_t>(index); i < files.size(); i += static_cast<size_t>(count))
      mine.push_back(files[i]);
    files = std::move(mine);
  }
  compute_labels(options, files, labels);
  return 0;
}

int run_evaluate(const TrainCliOptions& options) {
  std::string model_path = options.model;
  if (model_path.empty()) {
    const auto domain = load_domain(options.domain);
    const auto found = default_model_path(domain->name);
    if (!found) throw FlaxError(ExitCode::kBadInput, "no shipped model for domain '" + domain->name + "'; pass --model");
    model_path = *found;
  }
  const LabelOptions labels = label_options(options, 10.0);
  fmt::print("model {}\nlabels: {} within {} s per task; first {} tasks of each set\n", model_path,
             labels.engine, labels.time_cap_seconds, options.limit);
  fmt::print("{:<28} {:>5} {:>7} {:>9} {:>7} {:>9} {:>6}\n", "problems", "tasks", "skipped",
             "threshold", "recall", "precision", "kept");
  std::unique_ptr<ImportanceModel> model;
  for (const std::string& dir : options.problems) {
    std::vector<std::string> files = problem_files({dir});
    if (options.limit > 0 && files.size() > static_cast<size_t>(options.limit))
      files.resize(options.limit);
    LabelSet set = compute_labels(options, files, labels);
    if (!model && !set.examples.empty()) {
      model = std::make_unique<ImportanceModel>(
          ImportanceModel::load(model_path, set.examples.front().task.domain->name));
    }
    for (double threshold : {0.81, 0.5, 0.2}) {
      ImportanceQuality quality;
      quality.threshold = threshold;
      for (const LabeledTask& example : set.examples)
        quality.add(example.task, model->score(example.task), example.important);
      fmt::print("{:<28} {:>5} {:>7} {:>9.2f} {:>7.3f} {:>9.3f} {:>6.3f}\n",
                 std::filesystem::path(dir).filename().string(), set.examples.size(),
                 files.size() - set.examples.size(), threshold, quality.recall(),
                 quality.precision(), quality.kept_fraction());
      if (set.examples.empty()) break;
    }
  }
  fmt::print("recall/precision: of objects scoring >= threshold against the labels; kept: "
             "objects scoring >= threshold plus goal objects, over all objects\n");
  return 0;
}

std::function<int()> setup(CLI::App& app) {
  auto options = std::make_shared<TrainCliOptions>();
  app.add_option("--domain", options->domain, "PDDL domain file (required unless --sweep/--collect)");
  app.add_option("--problems", options->problems,
                 "problem directories (or files) (required unless --sweep/--collect)")
      ->expected(1, -1);
  app.add_option("--out", options->out,
                 "where to write the model (JSON); with --slurm the sweep folder");
  app.add_option("--seed", options->seed, "seed of the initial weights and the shuffles");
  app.add_option("--epochs", options->epochs, "training epochs (default 301)");
  app.add_option("--batch-size", options->batch_size, "graphs per batch (default 16)");
  app.add_option("--learning-rate", options->learning_rate, "Adam's learning rate (default 1e-3)");
  app.add_option("--time-cap", options->time_cap,
                 "time per task for the optimal labels: 120, 2m, 0.5 ... (default 120s; 10s "
                 "with --evaluate)")
      ->transform(Duration());
  app.add_option("--label-engine", options->label_engine,
                 "optimal engine of the labels: astar-auto (default: astar-cegar-pdb's "
                 "projection where it is at least LM-cut's value on the initial state, LM-cut "
                 "elsewhere; docs/search.md), astar-lmcut (the shipped models'), "
                 "astar-lmcut-pdb, astar-cegar-pdb, astar-hmax, astar-blind")
      ->check(CLI::IsMember({"astar-auto", "astar-lmcut", "astar-lmcut-pdb", "astar-cegar-pdb",
                             "astar-hmax", "astar-blind"}));
  app.add_option("--label-cache", options->label_cache,
                 "label cache directory (default $XDG_CACHE_HOME/flax/labels)");
  app.add_flag("--no-label-cache", options->no_label_cache, "neither read nor write label caches");
  app.add_option("--threads", options->threads, "labelling threads (default 2)");
  app.add_flag("--evaluate", options->evaluate,
               "measure --model (default: the shipped one) on the problem sets instead");
  app.add_option("--model", options->model, "model to evaluate (with --evaluate)");
  app.add_option("--limit", options->limit,
                 "with --evaluate: first N tasks of each set (default 30; 0: all)");
  app.add_flag("-q,--quiet", options->quiet, "no progress on stderr");
  app.add_flag("--labels-only", options->labels_only,
               "only compute the labels into the cache (no model); with --slurm as a job array");
  app.add_option("--shard", options->shard,
                 "with --labels-only: i/N, label only problems i, i+N, ... (0-based)");
  add_slurm_options(app, options->slurm);
  app.add_option("--sweep", options->sweep,
                 "with --labels-only: label shard --shard i/N of the label sweep in DIR (what an "
                 "array task runs)");
  app.add_option("--collect", options->collect,
                 "check that every problem of the label sweep in DIR has a label (exit 3 until "
                 "it does)");
  app.add_flag("--resume", options->resume,
               "with --collect: resubmit (sbatch) only the shards missing labels");
  return [options] {
    if (!options->collect.empty()) return collect_label_sweep(options->collect, options->resume);
    if (options->resume) throw FlaxError(ExitCode::kUsage, "flax train: --resume goes with --collect DIR");
    const bool needs_inputs = options->sweep.empty();
    if (needs_inputs && (options->domain.empty() || options->problems.empty())) {
      throw FlaxError(ExitCode::kUsage, "flax train: --domain and --problems are required");
    }
    if (!options->labels_only &&
        (options->slurm.enabled || !options->sweep.empty() || !options->shard.empty())) {
      throw FlaxError(ExitCode::kUsage,
                      "flax train: --slurm, --sweep and --shard go with --labels-only");
    }
    if (options->labels_only) return run_labels_only(*options);
    return options->evaluate ? run_evaluate(*options) : run_train(*options);
  };
}

const bool registered = register_command(
    {"train", "train the object-importance GNN from optimal plans (or --evaluate a model)",
     setup});

}  // namespace
}  // namespace flax::cli
