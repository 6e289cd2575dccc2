// SokomindPlus and DifficultLogistics end to end on small tasks: the defaults chosen per domain,
// the rules applied (relaxed task and complemented set checked by hand), the plan validated on
// the full task; the corrected DifficultLogistics rule file; generator determinism; pictures.
#include "flax/domains.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "flax/errors.hpp"
#include "flax/methods.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "flax/rules.hpp"
#include "flax/solve.hpp"
#include "flax/solve.hpp"
#include "test_data.hpp"

namespace flax {
namespace {

using Names = std::set<std::string>;

const std::string kDomains = std::string(FLAX_SOURCE_DIR) + "/data/domains/";

std::shared_ptr<const Domain> domain(const std::string& name) {
  return load_domain(kDomains + name + ".pddl");
}

Names atom_strings(const LiftedTask& task) {
  Names atoms;
  for (const GroundAtom& atom : task.init) atoms.insert(task.atom_string(atom));
  return atoms;
}

Names object_names(const LiftedTask& task) {
  return Names(task.object_names.begin(), task.object_names.end());
}

std::vector<ObjectId> ids(const LiftedTask& task, const std::vector<std::string>& names) {
  std::vector<ObjectId> out;
  for (const std::string& name : names) out.push_back(*task.find_object(name));
  return out;
}

// 5 x 5, no border walls (the reference layout):
//   R . . . .      0  1  2  3  4
//   . # . . .      5  6  7  8  9      wall p6
//   . . G . *     10 11 12 13 14      goal box b1 on p12, its goal p14
//   . . c . .     15 16 17 18 19      clutter box b0 on p17
//   . . . . .     20 21 22 23 24
domains::SokoGrid small_soko_grid() {
  domains::SokoGrid grid;
  grid.size = 5;
  grid.wall.assign(25, false);
  grid.wall[6] = true;
  grid.robot = 0;
  grid.boxes = {17, 12};
  grid.goal_cell = {-1, 14};
  return grid;
}

LiftedTask small_soko_task() {
  return parse_problem(domains::sokomindplus_problem_text(small_soko_grid()), "<soko>",
                       domain("sokomindplus"));
}

// Two cities; the goal package pkg1_1 at l1_1 (the airport of city 1) has pkg1_2 stacked on it
// and must reach l2_3, behind the hub l2_2, which is locked until truck2_1 carries the key pkg2_1
// to the panel l2_1 (city 2's airport). (Were the goal the hub itself, the relaxed task would
// keep it locked: RULES.md keeps every atom of a goal object, and rule1 removes the key.)
const char* kSmallLogistics = R"((define (problem small)
  (:domain difficultlogistics)
  (:objects pkg1_1 pkg1_2 pkg2_1 truck1_1 truck2_1 plane1 l1_1 l1_2 l2_1 l2_2 l2_3 city1 city2)
  (:init
    (OBJ pkg1_1) (OBJ pkg1_2) (OBJ pkg2_1) (TRUCK truck1_1) (TRUCK truck2_1) (AIRPLANE plane1)
    (LOCATION l1_1) (LOCATION l1_2) (LOCATION l2_1) (LOCATION l2_2) (LOCATION l2_3)
    (CITY city1) (CITY city2)
    (AIRPORT l1_1) (AIRPORT l2_1) (key-package pkg2_1)
    (ground-free l1_2) (ground-free l2_2) (ground-free l2_3)
    (locked l2_2) (switch-for l2_1 l2_2)
    (in-city l1_1 city1) (in-city l1_2 city1) (in-city l2_1 city2) (in-city l2_2 city2)
    (in-city l2_3 city2)
    (road l1_1 l1_2) (road l1_2 l1_1) (road l2_1 l2_2) (road l2_2 l2_1) (road l2_2 l2_3)
    (road l2_3 l2_2)
    (air-link l1_1 l2_1) (air-link l2_1 l1_1)
    (at truck1_1 l1_2) (at truck2_1 l2_1) (at plane1 l1_1)
    (at pkg1_1 l1_1) (at pkg1_2 l1_1) (at pkg2_1 l2_1)
    (on-ground pkg1_1) (on pkg1_2 pkg1_1) (on-ground pkg2_1) (clear pkg1_2) (clear pkg2_1)
    (slot-free truck1_1) (slot-free truck2_1) (slot-free plane1))
  (:goal (and (at pkg1_1 l2_3))))
)";

LiftedTask small_logistics_task() {
  return parse_problem(kSmallLogistics, "<logistics>", domain("difficultlogistics"));
}

// ---- defaults per domain -------------------------------------------------------------------

// The domain's default method with its shipped model and rules, as `flax plan` runs it.
MethodResult run_with_defaults(const LiftedTask& task, const MethodInputs& inputs) {
  MethodOptions options;
  options.method = inputs.method;
  options.time_limit = 60;
  options.model = &*inputs.model;
  options.relaxation_rules = &*inputs.relaxation;
  options.complementary_rules = &*inputs.complementary;
  options.full_task_alongside = inputs.full_task_alongside;  // the domain's own default
  return run_method(task, options);
}

TEST(DomainDefaults, EveryReferenceDomainIsKnownByName) {
  std::vector<std::string> names;
  for (const DomainDefaults& d : shipped_domains()) names.push_back(d.domain);
  EXPECT_EQ(names, (std::vector<std::string>{"mazenamo", "sokomindplus", "difficultlogistics"}));
  // PDDL names are case-insensitive.
  EXPECT_EQ(domain_defaults("SokomindPlus").relaxation_rules,
            "rules/sokomindplus_relaxation_rules_1.json");
  EXPECT_EQ(domain_defaults("difficultlogistics").relaxation_rules,
            "rules/difficultlogistics_relaxation_rules_1_corrected.json");
  // Any other domain follows the naming convention, so data added under $FLAX_DATA_DIR counts.
  EXPECT_EQ(domain_defaults("Blocks").complementary_rules, "rules/blocks_complementary_rules.json");
}

TEST(DomainDefaults, EachReferenceDomainDefaultsToFlaxWithItsOwnModelAndRules) {
  for (const char* name : {"mazenamo", "sokomindplus", "difficultlogistics"}) {
    SCOPED_TRACE(name);
    const MethodInputs inputs = resolve_method_inputs({}, *domain(name));
    EXPECT_EQ(inputs.method, Method::kFlax) << inputs.defaulted_to_pure;
    EXPECT_EQ(std::filesystem::path(inputs.model_path).filename(), std::string(name) + ".json");
    ASSERT_TRUE(inputs.model.has_value());
    ASSERT_TRUE(inputs.relaxation.has_value());
    ASSERT_TRUE(inputs.complementary.has_value());
    EXPECT_EQ(std::filesystem::path(inputs.relax_path).filename(),
              std::filesystem::path(domain_defaults(name).relaxation_rules).filename());
  }
  MethodRequest seeded;
  seeded.seed = 2;
  EXPECT_EQ(std::filesystem::path(resolve_method_inputs(seeded, *domain("sokomindplus")).model_path)
                .filename(),
            "sokomindplus_seed2.json");
}

TEST(DomainDefaults, AnExplicitFullTaskChoiceReplacesTheDomainsDefaultsButNotItsWeights) {
  MethodRequest request;
  request.method = "flax";
  const MethodInputs maze = locate_method_inputs(request, *domain("mazenamo"));
  const MethodInputs soko = locate_method_inputs(request, *domain("sokomindplus"));
  MethodOptions options;
  apply_full_task_choice(options, maze, "");  // the domain's: the size rule
  EXPECT_FALSE(options.full_task_alongside);
  EXPECT_EQ(options.full_task_alongside_above, 1000);
  EXPECT_EQ(options.full_task_alongside_up_to, 2000);
  apply_full_task_choice(options, maze, "after");  // the user's choice replaces the rule
  EXPECT_FALSE(options.full_task_alongside);
  EXPECT_EQ(options.full_task_alongside_above, 0);
  apply_full_task_choice(options, maze, "alongside");
  EXPECT_TRUE(options.full_task_alongside);
  EXPECT_FALSE(options.full_task_from_step1);
  EXPECT_EQ(options.alongside_turns, MethodOptions::TurnMeasure::kExpansions);
  apply_full_task_choice(options, soko, "");
  EXPECT_TRUE(options.full_task_alongside);
  EXPECT_TRUE(options.full_task_from_step1);
  EXPECT_EQ(options.full_task_weight, 0.25);
  EXPECT_EQ(options.alongside_turns, MethodOptions::TurnMeasure::kWork);
  apply_full_task_choice(options, soko, "after");
  EXPECT_FALSE(options.full_task_alongside);
  EXPECT_FALSE(options.full_task_from_step1);
  EXPECT_EQ(options.full_task_weight, 0.25);  // the weights stay the domain's
  EXPECT_EQ(options.alongside_turns, MethodOptions::TurnMeasure::kWork);  // and the measure
  apply_full_task_choice(options, soko, "throughout");
  EXPECT_TRUE(options.full_task_alongside);
  EXPECT_TRUE(options.full_task_from_step1);
}

TEST(DomainDefaults, OnlySokomindPlusRunsTheFullTaskAlongsideFlaxsLastPrunedStep) {
  for (const DomainDefaults& d : shipped_domains()) {
    EXPECT_EQ(d.full_task_alongside, d.domain == "sokomindplus") << d.domain;
    EXPECT_EQ(d.full_task_from_step1, d.domain == "sokomindplus") << d.domain;
    // After a fruitless step 1 the pipeline's steps get four turns to the full task's one:
    // SokomindPlus only.
    EXPECT_EQ(d.full_task_weight, d.domain == "sokomindplus" ? 0.25 : 1.0) << d.domain;
    // Turns counted in search work (about equal time) on SokomindPlus; MazeNamo's size rule
    // keeps expansions, as calibrated.
    EXPECT_EQ(d.turns_in_work, d.domain == "sokomindplus") << d.domain;
  }
  EXPECT_EQ(domain_defaults("Blocks").full_task_weight, 1.0);
  EXPECT_FALSE(domain_defaults("Blocks").full_task_alongside);
  EXPECT_FALSE(domain_defaults("Blocks").full_task_from_step1);
  for (const char* name : {"mazenamo", "sokomindplus", "difficultlogistics"}) {
    SCOPED_TRACE(name);
    const bool soko = std::string(name) == "sokomindplus";
    EXPECT_EQ(locate_method_inputs({}, *domain(name)).full_task_alongside, soko);
    EXPECT_EQ(locate_method_inputs({}, *domain(name)).full_task_from_step1, soko);
    // flax only: the baselines keep MethodOptions' default.
    for (const char* method : {"flax", "ploi+comp", "ploi+relax", "ploi", "pure"}) {
      MethodRequest request;
      request.method = method;
      const MethodInputs inputs = locate_method_inputs(request, *domain(name));
      EXPECT_EQ(inputs.full_task_alongside, soko && std::string(method) == "flax") << method;
      EXPECT_EQ(inputs.full_task_from_step1, soko && std::string(method) == "flax") << method;
      EXPECT_EQ(inputs.full_task_weight, soko && std::string(method) == "flax" ? 0.25 : 1.0)
          << method;
      EXPECT_EQ(inputs.turns_in_work, soko && std::string(method) == "flax") << method;
      // MazeNamo's size rule: alongside the last pruned step above 1,000 objects, flax only.
      const bool maze_flax = std::string(name) == "mazenamo" && std::string(method) == "flax";
      EXPECT_EQ(inputs.full_task_alongside_above, maze_flax ? 1000 : 0) << method;
      EXPECT_EQ(inputs.full_task_alongside_up_to, maze_flax ? 2000 : 0) << method;
    }
  }
}

TEST(DomainDefaults, ADomainWithoutShippedDataIsPlannedPureAndSaysWhy) {
  const auto blocks = parse_domain(
      "(define (domain nothing-shipped) (:predicates (p)) (:action a :parameters () "
      ":precondition (p) :effect (not (p))))",
      "<domain>");
  const MethodInputs inputs = resolve_method_inputs({}, *blocks);
  EXPECT_EQ(inputs.method, Method::kPure);
  EXPECT_EQ(inputs.defaulted_to_pure,
            "domain 'nothing-shipped' has no model (data/models/nothing-shipped.json) and no "
            "relaxation rules and no complementary rules, so not flax");
  MethodRequest flax;
  flax.method = "flax";
  try {
    resolve_method_inputs(flax, *blocks);
    FAIL() << "flax without a model";
  } catch (const FlaxError& error) {
    EXPECT_EQ(error.code(), ExitCode::kUsage);
    EXPECT_EQ(std::string(error.what()),
              "flax plan: method flax needs an importance model and domain 'nothing-shipped' "
              "ships none; give --model");
  }
}

TEST(DomainDefaults, TheReferenceLogisticsRelaxationFileIsRefusedNamingFileRuleAndPredicate) {
  const std::string reference =
      testing::test_data("reference/rules/difficultlogistics_relaxation_rules_1.json");
  MethodRequest request;
  request.relax_rules = reference;
  try {
    resolve_method_inputs(request, *domain("difficultlogistics"));
    FAIL() << "the reference file names loc-empty";
  } catch (const FlaxError& error) {
    EXPECT_EQ(error.code(), ExitCode::kBadInput);
    EXPECT_EQ(std::string(error.what()),
              reference +
                  ": rule rule3: add_effects names predicate 'loc-empty', which domain "
                  "'difficultlogistics' does not declare");
  }
}

TEST(DomainDefaults, TheCorrectedLogisticsFileDiffersOnlyInRuleThreesPredicate) {
  const auto logistics = domain("difficultlogistics");
  const RelaxationRules corrected =
      RelaxationRules::load(std::string(FLAX_SOURCE_DIR) +
                                "/data/rules/difficultlogistics_relaxation_rules_1_corrected.json",
                            *logistics);
  ASSERT_EQ(corrected.rules().size(), 4u);
  const RelaxationRule& rule3 = corrected.rules()[3];
  EXPECT_EQ(rule3.name, "rule3");
  ASSERT_EQ(rule3.add_effects.size(), 1u);
  EXPECT_EQ(rule3.add_effects[0].predicate, *logistics->find_predicate("ground-free"));
  EXPECT_EQ(rule3.precond.predicate, *logistics->find_predicate("location"));
}

// ---- SokomindPlus end to end -----------------------------------------------------------------

TEST(SokomindPlusEndToEnd, RulesByHandThenTheDefaultFlaxPlanHoldsOnTheFullTask) {
  const LiftedTask task = small_soko_task();
  const MethodInputs inputs = resolve_method_inputs({}, *task.domain);
  ASSERT_EQ(inputs.method, Method::kFlax);

  // Relaxed: the clutter box b0 vanishes and its cell p17 becomes empty; the goal box b1 stays
  // with its atoms (RULES.md's effects are not guarded by goal objects, so p12 is marked empty
  // too).
  std::vector<ObjectId> removed;
  const LiftedTask relaxed = inputs.relaxation->apply(task, &removed);
  EXPECT_EQ(removed, ids(task, {"b0"}));
  Names expected_objects = object_names(task);
  expected_objects.erase("b0");
  EXPECT_EQ(object_names(relaxed), expected_objects);
  Names expected_atoms = atom_strings(task);
  expected_atoms.erase("(oat b0 p17)");
  expected_atoms.erase("(isbox b0)");
  expected_atoms.insert("(posempty p17)");
  expected_atoms.insert("(posempty p12)");
  EXPECT_EQ(atom_strings(relaxed), expected_atoms);

  // Complemented: oAt in both directions, against the set given, in the order of the initial
  // atoms: (oat b0 p17) first, where the cell p17 brings the clutter box b0 on it, then
  // (oat b1 p12), where b1 brings its cell p12; b0 brings nothing more (it was not in the set
  // given).
  const auto added = inputs.complementary->additions(task, ids(task, {"r", "b1", "p17"}));
  std::vector<std::pair<std::string, std::string>> named;
  for (const auto& [object, rule] : added) named.emplace_back(task.object_names[object], rule);
  EXPECT_EQ(named,
            (std::vector<std::pair<std::string, std::string>>{{"b0", "oat"}, {"p12", "oat"}}));

  const MethodResult result = run_with_defaults(task, inputs);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  ASSERT_TRUE(result.plan.has_value());
  const ValidationResult validation = validate(task, *result.plan);
  EXPECT_TRUE(validation.valid) << validation.message;
  EXPECT_EQ(result.plan_cost, validation.cost);
  // Two pushes right move b1 from p12 to p14; the robot must first walk round to p11.
  EXPECT_GE(result.plan->steps.size(), 4u);
}

TEST(SokomindPlusGrid, TaskTextAndGridRoundTrip) {
  const domains::SokoGrid grid = small_soko_grid();
  const domains::SokoGrid back = domains::sokomindplus_grid(small_soko_task());
  EXPECT_EQ(back.size, grid.size);
  EXPECT_EQ(back.wall, grid.wall);
  EXPECT_EQ(back.robot, grid.robot);
  EXPECT_EQ(back.boxes, grid.boxes);
  EXPECT_EQ(back.goal_cell, grid.goal_cell);
}

// 4 x 4, no border walls:
//   . . . .      0  1  2  3
//   . . . .      4  5  6  7
//   . G # .      8  9 10 11      goal box b1 on p9, wall p10
//   c . # R     12 13 14 15      clutter b0 on p12: in the corner, frozen; wall p14; robot p15
// b1 cannot move sideways (wall p10) and the robot cannot reach p13 below it, so it can only be
// pushed down to p13, where the frozen b0, the wall p14 and the grid's edge hold it for good.
domains::SokoGrid cornered_soko_grid(int goal) {
  domains::SokoGrid grid;
  grid.size = 4;
  grid.wall.assign(16, false);
  grid.wall[10] = grid.wall[14] = true;
  grid.robot = 15;
  grid.boxes = {12, 9};
  grid.goal_cell = {-1, goal};
  return grid;
}

TEST(SokomindPlusDeadEnd, AGoalBoxThatCannotReachItsGoalAloneIsProvedDeadAndNamed) {
  // The first grid is 4 x 4 (rows 0-3); its goal p1 lies above the box, which can never go up.
  const auto reason = domains::sokomindplus_dead_end(cornered_soko_grid(1));
  ASSERT_TRUE(reason.has_value());
  EXPECT_NE(reason->find("goal box b1 at p9"), std::string::npos) << *reason;
  EXPECT_NE(reason->find("goal p1"), std::string::npos) << *reason;
  EXPECT_NE(reason->find("1 frozen boxes"), std::string::npos) << *reason;  // b0 in the corner
  // p13 is reachable (one push down): no proof.
  EXPECT_FALSE(domains::sokomindplus_dead_end(cornered_soko_grid(13)).has_value());
  // A goal box already on its goal needs nothing; the small solvable grid is not dead.
  EXPECT_FALSE(domains::sokomindplus_dead_end(cornered_soko_grid(9)).has_value());
  EXPECT_FALSE(domains::sokomindplus_dead_end(small_soko_grid()).has_value());
  // A frozen goal box off its goal: b1 in the corner p12 (b0 elsewhere).
  domains::SokoGrid frozen = cornered_soko_grid(1);
  frozen.boxes = {5, 12};
  const auto frozen_reason = domains::sokomindplus_dead_end(frozen);
  ASSERT_TRUE(frozen_reason.has_value());
  EXPECT_NE(frozen_reason->find("can never move"), std::string::npos) << *frozen_reason;
}

TEST(SokomindPlusDeadEnd, EveryProofIsConfirmedByAnExhaustiveSearchOnSmallGeneratedTasks) {
  // Soundness: on small reference-profile tasks, every task the check calls dead is proved
  // unsolvable by blind A* over the whole task, and some are (the check is not vacuous).
  domains::SokoOptions options;
  options.size = 5;
  options.wall_fraction = 0.25;
  options.box_fraction = 0.16;
  options.profile = domains::Profile::kReference;
  int dead = 0, checked = 0;
  for (uint64_t seed = 0; seed < 400 && dead < 4; ++seed) {
    const domains::SokoGrid grid = domains::generate_sokomindplus(options, seed);
    const auto reason = domains::sokomindplus_dead_end(grid);
    if (!reason) continue;
    ++dead;
    const LiftedTask task = parse_problem(domains::sokomindplus_problem_text(grid), "<dead>",
                                          domain("sokomindplus"));
    SearchOptions search;
    search.engine = "astar-blind";
    search.node_limit = 2'000'000;
    const SolveResult result = solve(task, search);
    EXPECT_EQ(result.status, SearchStatus::kUnsolvable) << "seed " << seed << ": " << *reason;
    ++checked;
  }
  EXPECT_GE(dead, 1);
  EXPECT_EQ(checked, dead);
}

TEST(SokomindPlusPictures, TheSvgDrawsWallsBoxesGoalsAndRobotAndThePlayerEveryState) {
  const domains::SokoGrid grid = small_soko_grid();
  const std::string svg = domains::render_sokomindplus_svg(grid, 20);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"100\""), std::string::npos);
  EXPECT_NE(svg.find("<title>goal of b1</title>"), std::string::npos);
  EXPECT_NE(svg.find("b1 (goal box)"), std::string::npos);
  EXPECT_NE(svg.find("b0 (clutter)"), std::string::npos);
  EXPECT_NE(svg.find("<title>robot r</title>"), std::string::npos);
  // The wall p6 is at column 1, row 1.
  EXPECT_NE(svg.find("<rect x=\"20\" y=\"20\" width=\"20\" height=\"20\" fill=\"#37474f\"/>"),
            std::string::npos);

  const LiftedTask task = small_soko_task();
  const Plan plan = parse_plan(
      "(moveforwardwhendown r p0 p5)\n(moveforwardwhendown r p5 p10)\n"
      "(moveforwardwhenright r p10 p11)\n(pushboxwhenright r b1 p11 p12 p13)\n"
      "(pushboxwhenright r b1 p12 p13 p14)\n",
      "<plan>", task);
  ASSERT_TRUE(validate(task, plan).valid) << validate(task, plan).message;
  const auto states = domains::sokomindplus_states(task, plan);
  ASSERT_EQ(states.size(), 6u);
  EXPECT_EQ(states.back().boxes, (std::vector<int>{17, 14}));
  EXPECT_EQ(states.back().robot, 13);
  const std::string html =
      domains::render_sokomindplus_html(states, {"a", "b", "c", "d", "e"}, "small <soko>");
  EXPECT_NE(html.find("small &lt;soko&gt;"), std::string::npos);
  EXPECT_NE(html.find("id=\"f5\""), std::string::npos);
  EXPECT_EQ(html.find("id=\"f6\""), std::string::npos);
}

// ---- DifficultLogistics end to end -----------------------------------------------------------

TEST(DifficultLogisticsEndToEnd, RulesByHandThenTheDefaultFlaxPlanHoldsOnTheFullTask) {
  const LiftedTask task = small_logistics_task();
  const MethodInputs inputs = resolve_method_inputs({}, *task.domain);
  ASSERT_EQ(inputs.method, Method::kFlax);

  // Relaxed (corrected file): rule0 unlocks l2_2; rule1 removes the packages that are not goal
  // packages (pkg1_2, the key pkg2_1) with their facts; rule2 puts the goal package on the
  // ground, clear; rule3 marks every location's ground free.
  std::vector<ObjectId> removed;
  const LiftedTask relaxed = inputs.relaxation->apply(task, &removed);
  EXPECT_EQ(removed, ids(task, {"pkg1_2", "pkg2_1"}));
  Names expected = atom_strings(task);
  for (const char* gone : {"(locked l2_2)", "(obj pkg1_2)", "(obj pkg2_1)", "(key-package pkg2_1)",
                           "(at pkg1_2 l1_1)", "(at pkg2_1 l2_1)", "(on pkg1_2 pkg1_1)",
                           "(on-ground pkg2_1)", "(clear pkg1_2)", "(clear pkg2_1)"}) {
    EXPECT_EQ(expected.erase(gone), 1u) << gone;
  }
  for (const char* added : {"(clear pkg1_1)", "(ground-free l1_1)", "(ground-free l2_1)"}) {
    EXPECT_TRUE(expected.insert(added).second) << added;
  }
  EXPECT_EQ(atom_strings(relaxed), expected);

  // Complemented from {pkg1_1, l2_2}: the markers first (the key pkg2_1; locked l2_2 is in the
  // set already), then the relations against the set given: pkg1_1's location l1_1 (at), the
  // package stacked on it (on), the panel of the hub l2_2 (switch-for).
  const auto added = inputs.complementary->additions(task, ids(task, {"pkg1_1", "l2_2"}));
  std::vector<std::pair<std::string, std::string>> named;
  for (const auto& [object, rule] : added) named.emplace_back(task.object_names[object], rule);
  EXPECT_EQ(
      named,
      (std::vector<std::pair<std::string, std::string>>{
          {"pkg2_1", "key-package"}, {"l1_1", "at"}, {"pkg1_2", "on"}, {"l2_1", "switch-for"}}));

  const MethodResult result = run_with_defaults(task, inputs);
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  ASSERT_TRUE(result.plan.has_value());
  const ValidationResult validation = validate(task, *result.plan);
  EXPECT_TRUE(validation.valid) << validation.message;
  // The hub must be unlocked: the plan activates the switch.
  bool activated = false;
  for (const PlanStep& step : result.plan->steps) {
    activated |= task.domain->actions[step.action].name == "activate-switch";
  }
  EXPECT_TRUE(activated);
}

// ---- generators ------------------------------------------------------------------------------

TEST(Generators, SameSeedSameTextOtherSeedOtherTextAndTheReferenceDomainParsesIt) {
  domains::SokoOptions soko;
  soko.size = 8;
  const std::string a = domains::sokomindplus_problem_text(domains::generate_sokomindplus(soko, 7));
  EXPECT_EQ(a, domains::sokomindplus_problem_text(domains::generate_sokomindplus(soko, 7)));
  EXPECT_NE(a, domains::sokomindplus_problem_text(domains::generate_sokomindplus(soko, 8)));
  const LiftedTask soko_task = parse_problem(a, "<a>", domain("sokomindplus"));
  const domains::SokoGrid grid = domains::sokomindplus_grid(soko_task);
  EXPECT_EQ(grid.size, 8);
  EXPECT_FALSE(soko_task.goal.empty());
  EXPECT_EQ(soko_task.goal.size(),
            static_cast<size_t>(std::count_if(grid.goal_cell.begin(), grid.goal_cell.end(),
                                              [](int cell) { return cell >= 0; })));

  domains::LogisticsOptions logistics;
  const std::string b = domains::generate_difficultlogistics(logistics, 7);
  EXPECT_EQ(b, domains::generate_difficultlogistics(logistics, 7));
  EXPECT_NE(b, domains::generate_difficultlogistics(logistics, 8));
  EXPECT_NO_THROW(parse_problem(b, "<b>", domain("difficultlogistics")));
  // Task i of a suite has its own seed, different per index and per suite seed.
  EXPECT_NE(domains::task_seed(0, 0), domains::task_seed(0, 1));
  EXPECT_NE(domains::task_seed(0, 0), domains::task_seed(1, 0));
}

// The reference profile: deterministic, other tasks than the classic one, and the statistics it
// is calibrated for (docs/domains.md, "Profiles").
TEST(Generators, ReferenceProfileSokomindPlusIsDeterministicAndPutsGoalBoxesFarther) {
  domains::SokoOptions classic;
  classic.size = 20;
  domains::SokoOptions reference = classic;
  reference.profile = domains::Profile::kReference;
  const std::string a =
      domains::sokomindplus_problem_text(domains::generate_sokomindplus(reference, 7));
  EXPECT_EQ(a, domains::sokomindplus_problem_text(domains::generate_sokomindplus(reference, 7)));
  EXPECT_NE(a, domains::sokomindplus_problem_text(domains::generate_sokomindplus(classic, 7)));
  EXPECT_NO_THROW(parse_problem(a, "<a>", domain("sokomindplus")));
  auto distances = [](const domains::SokoOptions& options, int* blocked) {
    std::vector<int> all;
    for (uint64_t seed = 0; seed < 60; ++seed) {
      const domains::SokoGrid grid = domains::generate_sokomindplus(options, seed);
      const int n = grid.size;
      for (size_t b = 0; b < grid.boxes.size(); ++b) {
        const int goal = grid.goal_cell[b];
        if (goal < 0) continue;
        const int box = grid.boxes[b];
        all.push_back(std::abs(box / n - goal / n) + std::abs(box % n - goal % n));
        // A straight run from the box towards its goal along the row or the column that
        // holds a clutter box counts as "clutter near the way" (kClassic keeps paths free).
        for (size_t o = 0; o < grid.boxes.size(); ++o) {
          if (o == b || grid.goal_cell[o] >= 0) continue;
          const int c = grid.boxes[o];
          const bool between_rows = std::min(box / n, goal / n) <= c / n &&
                                    c / n <= std::max(box / n, goal / n);
          const bool between_cols = std::min(box % n, goal % n) <= c % n &&
                                    c % n <= std::max(box % n, goal % n);
          if (between_rows && between_cols) {
            ++*blocked;
            break;
          }
        }
      }
    }
    return all;
  };
  int blocked_classic = 0, blocked_reference = 0;
  const std::vector<int> near = distances(classic, &blocked_classic);
  const std::vector<int> far = distances(reference, &blocked_reference);
  auto mean = [](const std::vector<int>& v) {
    double sum = 0;
    for (int x : v) sum += x;
    return sum / static_cast<double>(v.size());
  };
  for (int d : far) {
    EXPECT_GE(d, 1);
    EXPECT_LE(d, 20 + 20 / 4);  // the drawn distance's upper end
  }
  // The reference training set (10x10): 5.6 on average, about size / 2.
  EXPECT_GT(mean(far), 7.0);
  EXPECT_LT(mean(near), 5.0);
  EXPECT_GT(blocked_reference, blocked_classic);
}

TEST(Generators, ReferenceProfileDifficultLogisticsStacksKeysAndGoals) {
  domains::LogisticsOptions options;
  options.cities = 3;
  options.packages_min = 3;
  options.packages_max = 6;
  options.goals_min = 2;
  options.goals_max = 3;
  options.profile = domains::Profile::kReference;
  EXPECT_EQ(domains::generate_difficultlogistics(options, 3),
            domains::generate_difficultlogistics(options, 3));
  domains::LogisticsOptions classic = options;
  classic.profile = domains::Profile::kClassic;
  EXPECT_NE(domains::generate_difficultlogistics(options, 3),
            domains::generate_difficultlogistics(classic, 3));
  int goals = 0, buried_goals = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const LiftedTask task = parse_problem(domains::generate_difficultlogistics(options, seed),
                                          "<t>", domain("difficultlogistics"));
    const Domain& d = *task.domain;
    const PredicateId on = *d.find_predicate("on"), key = *d.find_predicate("key-package");
    const PredicateId locked = *d.find_predicate("locked"), at = *d.find_predicate("at");
    std::set<ObjectId> has_above, is_above, keys, locked_hubs;
    for (const GroundAtom& atom : task.init) {
      if (atom.predicate == on) {
        has_above.insert(atom.args[1]);
        is_above.insert(atom.args[0]);
      }
      if (atom.predicate == key) keys.insert(atom.args[0]);
      if (atom.predicate == locked) locked_hubs.insert(atom.args[0]);
    }
    // Stacks of at most two: no package both lies on one and carries one.
    for (ObjectId o : is_above) EXPECT_EQ(has_above.count(o), 0u) << task.object_names[o];
    // A key in every city: the keys' names pkgC_K name C = 1..3.
    std::set<char> key_cities;
    for (ObjectId o : keys) key_cities.insert(task.object_names[o][3]);
    EXPECT_EQ(key_cities.size(), 3u) << "seed " << seed;
    for (const GoalLiteral& goal : task.goal) {
      ASSERT_EQ(goal.atom.predicate, at);
      EXPECT_EQ(locked_hubs.count(goal.atom.args[1]), 0u) << "seed " << seed;
      ++goals;
      buried_goals += static_cast<int>(has_above.count(goal.atom.args[0]));
    }
  }
  // The reference training set: 74 % of the goal packages have a package on top.
  EXPECT_GT(buried_goals * 2, goals);
}

TEST(Generators, BadOptionsNameTheOptionAndTheRange) {
  domains::SokoOptions soko;
  soko.size = 2;
  try {
    domains::generate_sokomindplus(soko, 0);
    FAIL();
  } catch (const FlaxError& error) {
    EXPECT_EQ(error.code(), ExitCode::kUsage);
    EXPECT_EQ(std::string(error.what()), "--size 2: expected 4 to 64");
  }
  domains::LogisticsOptions logistics;
  logistics.locations_min = 4;
  logistics.locations_max = 3;
  EXPECT_THROW(domains::generate_difficultlogistics(logistics, 0), FlaxError);
}

TEST(Generators, ASuiteSortsSolvedTasksIntoLevelsAndIsTheSameTwice) {
  const auto root =
      std::filesystem::temp_directory_path() / ("flax_domains_suite_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  std::vector<std::string> manifests;
  for (int run = 0; run < 2; ++run) {
    domains::SuiteOptions options;
    options.domain = "sokomindplus";
    options.soko.size = 6;
    options.count = 4;
    options.seed = 3;
    options.cap_seconds = 20;
    options.thresholds = {5, 10, 15};  // all of these small tasks are easy, on any machine
    options.out_dir = (root / std::to_string(run)).string();
    options.quiet = true;
    const domains::SuiteSummary summary = domains::build_suite(options, nullptr);
    EXPECT_EQ(summary.tried, 4);
    EXPECT_EQ(summary.kept[0] + summary.unsolved + summary.too_hard, 4);
    EXPECT_GE(summary.kept[0], 1);
    std::vector<std::string> files;
    for (const auto& entry :
         std::filesystem::directory_iterator(root / std::to_string(run) / "easy"))
      files.push_back(entry.path().filename().string());
    std::sort(files.begin(), files.end());
    std::string listing;
    for (const std::string& file : files) {
      listing += file + "\n";
      if (file.ends_with(".pddl") && file != "domain.pddl") {
        // Every kept task's plan holds on it.
        const LiftedTask task = load_task((root / std::to_string(run) / "domain.pddl").string(),
                                          (root / std::to_string(run) / "easy" / file).string());
        const std::string plan_file =
            (root / std::to_string(run) / "easy" / (file.substr(0, file.size() - 5) + ".plan"))
                .string();
        EXPECT_TRUE(validate(task, load_plan(plan_file, task)).valid) << file;
      }
    }
    manifests.push_back(listing);
  }
  EXPECT_EQ(manifests[0], manifests[1]);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace flax
