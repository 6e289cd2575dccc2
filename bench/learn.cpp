// Object-importance benchmarks: graph building and inference on a 15x15 MazeNamo task (target:
// scoring under 1 ms), and one training epoch over the 200 reference 10x10 training tasks
// (target: 301 epochs under 60 s, i.e. an epoch under ~200 ms).
//
//   bench_learn --benchmark_filter=Score   (the 1 ms target)
//   bench_learn --benchmark_filter=Epoch   (x 301 for a full training run)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "flax/learn.hpp"
#include "flax/mazenamo.hpp"
#include "flax/pddl.hpp"
#include "methods/labels.hpp"

namespace {

flax::LiftedTask maze_task(int size, uint64_t seed) {
  flax::mazenamo::GeneratorOptions options;
  options.size = size;
  return flax::mazenamo::task_from_map(flax::mazenamo::generate(options, seed));
}

void BM_BuildGraph15x15(benchmark::State& state) {
  const flax::LiftedTask task = maze_task(15, 1);
  const flax::Vocabulary vocabulary = flax::Vocabulary::from_tasks({&task});
  for (auto _ : state) benchmark::DoNotOptimize(flax::build_graph(task, vocabulary));
  const flax::RelationalGraph graph = flax::build_graph(task, vocabulary);
  state.counters["nodes"] = graph.num_nodes;
  state.counters["edges"] = graph.num_edges;
}
BENCHMARK(BM_BuildGraph15x15)->Unit(benchmark::kMicrosecond);

void BM_ScoreGraph15x15(benchmark::State& state) {
  const flax::LiftedTask task = maze_task(15, 1);
  const flax::Vocabulary vocabulary = flax::Vocabulary::from_tasks({&task});
  const flax::ImportanceModel model(task.domain->name, vocabulary, flax::NetworkShape{}, 1);
  const flax::RelationalGraph graph = flax::build_graph(task, vocabulary);
  for (auto _ : state) benchmark::DoNotOptimize(model.score(graph));
  state.counters["nodes"] = graph.num_nodes;
  state.counters["edges"] = graph.num_edges;
}
BENCHMARK(BM_ScoreGraph15x15)->Unit(benchmark::kMicrosecond);

// Graph building included: what Flax's step 1 pays per task.
void BM_ScoreTask15x15(benchmark::State& state) {
  const flax::LiftedTask task = maze_task(15, 1);
  const flax::ImportanceModel model(task.domain->name, flax::Vocabulary::from_tasks({&task}),
                                    flax::NetworkShape{}, 1);
  for (auto _ : state) benchmark::DoNotOptimize(model.score(task));
}
BENCHMARK(BM_ScoreTask15x15)->Unit(benchmark::kMicrosecond);

// Labels do not change the arithmetic; goal objects plus a fixed sample stand in for them.
// The 200 training tasks are not copied into tests/data: without ../shared this one is skipped.
void BM_TrainEpoch200Reference10x10(benchmark::State& state) {
  const std::string root = FLAX_SHARED_DIR "/reference";
  if (!std::filesystem::is_directory(root + "/mazenamo/10x10_train")) {
    const std::string why = "../shared not found: " +
                            std::filesystem::path(root).parent_path().lexically_normal().string() +
                            " does not exist; this benchmark needs its 200 training tasks";
    state.SkipWithError(why.c_str());
    return;
  }
  const auto files = flax::problem_files({root + "/mazenamo/10x10_train"});
  const auto domain = flax::load_domain(root + "/domains/mazenamo.pddl");
  std::vector<flax::LabeledTask> examples;
  for (const std::string& file : files) {
    flax::LabeledTask example{flax::parse_problem(flax::read_file(file), file, domain), {}};
    example.important = example.task.goal_objects();
    for (int o = 0; o < example.task.num_objects(); o += 9) example.important.push_back(o);
    examples.push_back(std::move(example));
  }
  flax::TrainingOptions options;
  options.epochs = 1;
  for (auto _ : state) benchmark::DoNotOptimize(flax::train_importance_model(examples, options));
  state.counters["tasks"] = static_cast<double>(examples.size());
}
BENCHMARK(BM_TrainEpoch200Reference10x10)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
