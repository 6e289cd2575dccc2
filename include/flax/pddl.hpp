// Reading and writing PDDL.
//
// Supported: :strips, :typing (hierarchies, either), :negative-preconditions, :equality,
// :action-costs (constant or static-function increases of total-cost, the total-cost metric),
// constants, and untyped STRIPS. Anything beyond (conditional effects, quantifiers, disjunctions,
// derived predicates, numeric fluents, durative actions) throws UnsupportedError (exit 34), never
// a silent misreading. Malformed text throws ParseError (exit 33) naming file:line:column.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "flax/lifted_task.hpp"

namespace flax {

// Parses domain text. `file` labels error messages.
std::shared_ptr<const Domain> parse_domain(std::string_view text, const std::string& file);

// Parses problem text against `domain`.
LiftedTask parse_problem(std::string_view text, const std::string& file,
                         std::shared_ptr<const Domain> domain);

// Reads both files from disk (a missing file is a FlaxError with kBadInput).
LiftedTask load_task(const std::string& domain_path, const std::string& problem_path);
std::shared_ptr<const Domain> load_domain(const std::string& domain_path);
std::string read_file(const std::string& path);

// PDDL text that parses back to an equal domain / problem.
std::string write_domain(const Domain& domain);
std::string write_problem(const LiftedTask& task);

}  // namespace flax
