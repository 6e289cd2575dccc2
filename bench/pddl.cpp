// Parsing speed of the PDDL front-end on MazeNamo: the largest reference problem and synthetic
// n x n grids written the way the reference generator writes them (cells p{row*n+col}, obstacles
// o{cell}, adjacency upTo/downTo/leftTo/rightTo). Run with --benchmark_repetitions=N
// --benchmark_report_aggregates_only=true for medians.
#include "flax/pddl.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

namespace {

// The reference files, as copied into tests/data (a clone alone has them).
const std::string kReference = FLAX_TEST_DATA_DIR "/reference";

std::string mazenamo_domain_text() {
  return flax::read_file(kReference + "/domains/mazenamo.pddl");
}

// The largest problem of the reference MazeNamo suites (13,089 bytes), copied into tests/data.
std::string largest_reference_problem() {
  return flax::read_file(kReference + "/mazenamo/10x10_expert/mazenamo_problem_15.pddl");
}

// "o12", "p7": built by appending; g++ 12 warns falsely (-Wrestrict) on "literal" + string.
std::string named(char prefix, int id) {
  std::string name(1, prefix);
  name += std::to_string(id);
  return name;
}

void add_atom(std::string& out, const char* predicate, const std::string& a,
              const std::string& b = "") {
  out += "    (";
  out += predicate;
  out += ' ';
  out += a;
  if (!b.empty()) {
    out += ' ';
    out += b;
  }
  out += ")\n";
}

// A deterministic n x n maze: about half of the cells hold walls or boxes.
std::string synthetic_problem(int n) {
  std::string objects = "    r - robot\n", init;
  uint32_t state = 12345;
  auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  auto cell = [&](int row, int col) { return named('p', row * n + col); };
  init += "    (handempty)\n    (dirIsUp r)\n    (rAt r p0)\n";
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      const int id = row * n + col;
      const std::string p = cell(row, col);
      objects += "    ";
      objects += p;
      objects += " - pos\n";
      uint32_t roll = id == 0 || id == n * n - 1 ? 99 : next() % 6;
      if (roll <= 2) {
        const std::string o = named('o', id);
        objects += "    ";
        objects += o;
        objects += " - obstacle\n";
        add_atom(init, "oAt", o, p);
        if (roll >= 1) {
          add_atom(init, "onGround", o);
          add_atom(init, "clear", o);
          add_atom(init, "isMoveable", o);
          add_atom(init, roll == 1 ? "isHeavy" : "isLight", o);
        }
      } else {
        add_atom(init, "posEmpty", p);
      }
      if (row + 1 < n) add_atom(init, "upTo", p, cell(row + 1, col));
      if (row > 0) add_atom(init, "downTo", p, cell(row - 1, col));
      if (col + 1 < n) add_atom(init, "leftTo", p, cell(row, col + 1));
      if (col > 0) add_atom(init, "rightTo", p, cell(row, col - 1));
    }
  }
  std::string text = "(define (problem mazenamo_synthetic)\n  (:domain mazenamo)\n  (:objects\n";
  text += objects;
  text += "  )\n  (:init\n";
  text += init;
  text += "  )\n  (:goal (rAt r ";
  text += cell(n - 1, n - 1);
  text += "))\n)\n";
  return text;
}

void parse(benchmark::State& state, const std::string& problem) {
  auto domain = flax::parse_domain(mazenamo_domain_text(), "mazenamo.pddl");
  size_t atoms = 0;
  for (auto _ : state) {
    flax::LiftedTask task = flax::parse_problem(problem, "problem.pddl", domain);
    atoms = task.init.size();
    benchmark::DoNotOptimize(task);
  }
  state.counters["init_atoms"] = static_cast<double>(atoms);
  state.counters["bytes"] = static_cast<double>(problem.size());
}

void BM_ParseMazenamoDomain(benchmark::State& state) {
  const std::string text = mazenamo_domain_text();
  for (auto _ : state) benchmark::DoNotOptimize(flax::parse_domain(text, "mazenamo.pddl"));
}
BENCHMARK(BM_ParseMazenamoDomain)->Unit(benchmark::kMicrosecond);

void BM_ParseLargestReferenceMazenamo(benchmark::State& state) {
  parse(state, largest_reference_problem());
}
BENCHMARK(BM_ParseLargestReferenceMazenamo)->Unit(benchmark::kMicrosecond);

void BM_ParseSyntheticMazenamo(benchmark::State& state) {
  parse(state, synthetic_problem(static_cast<int>(state.range(0))));
}
// 15 x 15 is the size of the target; 22 x 22 has about 3,000 initial atoms.
BENCHMARK(BM_ParseSyntheticMazenamo)->Arg(15)->Arg(22)->Unit(benchmark::kMicrosecond);

void BM_WriteSyntheticMazenamo(benchmark::State& state) {
  auto domain = flax::parse_domain(mazenamo_domain_text(), "mazenamo.pddl");
  flax::LiftedTask task = flax::parse_problem(synthetic_problem(15), "problem.pddl", domain);
  for (auto _ : state) benchmark::DoNotOptimize(flax::write_problem(task));
}
BENCHMARK(BM_WriteSyntheticMazenamo)->Unit(benchmark::kMicrosecond);

void BM_RestrictSyntheticMazenamo(benchmark::State& state) {
  auto domain = flax::parse_domain(mazenamo_domain_text(), "mazenamo.pddl");
  flax::LiftedTask task = flax::parse_problem(synthetic_problem(15), "problem.pddl", domain);
  std::vector<flax::ObjectId> keep;
  for (flax::ObjectId i = 0; i < task.num_objects(); i += 2) keep.push_back(i);
  for (auto _ : state) benchmark::DoNotOptimize(task.restrict(keep));
}
BENCHMARK(BM_RestrictSyntheticMazenamo)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
