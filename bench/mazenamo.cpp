// MazeNamo micro-benchmarks: generating + writing one task, and rendering a plan to HTML.
#include <benchmark/benchmark.h>

#include "flax/mazenamo.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"

namespace {

using namespace flax;

// Target: under 1 ms for a 15 x 15 task.
void BM_GenerateAndWrite15x15(benchmark::State& state) {
  uint64_t seed = 0;
  for (auto _ : state) {
    mazenamo::Map map = mazenamo::generate({.size = 15}, mazenamo::maze_seed(1, seed++));
    std::string text = mazenamo::write_problem(map);
    benchmark::DoNotOptimize(text.data());
  }
}
BENCHMARK(BM_GenerateAndWrite15x15)->Unit(benchmark::kMicrosecond);

// The unsolvability proofs flax plan runs before grounding a MazeNamo task, over the first 20
// mazes of `flax mazenamo generate --size N --seed 19` (the time is for all 20): box reachability
// (argument 0), the gate boxes (1). Target: milliseconds a maze, small beside grounding.
void BM_UnsolvableProofs(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const bool gates = state.range(1) == 1;
  std::vector<mazenamo::Map> maps;
  for (uint64_t i = 0; i < 20; ++i) {
    maps.push_back(mazenamo::generate({.size = size}, mazenamo::maze_seed(19, i)));
  }
  int proved = 0;
  for (auto _ : state) {
    proved = 0;
    for (const mazenamo::Map& map : maps) {
      if (gates ? mazenamo::gate_box_proof(map) : mazenamo::box_reachability_proof(map)) ++proved;
    }
    benchmark::DoNotOptimize(proved);
  }
  state.counters["proved"] = proved;
}
BENCHMARK(BM_UnsolvableProofs)
    ->ArgsProduct({{20, 30, 50}, {0, 1}})
    ->ArgNames({"size", "gates"})
    ->Unit(benchmark::kMillisecond);

// The example's 19 steps, then turns in place up to 50 steps.
Plan fifty_steps(const LiftedTask& task) {
  Plan plan = load_plan(std::string(FLAX_SOURCE_DIR) + "/data/examples/mazenamo_10x10.plan", task);
  const char* turns[4] = {"turnleftwhenleft", "turnleftwhendown", "turnleftwhenright",
                          "turnleftwhenup"};
  ObjectId robot = *task.find_object("r");
  for (int i = 0; plan.steps.size() < 50; ++i) {
    plan.steps.push_back(PlanStep{*task.domain->find_action(turns[i % 4]), {robot}});
  }
  return plan;
}

// Target: under 100 ms for a 50-step plan (simulation, state reading and the page).
void BM_RenderHtml50Steps(benchmark::State& state) {
  LiftedTask task = mazenamo::load_task_or_map(std::string(FLAX_SOURCE_DIR) +
                                               "/data/examples/mazenamo_10x10.pddl");
  Plan plan = fifty_steps(task);
  for (auto _ : state) {
    std::vector<mazenamo::Map> states = mazenamo::plan_states(task, plan);
    std::vector<std::string> actions;
    for (const PlanStep& step : plan.steps) actions.push_back(step_string(step, task));
    std::string html = mazenamo::render_html(states, actions, "bench");
    benchmark::DoNotOptimize(html.data());
  }
}
BENCHMARK(BM_RenderHtml50Steps)->Unit(benchmark::kMillisecond);

// For comparison: the same 51 states as PNG frames in memory.
void BM_RenderPng50Steps(benchmark::State& state) {
  LiftedTask task = mazenamo::load_task_or_map(std::string(FLAX_SOURCE_DIR) +
                                               "/data/examples/mazenamo_10x10.pddl");
  std::vector<mazenamo::Map> states = mazenamo::plan_states(task, fifty_steps(task));
  for (auto _ : state) {
    for (const auto& map : states) benchmark::DoNotOptimize(mazenamo::render_png(map).data());
  }
}
BENCHMARK(BM_RenderPng50Steps)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
