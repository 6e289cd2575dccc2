// Recursive-descent reader of the PDDL fragment documented in docs/pddl.md.
//
// One pass over the token stream builds the interned tables directly; names are checked where they
// are used, so every error points at the token that is wrong. Features outside the fragment are
// refused where they are written (UnsupportedError), a declared requirement alone is not.
#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "pddl/lexer.hpp"

namespace flax {
namespace {

using pddl::describe;
using pddl::Token;
using pddl::TokenKind;
using pddl::TokenStream;

constexpr std::string_view kTotalCost = "total-cost";

// Requirements whose constructs Flax can recognise when they are used: declaring one is harmless
// (many published domains declare :adl and use only STRIPS), using the construct is refused.
const std::unordered_set<std::string_view>& accepted_requirements() {
  static const std::unordered_set<std::string_view> names = {
      ":strips",
      ":typing",
      ":negative-preconditions",
      ":equality",
      ":action-costs",
      ":adl",
      ":conditional-effects",
      ":disjunctive-preconditions",
      ":existential-preconditions",
      ":universal-preconditions",
      ":quantified-preconditions",
      ":derived-predicates",
      ":fluents",
      ":numeric-fluents",
      ":object-fluents",
      ":domain-axioms",
  };
  return names;
}

// Requirements that change what a plan is (time, preferences, trajectory constraints): a domain
// declaring them cannot be read as a classical task, so the declaration itself is refused.
const std::unordered_set<std::string_view>& refused_requirements() {
  static const std::unordered_set<std::string_view> names = {
      ":durative-actions",
      ":duration-inequalities",
      ":continuous-effects",
      ":timed-initial-literals",
      ":preferences",
      ":constraints",
      ":time",
  };
  return names;
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

// "predicate 'at' given 3 arguments, expected 2"
std::string arity_message(std::string_view kind, const Token& name, size_t given, int expected) {
  return std::string(kind) + " " + describe(name) + " given " + std::to_string(given) +
         (given == 1 ? " argument" : " arguments") + ", expected " + std::to_string(expected);
}

// The construct a keyword at the head of a formula stands for, when Flax refuses it.
std::string unsupported_construct(std::string_view head) {
  if (head == "or") return "disjunction (or)";
  if (head == "imply") return "implication (imply)";
  if (head == "exists") return "existential quantifier (exists)";
  if (head == "forall") return "universal quantifier (forall)";
  if (head == "when") return "conditional effect (when)";
  if (head == "preference") return "preference";
  if (head == "<" || head == ">" || head == "<=" || head == ">=") {
    return "numeric comparison (" + std::string(head) + ")";
  }
  if (head == "increase" || head == "decrease" || head == "assign" || head == "scale-up" ||
      head == "scale-down") {
    return "numeric fluents (" + std::string(head) + ")";
  }
  if (head == "at" || head == "over") return "temporal expression (" + std::string(head) + ")";
  return {};
}

class Reader {
 protected:
  Reader(std::string_view text, const std::string& file) : tokens_(text, file) {}

  [[noreturn]] void fail(const Token& at, const std::string& message) const {
    throw ParseError(tokens_.location(at), message);
  }
  [[noreturn]] void unexpected(const Token& at, std::string_view expected) const {
    fail(at, "unexpected " + describe(at) + ", expected " + std::string(expected));
  }
  [[noreturn]] void unsupported(const Token& at, const std::string& feature) const {
    throw UnsupportedError(tokens_.location(at), feature);
  }

  const Token& peek() const { return tokens_.peek(); }
  bool at_close() const { return peek().kind == TokenKind::kClose; }
  bool at_open() const { return peek().kind == TokenKind::kOpen; }

  const Token& expect_open(std::string_view expected) {
    if (!at_open()) unexpected(peek(), expected);
    return tokens_.next();
  }
  void expect_close(std::string_view expected) {
    if (!at_close()) unexpected(peek(), expected);
    tokens_.next();
  }
  const Token& expect_symbol(std::string_view expected) {
    if (peek().kind != TokenKind::kSymbol) unexpected(peek(), expected);
    return tokens_.next();
  }
  void expect_word(std::string_view word, std::string_view expected) {
    if (peek().kind != TokenKind::kSymbol || peek().text != word) unexpected(peek(), expected);
    tokens_.next();
  }
  // A name of a type, predicate, constant, object or action (not a variable or keyword).
  const Token& expect_name(std::string_view expected) {
    const Token& token = expect_symbol(expected);
    char first = token.text.front();
    if (first == '?' || first == ':' || token.text == "-") unexpected(token, expected);
    return token;
  }
  void expect_end(std::string_view what) {
    if (peek().kind != TokenKind::kEnd) {
      unexpected(peek(), "end of file after the " + std::string(what));
    }
  }
  int64_t parse_cost_number(const Token& token) const {
    int64_t value = 0;
    const char* begin = token.text.data();
    const char* end = begin + token.text.size();
    auto [ptr, error] = std::from_chars(begin, end, value);
    if (error != std::errc() || ptr != end || value < 0) {
      unexpected(token, "a non-negative integer");
    }
    return value;
  }

  void parse_requirements(std::vector<std::string>* out) {
    while (!at_close()) {
      const Token& token = expect_symbol("a requirement such as :strips, or ')'");
      if (refused_requirements().count(token.text)) {
        unsupported(token, "requirement " + std::string(token.text));
      }
      if (!accepted_requirements().count(token.text)) {
        fail(token, "unknown requirement " + describe(token) +
                        ", expected a PDDL requirement such as :strips or :typing");
      }
      if (out) out->emplace_back(token.text);
    }
    expect_close("')' closing :requirements");
  }

  TokenStream tokens_;
};

// ----------------------------------------------------------------------------------------------
// Domain

class DomainReader : public Reader {
 public:
  DomainReader(std::string_view text, const std::string& file) : Reader(text, file) {}

  std::shared_ptr<const Domain> read() {
    domain_ = std::make_shared<Domain>();
    domain_->types.push_back(Type{"object", -1});
    domain_->type_index.emplace("object", 0);

    expect_open("'(' opening '(define (domain ...) ...)'");
    expect_word("define", "'define'");
    expect_open("'(' opening '(domain NAME)'");
    expect_word("domain", "'domain'");
    domain_->name = expect_name("the domain's name").text;
    expect_close("')' closing '(domain NAME)'");

    while (!at_close()) {
      expect_open("'(' opening a domain section such as (:predicates ...), or ')'");
      const Token& section = expect_symbol("a section keyword such as :predicates or :action");
      std::string_view key = section.text;
      if (key == ":requirements") {
        once(section, seen_requirements_);
        parse_requirements(&domain_->requirements);
      } else if (key == ":types") {
        once(section, seen_types_);
        parse_types();
      } else if (key == ":constants") {
        once(section, seen_constants_);
        parse_constants();
      } else if (key == ":predicates") {
        once(section, seen_predicates_);
        parse_predicates();
      } else if (key == ":functions") {
        once(section, seen_functions_);
        parse_functions();
      } else if (key == ":action") {
        parse_action();
      } else if (key == ":derived") {
        unsupported(section, "derived predicates (:derived)");
      } else if (key == ":durative-action") {
        unsupported(section, "durative actions (:durative-action)");
      } else if (key == ":constraints") {
        unsupported(section, "trajectory constraints (:constraints)");
      } else {
        fail(section, "unknown domain section " + describe(section) +
                          ", expected :requirements, :types, :constants, :predicates, "
                          ":functions or :action");
      }
    }
    expect_close("')' closing the domain definition");
    expect_end("domain definition");
    return domain_;
  }

 private:
  void once(const Token& section, bool& seen) {
    if (seen) {
      fail(section, "second " + std::string(section.text) +
                        " section, expected each section "
                        "at most once");
    }
    seen = true;
  }

  TypeId type_named(const Token& token) {
    auto it = domain_->type_index.find(std::string(token.text));
    if (it == domain_->type_index.end()) {
      fail(token,
           "unknown type " + describe(token) + ", expected a type declared in :types or 'object'");
    }
    return it->second;
  }

  // `NAME` or `(either NAME ...)` after a '-'.
  TypeSpec parse_type_spec() {
    if (at_open()) {
      tokens_.next();
      expect_word("either", "'either' or a type name");
      TypeSpec spec;
      while (!at_close()) spec.push_back(type_named(expect_name("a type name or ')'")));
      if (spec.empty()) unexpected(peek(), "at least one type after 'either'");
      tokens_.next();
      return spec;
    }
    return {type_named(expect_name("a type name after '-'"))};
  }

  // `?a ?b - t ?c` until ')'; untyped variables get type object.
  // Predicates and functions may repeat a name (logistics writes `(in ?obj ?obj)`): their names
  // only document the arguments. Actions may not, `distinct` says which.
  std::vector<Parameter> parse_variables(std::string_view owner, bool distinct) {
    std::vector<Parameter> variables;
    std::vector<const Token*> names;  // for duplicate detection at the right place
    size_t untyped_from = 0;
    while (!at_close()) {
      const Token& token = peek();
      if (token.kind == TokenKind::kSymbol && token.text == "-") {
        tokens_.next();
        if (untyped_from == variables.size()) unexpected(token, "a variable such as ?x");
        TypeSpec spec = parse_type_spec();
        for (size_t i = untyped_from; i < variables.size(); ++i) variables[i].type = spec;
        untyped_from = variables.size();
        continue;
      }
      if (token.kind != TokenKind::kSymbol || token.text.front() != '?' || token.text.size() < 2) {
        unexpected(token, "a variable such as ?x, '-' or ')'");
      }
      for (const Parameter& earlier : variables) {
        if (distinct && earlier.name == token.text) {
          fail(token, "duplicate parameter " + describe(token) + " of " + std::string(owner) +
                          ", expected distinct parameter names");
        }
      }
      variables.push_back(Parameter{std::string(token.text), TypeSpec{0}});
      tokens_.next();
    }
    tokens_.next();
    return variables;
  }

  void parse_types() {
    struct Declared {
      const Token* name;
      const Token* parent;  // nullptr: object
    };
    std::vector<Declared> declared;
    size_t untyped_from = 0;
    while (!at_close()) {
      const Token& token = peek();
      if (token.kind == TokenKind::kSymbol && token.text == "-") {
        tokens_.next();
        if (untyped_from == declared.size()) unexpected(token, "a type name");
        if (at_open()) unsupported(peek(), "'either' as a parent type");
        const Token& parent = expect_name("a parent type name after '-'");
        for (size_t i = untyped_from; i < declared.size(); ++i) declared[i].parent = &parent;
        untyped_from = declared.size();
        continue;
      }
      declared.push_back(Declared{&expect_name("a type name, '-' or ')'"), nullptr});
    }
    tokens_.next();

    // Declared names first, in order; a parent that is never declared itself follows them.
    auto& index = domain_->type_index;
    auto is_object = [](const Token* parent) { return !parent || parent->text == "object"; };
    // A type may be declared twice only to refine the parent `object` to a real one (storage
    // writes `area - object` and later `area - surface`); the specific parent wins.
    std::vector<const Token*> parent_of(1, nullptr);
    std::vector<const Token*> declared_at(1, nullptr);
    for (const Declared& d : declared) {
      std::string name(d.name->text);
      if (name == "object") {
        if (!is_object(d.parent)) {
          fail(*d.parent, "type 'object' given the parent " + describe(*d.parent) +
                              ", expected 'object' to be the root of the hierarchy");
        }
        continue;
      }
      auto [it, inserted] = index.emplace(name, static_cast<TypeId>(domain_->types.size()));
      if (inserted) {
        domain_->types.push_back(Type{name, 0});
        parent_of.push_back(d.parent);
        declared_at.push_back(d.name);
        continue;
      }
      const Token*& earlier = parent_of[it->second];
      if (is_object(earlier) == is_object(d.parent) &&
          (is_object(earlier) || earlier->text == d.parent->text)) {
        fail(*d.name, "duplicate type " + describe(*d.name) + ", expected each type declared once");
      }
      if (!is_object(earlier) && !is_object(d.parent)) {
        fail(*d.name, "type " + describe(*d.name) + " declared with parents " + describe(*earlier) +
                          " and " + describe(*d.parent) + ", expected a single parent");
      }
      if (is_object(earlier)) earlier = d.parent;
    }
    const size_t num_declared = domain_->types.size();
    for (size_t t = 1; t < num_declared; ++t) {
      if (!parent_of[t]) continue;
      std::string parent(parent_of[t]->text);
      if (index.emplace(parent, static_cast<TypeId>(domain_->types.size())).second) {
        domain_->types.push_back(Type{parent, 0});
      }
    }
    for (size_t t = 1; t < num_declared; ++t) {
      if (parent_of[t]) domain_->types[t].parent = index.at(std::string(parent_of[t]->text));
    }
    for (size_t start = 1; start < num_declared; ++start) {
      TypeId at = domain_->types[start].parent;
      for (size_t steps = 0; at > 0; ++steps) {
        if (at == static_cast<TypeId>(start) || steps > domain_->types.size()) {
          fail(*declared_at[start], "type " + describe(*declared_at[start]) +
                                        " is its own ancestor, expected an acyclic type hierarchy");
        }
        at = domain_->types[at].parent;
      }
    }
  }

  void parse_constants() {
    std::vector<const Token*> pending;
    auto add = [&](TypeId type) {
      for (const Token* name : pending) {
        auto id = static_cast<ObjectId>(domain_->constant_names.size());
        if (!constant_index_.emplace(name->text, id).second) {
          fail(*name,
               "duplicate constant " + describe(*name) + ", expected each constant declared once");
        }
        domain_->constant_names.emplace_back(name->text);
        domain_->constant_types.push_back(type);
      }
      pending.clear();
    };
    while (!at_close()) {
      const Token& token = peek();
      if (token.kind == TokenKind::kSymbol && token.text == "-") {
        tokens_.next();
        if (pending.empty()) unexpected(token, "a constant name");
        if (at_open()) unsupported(peek(), "'either' as the type of a constant");
        add(type_named(expect_name("a type name after '-'")));
        continue;
      }
      pending.push_back(&expect_name("a constant name, '-' or ')'"));
    }
    add(0);
    tokens_.next();
  }

  void parse_predicates() {
    while (!at_close()) {
      expect_open("'(' opening a predicate declaration, or ')'");
      const Token& name = expect_name("a predicate name");
      if (name.text == "=") fail(name, "'=' declared as a predicate, expected another name");
      Predicate predicate;
      predicate.name = name.text;
      for (Parameter& p : parse_variables("predicate " + quoted(name.text), false)) {
        predicate.parameter_names.push_back(std::move(p.name));
        predicate.parameter_types.push_back(std::move(p.type));
      }
      auto id = static_cast<PredicateId>(domain_->predicates.size());
      if (!domain_->predicate_index.emplace(predicate.name, id).second) {
        fail(name,
             "duplicate predicate " + describe(name) + ", expected each predicate declared once");
      }
      domain_->predicates.push_back(std::move(predicate));
    }
    tokens_.next();
  }

  void parse_functions() {
    std::vector<std::pair<const Token*, Function>> pending;
    auto add = [&]() {
      for (auto& [name, function] : pending) {
        auto id = static_cast<FunctionId>(domain_->functions.size());
        if (!domain_->function_index.emplace(function.name, id).second) {
          fail(*name,
               "duplicate function " + describe(*name) + ", expected each function declared once");
        }
        domain_->functions.push_back(std::move(function));
      }
      pending.clear();
    };
    while (!at_close()) {
      const Token& token = peek();
      if (token.kind == TokenKind::kSymbol && token.text == "-") {
        tokens_.next();
        if (pending.empty()) unexpected(token, "a function declaration");
        const Token& type = peek();
        if (type.kind != TokenKind::kSymbol || type.text != "number") {
          if (type.kind == TokenKind::kSymbol) {
            unsupported(type, "object fluents (a function of type " + describe(type) + ")");
          }
          unexpected(type, "'number'");
        }
        tokens_.next();
        add();
        continue;
      }
      expect_open("'(' opening a function declaration, '-' or ')'");
      const Token& name = expect_name("a function name");
      Function function;
      function.name = name.text;
      for (Parameter& p : parse_variables("function " + quoted(name.text), false)) {
        function.parameter_names.push_back(std::move(p.name));
        function.parameter_types.push_back(std::move(p.type));
      }
      if (function.name == kTotalCost && function.arity() != 0) {
        fail(name, "'total-cost' declared with parameters, expected '(total-cost)'");
      }
      pending.emplace_back(&name, std::move(function));
    }
    add();
    tokens_.next();
  }

  // ---- action schemas

  struct Context {
    const std::vector<Parameter>* parameters;
    std::string_view action;
  };

  Term parse_term(const Token& token, const Context& context) {
    if (token.kind != TokenKind::kSymbol) unexpected(token, "a parameter or a constant");
    if (token.text.front() == '?') {
      for (size_t i = 0; i < context.parameters->size(); ++i) {
        if ((*context.parameters)[i].name == token.text)
          return Term::parameter(static_cast<int>(i));
      }
      fail(token, "undeclared parameter " + describe(token) + " in action " +
                      quoted(context.action) + ", expected one of its :parameters");
    }
    auto it = constant_index_.find(token.text);
    if (it == constant_index_.end()) {
      fail(token, "undeclared constant " + describe(token) + " in action " +
                      quoted(context.action) + ", expected a parameter or a domain constant");
    }
    return Term::object(it->second);
  }

  std::string spec_string(const TypeSpec& spec) const {
    if (spec.size() == 1) return quoted(domain_->types[spec[0]].name);
    std::string text = "(either";
    for (TypeId t : spec) text += " " + domain_->types[t].name;
    return "'" + text + ")'";
  }

  // An argument fits when every type it may take lies within what the predicate allows.
  void check_term_type(const Token& token, Term term, const TypeSpec& expected, int position,
                       std::string_view owner, const Context& context) {
    if (!domain_->typed()) return;
    if (term.is_parameter()) {
      const TypeSpec& spec = (*context.parameters)[term.parameter_index()].type;
      for (TypeId t : spec) {
        if (!domain_->matches(t, expected)) {
          fail(token, "parameter " + describe(token) + " of type " + spec_string(spec) +
                          " does not fit argument " + std::to_string(position + 1) + " of " +
                          quoted(owner) + ", expected type " + spec_string(expected));
        }
      }
    } else {
      TypeId t = domain_->constant_types[term.object_id()];
      if (!domain_->matches(t, expected)) {
        fail(token, "constant " + describe(token) + " of type " + quoted(domain_->types[t].name) +
                        " does not fit argument " + std::to_string(position + 1) + " of " +
                        quoted(owner) + ", expected type " + spec_string(expected));
      }
    }
  }

  // After '(' and the head symbol: the arguments of a predicate (or '=') and the closing ')'.
  Literal parse_atom_rest(const Token& head, const Context& context) {
    Literal literal;
    std::vector<const Token*> arg_tokens;
    while (!at_close()) {
      if (at_open()) unexpected(peek(), "a parameter, a constant or ')'");
      const Token& token = tokens_.next();
      arg_tokens.push_back(&token);
      literal.args.push_back(parse_term(token, context));
    }
    const Token& close = tokens_.next();
    if (head.text == "=") {
      literal.predicate = kEqualityPredicate;
      if (literal.args.size() != 2) {
        fail(head,
             "'=' with " + std::to_string(literal.args.size()) + " arguments, expected exactly 2");
      }
      return literal;
    }
    auto it = domain_->predicate_index.find(std::string(head.text));
    if (it == domain_->predicate_index.end()) {
      fail(head, "unknown predicate " + describe(head) +
                     ", expected a predicate declared in :predicates");
    }
    literal.predicate = it->second;
    const Predicate& predicate = domain_->predicates[it->second];
    if (static_cast<int>(literal.args.size()) != predicate.arity()) {
      fail(literal.args.size() > static_cast<size_t>(predicate.arity())
               ? *arg_tokens[predicate.arity()]
               : close,
           arity_message("predicate", head, literal.args.size(), predicate.arity()));
    }
    for (size_t i = 0; i < literal.args.size(); ++i) {
      check_term_type(*arg_tokens[i], literal.args[i], predicate.parameter_types[i],
                      static_cast<int>(i), predicate.name, context);
    }
    return literal;
  }

  bool is_predicate(std::string_view name) const {
    return domain_->predicate_index.count(std::string(name)) > 0;
  }

  void parse_precondition(std::vector<Literal>& out, const Context& context, bool negated) {
    expect_open("'(' opening a precondition");
    if (at_close()) {
      if (negated) unexpected(peek(), "an atom after 'not'");
      tokens_.next();  // `()`: the empty conjunction
      return;
    }
    const Token& head = expect_symbol("a predicate name, 'and' or 'not'");
    if (head.text == "and") {
      if (negated) unsupported(head, "negation of a conjunction (not (and ...))");
      while (!at_close()) parse_precondition(out, context, false);
      tokens_.next();
      return;
    }
    if (head.text == "not") {
      if (negated) unsupported(head, "double negation (not (not ...))");
      parse_precondition(out, context, true);
      expect_close("')' closing 'not'");
      return;
    }
    if (std::string feature = unsupported_construct(head.text);
        !feature.empty() && !is_predicate(head.text)) {
      unsupported(head, feature);
    }
    if (head.text == "=" && at_open()) unsupported(peek(), "numeric fluents (= on numbers)");
    if (head.text.front() == '?' || head.text.front() == ':') {
      unexpected(head, "a predicate name, 'and' or 'not'");
    }
    Literal literal = parse_atom_rest(head, context);
    literal.negated = negated;
    out.push_back(std::move(literal));
  }

  void parse_cost(const Token& head, ActionSchema& action, const Context& context) {
    expect_open("'(total-cost)'");
    const Token& target = expect_symbol("'total-cost'");
    if (target.text != kTotalCost) {
      unsupported(target, "numeric fluents (increase of " + describe(target) +
                              ", only total-cost may increase)");
    }
    expect_close("')' closing '(total-cost)'");
    if (action.cost.present) {
      unsupported(head, "a second increase of total-cost in action " + quoted(action.name));
    }
    action.cost.present = true;
    if (at_open()) {
      tokens_.next();
      const Token& name = expect_symbol("a cost function name");
      auto it = domain_->function_index.find(std::string(name.text));
      if (it == domain_->function_index.end()) {
        if (!unsupported_construct(name.text).empty() || name.text == "+" || name.text == "-" ||
            name.text == "*" || name.text == "/") {
          unsupported(name, "arithmetic in a cost expression (" + std::string(name.text) + ")");
        }
        fail(name,
             "unknown function " + describe(name) + ", expected a function declared in :functions");
      }
      if (name.text == kTotalCost) {
        unsupported(name, "numeric fluents (total-cost as a cost expression)");
      }
      const Function& function = domain_->functions[it->second];
      action.cost.function = it->second;
      std::vector<const Token*> arg_tokens;
      while (!at_close()) {
        if (at_open()) unsupported(peek(), "nested expressions in a cost function's arguments");
        const Token& token = tokens_.next();
        arg_tokens.push_back(&token);
        action.cost.args.push_back(parse_term(token, context));
      }
      const Token& close = tokens_.next();
      if (static_cast<int>(arg_tokens.size()) != function.arity()) {
        fail(arg_tokens.size() > static_cast<size_t>(function.arity())
                 ? *arg_tokens[function.arity()]
                 : close,
             arity_message("function", name, arg_tokens.size(), function.arity()));
      }
      for (size_t i = 0; i < arg_tokens.size(); ++i) {
        check_term_type(*arg_tokens[i], action.cost.args[i], function.parameter_types[i],
                        static_cast<int>(i), function.name, context);
      }
    } else {
      action.cost.constant = parse_cost_number(expect_symbol("a cost (integer or function)"));
    }
    expect_close("')' closing 'increase'");
  }

  void parse_effect(ActionSchema& action, const Context& context, bool negated) {
    expect_open("'(' opening an effect");
    if (at_close()) {
      if (negated) unexpected(peek(), "an atom after 'not'");
      tokens_.next();
      return;
    }
    const Token& head = expect_symbol("a predicate name, 'and', 'not' or 'increase'");
    if (head.text == "and" && !negated) {
      while (!at_close()) parse_effect(action, context, false);
      tokens_.next();
      return;
    }
    if (head.text == "not" && !negated) {
      parse_effect(action, context, true);
      expect_close("')' closing 'not'");
      return;
    }
    if (head.text == "increase" && !negated) {
      parse_cost(head, action, context);
      return;
    }
    if (head.text == "and" || head.text == "not" || head.text == "increase") {
      unexpected(head, "an atom after 'not'");
    }
    if (std::string feature = unsupported_construct(head.text);
        !feature.empty() && !is_predicate(head.text)) {
      unsupported(head, feature);
    }
    if (head.text == "=") fail(head, "'=' in an effect, expected a predicate");
    if (head.text.front() == '?' || head.text.front() == ':') {
      unexpected(head, "a predicate name, 'and', 'not' or 'increase'");
    }
    Literal literal = parse_atom_rest(head, context);
    (negated ? action.delete_effects : action.add_effects).push_back(std::move(literal));
  }

  void parse_action() {
    const Token& name = expect_name("the action's name");
    ActionSchema action;
    action.name = name.text;
    if (domain_->action_index.count(action.name)) {
      fail(name, "duplicate action " + describe(name) + ", expected each action declared once");
    }
    bool seen_parameters = false, seen_precondition = false, seen_effect = false;
    Context context{&action.parameters, name.text};
    while (!at_close()) {
      const Token& key = expect_symbol("':parameters', ':precondition', ':effect' or ')'");
      auto once_key = [&](bool& seen) {
        if (seen) {
          fail(key, "second " + std::string(key.text) + " in action " + quoted(action.name) +
                        ", expected it at most once");
        }
        seen = true;
      };
      if (key.text == ":parameters") {
        once_key(seen_parameters);
        if (seen_precondition || seen_effect) {
          fail(key, "':parameters' after the precondition or effect of action " +
                        quoted(action.name) + ", expected the parameters first");
        }
        expect_open("'(' opening the parameter list");
        action.parameters = parse_variables("action " + quoted(action.name), true);
      } else if (key.text == ":precondition") {
        once_key(seen_precondition);
        parse_precondition(action.precondition, context, false);
      } else if (key.text == ":effect") {
        once_key(seen_effect);
        parse_effect(action, context, false);
      } else {
        unexpected(key, "':parameters', ':precondition', ':effect' or ')'");
      }
    }
    tokens_.next();
    auto id = static_cast<ActionId>(domain_->actions.size());
    domain_->action_index.emplace(action.name, id);
    domain_->actions.push_back(std::move(action));
  }

  std::shared_ptr<Domain> domain_;
  // Views into domain_->constant_names would move with the vector; views into the text do not.
  std::unordered_map<std::string_view, ObjectId> constant_index_;
  bool seen_requirements_ = false, seen_types_ = false, seen_constants_ = false,
       seen_predicates_ = false, seen_functions_ = false;
};

// ----------------------------------------------------------------------------------------------
// Problem

class ProblemReader : public Reader {
 public:
  ProblemReader(std::string_view text, const std::string& file,
                std::shared_ptr<const Domain> domain)
      : Reader(text, file), domain_(std::move(domain)) {
    const Domain& d = *domain_;
    predicates_.reserve(d.predicates.size() * 2);
    for (size_t i = 0; i < d.predicates.size(); ++i) {
      predicates_.emplace(d.predicates[i].name, static_cast<PredicateId>(i));
    }
    for (size_t i = 0; i < d.functions.size(); ++i) {
      functions_.emplace(d.functions[i].name, static_cast<FunctionId>(i));
    }
    for (size_t i = 0; i < d.types.size(); ++i) {
      types_.emplace(d.types[i].name, static_cast<TypeId>(i));
    }
  }

  LiftedTask read() {
    const Domain& domain = *domain_;
    task_.domain = domain_;
    task_.object_names = domain.constant_names;
    task_.object_types = domain.constant_types;
    for (size_t i = 0; i < domain.constant_names.size(); ++i) {
      objects_.emplace(domain.constant_names[i], static_cast<ObjectId>(i));
    }

    expect_open("'(' opening '(define (problem ...) ...)'");
    expect_word("define", "'define'");
    expect_open("'(' opening '(problem NAME)'");
    expect_word("problem", "'problem'");
    task_.problem_name = expect_name("the problem's name").text;
    expect_close("')' closing '(problem NAME)'");

    // (:domain NAME) must come first: the rest is read against that domain.
    if (!(at_open() && peek_section() == ":domain")) {
      unexpected(at_open() ? tokens_.peek_at(1) : peek(),
                 "'(:domain NAME)' after '(problem NAME)'");
    }
    tokens_.next();
    tokens_.next();
    const Token& domain_name = expect_name("the domain's name");
    if (domain_name.text != domain.name) {
      fail(domain_name, "problem for domain " + describe(domain_name) + ", expected domain " +
                            quoted(domain.name));
    }
    expect_close("')' closing '(:domain NAME)'");

    bool seen_requirements = false, seen_objects = false, seen_init = false, seen_goal = false,
         seen_metric = false;
    while (!at_close()) {
      expect_open("'(' opening a problem section such as (:init ...), or ')'");
      const Token& section = expect_symbol("a section keyword such as :objects or :init");
      std::string_view key = section.text;
      auto once = [&](bool& seen) {
        if (seen) {
          fail(section, "second " + std::string(key) +
                            " section, expected each section at "
                            "most once");
        }
        seen = true;
      };
      if (key == ":requirements") {
        once(seen_requirements);
        parse_requirements(nullptr);
      } else if (key == ":objects") {
        once(seen_objects);
        if (seen_init || seen_goal) unexpected(section, "':objects' before ':init' and ':goal'");
        parse_objects();
      } else if (key == ":init") {
        once(seen_init);
        parse_init();
      } else if (key == ":goal") {
        once(seen_goal);
        parse_goal(false);
        expect_close("')' closing :goal");
      } else if (key == ":metric") {
        once(seen_metric);
        parse_metric();
      } else if (key == ":constraints") {
        unsupported(section, "trajectory constraints (:constraints)");
      } else if (key == ":domain") {
        fail(section, "second :domain section, expected it once, right after '(problem NAME)'");
      } else {
        fail(section, "unknown problem section " + describe(section) +
                          ", expected :objects, :init, :goal or :metric");
      }
    }
    const Token& close = peek();
    if (!seen_init) unexpected(close, "an (:init ...) section");
    if (!seen_goal) unexpected(close, "a (:goal ...) section");
    tokens_.next();
    expect_end("problem definition");

    task_.normalize();
    return std::move(task_);
  }

 private:
  std::string_view peek_section() const {
    const Token& token = tokens_.peek_at(1);
    return token.kind == TokenKind::kSymbol ? token.text : std::string_view{};
  }

  TypeId type_named(const Token& token) const {
    auto it = types_.find(token.text);
    if (it == types_.end()) {
      fail(token, "unknown type " + describe(token) +
                      ", expected a type declared in the domain's :types or 'object'");
    }
    return it->second;
  }

  ObjectId object_named(const Token& token) const {
    if (token.kind != TokenKind::kSymbol) unexpected(token, "an object name or ')'");
    auto it = objects_.find(token.text);
    if (it == objects_.end()) {
      fail(token, "undeclared object " + describe(token) +
                      ", expected an object of :objects or a domain constant");
    }
    return it->second;
  }

  std::string spec_string(const TypeSpec& spec) const {
    const Domain& d = *domain_;
    if (spec.size() == 1) return quoted(d.types[spec[0]].name);
    std::string text = "(either";
    for (TypeId t : spec) text += " " + d.types[t].name;
    return "'" + text + ")'";
  }

  void add_object(const Token& name, TypeId type) {
    auto id = static_cast<ObjectId>(task_.object_names.size());
    auto [it, inserted] = objects_.emplace(name.text, id);
    if (!inserted) {
      // Restating a constant is harmless and common when the stated type admits the constant
      // (its own type or an ancestor, e.g. untyped); the constant keeps its own type.
      if (it->second < task_.num_constants()) {
        if (domain_->is_subtype(task_.object_types[it->second], type)) return;
        fail(name, "object " + describe(name) + " redeclares a domain constant of type " +
                       quoted(domain_->types[task_.object_types[it->second]].name) + " with type " +
                       quoted(domain_->types[type].name) +
                       ", expected the constant's type or one of its ancestors");
      }
      fail(name, "duplicate object " + describe(name) + ", expected each object declared once");
    }
    task_.object_names.emplace_back(name.text);
    task_.object_types.push_back(type);
  }

  void parse_objects() {
    std::vector<const Token*> pending;
    while (!at_close()) {
      const Token& token = peek();
      if (token.kind == TokenKind::kSymbol && token.text == "-") {
        tokens_.next();
        if (pending.empty()) unexpected(token, "an object name");
        if (at_open()) unsupported(peek(), "'either' as the type of an object");
        TypeId type = type_named(expect_name("a type name after '-'"));
        for (const Token* name : pending) add_object(*name, type);
        pending.clear();
        continue;
      }
      pending.push_back(&expect_name("an object name, '-' or ')'"));
    }
    for (const Token* name : pending) add_object(*name, 0);
    tokens_.next();
  }

  // After '(' and the head: the arguments and ')' of a ground atom of `predicate`.
  GroundAtom parse_ground_rest(const Token& head) {
    auto it = predicates_.find(head.text);
    if (it == predicates_.end()) {
      if (head.text == "=") unsupported(head, "equality in the goal");
      fail(head, "unknown predicate " + describe(head) +
                     ", expected a predicate declared in the domain's :predicates");
    }
    const Predicate& predicate = domain_->predicates[it->second];
    GroundAtom atom;
    atom.predicate = it->second;
    atom.args.reserve(predicate.arity());
    const bool typed = domain_->typed();
    while (!at_close()) {
      const Token& token = tokens_.next();
      int position = static_cast<int>(atom.args.size());
      if (position >= predicate.arity() && token.kind == TokenKind::kSymbol) {
        size_t given = atom.args.size() + 1;
        for (size_t ahead = 0; tokens_.peek_at(ahead).kind == TokenKind::kSymbol; ++ahead) ++given;
        fail(token, arity_message("predicate", head, given, predicate.arity()));
      }
      ObjectId id = object_named(token);
      if (typed && !domain_->matches(task_.object_types[id], predicate.parameter_types[position])) {
        fail(token, "object " + describe(token) + " of type " +
                        quoted(domain_->types[task_.object_types[id]].name) +
                        " does not fit argument " + std::to_string(position + 1) + " of " +
                        quoted(predicate.name) + ", expected type " +
                        spec_string(predicate.parameter_types[position]));
      }
      atom.args.push_back(id);
    }
    if (static_cast<int>(atom.args.size()) != predicate.arity()) {
      fail(peek(), arity_message("predicate", head, atom.args.size(), predicate.arity()));
    }
    tokens_.next();
    return atom;
  }

  void parse_function_value() {
    expect_open("'(' opening a function term such as (total-cost)");
    const Token& name = expect_name("a function name");
    auto it = functions_.find(name.text);
    if (it == functions_.end() && name.text != kTotalCost) {
      fail(name, "unknown function " + describe(name) +
                     ", expected a function declared in the domain's :functions");
    }
    std::vector<ObjectId> args;
    std::vector<const Token*> arg_tokens;
    while (!at_close()) {
      const Token& token = tokens_.next();
      arg_tokens.push_back(&token);
      args.push_back(object_named(token));
    }
    const Token& close = tokens_.next();
    const Token& value_token = expect_symbol("a non-negative integer");
    int64_t value = parse_cost_number(value_token);
    expect_close("')' closing '='");
    if (name.text == kTotalCost) {
      if (!args.empty()) fail(*arg_tokens[0], "'total-cost' given arguments, expected none");
      return;  // the plan's cost starts from zero whatever the problem says
    }
    const Function& function = domain_->functions[it->second];
    if (static_cast<int>(args.size()) != function.arity()) {
      fail(args.size() > static_cast<size_t>(function.arity()) ? *arg_tokens[function.arity()]
                                                               : close,
           arity_message("function", name, args.size(), function.arity()));
    }
    if (domain_->typed()) {
      for (size_t i = 0; i < args.size(); ++i) {
        if (!domain_->matches(task_.object_types[args[i]], function.parameter_types[i])) {
          fail(*arg_tokens[i], "object " + describe(*arg_tokens[i]) + " of type " +
                                   quoted(domain_->types[task_.object_types[args[i]]].name) +
                                   " does not fit argument " + std::to_string(i + 1) + " of " +
                                   quoted(function.name) + ", expected type " +
                                   spec_string(function.parameter_types[i]));
        }
      }
    }
    if (!task_.function_values.emplace(std::pair{it->second, std::move(args)}, value).second) {
      fail(name, "second value for (" + function.name + " ...), expected one value per term");
    }
  }

  void parse_init() {
    task_.init.reserve(1024);
    while (!at_close()) {
      expect_open("'(' opening an initial atom, or ')'");
      const Token& head = expect_symbol("a predicate name or '='");
      if (head.text == "=") {
        parse_function_value();
      } else if (head.text == "not") {
        fail(head, "negative literal in :init, expected only true atoms (others are false)");
      } else if (head.text == "at") {
        // `at` is also a common predicate name; only a number after it makes it temporal.
        const Token& next = peek();
        bool timed = next.kind == TokenKind::kSymbol && !next.text.empty() &&
                     ((next.text[0] >= '0' && next.text[0] <= '9') || next.text[0] == '.');
        if (timed && !predicates_.count("at")) unsupported(head, "timed initial literals (at)");
        task_.init.push_back(parse_ground_rest(head));
      } else {
        task_.init.push_back(parse_ground_rest(head));
      }
    }
    tokens_.next();
  }

  void parse_goal(bool negated) {
    expect_open("'(' opening a goal condition");
    if (at_close()) {
      if (negated) unexpected(peek(), "an atom after 'not'");
      tokens_.next();
      return;
    }
    const Token& head = expect_symbol("a predicate name, 'and' or 'not'");
    if (head.text == "and") {
      if (negated) unsupported(head, "negation of a conjunction (not (and ...))");
      while (!at_close()) parse_goal(false);
      tokens_.next();
      return;
    }
    if (head.text == "not") {
      if (negated) unsupported(head, "double negation (not (not ...))");
      parse_goal(true);
      expect_close("')' closing 'not'");
      return;
    }
    if (!predicates_.count(head.text)) {
      if (std::string feature = unsupported_construct(head.text); !feature.empty()) {
        unsupported(head, feature);
      }
    }
    task_.goal.push_back(GoalLiteral{parse_ground_rest(head), negated});
  }

  void parse_metric() {
    const Token& direction = expect_symbol("'minimize'");
    if (direction.text != "minimize") {
      unsupported(direction, "metric " + describe(direction) + " (only minimize (total-cost))");
    }
    expect_open("'(total-cost)'");
    const Token& what = expect_symbol("'total-cost'");
    if (what.text != kTotalCost || !at_close()) {
      unsupported(what, "metric other than (total-cost)");
    }
    tokens_.next();
    expect_close("')' closing :metric");
    task_.metric_total_cost = true;
  }

  std::shared_ptr<const Domain> domain_;
  LiftedTask task_;
  // Keys view the domain's strings (alive as long as domain_) or the lexer's text.
  std::unordered_map<std::string_view, PredicateId> predicates_;
  std::unordered_map<std::string_view, FunctionId> functions_;
  std::unordered_map<std::string_view, TypeId> types_;
  std::unordered_map<std::string_view, ObjectId> objects_;
};

}  // namespace

std::shared_ptr<const Domain> parse_domain(std::string_view text, const std::string& file) {
  return DomainReader(text, file).read();
}

LiftedTask parse_problem(std::string_view text, const std::string& file,
                         std::shared_ptr<const Domain> domain) {
  if (!domain) throw FlaxError(ExitCode::kInternal, "parse_problem: no domain given");
  return ProblemReader(text, file, std::move(domain)).read();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(SourceLocation{path}, "cannot open the file, expected a readable file");
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad())
    throw ParseError(SourceLocation{path}, "cannot read the file, expected a readable file");
  return std::move(contents).str();
}

std::shared_ptr<const Domain> load_domain(const std::string& domain_path) {
  return parse_domain(read_file(domain_path), domain_path);
}

LiftedTask load_task(const std::string& domain_path, const std::string& problem_path) {
  return parse_problem(read_file(problem_path), problem_path, load_domain(domain_path));
}

}  // namespace flax
