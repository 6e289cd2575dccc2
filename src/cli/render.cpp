// `flax render TASK [--plan PLAN] --out FILE [--frames DIR]`: pictures of MazeNamo tasks.
//
// TASK is a PDDL problem (against --domain or the built-in MazeNamo domain) or a map file. The
// extension of --out picks PNG, SVG or, for .html, the interactive plan player. With --plan,
// images show the final state, the player shows every step, and --frames DIR writes one image
// per state. Frames come from the validator's simulation, so an invalid plan is an error (exit 1)
// naming the first inapplicable step.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/command.hpp"
#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "flax/plan.hpp"

namespace flax::cli {
namespace {

struct RenderArgs {
  std::string task, domain, plan, out, frames, frame_format = "png";
  int cell = 32;
};

int run_render(const RenderArgs& args) {
  if (args.out.empty() && args.frames.empty()) {
    throw FlaxError(ExitCode::kUsage, "nothing to do: give --out FILE and/or --frames DIR");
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
  return [args] { return run_render(*args); };
}

const bool registered =
    register_command({"render", "draw a MazeNamo task or plan (PNG, SVG, HTML player)", setup});

}  // namespace
}  // namespace flax::cli
