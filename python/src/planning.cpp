// flax._flax.Task, parse, plan, validate and score: the library calls of `flax plan`, `flax
// validate` and `flax score` (src/cli/plan_command.cpp, validate.cpp, score.cpp), with the results as
// Python dicts and lists for python/flax/__init__.py to wrap.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "flax/deadline.hpp"
#include "flax/errors.hpp"
#include "flax/learn.hpp"
#include "flax/mazenamo.hpp"
#include "flax/methods.hpp"
#include "flax/run_record.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "flax/rules.hpp"
#include "flax/search.hpp"

namespace flax::python {
namespace {

using Clock = std::chrono::steady_clock;

// PDDL names and messages quote user text, which need not be UTF-8; pybind11's own conversion
// would raise UnicodeDecodeError on such bytes.
py::str py_text(const std::string& text) {
  PyObject* object =
      PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace");
  if (object == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(object);
}

py::object optional_str(const std::string& text) {
  return text.empty() ? py::object(py::none()) : py::object(py_text(text));
}

std::string type_spec_string(const Domain& domain, const TypeSpec& spec) {
  if (spec.size() == 1) return domain.types[spec[0]].name;
  std::string text = "(either";
  for (TypeId type : spec) text += " " + domain.types[type].name;
  return text + ")";
}

std::string atom_string(const GroundAtom& atom, const LiftedTask& task) {
  return literal_string(GoalLiteral{atom, false}, task);
}

// ---- parse ---------------------------------------------------------------------------------

// A null text means: read the file named by the label.
TaskHandle parse_task(const std::optional<std::string>& domain_text,
                      const std::string& domain_label,
                      const std::optional<std::string>& problem_text,
                      const std::string& problem_label) {
  TaskHandle handle;
  handle.domain_label = domain_label;
  handle.problem_label = problem_label;
  py::gil_scoped_release release;
  std::shared_ptr<const Domain> domain =
      parse_domain(domain_text ? *domain_text : read_file(domain_label), domain_label);
  handle.task = std::make_shared<const LiftedTask>(parse_problem(
      problem_text ? *problem_text : read_file(problem_label), problem_label, std::move(domain)));
  return handle;
}

// ---- plan ----------------------------------------------------------------------------------

struct PlanArgs {
  std::string method;  // empty: flax where the domain ships a model and rules, else pure
  std::string engine;
  std::optional<double> time_limit;  // seconds; none: unlimited
  int64_t memory_limit_mb = 0;
  int64_t node_limit = 0;
  int seed = 0;
  std::string model, relax_rules, comp_rules;
  bool fallback = true;
  int64_t probe_nodes = kDefaultProbeNodes;
  std::string full_task;  // "after", "alongside", "throughout"; empty: the domain's default
};

// What the method needs besides the task, resolved as `flax plan` resolves it: explicit files
// first, else the shipped defaults of the task's domain (resolve_method_inputs).
MethodInputs method_inputs(const PlanArgs& args, const LiftedTask& task) {
  MethodRequest request;
  request.method = args.method;
  request.model = args.model;
  request.relax_rules = args.relax_rules;
  request.comp_rules = args.comp_rules;
  request.seed = args.seed;
  MethodCaller caller;
  caller.name = "flax.plan";
  caller.model_option = "model=";
  caller.relax_option = "relax_rules=";
  caller.comp_option = "comp_rules=";
  return resolve_method_inputs(request, *task.domain, caller);
}

struct PlanRun {
  MethodInputs inputs;
  MethodResult result;
  ValidationResult validation;
  double seconds = 0.0;
  std::string proof;  // MazeNamo's box reachability proof, when it decided the call
};

PlanRun run_plan(const LiftedTask& task, const PlanArgs& args) {
  const auto start = Clock::now();
  const Deadline deadline = args.time_limit ? Deadline::in_seconds(*args.time_limit) : Deadline();
  const auto engines = search_engines();
  if (std::find(engines.begin(), engines.end(), args.engine) == engines.end()) {
    throw FlaxError(ExitCode::kUsage,
                    fmt::format("flax.plan: unknown engine '{}' (expected one of: {})", args.engine,
                                fmt::join(engines, ", ")));
  }
  PlanRun run;
  run.inputs = method_inputs(args, task);
  MethodOptions options;
  options.method = run.inputs.method;
  options.engine = args.engine;
  // As in `flax plan`, the budget covers the whole call: the method gets what loading left.
  options.time_limit = deadline.unlimited() ? 0.0 : std::max(deadline.remaining_seconds(), 1e-6);
  options.memory_limit_mb = args.memory_limit_mb;
  options.node_limit = args.node_limit;
  options.fallback = args.fallback;
  options.probe_nodes = args.probe_nodes;
  // Where the full task runs: an explicit full_task, else the domain's defaults, and the
  // domain's turn weights, as `flax plan` applies them (there is no argument for the weights).
  apply_full_task_choice(options, run.inputs, args.full_task);
  options.model = run.inputs.model ? &*run.inputs.model : nullptr;
  options.relaxation_rules = run.inputs.relaxation ? &*run.inputs.relaxation : nullptr;
  options.complementary_rules = run.inputs.complementary ? &*run.inputs.complementary : nullptr;
  // As in `flax plan`: a MazeNamo maze that box reachability proves unsolvable is answered
  // without grounding or searching (flax/mazenamo.hpp).
  if (std::optional<std::string> proof = mazenamo::unsolvable_proof(task)) {
    run.result.status = SearchStatus::kUnsolvable;
    run.result.objects_total = task.num_objects();
    run.proof = std::move(*proof);
    run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return run;
  }
  run.result = run_method(task, options);
  if (run.result.status == SearchStatus::kSolved && run.result.plan) {
    // The methods layer validated the plan on the full task already; a wrong plan must never
    // reach the user, so it is checked once more, as `flax plan` does.
    run.validation = validate(task, *run.result.plan);
    if (!run.validation.valid) {
      throw FlaxError(ExitCode::kInternal,
                      std::string("flax: internal error: the ") + to_string(run.inputs.method) +
                          " plan failed validation: " + run.validation.message);
    }
  }
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

int exit_code_for(SearchStatus status) {
  switch (status) {
    case SearchStatus::kSolved:
      return static_cast<int>(ExitCode::kPlanFound);
    case SearchStatus::kUnsolvable:
      return static_cast<int>(ExitCode::kUnsolvable);
    case SearchStatus::kExhausted:
    case SearchStatus::kNodeLimit:
      return static_cast<int>(ExitCode::kSearchExhausted);
    case SearchStatus::kMemoryLimit:
      return static_cast<int>(ExitCode::kOutOfMemory);
    case SearchStatus::kTimeLimit:
      return static_cast<int>(ExitCode::kOutOfTime);
  }
  return static_cast<int>(ExitCode::kInternal);
}

py::dict grounding_dict(const GroundingStats& g) {
  py::dict d;
  d["atoms"] = g.reachable_atoms;
  d["static_atoms"] = g.static_atoms;
  d["operators"] = g.operators;
  d["variables"] = g.variables;
  d["mutex_groups"] = g.mutex_groups;
  d["state_bytes"] = g.state_bytes;
  d["seconds"] = g.seconds;
  return d;
}

py::dict search_dict(const SearchStats& s) {
  py::dict d;
  d["expansions"] = s.expansions;
  d["evaluations"] = s.evaluations;
  d["generated"] = s.generated;
  d["registered_states"] = s.registered_states;
  d["work"] = s.work;
  d["goal_dead_ends"] = s.goal_dead_ends;
  d["seconds"] = s.seconds;
  d["peak_memory_kb"] = s.peak_memory_kb;
  d["state_bytes"] = s.state_bytes;
  return d;
}

py::dict step_dict(const StepReport& step) {
  py::dict d;
  d["step"] = to_string(step.step);
  d["objects"] = step.objects;
  d["threshold"] = step.threshold ? py::object(py::float_(*step.threshold)) : py::none();
  d["started_at"] = step.started_at;
  d["seconds"] = step.seconds;
  d["ground_seconds"] = step.ground_seconds;
  d["status"] = to_string(step.status);
  d["plan_valid_on_full"] = step.plan_valid_on_full;
  py::list added;
  for (const AddedObject& object : step.added)
    added.append(py::make_tuple(py_text(object.name), py_text(object.reason)));
  d["added"] = added;
  d["detail"] = py_text(step.detail);
  d["grounding"] = grounding_dict(step.grounding);
  d["search"] = search_dict(step.search);
  return d;
}

py::dict plan_dict(const Plan& plan, int64_t cost, const LiftedTask& task) {
  py::list actions;
  for (const PlanStep& step : plan.steps) {
    py::list args;
    for (ObjectId o : step.args) args.append(py_text(task.object_names[o]));
    actions.append(py::make_tuple(py_text(task.domain->actions[step.action].name), args));
  }
  py::dict d;
  d["actions"] = actions;
  d["cost"] = cost;
  d["text"] = py_text(write_plan(plan, task));
  return d;
}

py::dict plan_binding(const TaskHandle& handle, const PlanArgs& args) {
  const LiftedTask& task = *handle.task;
  PlanRun run;
  {
    py::gil_scoped_release release;
    run = run_plan(task, args);
  }
  const MethodResult& result = run.result;
  py::dict d;
  d["status"] = to_string(result.status);
  d["exit_code"] = exit_code_for(result.status);
  d["method"] = to_string(run.inputs.method);
  d["model"] = optional_str(run.inputs.model_path);
  d["relax_rules"] = optional_str(run.inputs.relax_path);
  d["comp_rules"] = optional_str(run.inputs.comp_path);
  d["engine"] = args.engine;
  d["seconds"] = run.seconds;
  d["method_seconds"] = result.seconds;
  d["objects_total"] = result.objects_total;
  d["peak_memory_kb"] = process_peak_memory_kb();
  d["plan"] = result.status == SearchStatus::kSolved && result.plan
                  ? py::object(plan_dict(*result.plan, run.validation.cost, task))
                  : py::object(py::none());
  py::list steps;
  std::string detail;
  for (const StepReport& step : result.steps) {
    steps.append(step_dict(step));
    if (result.status == SearchStatus::kUnsolvable) detail = step.detail;
  }
  d["steps"] = steps;
  d["detail"] = py_text(run.proof.empty() ? detail : run.proof);
  py::list final_objects;
  for (ObjectId o : result.final_objects) final_objects.append(py_text(task.object_names[o]));
  d["final_objects"] = final_objects;
  return d;
}

// ---- validate ------------------------------------------------------------------------------

py::dict validate_binding(const TaskHandle& handle, const std::optional<std::string>& plan_text,
                          const std::string& plan_label) {
  const LiftedTask& task = *handle.task;
  Plan plan;
  ValidationResult result;
  {
    py::gil_scoped_release release;
    plan = plan_text ? parse_plan(*plan_text, plan_label, task) : load_plan(plan_label, task);
    result = validate(task, plan);
  }
  py::dict d;
  d["valid"] = result.valid;
  d["cost"] = result.cost;
  d["length"] = plan.steps.size();
  d["message"] = py_text(result.message);
  const bool step_failed = result.failed_step >= 0;
  d["failed_step"] = step_failed ? py::object(py::int_(result.failed_step)) : py::none();
  d["failed_action"] = step_failed
                           ? py::object(py_text(step_string(plan.steps[result.failed_step], task)))
                           : py::none();
  d["step_problem"] = py_text(result.step_problem);
  py::list unsatisfied, unmet;
  for (const GoalLiteral& literal : result.unsatisfied_literals) {
    unsatisfied.append(py_text(literal_string(literal, task)));
  }
  for (const GoalLiteral& literal : result.unmet_goals) {
    unmet.append(py_text(literal_string(literal, task)));
  }
  d["unsatisfied"] = unsatisfied;
  d["unmet_goals"] = unmet;
  return d;
}

// ---- score ---------------------------------------------------------------------------------

py::tuple score_binding(const TaskHandle& handle, const std::string& model) {
  const LiftedTask& task = *handle.task;
  std::string model_path = model;
  std::vector<double> scores;
  {
    py::gil_scoped_release release;
    if (model_path.empty()) {
      const auto found = default_model_path(task.domain->name);
      if (!found) {
        throw FlaxError(ExitCode::kBadInput,
                        "no shipped importance model for domain '" + task.domain->name +
                            "' (looked for data/models/" + task.domain->name +
                            ".json in $FLAX_DATA_DIR, the source tree and <prefix>/share/flax); "
                            "train one with `flax train` and pass model=");
      }
      model_path = *found;
    }
    scores = ImportanceModel::load(model_path, task.domain->name).score(task);
  }
  py::list pairs;
  for (ObjectId o = 0; o < task.num_objects(); ++o) {
    pairs.append(py::make_tuple(py_text(task.object_names[o]), scores[o]));
  }
  return py::make_tuple(py_text(model_path), pairs);
}

// ---- Task ----------------------------------------------------------------------------------

void bind_task(py::module_& m) {
  py::class_<TaskHandle, std::shared_ptr<TaskHandle>> task(
      m, "Task",
      "A parsed PDDL task (domain and problem). Immutable; made by flax.parse(). Objects list "
      "the domain's constants first, then the problem's objects; names are lower-case.");
  auto T = [](const TaskHandle& h) -> const LiftedTask& { return *h.task; };
  task.def_property_readonly(
          "name", [T](const TaskHandle& h) { return py_text(T(h).problem_name); },
          "the problem's name")
      .def_property_readonly("domain_name",
                             [T](const TaskHandle& h) { return py_text(T(h).domain->name); })
      .def_property_readonly(
          "domain_file", [](const TaskHandle& h) { return py_text(h.domain_label); },
          "the domain's path, or '<domain>' when parsed from text")
      .def_property_readonly(
          "problem_file", [](const TaskHandle& h) { return py_text(h.problem_label); },
          "the problem's path, or '<problem>' when parsed from text")
      .def_property_readonly("requirements",
                             [T](const TaskHandle& h) {
                               py::list out;
                               for (const auto& r : T(h).domain->requirements)
                                 out.append(py_text(r));
                               return out;
                             })
      .def_property_readonly(
          "types",
          [T](const TaskHandle& h) {
            py::dict out;
            const Domain& d = *T(h).domain;
            for (const Type& type : d.types) {
              out[py_text(type.name)] = type.parent < 0
                                            ? py::object(py::none())
                                            : py::object(py_text(d.types[type.parent].name));
            }
            return out;
          },
          "type name -> parent type name (None for 'object')")
      .def_property_readonly(
          "objects",
          [T](const TaskHandle& h) {
            py::list out;
            for (const auto& name : T(h).object_names) out.append(py_text(name));
            return out;
          },
          "every object name, constants first, in object-id order")
      .def_property_readonly(
          "object_types",
          [T](const TaskHandle& h) {
            const LiftedTask& t = T(h);
            py::dict out;
            for (ObjectId o = 0; o < t.num_objects(); ++o) {
              out[py_text(t.object_names[o])] = py_text(t.domain->types[t.object_types[o]].name);
            }
            return out;
          },
          "object name -> type name")
      .def_property_readonly("constants",
                             [T](const TaskHandle& h) {
                               py::list out;
                               for (const auto& name : T(h).domain->constant_names) {
                                 out.append(py_text(name));
                               }
                               return out;
                             })
      .def_property_readonly(
          "predicates",
          [T](const TaskHandle& h) {
            const Domain& d = *T(h).domain;
            py::dict out;
            for (const Predicate& p : d.predicates) {
              py::list types;
              for (const TypeSpec& spec : p.parameter_types) {
                types.append(py_text(type_spec_string(d, spec)));
              }
              out[py_text(p.name)] = py::tuple(types);
            }
            return out;
          },
          "predicate name -> tuple of its parameter types")
      .def_property_readonly(
          "actions",
          [T](const TaskHandle& h) {
            py::list out;
            for (const ActionSchema& a : T(h).domain->actions) {
              out.append(py_text(a.name));
            }
            return out;
          },
          "the action schemas' names, in declaration order")
      .def_property_readonly(
          "action_parameters",
          [T](const TaskHandle& h) {
            const Domain& d = *T(h).domain;
            py::dict out;
            for (const ActionSchema& a : d.actions) {
              py::list params;
              for (const Parameter& p : a.parameters) {
                params.append(
                    py::make_tuple(py_text(p.name), py_text(type_spec_string(d, p.type))));
              }
              out[py_text(a.name)] = params;
            }
            return out;
          },
          "action name -> list of (parameter, type)")
      .def_property_readonly(
          "init",
          [T](const TaskHandle& h) {
            const LiftedTask& t = T(h);
            py::list out;
            for (const GroundAtom& atom : t.init) {
              out.append(py_text(atom_string(atom, t)));
            }
            return out;
          },
          "the initial atoms as PDDL text, sorted")
      .def_property_readonly(
          "goal",
          [T](const TaskHandle& h) {
            const LiftedTask& t = T(h);
            py::list out;
            for (const GoalLiteral& g : t.goal) {
              out.append(py_text(literal_string(g, t)));
            }
            return out;
          },
          "the goal's literals as PDDL text, in the order written")
      .def_property_readonly(
          "goal_objects",
          [T](const TaskHandle& h) {
            const LiftedTask& t = T(h);
            py::list out;
            for (ObjectId o : t.goal_objects()) {
              out.append(py_text(t.object_names[o]));
            }
            return out;
          },
          "the objects the goal names (every method keeps them)")
      .def_property_readonly(
          "metric_total_cost", [T](const TaskHandle& h) { return T(h).metric_total_cost; },
          "whether the problem minimises total-cost (else each action costs 1)")
      .def(
          "domain_pddl", [T](const TaskHandle& h) { return py_text(write_domain(*T(h).domain)); },
          "the domain as PDDL text that parses back to an equal domain")
      .def(
          "problem_pddl", [T](const TaskHandle& h) { return py_text(write_problem(T(h))); },
          "the problem as PDDL text that parses back to an equal problem")
      .def("__repr__",
           [T](const TaskHandle& h) {
             const LiftedTask& t = T(h);
             return py_text(
                 fmt::format("<flax.Task {} (domain {}): {} objects, {} actions, {} goal "
                             "literals>",
                             t.problem_name, t.domain->name, t.num_objects(),
                             t.domain->actions.size(), t.goal.size()));
           })
      .def(py::pickle(
          [T](const TaskHandle& h) {
            return py::make_tuple(py_text(write_domain(*T(h).domain)), py_text(write_problem(T(h))),
                                  py_text(h.domain_label), py_text(h.problem_label));
          },
          [](const py::tuple& state) {
            if (state.size() != 4) throw std::runtime_error("flax.Task: bad pickle state");
            return parse_task(state[0].cast<std::string>(), state[2].cast<std::string>(),
                              state[1].cast<std::string>(), state[3].cast<std::string>());
          }));
}

}  // namespace

void bind_planning(py::module_& m) {
  bind_task(m);
  m.def("parse", &parse_task, py::arg("domain_text"), py::arg("domain_label"),
        py::arg("problem_text"), py::arg("problem_label"),
        "Parses a task; a None text reads the file its label names.");
  m.def(
      "plan",
      [](const TaskHandle& task, const std::string& method, const std::string& engine,
         std::optional<double> time_limit, int64_t memory_limit_mb, int64_t node_limit, int seed,
         const std::string& model, const std::string& relax_rules, const std::string& comp_rules,
         bool fallback, int64_t probe_nodes, const std::string& full_task) {
        PlanArgs args;
        args.method = method;
        args.engine = engine;
        args.time_limit = time_limit;
        args.memory_limit_mb = memory_limit_mb;
        args.node_limit = node_limit;
        args.seed = seed;
        args.model = model;
        args.relax_rules = relax_rules;
        args.comp_rules = comp_rules;
        args.fallback = fallback;
        args.probe_nodes = probe_nodes;
        if (!full_task.empty() && full_task != "after" && full_task != "alongside" &&
            full_task != "throughout") {
          throw FlaxError(ExitCode::kUsage,
                          "flax.plan: full_task '" + full_task +
                              "': expected 'after', 'alongside' or 'throughout'");
        }
        args.full_task = full_task;
        return plan_binding(task, args);
      },
      py::arg("task"), py::arg("method"), py::arg("engine"), py::arg("time_limit"),
      py::arg("memory_limit_mb"), py::arg("node_limit"), py::arg("seed"), py::arg("model"),
      py::arg("relax_rules"), py::arg("comp_rules"), py::arg("fallback"), py::arg("probe_nodes"),
      py::arg("full_task"),
      "Runs a method on a task with the GIL released; returns a dict (see flax.plan).");
  m.def("validate", &validate_binding, py::arg("task"), py::arg("plan_text"), py::arg("plan_label"),
        "Validates an IPC plan; a None text reads the file it names.");
  m.def("score", &score_binding, py::arg("task"), py::arg("model"),
        "(model path used, [(object, score)]); an empty model picks the shipped default.");
  m.def("methods", &method_names);
  m.def("engines", &search_engines);
  m.def("default_engine", [] { return std::string(kDefaultEngine); });
  m.def("default_probe_nodes", [] { return kDefaultProbeNodes; });
}

}  // namespace flax::python
