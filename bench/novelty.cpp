// NoveltyTables micro-benchmarks: bit tests per second of bfws's novelty evaluation, on states
// shaped like a SokomindPlus 18x18 task's (311 variables of 34 values: 10,574 facts, a 7 MB
// pair table per partition), where the evaluation is most of the search (docs/search.md,
// "The pair look-ups read before they write").
//
//   bench_novelty --benchmark_filter=Whole     a state evaluated whole (its partition differs
//                                              from its parent's): all 48,205 pairs
//   bench_novelty --benchmark_filter=Changed   a child in its parent's partition: the pairs with
//                                              the two facts its operator changed
// The states come from a fixed random generator, so every run evaluates the same sequence; the
// tables fill as the sequence goes on, so later evaluations mostly read bits set before, as in
// a search.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "search/novelty.hpp"

namespace {

constexpr int kVariables = 311;
constexpr int kValues = 34;
constexpr int kPartitions = 8;

std::vector<int32_t> random_state(std::mt19937& random) {
  std::vector<int32_t> facts(kVariables);
  // Values drawn from a few per variable, as a search's states share most of their facts.
  for (int v = 0; v < kVariables; ++v) facts[v] = v * kValues + static_cast<int32_t>(random() % 4);
  return facts;
}

void BM_Novelty_Whole(benchmark::State& bench) {
  std::mt19937 random(11);
  std::vector<std::vector<int32_t>> states;
  for (int i = 0; i < 256; ++i) states.push_back(random_state(random));
  flax::search::NoveltyTables tables(kVariables * kValues, 2, int64_t{1} << 30);
  int64_t evaluations = 0;
  size_t next = 0;
  for (auto _ : bench) {
    const auto& facts = states[next++ % states.size()];
    benchmark::DoNotOptimize(
        tables.evaluate(static_cast<int32_t>(evaluations % kPartitions), facts, nullptr));
    ++evaluations;
  }
  const double pairs = static_cast<double>(kVariables) * (kVariables - 1) / 2;
  bench.counters["tests/s"] =
      benchmark::Counter(static_cast<double>(evaluations) * pairs, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Novelty_Whole)->Unit(benchmark::kMicrosecond);

void BM_Novelty_Changed(benchmark::State& bench) {
  std::mt19937 random(12);
  std::vector<int32_t> parent = random_state(random);
  flax::search::NoveltyTables tables(kVariables * kValues, 2, int64_t{1} << 30);
  for (int p = 0; p < kPartitions; ++p) tables.evaluate(p, parent, nullptr);
  std::vector<int32_t> child;
  std::vector<int32_t> changed;
  int64_t evaluations = 0;
  for (auto _ : bench) {
    child = parent;
    changed.clear();
    for (int k = 0; k < 2; ++k) {
      const int v = static_cast<int>(random() % kVariables);
      child[v] = v * kValues + static_cast<int32_t>(random() % kValues);
      changed.push_back(child[v]);
    }
    if (changed[0] / kValues == changed[1] / kValues) changed.erase(changed.begin());
    benchmark::DoNotOptimize(
        tables.evaluate(static_cast<int32_t>(evaluations % kPartitions), child, &changed));
    ++evaluations;
  }
  bench.counters["tests/s"] = benchmark::Counter(
      static_cast<double>(evaluations) * 2 * kVariables, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Novelty_Changed)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
