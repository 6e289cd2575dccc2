// Malformed input gives exactly one line `file:line:column: what was wrong, what was expected`
// (ParseError, exit 33); features beyond the fragment give "unsupported: ..." (exit 34).
#include "flax/errors.hpp"

#include <gtest/gtest.h>

#include <string>

#include "flax/pddl.hpp"

namespace flax {
namespace {

// Line numbers in the expectations below count from these texts' first line.
const char* const kDomain = R"((define (domain d)
  (:requirements :strips :typing)
  (:types block - thing table - thing)
  (:constants t0 - table)
  (:predicates (on ?x - block ?y - thing) (clear ?x - thing))
  (:action move
    :parameters (?x - block ?y - thing)
    :precondition (and (clear ?x) (clear ?y))
    :effect (and (on ?x ?y) (not (clear ?y)))))
)";

const char* const kProblem = R"((define (problem p)
  (:domain d)
  (:objects a b - block)
  (:init (clear a) (clear b) (clear t0))
  (:goal (on a b)))
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  if (at == std::string::npos)
    ADD_FAILURE() << "no '" << from << "' in the base text";
  else
    text.replace(at, from.size(), to);
  return text;
}

struct Case {
  const char* label;
  std::string domain;
  std::string problem;  // empty: the domain itself is malformed
  std::string expected;
};

std::string error_of(const Case& c, ExitCode* code) {
  try {
    auto domain = parse_domain(c.domain, "d.pddl");
    if (c.problem.empty()) return "<no error>";
    parse_problem(c.problem, "p.pddl", domain);
    return "<no error>";
  } catch (const FlaxError& e) {
    *code = e.code();
    return e.what();
  }
}

TEST(Errors, BaseTextsParse) {
  auto domain = parse_domain(kDomain, "d.pddl");
  LiftedTask task = parse_problem(kProblem, "p.pddl", domain);
  EXPECT_EQ(task.num_objects(), 3);
  EXPECT_EQ(task.init.size(), 3u);
}

TEST(Errors, MalformedInputsNameTheSpot) {
  const std::string d = kDomain, p = kProblem;
  const Case cases[] = {
      {"unclosed paren", replace(d, "(clear ?y)))))", "(clear ?y))))"), "",
       "d.pddl:1:1: '(' is never closed, expected a matching ')'"},
      {"stray close", d + ")", "",
       "d.pddl:10:1: unmatched ')', expected every ')' to close an "
       "earlier '('"},
      {"unknown predicate in action", replace(d, "(clear ?x) (clear ?y)", "(clear ?x) (free ?y)"),
       "", "d.pddl:8:36: unknown predicate 'free', expected a predicate declared in :predicates"},
      {"unknown type", replace(d, "?y - thing)\n    :pre", "?y - thign)\n    :pre"), "",
       "d.pddl:7:34: unknown type 'thign', expected a type declared in :types or 'object'"},
      {"wrong arity in action", replace(d, "(on ?x ?y)", "(on ?x)"), "",
       "d.pddl:9:24: predicate 'on' given 1 argument, expected 2"},
      {"undeclared parameter", replace(d, "(clear ?y)))))", "(clear ?z)))))"), "",
       "d.pddl:9:41: undeclared parameter '?z' in action 'move', expected one of its "
       ":parameters"},
      {"undeclared constant", replace(d, "(on ?x ?y)", "(on ?x t1)"), "",
       "d.pddl:9:25: undeclared constant 't1' in action 'move', expected a parameter or a "
       "domain constant"},
      {"duplicate predicate", replace(d, "(clear ?x - thing))", "(clear ?x - thing) (on ?a ?b))"),
       "", "d.pddl:5:63: duplicate predicate 'on', expected each predicate declared once"},
      {"duplicate action", replace(d, "(not (clear ?y)))))", "(not (clear ?y))))\n(:action move))"),
       "", "d.pddl:10:10: duplicate action 'move', expected each action declared once"},
      {"duplicate type", replace(d, "table - thing)", "table - thing block - thing)"), "",
       "d.pddl:3:39: duplicate type 'block', expected each type declared once"},
      {"duplicate constant", replace(d, "t0 - table)", "t0 t0 - table)"), "",
       "d.pddl:4:18: duplicate constant 't0', expected each constant declared once"},
      {"duplicate parameter", replace(d, "(?x - block ?y - thing)", "(?x - block ?x - thing)"), "",
       "d.pddl:7:29: duplicate parameter '?x' of action 'move', expected distinct parameter "
       "names"},
      {"type mismatch in action", replace(d, "(on ?x ?y)", "(on ?y ?x)"), "",
       "d.pddl:9:22: parameter '?y' of type 'thing' does not fit argument 1 of 'on', expected "
       "type 'block'"},
      {"constant type mismatch", replace(d, "(on ?x ?y)", "(on t0 ?y)"), "",
       "d.pddl:9:22: constant 't0' of type 'table' does not fit argument 1 of 'on', expected "
       "type 'block'"},
      {"cyclic types",
       replace(d, "(:types block - thing table - thing)", "(:types block - thing thing - block)"),
       "", "d.pddl:3:11: type 'block' is its own ancestor, expected an acyclic type hierarchy"},
      {"unknown section", replace(d, "(:constants", "(:constant"), "",
       "d.pddl:4:4: unknown domain section ':constant', expected :requirements, :types, "
       ":constants, :predicates, :functions or :action"},
      {"unknown requirement", replace(d, ":typing", ":typong"), "",
       "d.pddl:2:26: unknown requirement ':typong', expected a PDDL requirement such as :strips "
       "or :typing"},
      {"not a domain", "(define (problem p))", "",
       "d.pddl:1:10: unexpected 'problem', "
       "expected 'domain'"},
      {"empty domain file", "  ; nothing\n", "",
       "d.pddl:2:1: unexpected end of file, expected "
       "'(' opening '(define (domain ...) ...)'"},
      {"text after domain", d + "(x)", "",
       "d.pddl:10:1: unexpected '(', expected end of file "
       "after the domain definition"},
      {"control character", replace(d, "(:types", "(:ty\x01pes"), "",
       "d.pddl:3:7: unexpected control character 0x01, expected a name, '(' or ')'"},
      {"missing domain", d, replace(p, "(:domain d)", ""),
       "p.pddl:3:4: unexpected ':objects', expected '(:domain NAME)' after '(problem NAME)'"},
      {"other domain", d, replace(p, "(:domain d)", "(:domain e)"),
       "p.pddl:2:12: problem for domain 'e', expected domain 'd'"},
      {"undeclared object", d, replace(p, "(clear b)", "(clear c)"),
       "p.pddl:4:27: undeclared object 'c', expected an object of :objects or a domain constant"},
      {"unknown predicate in init", d, replace(p, "(clear b)", "(clean b)"),
       "p.pddl:4:21: unknown predicate 'clean', expected a predicate declared in the domain's "
       ":predicates"},
      {"too many arguments in init", d, replace(p, "(clear b)", "(clear b a)"),
       "p.pddl:4:29: predicate 'clear' given 2 arguments, expected 1"},
      {"too few arguments in goal", d, replace(p, "(on a b)", "(on a)"),
       "p.pddl:5:15: predicate 'on' given 1 argument, expected 2"},
      {"duplicate object", d, replace(p, "a b - block", "a b a - block"),
       "p.pddl:3:17: duplicate object 'a', expected each object declared once"},
      {"object type mismatch", d, replace(p, "(on a b)", "(on t0 b)"),
       "p.pddl:5:14: object 't0' of type 'table' does not fit argument 1 of 'on', expected "
       "type 'block'"},
      {"constant redeclared with another type", d, replace(p, "a b - block", "a b t0 - block"),
       "p.pddl:3:17: object 't0' redeclares a domain constant of type 'table' with type "
       "'block', expected the constant's type or one of its ancestors"},
      {"unknown object type", d, replace(p, "a b - block", "a b - blok"),
       "p.pddl:3:19: unknown type 'blok', expected a type declared in the domain's :types or "
       "'object'"},
      {"negative init literal", d, replace(p, "(clear b)", "(not (clear b))"),
       "p.pddl:4:21: negative literal in :init, expected only true atoms (others are false)"},
      {"missing goal", d, replace(p, "(:goal (on a b))", ""),
       "p.pddl:5:3: unexpected ')', expected a (:goal ...) section"},
      {"duplicate init section", d, replace(p, "(:goal", "(:init) (:goal"),
       "p.pddl:5:4: second :init section, expected each section at most once"},
  };
  for (const Case& c : cases) {
    ExitCode code = ExitCode::kPlanFound;
    std::string message = error_of(c, &code);
    EXPECT_EQ(message, c.expected) << c.label;
    EXPECT_EQ(code, ExitCode::kBadInput) << c.label;
    EXPECT_EQ(message.find('\n'), std::string::npos) << c.label;
  }
}

TEST(Errors, MissingFileIsBadInput) {
  try {
    load_domain("/nonexistent/domain.pddl");
    FAIL() << "no error";
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kBadInput);
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/domain.pddl: cannot open the file, expected a readable file");
  }
}

}  // namespace
}  // namespace flax
