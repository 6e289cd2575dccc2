// Relaxation and complementary rules: the meaning of RULES.md on hand-made MazeNamo tasks and
// reference DifficultLogistics and SokomindPlus problems, and every way a rule file can be bad.
#include "flax/rules.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>
#include <string>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "plan/maze_fixture.hpp"

namespace flax {
namespace {

const std::string kData = FLAX_TEST_DATA_DIR;  // tests/data: copies of ../shared files
const std::string kRules = std::string(FLAX_SOURCE_DIR) + "/data/rules/";
const std::string kDomains = kData + "/reference/domains/";

using Names = std::set<std::string>;

std::shared_ptr<const Domain> domain(const std::string& name) {
  return load_domain(kDomains + name + ".pddl");
}

// #####     0  1  2  3  4
// #R..#     5  6  7  8  9
// #HL.#    10 11 12 13 14      heavy o12 on p11, light o13 on p12
// #.L.#    15 16 17 18 19      light o18 on p17
// #####    20 21 22 23 24
LiftedTask small_maze(const std::string& goal = "(rAt r p18)") {
  return parse_problem(testing::maze_problem({"#####", "#R..#", "#HL.#", "#.L.#", "#####"}, goal),
                       "<maze>", domain("mazenamo"));
}

Names object_names(const LiftedTask& task) {
  return Names(task.object_names.begin(), task.object_names.end());
}

Names atom_strings(const LiftedTask& task) {
  Names atoms;
  for (const GroundAtom& atom : task.init) atoms.insert(task.atom_string(atom));
  return atoms;
}

Names without(Names names, const Names& gone) {
  for (const std::string& name : gone) names.erase(name);
  return names;
}

Names with(Names names, const Names& more) {
  names.insert(more.begin(), more.end());
  return names;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<ObjectId> ids(const LiftedTask& task, const std::vector<std::string>& names) {
  std::vector<ObjectId> out;
  for (const std::string& name : names) out.push_back(*task.find_object(name));
  return out;
}

Names names_of(const LiftedTask& task, const std::vector<ObjectId>& objects) {
  Names out;
  for (ObjectId object : objects) out.insert(task.object_names[object]);
  return out;
}

TEST(RuleFiles, ShippedFilesAreTheReferenceFilesUnchanged) {
  for (const char* name :
       {"difficultlogistics_complementary_rules.json", "difficultlogistics_relaxation_rules_1.json",
        "mazenamo_complementary_rules.json", "mazenamo_relaxation_rules_1.json",
        "mazenamo_relaxation_rules_2.json", "sokomindplus_complementary_rules.json",
        "sokomindplus_relaxation_rules_1.json"}) {
    const std::string shipped = slurp(kRules + name);
    EXPECT_FALSE(shipped.empty()) << name;
    EXPECT_EQ(shipped, slurp(kData + "/reference/rules/" + name)) << name;
  }
}

TEST(RuleFiles, ReferenceFilesLoad) {
  const auto maze = domain("mazenamo");
  const RelaxationRules rule1 =
      RelaxationRules::load(kRules + "mazenamo_relaxation_rules_1.json", *maze);
  ASSERT_EQ(rule1.rules().size(), 1u);
  const RelaxationRule& rule = rule1.rules()[0];
  EXPECT_EQ(rule.name, "rule0");
  EXPECT_EQ(rule.precond.predicate, *maze->find_predicate("islight"));
  EXPECT_EQ(rule.precond.args, std::vector<int>{0});
  ASSERT_EQ(rule.pre_compute.size(), 1u);
  EXPECT_EQ(rule.pre_compute[0].predicate, *maze->find_predicate("oat"));
  EXPECT_EQ(rule.delete_effects.size(), 3u);
  EXPECT_EQ(rule.add_effects.size(), 1u);
  EXPECT_EQ(RelaxationRules::load(kRules + "mazenamo_relaxation_rules_2.json", *maze)
                .rules()[0]
                .delete_effects.size(),
            4u);
  EXPECT_EQ(
      ComplementaryRules::load(kRules + "mazenamo_complementary_rules.json", *maze).rules().size(),
      1u);
  const auto soko = domain("sokomindplus");
  EXPECT_NO_THROW(RelaxationRules::load(kRules + "sokomindplus_relaxation_rules_1.json", *soko));
  EXPECT_NO_THROW(
      ComplementaryRules::load(kRules + "sokomindplus_complementary_rules.json", *soko));
  const auto logistics = domain("difficultlogistics");
  const ComplementaryRules comp =
      ComplementaryRules::load(kRules + "difficultlogistics_complementary_rules.json", *logistics);
  ASSERT_EQ(comp.rules().size(), 6u);
  EXPECT_FALSE(comp.rules()[0].single_pair());
  EXPECT_TRUE(comp.rules()[4].single_pair());
}

TEST(RuleFiles, UndeclaredPredicateInTheReferenceLogisticsFileIsRefused) {
  const std::string path = kRules + "difficultlogistics_relaxation_rules_1.json";
  try {
    RelaxationRules::load(path, *domain("difficultlogistics"));
    FAIL() << "loc-empty is not declared by the domain";
  } catch (const FlaxError& error) {
    EXPECT_EQ(error.code(), ExitCode::kBadInput);
    EXPECT_EQ(std::string(error.what()),
              path +
                  ": rule rule3: add_effects names predicate 'loc-empty', which domain "
                  "'difficultlogistics' does not declare");
  }
}

TEST(MazeNamoRelaxation, RuleOneRemovesExactlyTheLightBoxesAndEmptiesTheirCells) {
  const LiftedTask task = small_maze();
  const RelaxationRules rules =
      RelaxationRules::load(kRules + "mazenamo_relaxation_rules_1.json", *task.domain);
  std::vector<ObjectId> removed;
  const LiftedTask relaxed = rules.apply(task, &removed);
  EXPECT_EQ(names_of(task, removed), (Names{"o13", "o18"}));
  EXPECT_EQ(object_names(relaxed), without(object_names(task), {"o13", "o18"}));
  const Names gone = {"(oat o13 p12)",  "(islight o13)", "(ismoveable o13)", "(onground o13)",
                      "(clear o13)",    "(oat o18 p17)", "(islight o18)",    "(ismoveable o18)",
                      "(onground o18)", "(clear o18)"};
  for (const std::string& atom : gone) ASSERT_TRUE(atom_strings(task).count(atom)) << atom;
  EXPECT_EQ(atom_strings(relaxed),
            with(without(atom_strings(task), gone), {"(posempty p12)", "(posempty p17)"}));
  EXPECT_EQ(relaxed.goal.size(), task.goal.size());
  EXPECT_EQ(relaxed.atom_string(relaxed.goal[0].atom), "(rat r p18)");
}

TEST(MazeNamoRelaxation, RuleTwoRemovesEveryMovableBoxButNoWall) {
  const LiftedTask task = small_maze();
  const LiftedTask relaxed =
      RelaxationRules::load(kRules + "mazenamo_relaxation_rules_2.json", *task.domain).apply(task);
  EXPECT_EQ(object_names(relaxed), without(object_names(task), {"o12", "o13", "o18"}));
  const Names atoms = atom_strings(relaxed);
  EXPECT_TRUE(atoms.count("(posempty p11)"));
  EXPECT_TRUE(atoms.count("(posempty p12)"));
  EXPECT_TRUE(atoms.count("(posempty p17)"));
  EXPECT_TRUE(atoms.count("(oat o1 p0)"));  // walls are not movable: they stay
  for (const std::string& atom : atoms) {
    EXPECT_EQ(atom.find("isheavy"), std::string::npos) << atom;
    EXPECT_EQ(atom.find("islight"), std::string::npos) << atom;
    EXPECT_EQ(atom.find("ismoveable"), std::string::npos) << atom;
  }
}

TEST(MazeNamoRelaxation, GoalObjectsAndTheirAtomsStay) {
  // o13 is named in the goal: it is neither removed nor stripped of its atoms. The rule still
  // adds (posempty p12) for it, as RULES.md's effects are not guarded by goal objects.
  const LiftedTask task = small_maze("(rAt r p18) (holding r o13)");
  std::vector<ObjectId> removed;
  const LiftedTask relaxed =
      RelaxationRules::load(kRules + "mazenamo_relaxation_rules_1.json", *task.domain)
          .apply(task, &removed);
  EXPECT_EQ(names_of(task, removed), Names{"o18"});
  const Names atoms = atom_strings(relaxed);
  EXPECT_TRUE(atoms.count("(oat o13 p12)"));
  EXPECT_TRUE(atoms.count("(islight o13)"));
  EXPECT_TRUE(atoms.count("(ismoveable o13)"));
  EXPECT_TRUE(atoms.count("(posempty p12)"));
  EXPECT_TRUE(atoms.count("(posempty p17)"));
  EXPECT_FALSE(atoms.count("(oat o18 p17)"));
}

TEST(MazeNamoRelaxation, ABoxWithoutAPositionLosesOnlyTheEffectsThatNeedOne) {
  // A light box held by the robot has no oAt atom: the pre_compute table has no entry for it, so
  // the effects that need its cell are skipped; the box itself still vanishes.
  LiftedTask task = small_maze();
  const auto oat = *task.domain->find_predicate("oat");
  const ObjectId o13 = *task.find_object("o13");
  std::erase_if(task.init, [&](const GroundAtom& atom) {
    return atom.predicate == oat && atom.args[0] == o13;
  });
  task.normalize();
  const LiftedTask relaxed =
      RelaxationRules::load(kRules + "mazenamo_relaxation_rules_1.json", *task.domain).apply(task);
  EXPECT_FALSE(relaxed.find_object("o13").has_value());
  EXPECT_FALSE(atom_strings(relaxed).count("(posempty p12)"));
  EXPECT_TRUE(atom_strings(relaxed).count("(posempty p17)"));
}

TEST(MazeNamoComplement, ObstacleBringsItsCellAndCellBringsItsObstaclesInOnePass) {
  LiftedTask task = small_maze();
  // Stack the light box o13 onto the heavy box o12 on p11, so that a cell holds two obstacles.
  const auto oat = *task.domain->find_predicate("oat");
  const ObjectId o13 = *task.find_object("o13");
  for (GroundAtom& atom : task.init) {
    if (atom.predicate == oat && atom.args[0] == o13) atom.args[1] = *task.find_object("p11");
  }
  task.normalize();
  const ComplementaryRules rules =
      ComplementaryRules::load(kRules + "mazenamo_complementary_rules.json", *task.domain);

  // The heavy box brings its cell; the cell's other obstacle would need a second pass.
  std::vector<ObjectId> set = ids(task, {"r", "o12", "p18"});
  EXPECT_EQ(names_of(task, rules.complement(task, set)), (Names{"r", "o12", "p18", "p11"}));

  // A cell brings every obstacle on it; the robot on p6 is not an obstacle.
  set = ids(task, {"r", "p11", "p6"});
  const auto added = rules.additions(task, set);
  Names added_names;
  for (const auto& [object, rule] : added) {
    added_names.insert(task.object_names[object]);
    EXPECT_EQ(rule, "oat");
  }
  EXPECT_EQ(added_names, (Names{"o12", "o13"}));
  EXPECT_EQ(names_of(task, rules.complement(task, set)), (Names{"r", "p11", "p6", "o12", "o13"}));

  // Walls: a wall's cell and the wall come together as well.
  set = ids(task, {"o1"});
  EXPECT_EQ(names_of(task, rules.complement(task, set)), (Names{"o1", "p0"}));
  // An empty set stays empty: two-pair rules need a member to start from.
  EXPECT_TRUE(rules.additions(task, {}).empty());
}

LiftedTask logistics_problem_10() {
  return load_task(
      kDomains + "difficultlogistics.pddl",
      kData + "/reference/difficultlogistics/train/difficultlogistics_problem_10.pddl");
}

TEST(LogisticsComplement, SinglePairMarkersFirstThenRelationsAgainstTheSetGiven) {
  const LiftedTask task = logistics_problem_10();
  const ComplementaryRules rules = ComplementaryRules::load(
      kRules + "difficultlogistics_complementary_rules.json", *task.domain);
  const auto added = rules.additions(task, ids(task, {"pkg2_2", "l2_2"}));
  std::vector<std::pair<std::string, std::string>> named;
  for (const auto& [object, rule] : added) named.emplace_back(task.object_names[object], rule);
  // locked l2_1 and both key packages come first (markers the set lacks); then plane2, at l2_2,
  // and pkg2_1, stacked on pkg2_2. pkg2_2's own location l2_1 was already claimed by "locked".
  // switch-for(l2_3, l2_1) adds nothing: l2_1 was not in the set given.
  const std::vector<std::pair<std::string, std::string>> expected = {{"l2_1", "locked"},
                                                                     {"pkg1_1", "key-package"},
                                                                     {"pkg1_2", "key-package"},
                                                                     {"plane2", "at"},
                                                                     {"pkg2_1", "on"}};
  EXPECT_EQ(named, expected);
}

TEST(LogisticsComplement, AMarkerTheSetAlreadyHoldsAddsNothing) {
  const LiftedTask task = logistics_problem_10();
  const Domain& logistics = *task.domain;
  const ComplementaryRules locked = ComplementaryRules::parse(
      R"({"locked": {"cond": [[0]], "cmpl": [[0]]}})", "locked.json", logistics);
  EXPECT_EQ(names_of(task, locked.complement(task, ids(task, {"pkg2_2"}))),
            (Names{"pkg2_2", "l2_1"}));
  EXPECT_TRUE(locked.additions(task, ids(task, {"l2_1"})).empty());
  // A marker whose cond and cmpl differ: switch-for(panel, hub) brings the hub's panel when the
  // set lacks the hub... read as a single pair, cond [[1]] cmpl [[0]].
  const ComplementaryRules panel = ComplementaryRules::parse(
      R"({"switch-for": {"cond": [[1]], "cmpl": [[0]]}})", "panel.json", logistics);
  EXPECT_EQ(names_of(task, panel.complement(task, {})), Names{"l2_3"});
  EXPECT_TRUE(panel.additions(task, ids(task, {"l2_1"})).empty());
}

TEST(LogisticsRelaxation, RulesApplyInOrderEachOnTheTaskTheLastLeft) {
  const LiftedTask task = logistics_problem_10();
  // The reference file without its rule3 (which names the undeclared loc-empty).
  nlohmann::ordered_json json =
      nlohmann::ordered_json::parse(slurp(kRules + "difficultlogistics_relaxation_rules_1.json"));
  json.erase("rule3");
  const RelaxationRules rules = RelaxationRules::parse(json.dump(), "three.json", *task.domain);
  std::vector<ObjectId> removed;
  const LiftedTask relaxed = rules.apply(task, &removed);
  // rule0 unlocks every hub; rule1 removes every package but the goal's pkg2_2; rule2 then finds
  // only pkg2_2 and puts it on the ground, clear (pkg2_1 stacked on it has gone).
  EXPECT_EQ(names_of(task, removed), (Names{"pkg1_1", "pkg1_2", "pkg2_1"}));
  const Names atoms = atom_strings(relaxed);
  EXPECT_FALSE(atoms.count("(locked l2_1)"));
  EXPECT_TRUE(atoms.count("(switch-for l2_3 l2_1)"));
  EXPECT_TRUE(atoms.count("(obj pkg2_2)"));
  EXPECT_TRUE(atoms.count("(on-ground pkg2_2)"));
  EXPECT_TRUE(atoms.count("(clear pkg2_2)"));
  EXPECT_TRUE(atoms.count("(at pkg2_2 l2_1)"));
  for (const std::string& atom : atoms) {
    EXPECT_EQ(atom.find("key-package"), std::string::npos) << atom;
    EXPECT_EQ(atom.find("pkg1"), std::string::npos) << atom;
  }
}

TEST(SokomindRelaxation, EveryBoxButTheGoalBoxVanishes) {
  const LiftedTask task =
      load_task(kDomains + "sokomindplus.pddl",
                kData + "/reference/sokomindplus/train/sokomindplus_problem_0.pddl");
  std::vector<ObjectId> removed;
  const LiftedTask relaxed =
      RelaxationRules::load(kRules + "sokomindplus_relaxation_rules_1.json", *task.domain)
          .apply(task, &removed);
  const PredicateId isbox = *task.domain->find_predicate("isbox");
  Names boxes;
  for (const GroundAtom& atom : task.init) {
    if (atom.predicate == isbox) boxes.insert(task.object_names[atom.args[0]]);
  }
  ASSERT_TRUE(boxes.count("b12"));
  EXPECT_EQ(names_of(task, removed), without(boxes, {"b12"}));
  EXPECT_TRUE(relaxed.find_object("b12").has_value());
  EXPECT_EQ(relaxed.num_objects(), task.num_objects() - static_cast<int>(boxes.size()) + 1);
}

struct BadRule {
  const char* name;  // the test's parameter name, e.g. RelaxationRuleErrors.../<name>
  const char* json;
  const char* message;  // after "bad.json"
};

// gtest prints a test's parameter when it fails or is listed; the name says which case it is.
void PrintTo(const BadRule& rule, std::ostream* os) { *os << rule.name; }

std::string case_name(const ::testing::TestParamInfo<BadRule>& info) { return info.param.name; }

class RelaxationRuleErrors : public ::testing::TestWithParam<BadRule> {};

TEST_P(RelaxationRuleErrors, AreBadInputNamingFileRuleAndReason) {
  try {
    RelaxationRules::parse(GetParam().json, "bad.json", *domain("mazenamo"));
    FAIL() << "accepted " << GetParam().json;
  } catch (const FlaxError& error) {
    EXPECT_EQ(error.code(), ExitCode::kBadInput);
    EXPECT_EQ(std::string(error.what()), std::string("bad.json") + GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, RelaxationRuleErrors,
    ::testing::Values(
        BadRule{
            "json_ends_early",
            "{\"rule0\": {\"precond\": {\"islight\": [0]},\n  \"delete_objects\": [0]",
            ":2:24: malformed JSON, expected a JSON object of rules: syntax error while parsing object - unexpected end of input; "
            "expected '}'"},
        BadRule{"json_stray_bracket", "{\"rule0\": {\"precond\": {\"islight\": [0]} ] }",
                ":1:40: malformed JSON, expected a JSON object of rules: syntax error while parsing object - unexpected ']'; "
                "expected '}'"},
        BadRule{"not_an_object", "[1, 2]", ": expected a JSON object of rules, got array"},
        BadRule{"unknown_predicate", R"({"r": {"precond": {"isround": [0]}}})",
                ": rule r: precond names predicate 'isround', which domain 'mazenamo' does not "
                "declare"},
        BadRule{"position_out_of_range", R"({"r": {"precond": {"islight": [1]}}})",
                ": rule r: precond islight: argument position 1 is out of range: islight has 1 "
                "argument (positions are 0-based)"},
        BadRule{"negative_position", R"({"r": {"precond": {"islight": [-1]}}})",
                ": rule r: precond islight: expected non-negative integers, got -1"},
        BadRule{"position_as_string", R"({"r": {"precond": {"islight": ["0"]}}})",
                ": rule r: precond islight: expected non-negative integers, got \"0\""},
        BadRule{"pre_compute_out_of_range",
                R"({"r": {"precond": {"islight": [0]}, "pre_compute": {"oat": [0, 2]}}})",
                ": rule r: pre_compute oat: argument position 2 is out of range: oat has 2 "
                "arguments (positions are 0-based)"},
        BadRule{"pre_compute_one_position",
                R"({"r": {"precond": {"islight": [0]}, "pre_compute": {"oat": [0]}}})",
                ": rule r: pre_compute oat: expected two different positions [from, to]"},
        BadRule{"add_effect_unbound_variable",
                R"({"r": {"precond": {"islight": [0]}, "add_effects": {"posempty": [1]}}})",
                ": rule r: add_effects posempty: variable 1 is bound neither by precond nor by "
                "pre_compute"},
        BadRule{"delete_effect_wrong_arity",
                R"({"r": {"precond": {"islight": [0]}, "delete_effects": {"oat": [0]}}})",
                ": rule r: delete_effects oat: oat has 2 arguments, the rule gives 1"},
        BadRule{"deleted_object_unbound",
                R"({"r": {"precond": {"islight": [0]}, "delete_objects": [3]}})",
                ": rule r: delete_objects: variable 3 is bound neither by precond nor by "
                "pre_compute"},
        BadRule{"add_objects_not_empty",
                R"({"r": {"precond": {"islight": [0]}, "add_objects": [0]}})",
                ": rule r: add_objects must be empty: the reference gives it no meaning "
                "(RULES.md)"},
        BadRule{"unknown_key", R"({"r": {"precond": {"islight": [0]}, "delete_object": [0]}})",
                ": rule r: unknown key 'delete_object', expected pre_compute, precond, "
                "delete_objects, add_objects, delete_effects or add_effects"},
        BadRule{"missing_precond", R"({"r": {"delete_objects": [0]}})",
                ": rule r: missing 'precond'"},
        BadRule{"two_preconditions", R"({"r": {"precond": {"islight": [0], "isheavy": [0]}}})",
                ": rule r: precond must name exactly one predicate, got 2"},
        BadRule{"rule_not_an_object", R"({"r": [1]})",
                ": rule r: the rule: expected an object, got array"}),
    case_name);

class ComplementaryRuleErrors : public ::testing::TestWithParam<BadRule> {};

TEST_P(ComplementaryRuleErrors, AreBadInputNamingFileRuleAndReason) {
  try {
    ComplementaryRules::parse(GetParam().json, "bad.json", *domain("mazenamo"));
    FAIL() << "accepted " << GetParam().json;
  } catch (const FlaxError& error) {
    EXPECT_EQ(error.code(), ExitCode::kBadInput);
    EXPECT_EQ(std::string(error.what()), std::string("bad.json") + GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, ComplementaryRuleErrors,
    ::testing::Values(
        BadRule{
            "json_ends_early", R"({"oat": {"cond": [[0], [1]], "cmpl": [[1], [0]])",
            ":1:48: malformed JSON, expected a JSON object of rules: syntax error while parsing object - unexpected end of input; "
            "expected '}'"},
        BadRule{"unknown_predicate", R"({"loc-empty": {"cond": [[0]], "cmpl": [[0]]}})",
                ": rule loc-empty: the rule names predicate 'loc-empty', which domain "
                "'mazenamo' does not declare"},
        BadRule{"position_out_of_range", R"({"oat": {"cond": [[0], [2]], "cmpl": [[1], [0]]}})",
                ": rule oat: cond: argument position 2 is out of range: oat has 2 arguments "
                "(positions are 0-based)"},
        BadRule{"unpaired_lists", R"({"oat": {"cond": [[0], [1]], "cmpl": [[1]]}})",
                ": rule oat: cond and cmpl must pair up, got 2 and 1 lists"},
        BadRule{"missing_cmpl", R"({"oat": {"cond": [[0], [1]]}})", ": rule oat: missing 'cmpl'"},
        BadRule{"empty_cond", R"({"oat": {"cond": [], "cmpl": []}})",
                ": rule oat: cond: expected a non-empty list of position lists, got []"},
        BadRule{"empty_position_list", R"({"oat": {"cond": [[]], "cmpl": [[0]]}})",
                ": rule oat: cond: a position list is empty"},
        BadRule{"unknown_key", R"({"oat": {"cond": [[0]], "cmpl": [[0]], "extra": 1}})",
                ": rule oat: unknown key 'extra', expected cond and cmpl"}),
    case_name);

}  // namespace
}  // namespace flax
