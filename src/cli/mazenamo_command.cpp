// `flax mazenamo generate|show|convert`: MazeNamo data sets and maps on the command line.
//
//   generate --size N --count K --seed S --out DIR [--no-solve] [--jobs J] [--thresholds a,b,c]
//            [--quota e,m,h,x] [--cap S] [--min-time S] [--engine E]
//   show TASK [--domain D] [--json]       the task's initial state as a map (text or JSON)
//   convert IN --out OUT [--domain D]     between .pddl, .map/.txt and .json by OUT's extension
//   time TASK... [--cap S] [--engine E]   solve times as the builder measures them
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "flax/training.hpp"

namespace flax::cli {
namespace {

template <typename T, size_t N>
std::array<T, N> parse_list(const std::string& text, const char* option) {
  std::array<T, N> values{};
  std::istringstream in(text);
  std::string item;
  size_t count = 0;
  while (std::getline(in, item, ',')) {
    if (count == N) break;
    std::istringstream field(item);
    if (!(field >> values[count]) || !field.eof()) {
      throw FlaxError(ExitCode::kUsage,
                      fmt::format("{}: \"{}\" is not a number", option, item));
    }
    ++count;
  }
  if (count != N || std::getline(in, item, ',')) {
    throw FlaxError(ExitCode::kUsage, fmt::format("{} expects {} comma-separated values, got \"{}\"",
                                                  option, N, text));
  }
  return values;
}

struct GenerateArgs {
  training::DatasetOptions options;
  std::string thresholds, quota;
};

int run_generate(GenerateArgs& args) {
  if (!args.thresholds.empty()) {
    // Durations like every other time option: "0.5,2,10" or "0.5s,2s,10s".
    std::istringstream in(args.thresholds);
    std::string item;
    size_t count = 0;
    while (std::getline(in, item, ',')) {
      Parsed<double> parsed = parse_duration(item);
      if (!parsed.value) {
        throw FlaxError(ExitCode::kUsage, "flax mazenamo generate: --thresholds: " + parsed.error);
      }
      if (count < 3) args.options.thresholds[count] = *parsed.value;
      ++count;
    }
    if (count != 3) {
      throw FlaxError(ExitCode::kUsage,
                      "flax mazenamo generate: --thresholds expects 3 comma-separated durations, "
                      "got \"" + shown(args.thresholds) + "\"");
    }
  }
  if (!args.quota.empty()) args.options.quota = parse_list<int64_t, 4>(args.quota, "--quota");
  training::DatasetSummary summary = training::build_dataset(args.options, &std::cerr);
  if (args.options.solve) {
    fmt::print("kept: easy {} medium {} hard {} expert {}; discarded: trivial {} unsolved {} "
               "too-hard {} over-quota {}; {} mazes decided ({} resumed){}\n",
               summary.kept[0], summary.kept[1], summary.kept[2], summary.kept[3],
               summary.trivial, summary.unsolved, summary.too_hard, summary.over_quota,
               summary.decided, summary.resumed, summary.quotas_filled ? "; quotas filled" : "");
  } else {
    fmt::print("wrote {} mazes to {}/generated ({} resumed)\n", summary.decided,
               args.options.out_dir, summary.resumed);
  }
  return 0;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void write_output(const std::string& path, const std::string& contents) {
  if (path == "-") {
    std::cout << contents;
    return;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
  if (!out) throw FlaxError(ExitCode::kBadInput, path + ": cannot write file");
}

std::function<int()> setup(CLI::App& app) {
  app.require_subcommand(1);

  auto generate = std::make_shared<GenerateArgs>();
  CLI::App* gen = app.add_subcommand("generate", "generate (and solve and sort) random mazes");
  auto& o = generate->options;
  gen->add_option("--size", o.size, "maze side n (the grid is n x n, border included)")
      ->required();
  gen->add_option("--count", o.count, "mazes to try")->required();
  gen->add_option("--seed", o.seed, "data set seed; maze i uses maze_seed(seed, i)")->required();
  gen->add_option("--out", o.out_dir, "output directory (resumes when it holds a manifest)")
      ->required();
  gen->add_flag("--no-solve", [&o](int64_t) { o.solve = false; },
                "write the mazes to DIR/generated without solving or sorting them");
  gen->add_option("--jobs", o.jobs, "worker threads")->default_val(2);
  gen->add_option("--thresholds", generate->thresholds,
                  "solve-time level boundaries a,b,c, durations (easy < a <= medium < b <= hard "
                  "< c <= expert)");
  gen->add_option("--quota", generate->quota,
                  "tasks to keep per level e,m,h,x (-1: unlimited; default 300,200,100,100)");
  gen->add_option("--cap", o.cap_seconds,
                  "solve-time cap (30, 30s, 2m; seconds without a unit); slower mazes are too "
                  "hard")
      ->transform(Duration());
  gen->add_option("--min-time", o.min_seconds,
                  "solve time below which a maze is trivial (0.01, 0.5s, 0)")
      ->transform(Duration(true));
  gen->add_option("--engine", o.engine, "search engine")->default_val("lama-first");
  gen->add_flag("--quiet", o.quiet, "no progress lines on stderr");

  struct ShowArgs {
    std::string task, domain;
    bool json = false;
  };
  auto show = std::make_shared<ShowArgs>();
  CLI::App* show_app = app.add_subcommand("show", "print a task's initial state as a map");
  show_app->add_option("task", show->task, "PDDL problem or map file")->required();
  show_app->add_option("--domain", show->domain, "PDDL domain (default: the built-in one)");
  show_app->add_flag("--json", show->json, "print the JSON map format");

  struct ConvertArgs {
    std::string in, out, domain, name = "mazenamo_problem";
  };
  auto convert = std::make_shared<ConvertArgs>();
  CLI::App* convert_app =
      app.add_subcommand("convert", "convert between PDDL, text maps and JSON maps");
  convert_app->add_option("input", convert->in, "PDDL problem or map file")->required();
  convert_app->add_option("--out", convert->out, "output file: .pddl, .map, .txt or .json")
      ->required();
  convert_app->add_option("--domain", convert->domain, "PDDL domain (default: the built-in one)");
  convert_app->add_option("--name", convert->name, "problem name for PDDL output");

  struct TimeArgs {
    std::vector<std::string> tasks;
    std::string domain, engine = "lama-first";
    double cap = 60;
  };
  auto timing = std::make_shared<TimeArgs>();
  CLI::App* time_app = app.add_subcommand(
      "time", "solve tasks as the data-set builder does and print their solve times (TSV)");
  time_app->add_option("tasks", timing->tasks, "PDDL problems or map files")->required();
  time_app->add_option("--domain", timing->domain, "PDDL domain (default: the built-in one)");
  time_app->add_option("--engine", timing->engine, "search engine")->default_val("lama-first");
  time_app->add_option("--cap", timing->cap, "time per task (60, 60s, 1m)")
      ->transform(Duration())
      ->default_val(60);

  return [generate, gen, show, show_app, convert, convert_app, timing, time_app]() -> int {
    if (gen->parsed()) return run_generate(*generate);
    if (time_app->parsed()) {
      fmt::print("task\tstatus\tsolve_seconds\tplan_length\texpansions\n");
      for (const std::string& file : timing->tasks) {
        training::SolveRun run = training::solve_for_dataset(
            mazenamo::load_task_or_map(file, timing->domain), timing->engine, timing->cap, 0);
        fmt::print("{}\t{}\t{:.4f}\t{}\t{}\n", file, run.status, run.seconds, run.plan_length,
                   run.expansions);
        std::fflush(stdout);
      }
      return 0;
    }
    if (show_app->parsed()) {
      mazenamo::Map map = mazenamo::map_from_task(mazenamo::load_task_or_map(show->task, show->domain));
      std::cout << (show->json ? mazenamo::map_to_json(map) : mazenamo::map_to_text(map));
      return 0;
    }
    if (convert_app->parsed()) {
      mazenamo::Map map =
          mazenamo::map_from_task(mazenamo::load_task_or_map(convert->in, convert->domain));
      std::string ext = lower_extension(convert->out);
      if (ext == ".pddl") {
        write_output(convert->out, mazenamo::write_problem(map, convert->name));
      } else if (ext == ".json") {
        write_output(convert->out, mazenamo::map_to_json(map));
      } else if (ext == ".map" || ext == ".txt") {
        write_output(convert->out, mazenamo::map_to_text(map));
      } else {
        throw FlaxError(ExitCode::kUsage, convert->out +
                                              ": unknown output format, expected .pddl, .map, "
                                              ".txt or .json");
      }
      return 0;
    }
    return static_cast<int>(ExitCode::kUsage);
  };
}

const bool registered = register_command(
    {"mazenamo", "MazeNamo: generate data sets, show and convert maps", setup});

}  // namespace
}  // namespace flax::cli
