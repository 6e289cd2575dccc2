// `flax render TASK [--plan PLAN] --out FILE [--frames DIR]`: pictures of MazeNamo tasks.
//
// TASK is a PDDL problem (against --domain or the built-in MazeNamo domain) or a map file. The
// extension of --out picks PNG, SVG or, for .html, the interactive plan player. With --plan,
// images show the final state, the player shows every step, and --frames DIR writes one image
// per state. Frames come from the validator's simulation, so an invalid plan is an error (exit 1)
// naming the first inapplicable step. --sets STATS.json draws the object sets of a method's
// run (`flax plan --stats-json`) over the maze, like the paper's importance-set figure.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "flax/plan.hpp"
#include "flax/run_record.hpp"
#include "flax/scene.hpp"

namespace flax::cli {
namespace {

struct RenderArgs {
  std::string task, domain, plan, out, frames, frame_format = "png", sets;
  int cell = 32;
  int step = 0;  // with --sets: the sets as of this step (1-based); 0: the last before a fallback
};

mazenamo::ObjectSet set_from_reason(const std::string& reason) {
  if (reason.rfind("rough plan", 0) == 0) return mazenamo::ObjectSet::kRoughPlan;
  if (reason.rfind("rule", 0) == 0) return mazenamo::ObjectSet::kRule;
  return mazenamo::ObjectSet::kKept;  // "goal", "score ..."
}

// The objects of a run's steps up to `step`, each with the set that first brought it in.
std::vector<std::pair<std::string, mazenamo::ObjectSet>> read_sets(const std::string& path,
                                                                   int step) {
  std::ifstream in(path);
  if (!in) throw FlaxError(ExitCode::kBadInput, path + ": cannot read the stats file");
  RunRecord stats;
  try {
    stats = run_record_from_json(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception& error) {
    throw FlaxError(ExitCode::kBadInput, path + ": not JSON: " + error.what());
  } catch (const FlaxError& error) {
    throw FlaxError(ExitCode::kBadInput, path + ": " + error.what());
  }
  if (stats.steps.empty()) {
    throw FlaxError(ExitCode::kBadInput,
                    path + ": no steps (write it with flax plan --method flax|ploi|... "
                           "--stats-json)");
  }
  const std::vector<StepRecord>& steps = stats.steps;
  size_t last = steps.size();
  if (step > 0) {
    if (static_cast<size_t>(step) > steps.size()) {
      throw FlaxError(ExitCode::kUsage, fmt::format("--step {}: the run has {} steps", step,
                                                    steps.size()));
    }
    last = static_cast<size_t>(step);
  } else {
    // The fallback to the full task keeps everything: show the sets the method itself built.
    for (size_t i = 0; i < steps.size(); ++i) {
      if ((steps[i].step == StepKind::kFull || steps[i].step == StepKind::kFallback) && i > 0) {
        last = i;
        break;
      }
    }
  }
  std::vector<std::pair<std::string, mazenamo::ObjectSet>> sets;
  for (size_t i = 0; i < last; ++i) {
    if (!steps[i].added) {
      throw FlaxError(ExitCode::kBadInput,
                      fmt::format("{}: steps[{}].added: missing (a stats file of flax plan has "
                                  "it on every step)", path, i));
    }
    for (const AddedObject& added : *steps[i].added) {
      sets.emplace_back(added.name, set_from_reason(added.reason));
    }
  }
  return sets;
}

int run_render(const RenderArgs& args) {
  if (args.out.empty() && args.frames.empty()) {
    throw FlaxError(ExitCode::kUsage, "nothing to do: give --out FILE and/or --frames DIR");
  }
  // A robot scene (docs/scene.md) has its own pictures; its --plan is a skill file.
  if (scene::is_scene_file(args.task)) {
    scene::render_scene_file(args.task, args.plan, args.out, args.cell);
    return 0;
  }
  LiftedTask task = mazenamo::load_task_or_map(args.task, args.domain);
  std::vector<mazenamo::Map> states;
  std::vector<std::string> actions;
  if (args.plan.empty()) {
    states.push_back(mazenamo::map_from_task(task));
  } else {
    Plan plan = load_plan(args.plan, task);
    states = mazenamo::plan_states(task, plan);
    for (const PlanStep& step : plan.steps) actions.push_back(step_string(step, task));
  }
  mazenamo::RenderOptions options;
  options.cell_pixels = args.cell;
  if (!args.sets.empty()) options.marks = mazenamo::object_marks(task, read_sets(args.sets, args.step));
  if (!args.out.empty()) {
    std::string ext = std::filesystem::path(args.out).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".html" || ext == ".htm") {
      std::string title = std::filesystem::path(args.task).filename().string();
      std::string page = mazenamo::render_html(states, actions, title, options);
      std::ofstream out(args.out, std::ios::binary | std::ios::trunc);
      out << page;
      if (!out) throw FlaxError(ExitCode::kBadInput, args.out + ": cannot write file");
    } else {
      mazenamo::render_image(states.back(), args.out, options);
    }
  }
  if (!args.frames.empty()) {
    auto paths = mazenamo::render_frames(states, args.frames, args.frame_format, options);
    fmt::print("wrote {} frames to {}\n", paths.size(), args.frames);
  }
  return 0;
}

std::function<int()> setup(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  app.add_option("task", args->task, "PDDL problem or map file (.map text or .json)")->required();
  app.add_option("--domain", args->domain, "PDDL domain (default: the built-in MazeNamo domain)");
  app.add_option("--plan", args->plan, "plan in the IPC format to draw step by step");
  app.add_option("--out", args->out, "output: .png, .svg, or .html (the plan player)");
  app.add_option("--frames", args->frames, "write one image per plan state into this directory");
  app.add_option("--frame-format", args->frame_format, "png or svg")->default_val("png");
  app.add_option("--cell", args->cell, "pixels per cell")->default_val(32);
  app.add_option("--sets", args->sets,
                 "stats JSON of a flax plan run: draw its object sets (kept, rough plan, rule, "
                 "pruned) over the maze");
  app.add_option("--step", args->step,
                 "with --sets: the sets as of step N (default: the last step before a fallback)")
      ->check(CLI::NonNegativeNumber);
  return [args] { return run_render(*args); };
}

const bool registered =
    register_command({"render", "draw a MazeNamo task or plan (PNG, SVG, HTML player)", setup});

}  // namespace
}  // namespace flax::cli
