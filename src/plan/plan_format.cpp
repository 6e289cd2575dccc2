// The IPC plan format: one "(action arg ...)" per line, ';' starts a comment, blank lines allowed.
//
// The reader is line-oriented and strict: a step never spans lines and a line holds at most one
// step, so every error can point at the exact line and column where the text stops making sense.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"

namespace flax {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

bool is_name_char(char c) { return !is_space(c) && c != '(' && c != ')' && c != ';'; }

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A token quoted for an error message: bounded in length, control bytes shown as escapes, so a
// binary file gives a readable one-line error.
std::string quoted(std::string_view token) {
  constexpr size_t kMaxShown = 40;
  std::string out = "'";
  for (size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (std::isprint(c)) {
      out += static_cast<char>(c);
    } else {
      static const char* kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (token.size() > kMaxShown) out += "...";
  return out + "'";
}

struct Token {
  std::string_view text;
  int column;  // 1-based
};

class LineParser {
 public:
  LineParser(const std::string& file, const LiftedTask& task) : file_(file), task_(task) {}

  // Appends the line's step, if it has one, to `plan`.
  void parse(std::string_view line, int line_number, Plan& plan) {
    line_number_ = line_number;
    size_t i = skip_space(line, 0);
    if (i == line.size() || line[i] == ';') return;
    if (line[i] == ')') {
      fail(i, "unbalanced parentheses: ')' without a matching '(', expected '(' to start a step");
    }
    if (line[i] != '(') {
      fail(i, "unexpected " + quoted(line.substr(i, name_end(line, i) - i)) +
                  ", expected '(' to start a step or ';' to start a comment");
    }
    const size_t open = i++;
    std::vector<Token> tokens;
    while (true) {
      i = skip_space(line, i);
      if (i == line.size() || line[i] == ';') {
        fail(open,
             "unbalanced parentheses: '(' is not closed, expected ')' before the end of "
             "the line (a step takes exactly one line)");
      }
      if (line[i] == ')') break;
      if (line[i] == '(') {
        fail(i, "unexpected '(' inside a step, expected an object name or ')'");
      }
      const size_t end = name_end(line, i);
      tokens.push_back(Token{line.substr(i, end - i), static_cast<int>(i) + 1});
      i = end;
    }
    i = skip_space(line, i + 1);
    if (i < line.size() && line[i] == ')') {
      fail(i,
           "unbalanced parentheses: ')' without a matching '(', expected the end of the line "
           "or a ';' comment");
    }
    if (i < line.size() && line[i] != ';') {
      fail(i, "unexpected " + quoted(line.substr(i, std::max(name_end(line, i), i + 1) - i)) +
                  " after the step, expected one step per line (a ';' comment may follow)");
    }
    if (tokens.empty()) fail(open, "empty step '()', expected an action name and its arguments");
    plan.steps.push_back(resolve(tokens, open));
  }

 private:
  static size_t skip_space(std::string_view line, size_t i) {
    while (i < line.size() && is_space(line[i])) ++i;
    return i;
  }
  static size_t name_end(std::string_view line, size_t i) {
    while (i < line.size() && is_name_char(line[i])) ++i;
    return i;
  }

  PlanStep resolve(const std::vector<Token>& tokens, size_t open) {
    const Domain& domain = *task_.domain;
    PlanStep step;
    const std::string action_name = lower(tokens[0].text);
    const std::optional<ActionId> action = domain.find_action(action_name);
    if (!action) {
      fail_at(tokens[0].column, "unknown action " + quoted(tokens[0].text) +
                                    ", expected an action of domain '" + domain.name + "'");
    }
    step.action = *action;
    const ActionSchema& schema = domain.actions[*action];
    const size_t given = tokens.size() - 1;
    if (given != schema.parameters.size()) {
      fail(open, "wrong number of arguments: action '" + schema.name + "' takes " +
                     std::to_string(schema.parameters.size()) + ", got " + std::to_string(given));
    }
    for (size_t k = 1; k < tokens.size(); ++k) {
      const std::optional<ObjectId> object = task_.find_object(lower(tokens[k].text));
      if (!object) {
        fail_at(tokens[k].column, "unknown object " + quoted(tokens[k].text) +
                                      ", expected an object of problem '" + task_.problem_name +
                                      "'");
      }
      step.args.push_back(*object);
    }
    return step;
  }

  [[noreturn]] void fail(size_t index, const std::string& message) const {
    fail_at(static_cast<int>(index) + 1, message);
  }
  [[noreturn]] void fail_at(int column, const std::string& message) const {
    throw ParseError(SourceLocation{file_, line_number_, column}, message);
  }

  const std::string& file_;
  const LiftedTask& task_;
  int line_number_ = 0;
};

}  // namespace

Plan parse_plan(std::string_view text, const std::string& file, const LiftedTask& task) {
  Plan plan;
  LineParser parser(file, task);
  // A UTF-8 byte-order mark is an editor's artefact, not part of the first step.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  int line_number = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    parser.parse(text.substr(start, end - start), ++line_number, plan);
    start = end + 1;
  }
  return plan;
}

Plan load_plan(const std::string& path, const LiftedTask& task) {
  return parse_plan(read_file(path), path, task);
}

std::string step_string(const PlanStep& step, const LiftedTask& task) {
  const auto& actions = task.domain->actions;
  if (step.action < 0 || step.action >= static_cast<ActionId>(actions.size())) {
    throw FlaxError(ExitCode::kInternal,
                    fmt::format("plan step names action id {}, which domain '{}' does not have",
                                step.action, task.domain->name));
  }
  std::string text = "(" + actions[step.action].name;
  for (ObjectId arg : step.args) {
    if (arg < 0 || arg >= task.num_objects()) {
      throw FlaxError(
          ExitCode::kInternal,
          fmt::format("plan step names object id {}, which the task does not have", arg));
    }
    text += " " + task.object_names[arg];
  }
  return text + ")";
}

std::string write_plan(const Plan& plan, const LiftedTask& task) {
  std::string text;
  int64_t cost = 0;
  for (const PlanStep& step : plan.steps) {
    text += step_string(step, task) + "\n";
    cost += task.uses_action_costs() ? task.action_cost(step.action, step.args) : 1;
  }
  fmt::format_to(std::back_inserter(text), "; cost = {} ({} cost)\n", cost,
                 task.uses_action_costs() ? "general" : "unit");
  return text;
}

std::optional<Plan> translate_plan(const Plan& plan, const LiftedTask& from, const LiftedTask& to) {
  Plan translated;
  translated.steps.reserve(plan.steps.size());
  for (const PlanStep& step : plan.steps) {
    if (step.action < 0 || step.action >= static_cast<ActionId>(from.domain->actions.size())) {
      return std::nullopt;
    }
    PlanStep moved;
    if (from.domain == to.domain) {
      moved.action = step.action;
    } else {
      const std::optional<ActionId> action =
          to.domain->find_action(from.domain->actions[step.action].name);
      if (!action) return std::nullopt;
      moved.action = *action;
    }
    moved.args.reserve(step.args.size());
    for (ObjectId arg : step.args) {
      if (arg < 0 || arg >= from.num_objects()) return std::nullopt;
      const std::optional<ObjectId> object = to.find_object(from.object_names[arg]);
      if (!object) return std::nullopt;
      moved.args.push_back(*object);
    }
    translated.steps.push_back(std::move(moved));
  }
  return translated;
}

}  // namespace flax
