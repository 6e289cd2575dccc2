// `flax scene abstract|plan|generate`: from a robot's metric scene to a MazeNamo task and back
// to skills (docs/scene.md).
//
//   abstract SCENE --out task.pddl [--mapping m.json] [--seed S]
//   plan SCENE --out skills.json [--time-limit B] [--seed S] [--max-packings K] [--method M]
//        [--plan-file P] [--task-out T] [--mapping M]
//   generate --size N --count K --seed S --out DIR [--boxes B] [--pddl]
//
// Exit codes: 0 done; plan: 11 every packing tried proven unsolvable, 12 stopped without proof,
// 22 memory, 23 time; 33 a malformed or non-abstractable scene (the JSON path and the reason).
#include "flax/scene.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"

namespace flax::cli {
namespace {

void write_file(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
  out.flush();
  if (!out) throw FlaxError(ExitCode::kBadInput, path + ": cannot write file");
}

struct AbstractArgs {
  std::string scene, out, mapping;
  uint64_t seed = 0;
  bool quiet = false;
};

int run_abstract(const AbstractArgs& args) {
  scene::Scene s = scene::load_scene(args.scene);
  scene::Abstraction a = scene::abstract_scene(s, args.seed);
  write_file(args.out, a.problem_pddl);
  if (!args.mapping.empty()) write_file(args.mapping, scene::mapping_json(s, a));
  if (!args.quiet) {
    int stones = 0, obstacle_positions = 0;
    for (const scene::Position& p : a.positions) {
      stones += p.kind == scene::PositionKind::kSteppingStone;
      obstacle_positions += p.kind == scene::PositionKind::kObstacle;
    }
    fmt::print(stderr,
               "{}: {} positions ({} obstacle positions, {} stepping stones), {} edges, {} "
               "obstacles; seed {}; {:.1f} ms\n",
               args.scene, a.positions.size(), obstacle_positions, stones, a.edges.size(),
               a.obstacles.size(), args.seed, a.seconds * 1000);
  }
  return 0;
}

struct PlanArgs {
  std::string scene, out, plan_file, task_out, mapping;
  scene::ScenePlanOptions options;
  bool quiet = false;
};

int run_plan(PlanArgs& args) {
  scene::Scene s = scene::load_scene(args.scene);
  if (!args.quiet) args.options.progress = &std::cerr;
  scene::ScenePlanResult result = scene::plan_scene(s, args.options);
  // The last abstraction is written either way: it is what a failure is about.
  if (result.abstraction) {
    if (!args.task_out.empty()) write_file(args.task_out, result.abstraction->problem_pddl);
    if (!args.mapping.empty())
      write_file(args.mapping, scene::mapping_json(s, *result.abstraction));
  }
  if (result.exit_code != ExitCode::kPlanFound) {
    throw FlaxError(result.exit_code, "flax scene plan: " + args.scene + ": " + result.message);
  }
  write_file(args.out, scene::skills_json(s, args.scene, result));
  if (!args.plan_file.empty()) write_file(args.plan_file, result.plan_text);
  if (!args.quiet) {
    fmt::print(stderr,
               "{} skills from a {}-step plan ({}, packing seed {}, {} packing{}) in "
               "{:.2f} s\n",
               result.skills.size(), result.plan->steps.size(), result.method,
               result.abstraction->seed, result.attempts.size(),
               result.attempts.size() == 1 ? "" : "s", result.seconds);
  }
  return 0;
}

struct GenerateArgs {
  scene::SceneGeneratorOptions options;
  int count = 1;
  uint64_t seed = 0;
  std::string out;
  bool pddl = false;
  bool quiet = false;
};

int run_generate(const GenerateArgs& args) {
  std::filesystem::create_directories(args.out);
  if (args.pddl)
    write_file((std::filesystem::path(args.out) / "domain.pddl").string(), mazenamo::domain_pddl());
  for (int i = 0; i < args.count; ++i) {
    const uint64_t seed = mazenamo::maze_seed(args.seed, static_cast<uint64_t>(i));
    scene::Scene s = scene::generate_scene(args.options, seed);
    const std::string stem = fmt::format("scene_{:04d}", i);
    s.name = stem;
    write_file((std::filesystem::path(args.out) / (stem + ".json")).string(),
               scene::scene_to_json(s));
    if (args.pddl) {
      scene::Abstraction a = scene::abstract_scene(s, 0);
      write_file((std::filesystem::path(args.out) / (stem + ".pddl")).string(), a.problem_pddl);
    }
    if (!args.quiet && ((i + 1) % 10 == 0 || i + 1 == args.count)) {
      fmt::print(stderr, "generated {}/{}\n", i + 1, args.count);
    }
  }
  fmt::print("wrote {} scenes of {}x{} units to {}\n", args.count, args.options.size,
             args.options.size, args.out);
  return 0;
}

std::function<int()> setup(CLI::App& app) {
  app.require_subcommand(1);
  auto abstract = std::make_shared<AbstractArgs>();
  CLI::App* abs_app =
      app.add_subcommand("abstract", "write the MazeNamo problem (and mapping) of a scene");
  abs_app->add_option("scene", abstract->scene, "scene file (docs/scene.md)")->required();
  abs_app->add_option("--out", abstract->out, "PDDL problem to write")->required();
  abs_app->add_option("--mapping", abstract->mapping,
                      "mapping JSON to write: position -> metres, obstacle -> scene id");
  abs_app->add_option("--seed", abstract->seed, "stepping-stone packing seed")->default_val(0);
  abs_app->add_flag("-q,--quiet", abstract->quiet, "no summary on stderr");

  auto plan = std::make_shared<PlanArgs>();
  CLI::App* plan_app = app.add_subcommand(
      "plan", "abstract, plan (flax with the shipped MazeNamo model), validate, export skills");
  plan_app->add_option("scene", plan->scene, "scene file (docs/scene.md)")->required();
  plan_app->add_option("--out", plan->out, "skill file to write (JSON)")->required();
  plan_app
      ->add_option("--time-limit", plan->options.time_limit,
                   "for the whole call, all packings together: 30, 30s, 5m, 1h, 0.5 (seconds "
                   "without a unit)")
      ->transform(Duration());
  plan_app
      ->add_option("--seed", plan->options.seed,
                   "seed of the first packing; packing k uses seed + k")
      ->default_val(0);
  plan_app
      ->add_option("--max-packings", plan->options.max_packings,
                   "packings to try when one has no plan (1 .. 1000)")
      ->default_val(3)
      ->check(WholeNumber(1000))
      ->check(CLI::Range(1, 1000));
  plan_app->add_option("--method", plan->options.method,
                       "flax (default), ploi, ploi+comp, ploi+relax or pure (docs/methods.md)");
  plan_app->add_option("--plan-file", plan->plan_file, "also write the symbolic plan (IPC format)");
  plan_app->add_option("--task-out", plan->task_out, "also write the last packing's PDDL problem");
  plan_app->add_option("--mapping", plan->mapping, "also write the last packing's mapping");
  plan_app->add_flag("-q,--quiet", plan->quiet, "no progress on stderr");
  plan_app->footer(
      "Exit codes: 0 skills written, 11 every packing proven unsolvable, 12 stopped "
      "without proof, 22 out of memory, 23 out of time, 33 bad scene.");

  auto generate = std::make_shared<GenerateArgs>();
  CLI::App* gen_app =
      app.add_subcommand("generate", "generate warehouse scenes: racks, aisles, boxes");
  gen_app->add_option("--size", generate->options.size, "floor side in units, 10 .. 30")
      ->required();
  gen_app->add_option("--count", generate->count, "scenes to write")
      ->required()
      ->check(CLI::PositiveNumber);
  gen_app->add_option("--seed", generate->seed, "data set seed; scene i uses maze_seed(seed, i)")
      ->required();
  gen_app->add_option("--out", generate->out, "output directory")->required();
  gen_app->add_option("--unit", generate->options.unit, "metres per unit")->default_val(1.0);
  gen_app->add_option("--boxes", generate->options.boxes,
                      "boxes per scene (default: about one per 8 free aisle cells)");
  gen_app->add_flag("--pddl", generate->pddl,
                    "also write each scene's abstraction (seed 0) and domain.pddl: a flax bench "
                    "suite");
  gen_app->add_flag("-q,--quiet", generate->quiet, "no progress on stderr");

  return [=]() -> int {
    if (abs_app->parsed()) return run_abstract(*abstract);
    if (plan_app->parsed()) return run_plan(*plan);
    if (gen_app->parsed()) return run_generate(*generate);
    return static_cast<int>(ExitCode::kUsage);
  };
}

const bool registered = register_command(
    {"scene", "robot scenes: abstract to MazeNamo, plan to skills, generate warehouses", setup});

}  // namespace
}  // namespace flax::cli
