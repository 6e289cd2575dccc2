// Heuristic evaluations per second on 10x10 MazeNamo expert task 0: LM-cut, and landmark count
// with preferred operators (as lama-first asks for them). The states are the initial state and
// those of a fixed random walk from it, so values are not just those of one state.
//   bench_heuristics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "search/heuristic.hpp"
#include "search/landmarks.hpp"

namespace {

using flax::search::StateId;
using State = std::vector<int32_t>;

struct Fixture {
  flax::GroundTask task;
  std::vector<State> walk;  // walk[0] is the initial state; walk[i + 1] = walk[i] after ops[i]
  std::vector<int32_t> ops;
};

const Fixture& fixture() {
  static const Fixture fixture = [] {
    const std::string root = FLAX_TEST_DATA_DIR "/reference/";  // tests/data's copy
    flax::LiftedTask lifted = flax::load_task(
        root + "domains/mazenamo.pddl", root + "mazenamo/10x10_expert/mazenamo_problem_0.pddl");
    Fixture f;
    f.task = flax::ground(lifted).task;
    f.walk.push_back(f.task.initial_state);
    std::mt19937 rng(1);
    for (int step = 0; step < 63; ++step) {
      const State& s = f.walk.back();
      std::vector<int32_t> applicable;
      for (int32_t o = 0; o < f.task.num_operators(); ++o) {
        bool ok = true;
        for (const flax::FactPair& p : f.task.operators[o].preconditions) ok &= s[p.var] == p.value;
        if (ok) applicable.push_back(o);
      }
      if (applicable.empty()) break;
      int32_t op = applicable[rng() % applicable.size()];
      State t = s;
      for (const flax::FactPair& e : f.task.operators[op].effects) t[e.var] = e.value;
      f.ops.push_back(op);
      f.walk.push_back(t);
    }
    return f;
  }();
  return fixture;
}

void BM_LmCut(benchmark::State& state) {
  const Fixture& f = fixture();
  auto h = flax::search::make_lmcut(f.task);
  size_t i = 0;
  int64_t sum = 0;
  for (auto _ : state) {
    sum += h->evaluate(f.walk[i], static_cast<StateId>(i), nullptr);
    i = (i + 1) % f.walk.size();
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
  state.counters["operators"] = f.task.num_operators();
  state.counters["h_init"] = static_cast<double>(h->evaluate(f.walk[0], 0, nullptr));
}
BENCHMARK(BM_LmCut)->Unit(benchmark::kMicrosecond);

void BM_LandmarkCount(benchmark::State& state) {
  const Fixture& f = fixture();
  auto h = flax::search::make_landmark_count(f.task);
  h->notify_initial_state(f.walk[0], 0);
  for (size_t i = 0; i < f.ops.size(); ++i) {
    h->notify_transition(f.walk[i], static_cast<StateId>(i), f.ops[i], f.walk[i + 1],
                         static_cast<StateId>(i + 1));
  }
  size_t i = 0;
  int64_t sum = 0;
  std::vector<int32_t> preferred;
  for (auto _ : state) {
    preferred.clear();
    sum += h->evaluate(f.walk[i], static_cast<StateId>(i), &preferred);
    i = (i + 1) % f.walk.size();
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
  state.counters["landmarks"] = flax::search::compute_landmarks(f.task).num_landmarks();
  state.counters["h_init"] = static_cast<double>(h->evaluate(f.walk[0], 0, nullptr));
}
BENCHMARK(BM_LandmarkCount)->Unit(benchmark::kMicrosecond);

void BM_LandmarkTransition(benchmark::State& state) {
  const Fixture& f = fixture();
  auto h = flax::search::make_landmark_count(f.task);
  h->notify_initial_state(f.walk[0], 0);
  size_t i = 0;
  for (auto _ : state) {
    h->notify_transition(f.walk[i], static_cast<StateId>(i), f.ops[i], f.walk[i + 1],
                         static_cast<StateId>(i + 1));
    i = (i + 1) % f.ops.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LandmarkTransition)->Unit(benchmark::kMicrosecond);

void BM_LandmarkGeneration(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(flax::search::compute_landmarks(f.task));
}
BENCHMARK(BM_LandmarkGeneration)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
