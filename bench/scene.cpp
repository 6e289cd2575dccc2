// Scene abstraction: a 30x30-unit warehouse with 200 obstacles (walls, racks and boxes) to a
// MazeNamo problem, packing and adjacency and PDDL text included. Target: under 50 ms.
#include "flax/scene.hpp"

#include <benchmark/benchmark.h>

namespace {

flax::scene::Scene warehouse_with(int size, int obstacles, uint64_t seed) {
  flax::scene::SceneGeneratorOptions options;
  options.size = size;
  options.boxes = 0;
  const int fixed = static_cast<int>(flax::scene::generate_scene(options, seed).fixed.size());
  options.boxes = obstacles - fixed;
  return flax::scene::generate_scene(options, seed);
}

void BM_AbstractWarehouse30x30With200Obstacles(benchmark::State& state) {
  const flax::scene::Scene scene = warehouse_with(30, 200, 1);
  uint64_t seed = 0;
  size_t positions = 0, edges = 0;
  for (auto _ : state) {
    flax::scene::Abstraction a = flax::scene::abstract_scene(scene, seed++ % 8);
    positions = a.positions.size();
    edges = a.edges.size();
    benchmark::DoNotOptimize(a.problem_pddl.data());
  }
  state.counters["obstacles"] = static_cast<double>(scene.fixed.size() + scene.movable.size());
  state.counters["positions"] = static_cast<double>(positions);
  state.counters["edges"] = static_cast<double>(edges);
  state.SetLabel("fixed " + std::to_string(scene.fixed.size()) + ", boxes " +
                 std::to_string(scene.movable.size()));
}
BENCHMARK(BM_AbstractWarehouse30x30With200Obstacles)->Unit(benchmark::kMillisecond);

// The same abstraction parsed into a LiftedTask, as `flax scene plan` does before planning.
void BM_AbstractAndParse30x30(benchmark::State& state) {
  const flax::scene::Scene scene = warehouse_with(30, 200, 1);
  for (auto _ : state) {
    flax::scene::Abstraction a = flax::scene::abstract_scene(scene, 0);
    flax::LiftedTask task = flax::scene::abstraction_task(a);
    benchmark::DoNotOptimize(task.object_names.data());
  }
}
BENCHMARK(BM_AbstractAndParse30x30)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
