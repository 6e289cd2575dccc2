// LiftedTask semantics: what the parser stores, restrict(), action costs, the writer on restricted
// tasks, case-insensitivity and determinism.
#include <gtest/gtest.h>

#include <string>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"

namespace flax {
namespace {

const std::string kData = FLAX_TEST_DATA_DIR;  // tests/data: copies of ../shared files

const char* const kDomain = R"(; a small typed domain with constants and costs
(define (domain Shop)
  (:requirements :strips :typing :negative-preconditions :equality :action-costs)
  (:types robot place - object  shelf - place)
  (:constants home - place)
  (:predicates (at ?r - robot ?p - place) (link ?a ?b - place) (visited ?p - place))
  (:functions (total-cost) - number (distance ?a ?b - place) - number)
  (:action Go
    :parameters (?r - robot ?from ?to - place)
    :precondition (and (at ?r ?from) (link ?from ?to) (not (= ?from ?to))
                       (and (not (visited ?to))))
    :effect (and (not (at ?r ?from)) (at ?r ?to) (visited ?to)
                 (increase (total-cost) (distance ?from ?to))))
  (:action Rest
    :parameters (?r - robot)
    :precondition (at ?r HOME)
    :effect (and (increase (total-cost) 3))))
)";

const char* const kProblem = R"((define (problem Trip)
  (:domain shop)
  (:objects R1 - robot s1 s2 s3 - shelf HOME - place)
  (:init (at r1 home) (link home s1) (link s1 s2) (link s2 s3) (link home s1)
         (= (distance home s1) 4) (= (distance s1 s2) 2) (= (total-cost) 0))
  (:goal (and (at r1 s2) (not (visited s3))))
  (:metric minimize (total-cost)))
)";

LiftedTask shop() { return parse_problem(kProblem, "p.pddl", parse_domain(kDomain, "d.pddl")); }

TEST(Task, TablesFollowTheContract) {
  LiftedTask task = shop();
  const Domain& d = *task.domain;
  EXPECT_EQ(d.name, "shop");
  ASSERT_EQ(d.types.size(), 4u);
  EXPECT_EQ(d.types[0].name, "object");
  EXPECT_EQ(d.types[3].name, "shelf");
  EXPECT_TRUE(d.is_subtype(*d.find_type("shelf"), *d.find_type("place")));
  EXPECT_FALSE(d.is_subtype(*d.find_type("place"), *d.find_type("shelf")));
  // Constants come first; a problem object restating a constant with its type is the constant.
  ASSERT_EQ(task.num_constants(), 1);
  EXPECT_EQ(task.object_names, (std::vector<std::string>{"home", "r1", "s1", "s2", "s3"}));
  // Init is sorted and unique: (link home s1) was written twice.
  EXPECT_EQ(task.init.size(), 4u);
  EXPECT_TRUE(std::is_sorted(task.init.begin(), task.init.end()));
  EXPECT_EQ(task.atom_string(task.init.front()), "(at r1 home)");
  // total-cost has no stored value; the static cost function has two.
  EXPECT_EQ(task.function_values.size(), 2u);
  ASSERT_EQ(task.goal.size(), 2u);
  EXPECT_FALSE(task.goal[0].negated);
  EXPECT_TRUE(task.goal[1].negated);
  EXPECT_EQ(task.atom_string(task.goal[1].atom), "(visited s3)");
  EXPECT_TRUE(task.metric_total_cost);

  const ActionSchema& go = d.actions[*d.find_action("go")];
  // Nested `and` is flattened; the equality literal keeps its place.
  ASSERT_EQ(go.precondition.size(), 4u);
  EXPECT_EQ(go.precondition[2].predicate, kEqualityPredicate);
  EXPECT_TRUE(go.precondition[2].negated);
  EXPECT_TRUE(go.precondition[3].negated);
  EXPECT_EQ(go.add_effects.size(), 2u);
  EXPECT_EQ(go.delete_effects.size(), 1u);
  EXPECT_EQ(go.cost.function, *d.find_function("distance"));
  EXPECT_EQ(go.cost.args, (std::vector<Term>{Term::parameter(1), Term::parameter(2)}));
  EXPECT_EQ(go.parameters[1].type, (TypeSpec{*d.find_type("place")}));
  const ActionSchema& rest = d.actions[*d.find_action("rest")];
  EXPECT_EQ(rest.precondition[0].args[1], Term::object(0));  // HOME is the constant
}

TEST(Task, RestatedConstantsMergeWhenTheTypeAdmitsThem) {
  auto domain = parse_domain(kDomain, "d.pddl");
  std::string untyped = kProblem;
  untyped.replace(untyped.find("HOME - place"), 12, "HOME");
  LiftedTask task = parse_problem(untyped, "p.pddl", domain);
  EXPECT_TRUE(task == shop());
  EXPECT_EQ(task.object_types[0], *domain->find_type("place"));
  std::string narrower = kProblem;
  narrower.replace(narrower.find("HOME - place"), 12, "HOME - shelf");
  EXPECT_THROW(parse_problem(narrower, "p.pddl", domain), ParseError);
}

TEST(Task, ActionCosts) {
  LiftedTask task = shop();
  const ObjectId home = *task.find_object("home"), s1 = *task.find_object("s1"),
                 s2 = *task.find_object("s2"), s3 = *task.find_object("s3"),
                 r1 = *task.find_object("r1");
  ActionId go = *task.domain->find_action("go"), rest = *task.domain->find_action("rest");
  EXPECT_EQ(task.action_cost(go, {r1, home, s1}), 4);
  EXPECT_EQ(task.action_cost(go, {r1, s1, s2}), 2);
  EXPECT_EQ(task.action_cost(rest, {r1}), 3);
  EXPECT_THROW(task.action_cost(go, {r1, s2, s3}), FlaxError);
  task.metric_total_cost = false;  // without the metric every action costs 1
  EXPECT_EQ(task.action_cost(go, {r1, s2, s3}), 1);
}

TEST(Task, ElevatorsCostsComeFromStaticFunctions) {
  LiftedTask task = load_task(kData + "/ipc/elevators-opt08-strips/domain.pddl",
                              kData + "/ipc/elevators-opt08-strips/p01.pddl");
  ASSERT_TRUE(task.uses_action_costs());
  const Domain& d = *task.domain;
  ActionId up = *d.find_action("move-up-slow");
  ObjectId lift = *task.find_object("slow0-0"), n0 = *task.find_object("n0"),
           n2 = *task.find_object("n2");
  auto expected = task.function_values.at({*d.find_function("travel-slow"), {n0, n2}});
  EXPECT_GT(expected, 0);
  EXPECT_EQ(task.action_cost(up, {lift, n0, n2}), expected);
  EXPECT_EQ(task.action_cost(*d.find_action("board"), {0, 0, 0, 0, 0}), 0);  // no increase
}

TEST(Task, RestrictKeepsObjectsConstantsGoalObjectsAndTheirAtoms) {
  LiftedTask task = shop();
  EXPECT_EQ(task.goal_objects(),
            (std::vector<ObjectId>{*task.find_object("r1"), *task.find_object("s2"),
                                   *task.find_object("s3")}));
  // Keep s1 only: r1, s2, s3 stay as goal objects, home as a constant.
  LiftedTask small = task.restrict({*task.find_object("s1")});
  EXPECT_EQ(small.object_names, (std::vector<std::string>{"home", "r1", "s1", "s2", "s3"}));
  // Keep nothing: s1 goes, and with it every atom and function value that names it.
  LiftedTask tiny = task.restrict({});
  EXPECT_EQ(tiny.object_names, (std::vector<std::string>{"home", "r1", "s2", "s3"}));
  EXPECT_EQ(tiny.object_types.size(), 4u);
  std::vector<std::string> atoms;
  for (const GroundAtom& atom : tiny.init) atoms.push_back(tiny.atom_string(atom));
  EXPECT_EQ(atoms, (std::vector<std::string>{"(at r1 home)", "(link s2 s3)"}));
  EXPECT_TRUE(tiny.function_values.empty());
  EXPECT_EQ(*tiny.find_object("s3"), 3);
  EXPECT_FALSE(tiny.find_object("s1").has_value());
  EXPECT_EQ(tiny.atom_string(tiny.goal[0].atom), "(at r1 s2)");
  EXPECT_TRUE(tiny.goal[1].negated);
  EXPECT_EQ(tiny.domain, task.domain);  // the domain is shared, not copied
  EXPECT_TRUE(std::is_sorted(tiny.init.begin(), tiny.init.end()));
  // Restricting to everything changes nothing.
  std::vector<ObjectId> all;
  for (ObjectId i = 0; i < task.num_objects(); ++i) all.push_back(i);
  EXPECT_TRUE(task.restrict(all) == task);
  EXPECT_THROW(task.restrict({99}), FlaxError);
}

TEST(Task, RestrictedTasksRoundTripThroughTheWriter) {
  LiftedTask task = load_task(kData + "/reference/domains/mazenamo.pddl",
                              kData + "/reference/mazenamo/10x10_expert/mazenamo_problem_15.pddl");
  std::vector<ObjectId> keep;
  for (ObjectId i = 0; i < task.num_objects(); i += 3) keep.push_back(i);
  LiftedTask restricted = task.restrict(keep);
  EXPECT_LT(restricted.num_objects(), task.num_objects());
  EXPECT_LT(restricted.init.size(), task.init.size());
  LiftedTask again = parse_problem(write_problem(restricted), "<restricted>", task.domain);
  EXPECT_TRUE(again == restricted);
  // Every kept atom names only kept objects.
  for (const GroundAtom& atom : restricted.init) {
    for (ObjectId id : atom.args) ASSERT_LT(id, restricted.num_objects());
  }
}

TEST(Task, NamesAreCaseInsensitive) {
  std::string upper_domain = kDomain, upper_problem = kProblem;
  for (char& c : upper_domain) c = static_cast<char>(std::toupper(c));
  for (char& c : upper_problem) c = static_cast<char>(std::toupper(c));
  auto domain = parse_domain(upper_domain, "D.PDDL");
  LiftedTask upper = parse_problem(upper_problem, "P.PDDL", domain);
  EXPECT_TRUE(upper == shop());
  EXPECT_EQ(domain->actions[0].parameters[0].name, "?r");
}

TEST(Task, ParsingAndWritingAreDeterministic) {
  LiftedTask a = shop(), b = shop();
  EXPECT_TRUE(a == b);
  EXPECT_EQ(write_domain(*a.domain), write_domain(*b.domain));
  EXPECT_EQ(write_problem(a), write_problem(b));
  LiftedTask again =
      parse_problem(write_problem(a), "w", parse_domain(write_domain(*a.domain), "w"));
  EXPECT_TRUE(again == a);
  EXPECT_EQ(write_problem(again), write_problem(a));
}

TEST(Task, NormalizeSortsAndRebuildsTheIndex) {
  LiftedTask task = shop();
  std::reverse(task.init.begin(), task.init.end());
  task.init.push_back(task.init.front());
  task.object_index.clear();
  task.normalize();
  EXPECT_TRUE(task == shop());
  EXPECT_EQ(task.find_object("s2"), shop().find_object("s2"));
}

TEST(Task, UntypedStripsPutsEverythingInObject) {
  LiftedTask task = load_task(kData + "/reference/domains/difficultlogistics.pddl",
                              kData +
                                  "/reference/difficultlogistics/train/"
                                  "difficultlogistics_problem_0.pddl");
  EXPECT_FALSE(task.domain->typed());
  for (TypeId t : task.object_types) EXPECT_EQ(t, 0);
  for (const ActionSchema& a : task.domain->actions) {
    for (const Parameter& p : a.parameters) EXPECT_EQ(p.type, TypeSpec{0});
  }
}

TEST(Task, EitherTypes) {
  LiftedTask task = load_task(kData + "/ipc/storage/domain.pddl", kData + "/ipc/storage/p01.pddl");
  const Domain& d = *task.domain;
  const Predicate& in = d.predicates[*d.find_predicate("in")];
  EXPECT_EQ(in.parameter_types[0], (TypeSpec{*d.find_type("storearea"), *d.find_type("crate")}));
  // `area` is declared under object and again under surface: the specific parent wins.
  EXPECT_EQ(d.types[*d.find_type("area")].parent, *d.find_type("surface"));
}

}  // namespace
}  // namespace flax
