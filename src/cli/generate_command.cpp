// `flax generate --domain sokomindplus|difficultlogistics`: seeded suites of tasks in the
// reference layout, solved and sorted into difficulty levels by planner time (flax/domains.hpp,
// docs/domains.md). MazeNamo has its own builder, `flax mazenamo generate`.
//
//   generate --domain D --count K --seed S --out DIR [--no-solve] [--cap 60] [--engine E]
//            [--thresholds a,b,c] [--quota e,m,h,x] [--profile classic|reference]
//            [--keep-too-hard]
//            SokomindPlus: [--size 10] [--walls 0.2] [--boxes 0.12] [--goal-boxes 1,2]
//            DifficultLogistics: [--cities 2] [--locations 3,5] [--packages 2,6] [--goals 1,2]
//                                [--locked 0.5]
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "flax/domains.hpp"
#include "flax/errors.hpp"

namespace flax::cli {
namespace {

// "a,b" or "a,b,c,d": exactly `n` comma-separated numbers.
template <typename T>
std::vector<T> number_list(const std::string& text, size_t n, const char* option) {
  std::vector<T> values;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::istringstream field(item);
    T value{};
    if (!(field >> value) || !field.eof()) {
      throw FlaxError(ExitCode::kUsage,
                      fmt::format("flax generate: {}: \"{}\" is not a number", option, item));
    }
    values.push_back(value);
  }
  if (values.size() != n) {
    throw FlaxError(ExitCode::kUsage,
                    fmt::format("flax generate: {} expects {} comma-separated values, got \"{}\"",
                                option, n, text));
  }
  return values;
}

struct GenerateArgs {
  domains::SuiteOptions options;
  std::string thresholds, quota, goal_boxes, locations, packages, goals;
  std::string profile = "classic";
};

int run(GenerateArgs& args) {
  auto& o = args.options;
  if (args.profile == "classic" || args.profile == "reference") {
    const auto profile = args.profile == "classic" ? domains::Profile::kClassic
                                                   : domains::Profile::kReference;
    o.soko.profile = profile;
    o.logistics.profile = profile;
  } else {
    throw FlaxError(ExitCode::kUsage, "flax generate: --profile " + args.profile +
                                          ": expected classic or reference");
  }
  if (!args.thresholds.empty()) {
    std::istringstream in(args.thresholds);
    std::string item;
    size_t count = 0;
    while (std::getline(in, item, ',')) {
      Parsed<double> parsed = parse_duration(item);
      if (!parsed.value)
        throw FlaxError(ExitCode::kUsage, "flax generate: --thresholds: " + parsed.error);
      if (count < 3) o.thresholds[count] = *parsed.value;
      ++count;
    }
    if (count != 3) {
      throw FlaxError(ExitCode::kUsage,
                      "flax generate: --thresholds expects 3 comma-separated "
                      "durations, got \"" +
                          args.thresholds + "\"");
    }
  }
  if (!args.quota.empty()) {
    const auto q = number_list<int64_t>(args.quota, 4, "--quota");
    for (int i = 0; i < 4; ++i) o.quota[i] = q[i];
  }
  auto pair = [](const std::string& text, const char* option, int* low, int* high) {
    if (text.empty()) return;
    const auto v = number_list<int>(text, 2, option);
    *low = v[0];
    *high = v[1];
  };
  pair(args.goal_boxes, "--goal-boxes", &o.soko.goal_boxes_min, &o.soko.goal_boxes_max);
  pair(args.locations, "--locations", &o.logistics.locations_min, &o.logistics.locations_max);
  pair(args.packages, "--packages", &o.logistics.packages_min, &o.logistics.packages_max);
  pair(args.goals, "--goals", &o.logistics.goals_min, &o.logistics.goals_max);
  const domains::SuiteSummary summary = domains::build_suite(o, &std::cerr);
  if (o.solve) {
    if (o.keep_too_hard) {
      fmt::print(
          "kept: easy {} medium {} hard {} expert {} too-hard {}; discarded: unsolved {} "
          "over-quota {}; {} tasks tried\n",
          summary.kept[0], summary.kept[1], summary.kept[2], summary.kept[3], summary.too_hard,
          summary.unsolved, summary.over_quota, summary.tried);
    } else {
      fmt::print(
          "kept: easy {} medium {} hard {} expert {}; discarded: unsolved {} too-hard {} "
          "over-quota {}; {} tasks tried\n",
          summary.kept[0], summary.kept[1], summary.kept[2], summary.kept[3], summary.unsolved,
          summary.too_hard, summary.over_quota, summary.tried);
    }
  } else {
    fmt::print("wrote {} tasks to {}/generated\n", summary.generated, o.out_dir);
  }
  return 0;
}

std::function<int()> setup(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  auto& o = args->options;
  app.add_option("--domain", o.domain, "sokomindplus or difficultlogistics")->required();
  app.add_option("--count", o.count, "tasks to try")->required();
  app.add_option("--seed", o.seed, "suite seed; task i uses task_seed(seed, i)")->required();
  app.add_option("--out", o.out_dir, "output directory")->required();
  app.add_flag(
      "--no-solve", [&o](int64_t) { o.solve = false; },
      "write the tasks to DIR/generated without solving or sorting them");
  app.add_option("--cap", o.cap_seconds, "solve-time cap (60, 60s, 1m); slower tasks are too hard")
      ->transform(Duration())
      ->default_val(60);
  app.add_option("--engine", o.engine, "search engine of the sorting")->default_val("lama-first");
  app.add_option("--thresholds", args->thresholds,
                 "solve-time level boundaries a,b,c (default 0.5,2,10: easy < a <= medium < b "
                 "<= hard < c <= expert)");
  app.add_option("--quota", args->quota, "tasks to keep per level e,m,h,x (-1: unlimited)");
  app.add_option("--profile", args->profile,
                 "classic (the first generators, the default) or reference (calibrated to the "
                 "reference training sets; docs/domains.md)");
  app.add_option("--size", o.soko.size, "SokomindPlus: grid side (default 10)");
  app.add_option("--walls", o.soko.wall_fraction, "SokomindPlus: wall fraction (default 0.2)");
  app.add_option("--boxes", o.soko.box_fraction,
                 "SokomindPlus: mean box fraction of the cells (default 0.12)");
  app.add_option("--goal-boxes", args->goal_boxes,
                 "SokomindPlus: goal boxes min,max (default 1,2)");
  app.add_option("--cities", o.logistics.cities, "DifficultLogistics: cities (default 2)");
  app.add_option("--locations", args->locations,
                 "DifficultLogistics: locations per city min,max (default 3,5)");
  app.add_option("--packages", args->packages,
                 "DifficultLogistics: packages per city min,max (default 2,6)");
  app.add_option("--goals", args->goals, "DifficultLogistics: goal packages min,max (default 1,2)");
  app.add_option("--locked", o.logistics.locked_probability,
                 "DifficultLogistics: chance that a city has a locked hub (default 0.5)");
  app.add_flag("--keep-too-hard", o.keep_too_hard,
               "write tasks that reach --cap to DIR/too-hard instead of dropping them");
  app.add_flag("--quiet", o.quiet, "no progress lines on stderr");
  return [args] { return run(*args); };
}

const bool registered = register_command(
    {"generate", "generate SokomindPlus or DifficultLogistics suites, sorted by planner time",
     setup});

}  // namespace
}  // namespace flax::cli
