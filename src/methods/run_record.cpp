// The record of a run: enums, their spellings, and the JSON reader and writer (contract in
// include/flax/run_record.hpp).
#include "flax/run_record.hpp"

#include <ostream>

#include "flax/errors.hpp"

#ifndef FLAX_BUILD_COMMIT
#include "flax_build_commit.hpp"  // generated at configure time (CMakeLists.txt)
#include "jsonio/read.hpp"
#endif

namespace flax {

using nlohmann::json;

const std::vector<StepKind>& step_kinds() {
  static const std::vector<StepKind> kinds = {StepKind::kPloi,       StepKind::kRelax,
                                              StepKind::kEnhanced,   StepKind::kComplement,
                                              StepKind::kFull,       StepKind::kFallback};
  return kinds;
}

const char* to_string(StepKind kind) {
  switch (kind) {
    case StepKind::kPloi: return "ploi";
    case StepKind::kRelax: return "relax";
    case StepKind::kEnhanced: return "enhanced";
    case StepKind::kComplement: return "complement";
    case StepKind::kFull: return "full";
    case StepKind::kFallback: return "fallback";
  }
  return "?";
}

std::optional<StepKind> parse_step_kind(std::string_view name) {
  for (StepKind kind : step_kinds()) {
    if (name == to_string(kind)) return kind;
  }
  return std::nullopt;
}

const std::vector<RunStatus>& run_statuses() {
  static const std::vector<RunStatus> statuses = {
      RunStatus::kSolved,      RunStatus::kUnsolvable,  RunStatus::kExhausted,
      RunStatus::kTimeLimit,   RunStatus::kMemoryLimit, RunStatus::kNodeLimit,
      RunStatus::kError,       RunStatus::kCrash,       RunStatus::kTimeout,
      RunStatus::kInvalidPlan, RunStatus::kBadStats,    RunStatus::kSpawnFailed,
      RunStatus::kOverBudget,  RunStatus::kInterrupted};
  return statuses;
}

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::kSolved: return "solved";
    case RunStatus::kUnsolvable: return "unsolvable";
    case RunStatus::kExhausted: return "exhausted";
    case RunStatus::kTimeLimit: return "time-limit";
    case RunStatus::kMemoryLimit: return "memory-limit";
    case RunStatus::kNodeLimit: return "node-limit";
    case RunStatus::kError: return "error";
    case RunStatus::kCrash: return "crash";
    case RunStatus::kTimeout: return "timeout";
    case RunStatus::kInvalidPlan: return "invalid-plan";
    case RunStatus::kBadStats: return "bad-stats";
    case RunStatus::kSpawnFailed: return "spawn-failed";
    case RunStatus::kOverBudget: return "over-budget";
    case RunStatus::kInterrupted: return "interrupted";
  }
  return "?";
}

std::optional<RunStatus> parse_run_status(std::string_view name) {
  for (RunStatus status : run_statuses()) {
    if (name == to_string(status)) return status;
  }
  return std::nullopt;
}

bool is_planner_status(RunStatus status) {
  return static_cast<int>(status) <= static_cast<int>(RunStatus::kError);
}

RunStatus run_status(SearchStatus status) {
  switch (status) {
    case SearchStatus::kSolved: return RunStatus::kSolved;
    case SearchStatus::kUnsolvable: return RunStatus::kUnsolvable;
    case SearchStatus::kTimeLimit: return RunStatus::kTimeLimit;
    case SearchStatus::kMemoryLimit: return RunStatus::kMemoryLimit;
    case SearchStatus::kNodeLimit: return RunStatus::kNodeLimit;
    case SearchStatus::kExhausted: return RunStatus::kExhausted;
  }
  return RunStatus::kError;
}

std::ostream& operator<<(std::ostream& out, RunStatus status) { return out << to_string(status); }
std::ostream& operator<<(std::ostream& out, StepKind kind) { return out << to_string(kind); }

std::optional<SearchStatus> parse_search_status(std::string_view name) {
  for (SearchStatus status : {SearchStatus::kSolved, SearchStatus::kUnsolvable,
                              SearchStatus::kTimeLimit, SearchStatus::kMemoryLimit,
                              SearchStatus::kNodeLimit, SearchStatus::kExhausted}) {
    if (name == to_string(status)) return status;
  }
  return std::nullopt;
}

namespace {

// Reads the fields of one JSON object, naming the path of whatever is wrong.
class Reader {
 public:
  Reader(const json& object, std::string path) : object_(object), path_(std::move(path)) {
    if (!object_.is_object()) fail(path_.empty() ? "the record" : path_, "an object");
  }

  std::string path_of(const char* name) const {
    return path_.empty() ? std::string(name) : path_ + "." + name;
  }

  [[noreturn]] static void fail(const std::string& path, const std::string& expected) {
    throw FlaxError(ExitCode::kBadInput, path + ": expected " + expected);
  }

  // The field, or nullptr when absent or null.
  const json* find(const char* name) const {
    auto it = object_.find(name);
    return it == object_.end() || it->is_null() ? nullptr : &*it;
  }

  const json& require(const char* name) const {
    const json* value = find(name);
    if (!value) throw FlaxError(ExitCode::kBadInput, path_of(name) + ": missing");
    return *value;
  }

  std::optional<double> number(const char* name) const {
    const json* value = find(name);
    if (!value) return std::nullopt;
    if (!value->is_number()) fail(path_of(name), "a number");
    return value->get<double>();
  }

  std::optional<int64_t> integer(const char* name) const {
    const json* value = find(name);
    if (!value) return std::nullopt;
    // A float is accepted when it is integral and in range (3.0); 4.2e20 is not an integer.
    const std::optional<int64_t> v = jsonio::integral<int64_t>(*value);
    if (!v) fail(path_of(name), "an integer of 64 bits");
    return *v;
  }

  std::optional<bool> boolean(const char* name) const {
    const json* value = find(name);
    if (!value) return std::nullopt;
    if (!value->is_boolean()) fail(path_of(name), "true or false");
    return value->get<bool>();
  }

  std::optional<std::string> string(const char* name) const {
    const json* value = find(name);
    if (!value) return std::nullopt;
    if (!value->is_string()) fail(path_of(name), "a string");
    return value->get<std::string>();
  }

 private:
  const json& object_;
  std::string path_;
};

template <typename Enum>
std::string spellings(const std::vector<Enum>& values) {
  std::string text;
  for (Enum value : values) text += (text.empty() ? "" : ", ") + std::string(to_string(value));
  return text;
}

StepKind step_kind_at(const json& value, const std::string& path) {
  if (!value.is_string()) Reader::fail(path, "a step kind string");
  auto kind = parse_step_kind(value.get<std::string>());
  if (!kind) {
    throw FlaxError(ExitCode::kBadInput, path + ": unknown step \"" + value.get<std::string>() +
                                             "\", expected one of " + spellings(step_kinds()));
  }
  return *kind;
}

// A stats file carries the planner's statuses only; a result row any of them.
RunStatus run_status_at(const json& value, const std::string& path, bool planner_only) {
  if (!value.is_string()) Reader::fail(path, "a status string");
  auto status = parse_run_status(value.get<std::string>());
  if (!status || (planner_only && !is_planner_status(*status))) {
    std::vector<RunStatus> allowed;
    for (RunStatus s : run_statuses()) {
      if (!planner_only || is_planner_status(s)) allowed.push_back(s);
    }
    throw FlaxError(ExitCode::kBadInput, path + ": unknown status \"" +
                                             value.get<std::string>() + "\", expected one of " +
                                             spellings(allowed));
  }
  return *status;
}

SearchStatus search_status_at(const json& value, const std::string& path) {
  if (!value.is_string()) Reader::fail(path, "a status string");
  auto status = parse_search_status(value.get<std::string>());
  if (!status) {
    Reader::fail(path, "one of solved, unsolvable, time-limit, memory-limit, node-limit, "
                       "exhausted");
  }
  return *status;
}

template <typename T>
json or_null(const std::optional<T>& value) {
  return value ? json(*value) : json(nullptr);
}

}  // namespace

void to_json(json& j, StepKind kind) { j = to_string(kind); }
void from_json(const json& j, StepKind& kind) { kind = step_kind_at(j, "step"); }
void to_json(json& j, RunStatus status) { j = to_string(status); }
void from_json(const json& j, RunStatus& status) {
  status = run_status_at(j, "status", /*planner_only=*/false);
}

void to_json(json& j, const AddedObject& added) {
  j = {{"name", added.name}, {"reason", added.reason}};
}

void to_json(json& j, const StepRecord& step) {
  j = json::object();
  j["step"] = step.step;
  j["objects"] = step.objects;
  j["threshold"] = or_null(step.threshold);
  if (step.started_at) j["started_at"] = *step.started_at;
  j["seconds"] = step.seconds;
  if (step.ground_seconds) j["ground_seconds"] = *step.ground_seconds;
  j["status"] = to_string(step.status);
  if (step.plan_valid_on_full) j["plan_valid_on_full"] = *step.plan_valid_on_full;
  if (step.operators) j["operators"] = *step.operators;
  if (step.expansions) j["expansions"] = *step.expansions;
  if (step.work) j["work"] = *step.work;
  if (step.goal_dead_ends) j["goal_dead_ends"] = *step.goal_dead_ends;
  if (step.added) j["added"] = *step.added;
  if (step.decided_by_check) j["decided_by_check"] = *step.decided_by_check;
  if (step.derived_grounding) j["derived_grounding"] = *step.derived_grounding;
}

StepRecord step_record_from_json(const json& j, const std::string& where) {
  Reader in(j, where);
  StepRecord step;
  step.step = step_kind_at(in.require("step"), in.path_of("step"));
  step.objects = in.integer("objects").value_or(0);
  step.threshold = in.number("threshold");
  step.started_at = in.number("started_at");
  step.seconds = in.number("seconds").value_or(0);
  step.ground_seconds = in.number("ground_seconds");
  step.status = search_status_at(in.require("status"), in.path_of("status"));
  step.plan_valid_on_full = in.boolean("plan_valid_on_full");
  step.operators = in.integer("operators");
  step.expansions = in.integer("expansions");
  step.work = in.integer("work");
  step.goal_dead_ends = in.integer("goal_dead_ends");
  step.decided_by_check = in.boolean("decided_by_check");
  step.derived_grounding = in.boolean("derived_grounding");
  if (const json* added = in.find("added")) {
    const std::string path = in.path_of("added");
    if (!added->is_array()) Reader::fail(path, "an array");
    step.added.emplace();
    for (size_t i = 0; i < added->size(); ++i) {
      Reader entry((*added)[i], path + "[" + std::to_string(i) + "]");
      step.added->push_back({entry.string("name").value_or(""),
                             entry.string("reason").value_or("")});
    }
  }
  return step;
}

void from_json(const json& j, StepRecord& step) { step = step_record_from_json(j, ""); }

void to_json(json& j, const RunRecord& record) {
  j = json::object();
  j["status"] = record.status;
  j["exit_code"] = record.exit_code;
  j["method"] = record.method;
  j["model"] = or_null(record.model);
  j["search"] = record.search;
  j["time_limit"] = or_null(record.time_limit);
  j["memory_limit_mb"] = record.memory_limit_mb;
  j["node_limit"] = record.node_limit;
  if (record.total_seconds) j["total_seconds"] = *record.total_seconds;
  j["plan_length"] = record.plan_length;
  j["plan_cost"] = record.plan_cost;
  j["plan_valid"] = record.plan_valid;
  j["peak_memory_kb"] = record.peak_memory_kb;
  if (record.objects_total) j["objects_total"] = *record.objects_total;
  j["steps"] = record.steps;
  if (record.grounding) {
    const GroundingRecord& g = *record.grounding;
    j["grounding"] = {{"atoms", g.atoms},
                      {"static_atoms", g.static_atoms},
                      {"operators", g.operators},
                      {"variables", g.variables},
                      {"mutex_groups", g.mutex_groups},
                      {"state_bytes", g.state_bytes},
                      {"seconds", g.seconds}};
    if (g.partial) j["grounding"]["partial"] = *g.partial;
    if (g.rounds) j["grounding"]["rounds"] = *g.rounds;
    if (g.cost_bound) j["grounding"]["cost_bound"] = *g.cost_bound;
  }
  if (record.search_stats) {
    const SearchRecord& s = *record.search_stats;
    j["search_stats"] = {{"expansions", s.expansions},
                         {"evaluations", s.evaluations},
                         {"generated", s.generated},
                         {"registered_states", s.registered_states},
                         {"work", s.work},
                         {"seconds", s.seconds}};
    if (s.initial_h) j["search_stats"]["initial_h"] = *s.initial_h;
    if (s.heuristic_seconds > 0) j["search_stats"]["heuristic_seconds"] = s.heuristic_seconds;
    if (s.goal_dead_ends > 0) j["search_stats"]["goal_dead_ends"] = s.goal_dead_ends;
  }
  if (!record.detail.empty()) j["detail"] = record.detail;
  if (!record.commit.empty()) j["commit"] = record.commit;
  if (record.portfolio) {
    json members = json::array();
    for (const PortfolioMemberRecord& m : record.portfolio->members) {
      members.push_back({{"name", m.name}, {"status", m.status}, {"seconds", m.seconds},
                         {"steps", m.steps}, {"stopped", m.stopped}, {"plan_cost", m.plan_cost},
                         {"work", m.work}, {"finished_at", m.finished_at}});
    }
    j["portfolio"] = {{"threads", record.portfolio->threads},
                      {"winner", or_null(record.portfolio->winner)},
                      {"members", std::move(members)}};
  }
}

RunRecord run_record_from_json(const json& j, const std::string& where) {
  Reader in(j, where);
  RunRecord record;
  record.status = run_status_at(in.require("status"), in.path_of("status"), /*planner_only=*/true);
  record.exit_code = static_cast<int>(in.integer("exit_code").value_or(0));
  record.method = in.string("method").value_or("");
  record.model = in.string("model");
  record.search = in.string("search").value_or("");
  record.time_limit = in.number("time_limit");
  record.memory_limit_mb = in.integer("memory_limit_mb").value_or(0);
  record.node_limit = in.integer("node_limit").value_or(0);
  record.total_seconds = in.number("total_seconds");
  record.plan_length = in.integer("plan_length").value_or(0);
  record.plan_cost = in.integer("plan_cost").value_or(0);
  record.plan_valid = in.boolean("plan_valid").value_or(false);
  record.peak_memory_kb = in.integer("peak_memory_kb").value_or(0);
  record.objects_total = in.integer("objects_total");
  if (const json* steps = in.find("steps")) {
    const std::string path = in.path_of("steps");
    if (!steps->is_array()) Reader::fail(path, "an array");
    for (size_t i = 0; i < steps->size(); ++i) {
      record.steps.push_back(
          step_record_from_json((*steps)[i], path + "[" + std::to_string(i) + "]"));
    }
  }
  if (in.find("grounding")) {
    Reader g(in.require("grounding"), in.path_of("grounding"));
    GroundingRecord& out = record.grounding.emplace();
    out.atoms = g.integer("atoms").value_or(0);
    out.static_atoms = g.integer("static_atoms").value_or(0);
    out.operators = g.integer("operators").value_or(0);
    out.variables = g.integer("variables").value_or(0);
    out.mutex_groups = g.integer("mutex_groups").value_or(0);
    out.state_bytes = g.integer("state_bytes").value_or(0);
    out.seconds = g.number("seconds").value_or(0);
    out.partial = g.boolean("partial");
    out.rounds = g.integer("rounds");
    out.cost_bound = g.integer("cost_bound");
  }
  if (in.find("search_stats")) {
    Reader s(in.require("search_stats"), in.path_of("search_stats"));
    SearchRecord& out = record.search_stats.emplace();
    out.expansions = s.integer("expansions").value_or(0);
    out.evaluations = s.integer("evaluations").value_or(0);
    out.generated = s.integer("generated").value_or(0);
    out.registered_states = s.integer("registered_states").value_or(0);
    out.work = s.integer("work").value_or(0);
    out.seconds = s.number("seconds").value_or(0);
    out.initial_h = s.integer("initial_h");
    out.heuristic_seconds = s.number("heuristic_seconds").value_or(0);
    out.goal_dead_ends = s.integer("goal_dead_ends").value_or(0);
  }
  record.detail = in.string("detail").value_or("");
  record.commit = in.string("commit").value_or("");
  if (in.find("portfolio")) {
    Reader p(in.require("portfolio"), in.path_of("portfolio"));
    PortfolioRecord& out = record.portfolio.emplace();
    out.threads = p.integer("threads").value_or(1);
    out.winner = p.string("winner");
    if (const json* members = p.find("members")) {
      const std::string path = p.path_of("members");
      if (!members->is_array()) Reader::fail(path, "an array");
      for (size_t i = 0; i < members->size(); ++i) {
        const std::string at = path + "[" + std::to_string(i) + "]";
        Reader m((*members)[i], at);
        PortfolioMemberRecord member;
        member.name = m.string("name").value_or("");
        if (const json* status = m.find("status")) {
          member.status = run_status_at(*status, m.path_of("status"), /*planner_only=*/true);
        }
        member.seconds = m.number("seconds").value_or(0);
        member.steps = m.integer("steps").value_or(0);
        member.stopped = m.boolean("stopped").value_or(false);
        member.plan_cost = m.integer("plan_cost").value_or(0);
        member.work = m.integer("work").value_or(0);
        member.finished_at = m.number("finished_at").value_or(0);
        out.members.push_back(std::move(member));
      }
    }
  }
  return record;
}

void from_json(const json& j, RunRecord& record) { record = run_record_from_json(j, ""); }

const char* build_commit() { return FLAX_BUILD_COMMIT; }

}  // namespace flax
