// Grounding on the reference tasks: Fast Downward's operator counts on MazeNamo, the MazeNamo
// variables, permutation invariance (tests/data), and every IPC task (../shared, where it exists).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flax/ground_task.hpp"
#include "flax/pddl.hpp"
#include "ground/ground_checks.hpp"
#include "test_data.hpp"

namespace flax {
namespace {

using testing::test_data;

struct FdRow {
  std::string suite, problem;
  int64_t operators = 0;
};

std::vector<FdRow> fd_rows() {
  std::ifstream in(test_data("reference/fd_lama_first_10x10.tsv"));
  std::string line;
  std::getline(in, line);
  std::vector<FdRow> rows;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    FdRow row;
    fields >> row.suite >> row.problem >> row.operators;
    rows.push_back(row);
  }
  return rows;
}

std::shared_ptr<const Domain> mazenamo_domain() {
  static auto domain = load_domain(test_data("reference/domains/mazenamo.pddl"));
  return domain;
}

LiftedTask mazenamo(const std::string& suite, const std::string& problem) {
  const std::string path = test_data("reference/mazenamo/" + suite + "/" + problem);
  return parse_problem(read_file(path), path, mazenamo_domain());
}

// Fast Downward's translator keeps exactly the relaxed-reachable operators that change some
// variable; so does Flax, and the counts agree on all 40 reference tasks.
TEST(GroundReference, MazeNamoOperatorCountsMatchFastDownward) {
  const std::vector<FdRow> rows = fd_rows();
  ASSERT_EQ(rows.size(), 40u);
  for (const FdRow& row : rows) {
    GroundingResult r = ground(mazenamo(row.suite, row.problem));
    ASSERT_EQ(r.status, GroundingStatus::kOk) << row.suite << "/" << row.problem;
    EXPECT_EQ(r.stats.operators, row.operators) << row.suite << "/" << row.problem;
  }
}

const GroundVariable* variable_of(const GroundTask& g, const LiftedTask& t,
                                  const std::string& atom) {
  for (size_t a = 0; a < g.atoms.size(); ++a) {
    if (t.atom_string(g.atoms[a]) == atom) return &g.variables.at(g.atom_facts[a].var);
  }
  return nullptr;
}

std::vector<std::string> value_names(const GroundTask& g, const LiftedTask& t,
                                     const GroundVariable& var) {
  std::vector<std::string> names;
  for (int32_t atom : var.value_atoms) {
    names.push_back(atom < 0 ? "none" : t.atom_string(g.atoms[atom]));
  }
  return names;
}

TEST(GroundReference, MazeNamoVariables) {
  LiftedTask task = mazenamo("10x10_expert", "mazenamo_problem_0.pddl");
  GroundingResult r = ground(task);
  ASSERT_EQ(r.status, GroundingStatus::kOk);
  const GroundTask& g = r.task;
  testing::check_contract(g);

  // The robot's position: one variable over every reachable rAt atom, never empty.
  const GroundVariable* position = variable_of(g, task, "(rat r p36)");
  ASSERT_NE(position, nullptr);
  int reachable_positions = 0;
  for (const GroundAtom& a : g.atoms)
    reachable_positions += task.atom_string(a).rfind("(rat ", 0) == 0;
  EXPECT_EQ(position->domain_size(), reachable_positions);
  for (const std::string& name : value_names(g, task, *position))
    EXPECT_EQ(name.rfind("(rat r ", 0), 0u);

  // The heading: one variable of four values.
  const GroundVariable* heading = variable_of(g, task, "(dirisup r)");
  ASSERT_NE(heading, nullptr);
  EXPECT_EQ(value_names(g, task, *heading),
            (std::vector<std::string>{"(dirisup r)", "(dirisdown r)", "(dirisleft r)",
                                      "(dirisright r)"}));

  // A light box: its cell or the robot's gripper, never both, never neither.
  const GroundVariable* box = variable_of(g, task, "(oat o12 p11)");
  ASSERT_NE(box, nullptr);
  const std::vector<std::string> box_values = value_names(g, task, *box);
  EXPECT_NE(std::find(box_values.begin(), box_values.end(), "(holding r o12)"), box_values.end());
  EXPECT_EQ(std::find(box_values.begin(), box_values.end(), "none"), box_values.end());

  // Walls never move: their positions are static, compiled away.
  EXPECT_EQ(variable_of(g, task, "(oat o1 p0)"), nullptr);
  EXPECT_GT(r.stats.static_atoms, 0);
  EXPECT_LE(r.stats.state_bytes, 32);
  EXPECT_GE(r.stats.mutex_groups, 20);
  testing::check_against_strips(task, g, 3, 60, 7);
}

TEST(GroundReference, SameGroundingWhateverTheInputOrder) {
  std::vector<LiftedTask> tasks;
  tasks.push_back(mazenamo("10x10_easy", "mazenamo_problem_0.pddl"));
  for (const char* dir : {"depot", "tidybot-opt11-strips", "elevators-opt08-strips", "mprime"}) {
    const std::string base = test_data("ipc/" + std::string(dir) + "/");
    tasks.push_back(load_task(base + "domain.pddl",
                              base + (std::string(dir) == "mprime" ? "prob01.pddl" : "p01.pddl")));
  }
  for (const LiftedTask& task : tasks) {
    GroundingResult original = ground(task);
    ASSERT_EQ(original.status, GroundingStatus::kOk) << task.problem_name;
    const std::vector<std::string> expected = testing::render(original.task, task);
    for (uint32_t seed : {1u, 2u, 3u}) {
      LiftedTask shuffled = testing::permuted(task, seed);
      ASSERT_NE(shuffled.object_names, task.object_names);
      GroundingResult again = ground(shuffled);
      ASSERT_EQ(again.status, GroundingStatus::kOk);
      EXPECT_EQ(testing::render(again.task, shuffled), expected)
          << task.problem_name << " seed " << seed;
    }
  }
}

// Grounds every task of an optimal_costs.tsv under `ipc`; the first task of each domain is also
// walked against STRIPS.
void ground_every_task(const std::string& ipc) {
  std::string previous_domain;
  for (const testing::IpcTask& t : testing::read_ipc_table(ipc + "optimal_costs.tsv")) {
    SCOPED_TRACE(t.problem_file);
    LiftedTask task = load_task(t.domain_path(), t.problem_path());
    GroundingResult r = ground(task);
    ASSERT_EQ(r.status, GroundingStatus::kOk) << r.reason;
    EXPECT_GT(r.stats.operators, 0);
    EXPECT_EQ(r.task.unit_cost,
              !task.uses_action_costs() ||
                  std::all_of(r.task.operators.begin(), r.task.operators.end(),
                              [](const GroundOperator& op) { return op.cost == 1; }));
    if (t.domain_file != previous_domain) {
      testing::check_contract(r.task);
      testing::check_against_strips(task, r.task, 2, 25, 11);
    }
    previous_domain = t.domain_file;
  }
}

TEST(GroundReference, EveryCopiedIpcTaskGrounds) {
  ASSERT_GE(testing::data_ipc_tasks().size(), 15u);
  ground_every_task(test_data("ipc/"));
}

TEST(GroundReference, EveryIpcTaskGrounds) {
  FLAX_SKIP_WITHOUT_SHARED("grounding every IPC task of ../shared/ipc");
  ASSERT_GE(testing::read_ipc_table(testing::shared("ipc/optimal_costs.tsv")).size(), 90u);
  ground_every_task(testing::shared("ipc/"));
}

}  // namespace
}  // namespace flax
