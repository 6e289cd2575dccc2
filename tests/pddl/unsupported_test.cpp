// Constructs beyond the fragment are refused where they are written, as UnsupportedError with
// "unsupported: ..." and exit code 34; declaring a requirement alone is accepted.
#include <gtest/gtest.h>

#include <string>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"

namespace flax {
namespace {

std::string domain_with(const std::string& requirements, const std::string& extra_functions,
                        const std::string& precondition, const std::string& effect) {
  return "(define (domain d)\n"
         "  (:requirements " +
         requirements +
         ")\n"
         "  (:types item)\n"
         "  (:predicates (p ?x - item) (q ?x - item))\n" +
         extra_functions +
         "  (:action a :parameters (?x - item)\n"
         "    :precondition " +
         precondition +
         "\n"
         "    :effect " +
         effect + "))\n";
}

std::string unsupported_message(const std::string& domain, const std::string& problem = "") {
  try {
    auto parsed = parse_domain(domain, "d.pddl");
    if (!problem.empty()) parse_problem(problem, "p.pddl", parsed);
  } catch (const UnsupportedError& e) {
    EXPECT_EQ(e.code(), ExitCode::kUnsupported);
    return e.what();
  } catch (const FlaxError& e) {
    return std::string("<not unsupported: ") + e.what() + ">";
  }
  return "<accepted>";
}

TEST(Unsupported, ConstructsInActionBodies) {
  struct Case {
    std::string precondition, effect, functions, expected;
  };
  const Case cases[] = {
      {"(or (p ?x) (q ?x))", "(q ?x)", "", "d.pddl:6:20: unsupported: disjunction (or)"},
      {"(imply (p ?x) (q ?x))", "(q ?x)", "", "d.pddl:6:20: unsupported: implication (imply)"},
      {"(exists (?y - item) (p ?y))", "(q ?x)", "",
       "d.pddl:6:20: unsupported: existential quantifier (exists)"},
      {"(forall (?y - item) (p ?y))", "(q ?x)", "",
       "d.pddl:6:20: unsupported: universal quantifier (forall)"},
      {"(p ?x)", "(when (p ?x) (q ?x))", "", "d.pddl:7:14: unsupported: conditional effect (when)"},
      {"(p ?x)", "(forall (?y - item) (q ?y))", "",
       "d.pddl:7:14: unsupported: universal quantifier (forall)"},
      {"(> (fuel ?x) 0)", "(q ?x)", "  (:functions (fuel ?x - item))\n",
       "d.pddl:7:20: unsupported: numeric comparison (>)"},
      {"(= (fuel ?x) 0)", "(q ?x)", "  (:functions (fuel ?x - item))\n",
       "d.pddl:7:22: unsupported: numeric fluents (= on numbers)"},
      {"(p ?x)", "(decrease (fuel ?x) 1)", "  (:functions (fuel ?x - item))\n",
       "d.pddl:8:14: unsupported: numeric fluents (decrease)"},
      {"(p ?x)", "(increase (fuel ?x) 1)", "  (:functions (fuel ?x - item))\n",
       "d.pddl:8:24: unsupported: numeric fluents (increase of 'fuel', only total-cost may "
       "increase)"},
      {"(p ?x)", "(and (increase (total-cost) 1) (increase (total-cost) 2))",
       "  (:functions (total-cost))\n",
       "d.pddl:8:45: unsupported: a second increase of total-cost in action 'a'"},
      {"(p ?x)", "(increase (total-cost) (+ 1 2))", "  (:functions (total-cost))\n",
       "d.pddl:8:37: unsupported: arithmetic in a cost expression (+)"},
      {"(not (and (p ?x) (q ?x)))", "(q ?x)", "",
       "d.pddl:6:25: unsupported: negation of a conjunction (not (and ...))"},
      {"(p ?x)", "(q ?x)", "  (:functions (loc ?x - item) - item)\n",
       "d.pddl:5:33: unsupported: object fluents (a function of type 'item')"},
  };
  for (const Case& c : cases) {
    std::string domain = domain_with(":strips :typing", c.functions, c.precondition, c.effect);
    EXPECT_EQ(unsupported_message(domain), c.expected) << domain;
  }
}

TEST(Unsupported, SectionsAndRequirements) {
  std::string base = domain_with(":strips :typing", "", "(p ?x)", "(q ?x)");
  auto with_section = [&](const std::string& section) {
    std::string text = base;
    text.insert(text.rfind(')'), section);
    return text;
  };
  EXPECT_EQ(unsupported_message(with_section("(:derived (p ?x) (q ?x))")),
            "d.pddl:7:21: unsupported: derived predicates (:derived)");
  EXPECT_EQ(unsupported_message(with_section("(:durative-action b)")),
            "d.pddl:7:21: unsupported: durative actions (:durative-action)");
  EXPECT_EQ(unsupported_message(domain_with(":strips :durative-actions", "", "(p ?x)", "(q ?x)")),
            "d.pddl:2:26: unsupported: requirement :durative-actions");
  EXPECT_EQ(unsupported_message(domain_with(":timed-initial-literals", "", "(p ?x)", "(q ?x)")),
            "d.pddl:2:18: unsupported: requirement :timed-initial-literals");
}

TEST(Unsupported, DeclaredButUnusedRequirementsAreAccepted) {
  const std::string domain = domain_with(
      ":adl :conditional-effects :quantified-preconditions :derived-predicates :fluents "
      ":numeric-fluents :disjunctive-preconditions :negative-preconditions :equality",
      "", "(and (p ?x) (not (q ?x)) (not (= ?x ?x)))", "(q ?x)");
  auto parsed = parse_domain(domain, "d.pddl");
  EXPECT_EQ(parsed->requirements.size(), 9u);
  ASSERT_EQ(parsed->actions.size(), 1u);
  EXPECT_EQ(parsed->actions[0].precondition.size(), 3u);
  EXPECT_EQ(parsed->actions[0].precondition[2].predicate, kEqualityPredicate);
  EXPECT_TRUE(parsed->actions[0].precondition[2].negated);
}

TEST(Unsupported, ProblemConstructs) {
  const std::string domain = domain_with(":strips :typing", "", "(p ?x)", "(q ?x)");
  auto problem = [](const std::string& goal, const std::string& tail = "") {
    return "(define (problem x) (:domain d) (:objects i - item)\n(:init (p i))\n(:goal " + goal +
           ")" + tail + ")";
  };
  EXPECT_EQ(unsupported_message(domain, problem("(or (p i) (q i))")),
            "p.pddl:3:9: unsupported: disjunction (or)");
  EXPECT_EQ(unsupported_message(domain, problem("(exists (?y - item) (q ?y))")),
            "p.pddl:3:9: unsupported: existential quantifier (exists)");
  EXPECT_EQ(unsupported_message(domain, problem("(= i i)")),
            "p.pddl:3:9: unsupported: equality in the goal");
  EXPECT_EQ(unsupported_message(domain, problem("(q i)", "(:metric maximize (total-cost))")),
            "p.pddl:3:23: unsupported: metric 'maximize' (only minimize (total-cost))");
  EXPECT_EQ(unsupported_message(domain, problem("(q i)", "(:constraints (q i))")),
            "p.pddl:3:15: unsupported: trajectory constraints (:constraints)");
}

}  // namespace
}  // namespace flax
