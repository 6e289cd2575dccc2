// Validation speed: a 60-step plan on 15x15 and 22x22 MazeNamo tasks (the 22x22 one has about
// 3,000 initial atoms). The target is under 1 ms for the 60-step plan on 15x15.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "../tests/plan/maze_fixture.hpp"
#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"

namespace {

const std::string kReference = FLAX_TEST_DATA_DIR "/reference";  // tests/data's copy

// Rows 1-6 are open for the robot's walk; below them walls, heavy and light boxes and empty
// cells alternate, so the state is as large as a real maze's.
std::vector<std::string> maze_rows(int size) {
  std::vector<std::string> rows(size, std::string(size, '#'));
  const char pattern[] = "#H.L.#.H..L";
  for (int row = 1; row + 1 < size; ++row) {
    for (int col = 1; col + 1 < size; ++col) {
      rows[row][col] = row <= 6 ? '.' : pattern[(row * 7 + col * 3) % (sizeof(pattern) - 1)];
    }
  }
  rows[1][1] = 'R';
  return rows;
}

// A serpentine walk through the open rows from the top-left interior cell, facing right: exactly
// `steps` moves and turns. Returns the plan text; `end_cell` gets the robot's last cell.
std::string walk(int size, int steps, int& end_cell) {
  std::vector<std::string> plan;
  int row = 1, col = 1;
  bool heading_right = true;
  const auto cell = [&](int r, int c) { return flax::testing::maze_cell(r * size + c); };
  const auto room = [&] { return static_cast<int>(plan.size()) < steps; };
  const auto move = [&](int to_row, int to_col, const std::string& direction) {
    if (!room()) return;
    plan.push_back("(MoveForwardWhen" + direction + " r " + cell(row, col) + " " +
                   cell(to_row, to_col) + ")");
    row = to_row;
    col = to_col;
  };
  const auto turn = [&](const std::string& action) {
    if (room()) plan.push_back(action);
  };
  while (room()) {
    const int next = heading_right ? col + 1 : col - 1;
    if (next >= 1 && next <= size - 2) {
      move(row, next, heading_right ? "Right" : "Left");
      continue;
    }
    turn(heading_right ? "(TurnRightWhenRight r)" : "(TurnLeftWhenLeft r)");
    move(row + 1, col, "Down");
    turn(heading_right ? "(TurnRightWhenDown r)" : "(TurnLeftWhenDown r)");
    heading_right = !heading_right;
  }
  end_cell = row * size + col;
  std::string text;
  for (const std::string& step : plan) text += step + "\n";
  return text;
}

struct Fixture {
  flax::LiftedTask task;
  flax::Plan plan;
  std::string plan_text;
};

Fixture make_fixture(int size) {
  int end_cell = 0;
  std::string plan_text = walk(size, 60, end_cell);
  const auto domain = flax::load_domain(kReference + "/domains/mazenamo.pddl");
  Fixture fixture{
      flax::parse_problem(flax::testing::maze_problem(
                              maze_rows(size), "(rAt r " + flax::testing::maze_cell(end_cell) + ")",
                              "Right", "synthetic"),
                          "<synthetic>", domain),
      {},
      plan_text};
  fixture.plan = flax::parse_plan(plan_text, "<walk>", fixture.task);
  const flax::ValidationResult result = flax::validate(fixture.task, fixture.plan);
  if (!result.valid || fixture.plan.steps.size() != 60) {
    throw flax::FlaxError(flax::ExitCode::kInternal, "benchmark plan is broken: " + result.message);
  }
  return fixture;
}

void BM_Validate60Steps(benchmark::State& state) {
  const Fixture fixture = make_fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(flax::validate(fixture.task, fixture.plan));
  state.counters["init_atoms"] = static_cast<double>(fixture.task.init.size());
  state.counters["steps"] = static_cast<double>(fixture.plan.steps.size());
}
BENCHMARK(BM_Validate60Steps)->Arg(15)->Arg(22)->Unit(benchmark::kMicrosecond);

void BM_ParseAndValidate60Steps(benchmark::State& state) {
  const Fixture fixture = make_fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const flax::Plan plan = flax::parse_plan(fixture.plan_text, "<walk>", fixture.task);
    benchmark::DoNotOptimize(flax::validate(fixture.task, plan));
  }
}
BENCHMARK(BM_ParseAndValidate60Steps)->Arg(15)->Unit(benchmark::kMicrosecond);

void BM_Simulate60Steps(benchmark::State& state) {
  const Fixture fixture = make_fixture(15);
  for (auto _ : state) benchmark::DoNotOptimize(flax::simulate(fixture.task, fixture.plan));
}
BENCHMARK(BM_Simulate60Steps)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
