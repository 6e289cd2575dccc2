// Methods: the planners a user picks. Each is a short policy over restrict / relax / complement /
// ground-and-search under one Deadline, and none reaches into search internals.
//
//   pure        the full task
//   ploi        importance-guided pruning (PLOI): goal objects plus the objects the GNN scores
//               above a threshold (0.81, times 0.9 until some new object passes), the whole budget
//   ploi+comp   ploi until B/2, then the complementary rules on its last set for the rest
//   ploi+relax  ploi until B/6, the rule-relaxed full task until B/2 (its rough plan's objects
//               are added), the rest of the budget on that set
//   flax        step 1 (ploi) until B/6, step 2 (rough plan of the relaxed task) until B/2, step 3
//               (complementary rules on step 2's set) for the rest
//
// Contract:
// - A plan in MethodResult is valid on the full task: every attempt is one solve()
//   (flax/solve.hpp), which translates its plan to the full task and validates it there once;
//   a plan that fails is never returned, and one that is returned needs no second validation.
// - All step boundaries are measured from the start of the call, as in the reference.
// - With `fallback` (the default) a method that would give up while budget remains (the final task
//   proves unsolvable, its plan is invalid on the full task, no rough plan exists) plans on the
//   full task with what is left; `fallback = false` is the paper-faithful behaviour. With
//   fallback, a last step on a pruned set ends at `final_fraction` of B (0.75), so that the full
//   task always keeps a reserve.
// - Deterministic: the same task, model, rules and options give the same plan.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "flax/deadline.hpp"
#include "flax/ground_task.hpp"
#include "flax/learn.hpp"
#include "flax/plan.hpp"
#include "flax/rules.hpp"
#include "flax/run_record.hpp"
#include "flax/search.hpp"
#include "flax/solve.hpp"

namespace flax {

enum class Method { kPure, kPloi, kPloiComp, kPloiRelax, kFlax };

const char* to_string(Method method);
// Throws FlaxError(kUsage) for an unknown name.
Method parse_method(const std::string& name);
// The one list of methods, from the baseline to the full pipeline (pure, ploi, ploi+comp,
// ploi+relax, flax): the order of reports and --help. Names and text are derived from it.
const std::vector<Method>& all_methods();
std::vector<std::string> method_names();
std::string method_list_text();  // "pure, ploi, ploi+comp, ploi+relax or flax"

struct StepReport;

// MethodOptions::probe_nodes's default, for front ends that hold their own copy of the option.
inline constexpr int64_t kDefaultProbeNodes = 3000;
// MethodOptions::cut_step1_fraction's default, likewise.
inline constexpr double kDefaultCutStep1Fraction = 1.0 / 12.0;
// MethodOptions::last_step_round_share's default, likewise.
inline constexpr double kDefaultLastStepRoundShare = 0.15;

struct MethodOptions {
  Method method = Method::kFlax;
  std::string engine = kDefaultEngine;  // the symbolic planner used for every attempt
  // Where bfws prunes goal dead ends (SearchOptions::prune_goal_dead_ends; docs/search.md, "Goal
  // dead ends"): kPrunedSets (the default) on the subtasks of pruned object sets, where a removed
  // object's cell is a wall and a goal object's value next to it often cannot reach its goal;
  // kAll on the full task too; kOff nowhere. The full task keeps the search it had by default:
  // there the pruning removes few states and moves bfws's course as often to a loss as to a win.
  enum class GoalDeadEnds { kOff, kPrunedSets, kAll };
  GoalDeadEnds goal_dead_ends = GoalDeadEnds::kPrunedSets;
  double time_limit = 0.0;             // budget B in seconds; <= 0: no limit
  int64_t memory_limit_mb = 0;         // 0: none
  int64_t node_limit = 0;              // per attempt; 0: none
  bool fallback = true;
  double initial_threshold = 0.81;     // PLOI's first threshold
  double threshold_decay = 0.9;
  // Step boundaries as fractions of B (the reference's B/6 and B/2).
  double step1_fraction = 1.0 / 6.0;
  double step2_fraction = 0.5;
  // flax only (the paper's baselines stay as published), a shorter step 1 on large tasks (issue 19; docs/grounding.md, "A
  // shorter step 1"): step 1 ends at cut_step1_fraction of B instead of step1_fraction on a task
  // of more than large_task_objects objects, and on any task once one of PLOI's attempts was cut
  // (its exploration passed auto's threshold: GroundingPolicy::cut_deadline bounds the search of
  // that attempt's cut rounds). At 30x30-50x50 MazeNamo a PLOI step that had not solved by 5 s
  // almost never did by 10 s, and the complement then solved in about a second. A fraction not
  // below step1_fraction (or <= 0) keeps step1_fraction everywhere; large_task_objects = 0 keeps
  // only the cut trigger. Tasks grounded whole with at most large_task_objects objects (every
  // 10x10-20x20 MazeNamo task) are unchanged.
  double cut_step1_fraction = kDefaultCutStep1Fraction;
  int large_task_objects = 1000;
  // With `fallback`, the last step on a pruned set (step 3, ploi+relax's enhanced set,
  // ploi+comp's complement) ends at this fraction of B and the full task gets the rest: a pruned
  // set that is unsolvable but too big to prove so would otherwise take the whole rest of the
  // budget and leave the fallback nothing (docs/methods.md, "The fallback's reserve"). 1: no
  // reserve. Without fallback the last step always runs to B.
  double final_fraction = 0.75;
  // With `fallback`, before that last pruned step: the full task for this fraction of B first
  // (a "full-task probe", recorded as a fallback step; 0: none, the default). Pruned sets that
  // are unsolvable but too big to prove so (SokomindPlus: a clutter box turned into a wall) can
  // search for their whole slice where the full task takes a fraction of a second; the probe
  // caps that loss at its slice for the tasks where the full task would not finish
  // (docs/methods.md, "The full-task probe").
  double full_probe_fraction = 0.0;
  // With `fallback`: the full task *alongside* the last pruned step instead of after it. From
  // that step's start the two take turns on one core (each on its own thread, only one running
  // at a time), `alongside_quantum` expansions each (flax/expansion_hook.hpp); the first plan
  // ends both, and when one side ends without a plan the other runs alone. The pruned side still
  // ends at final_fraction x B, the full side at B. So the call costs about twice the faster of
  // the two instead of the pruned step's whole slice plus the full task: on SokomindPlus a pruned
  // set that turns a needed clutter box into a wall is unsolvable without a proof in reach
  // (docs/methods.md, "The full task alongside"). Deterministic: the turns are counted in
  // expansions, not time. Replaces the full-task probe where both are set; off by default, on
  // for flax on the domains whose DomainDefaults say so (SokomindPlus). Each side grounds its
  // own task (no reuse_grounding).
  bool full_task_alongside = false;
  // The same, only on a task of more than full_task_alongside_above and at most
  // full_task_alongside_up_to objects; above 0: never (the default). MazeNamo's DomainDefaults
  // set 1,000 to 2,000 for flax: on 30x30 mazes (about 1,350 objects) the full task beside the
  // complement found the plans the complement missed (#40 16.3 -> 6.1 s, #49 45.1 -> 6.4 s;
  // 30x30's WPT 11.4 -> 8.3 %). On 50x50 mazes (about 3,700) the full task's cut rounds ground a
  // million operators at a time within one turn (turns change hands only at expansions), the
  // complement starved (#16: solved in 16 s after, lost alongside) and the WPT did not move
  // (14.0 / 13.9 %). 10x10-20x20 tasks (at most 631 objects) keep the full task after the last
  // step (docs/methods.md, "The full task alongside").
  int64_t full_task_alongside_above = 0;
  int64_t full_task_alongside_up_to = 0;
  int64_t alongside_quantum = 1000;
  // What the turns alongside are counted in. kExpansions (the default): `alongside_quantum`
  // expansions a turn. kWork: `alongside_work_quantum` units of search work a turn
  // (search_work_done(), flax/expansion_hook.hpp: about a novelty pair test or a relaxed
  // exploration step each; SokomindPlus's searches count 550-650 million a second here, so
  // 5 million is about 8 ms), so that the two sides get about equal time rather than equal
  // expansions: on SokomindPlus 18x18 an expansion of the full task costs about five of a pruned
  // one's (its states are bigger and change partition more often), and equal expansions gave
  // the pipeline about an eighth of the core (docs/methods.md, "Turns in work"). Deterministic
  // either way. The weights below multiply whichever quantum applies.
  enum class TurnMeasure { kExpansions, kWork };
  TurnMeasure alongside_turns = TurnMeasure::kExpansions;
  int64_t alongside_work_quantum = 5'000'000;
  // With full_task_alongside: the full task from step 1 on (after flax's probe), beside the whole
  // pipeline, not only its last pruned step; the pipeline's steps keep their boundaries, and its
  // own fallback is the full task already running. Off by default.
  bool full_task_from_step1 = false;
  // With full_task_from_step1: once step 1 (PLOI's attempts) has ended without a plan, the full
  // task's turns are this many times alongside_quantum expansions (the pipeline's stay
  // alongside_quantum): above 1 the full task gets the bigger share of the core for the rest of
  // the call, below 1 the pipeline's steps 2 and 3 do (turns of at least one expansion). 1: equal
  // turns throughout (the default); SokomindPlus's DomainDefaults::full_task_weight, 0.25
  // (docs/methods.md, "The full task alongside"). Still counted in expansions, so deterministic.
  double full_task_weight = 1.0;
  // The same during step 1 (from the first turn on); 1: equal turns there (the default).
  double full_task_weight_step1 = 1.0;
  // With the full task beside the pipeline from step 1 (full_task_from_step1): step 1's slice
  // is counted on the pipeline's share of the core rather than on the wall clock. The pipeline
  // gets 1 / (1 + full_task_weight_step1) of the core there, so step 1 ends at step1_fraction x
  // (1 + full_task_weight_step1) of B (B/3 with equal turns; never past step2_fraction): PLOI's
  // attempts get the core time the paper's B/6 gives them alone, and the full task its own
  // share beside them. False: step 1 ends at step1_fraction of the wall clock, as without the
  // full task (docs/methods.md, "Step 1 on the pipeline's share").
  bool step1_on_pipeline_share = false;
  // Required by every method but pure: the GNN, or any other scorer (one score in [0, 1] per
  // object of the task, in object-id order). `scorer` wins when both are set.
  const ImportanceModel* model = nullptr;
  std::function<std::vector<double>(const LiftedTask&)> scorer;
  // Required by ploi+relax and flax.
  const RelaxationRules* relaxation_rules = nullptr;
  // Required by ploi+comp and flax.
  const ComplementaryRules* complementary_rules = nullptr;
  // A stop request ends the call as the deadline does (the portfolio's cancellation).
  std::stop_token stop;
  // Called on the method's thread with each step as soon as it is recorded (the same reports
  // and order as MethodResult::steps), so that a caller can tell how far a call got should it
  // have to end it from outside (`flax plan`'s budget guard). Empty: nothing is called.
  std::function<void(const StepReport&)> on_step;
  // From the second restricted attempt on, explore the full task once and derive each
  // restriction's grounding from it (flax/ground_restrict.hpp); the result is the same. Off by
  // default: at 15x15 it saves only the exploration (20-30% of a restriction's grounding; the
  // later stages dominate), and the one full exploration can eat a short step-1 slice
  // (docs/methods.md).
  bool reuse_grounding = false;
  // Before the engine, on every pruned subtask: a projection proof, then a blind exhaustive
  // search this small (flax/solve.hpp), so that an unsolvable subtask is refused in milliseconds
  // instead of costing its whole slice. nodes = 0 turns both off, projection_states = 0 the
  // projection proof.
  ExhaustiveCheck exhaustive_check{.nodes = 50000, .share = 0.1, .projection_states = 30000};
  // How every attempt grounds its task (flax/solve.hpp): by default the full task, unless its
  // exploration finds more than auto_full_below action instances.
  GroundingPolicy grounding{.mode = GroundingMode::kAuto};
  // flax only (the paper's baselines stay as published): before scoring, a short attempt on the
  // full task, at most probe_nodes expansions and probe_share of B, for tasks of at most
  // probe_max_objects objects (docs/methods.md, "The probe"). Where the full task is easy,
  // pruning can only cost time: on the 10x10 reference suites a pruned subtask that is
  // unsolvable but too large to prove so took whole slices while the full task needed a few
  // hundred expansions. probe_nodes = 0 is the paper's Flax (`flax plan --probe-nodes 0`).
  int64_t probe_nodes = kDefaultProbeNodes;
  double probe_share = 0.04;
  int probe_max_objects = 300;
  // The engine of the relax step's cut rounds (its rough plan on a task too big to ground whole;
  // GroundingPolicy::cut_engine), whatever `engine` is; empty: `engine`. Issue 19: on the relaxed
  // tasks of seven 50x50 mazes (6,000-11,000 operators in the first round) lama-first found the
  // rough plan in 79-439 expansions and 0.01-0.06 s of CPU, bfws in 4,475-149,293 expansions and
  // 1-9 s (one maze needed round 4), which is what made the relax step time out there. A task
  // grounded whole (every 10x10-15x15 task) is searched with `engine` as before.
  std::string rough_plan_cut_engine = "lama-first";
  // The memory bound of the last steps' cut rounds' searches (complement, enhanced, fallback;
  // GroundingPolicy::cut_search_memory_mb, unless the policy sets its own), in MiB of the
  // process's resident memory; 0: none. Issue 19: at 50x50 the runs above 1 GB were those
  // searches (BFWS, 5-14M expansions). 600, not 1,000: on maze 38 a bound of 800 still peaked
  // at 1,118 MB (the search's tables grow past the bound before the next check, and the second
  // engine starts on what the first left).
  int64_t last_step_search_memory_mb = 600;
  // The share of the time left that each cut round of the last steps gets before the next,
  // bigger round (GroundingPolicy::round_share for those steps; docs/grounding.md).
  double last_step_round_share = kDefaultLastStepRoundShare;
};

// One planning attempt (one solve()), in the order they ran. AddedObject and StepKind are the
// record's (flax/run_record.hpp); to_record() gives the entry of the stats file.
struct StepReport {
  StepKind step = StepKind::kFull;
  int objects = 0;            // objects of the task searched
  std::optional<double> threshold;  // ploi attempts
  double started_at = 0.0;    // seconds since the start of the call
  double seconds = 0.0;       // wall time of the attempt: restrict, ground, search, validate
  double ground_seconds = 0.0;
  SearchStatus status = SearchStatus::kTimeLimit;
  bool plan_valid_on_full = false;  // solved attempts: did the plan hold on the full task
  std::vector<AddedObject> added;   // objects new in this attempt's set, with why
  std::string detail;               // e.g. the goal atom grounding found unreachable
  bool decided_by_check = false;    // the exhaustive check proved it unsolvable or solved it
  bool derived_grounding = false;   // grounded from the full task's exploration
  GroundingStats grounding;
  SearchStats search;
};

StepRecord to_record(const StepReport& step);

struct MethodResult {
  SearchStatus status = SearchStatus::kTimeLimit;
  std::optional<Plan> plan;   // on the full task, validated there once (by solve()): trust it
  int64_t plan_cost = 0;      // the validator's cost of `plan`
  double seconds = 0.0;
  int objects_total = 0;
  std::vector<StepReport> steps;
  // The object sets behind the final attempt, for drawing (ids of the full task).
  std::vector<ObjectId> final_objects;
};

MethodResult run_method(const LiftedTask& task, const MethodOptions& options);

// Where Flax's shipped data lives, first match wins (docs/install.md): $FLAX_DATA_DIR; the source
// tree's data/ for programs running from the build tree; <program>/../share/flax/data; the
// install prefix's share/flax/data (compiled in). Returns the full path of `relative` if found.
std::optional<std::string> find_data_file(const std::string& relative);

// ---- Defaults per domain (src/methods/domain_defaults.cpp) ------------------------------------
//
// The one place that knows which model, rules and method a domain gets when the caller names
// none: `flax plan`, the Python module and the scene planner all resolve their inputs through
// resolve_method_inputs(). Domains are recognised by their PDDL name, case-insensitively.

// The shipped data of a domain Flax knows, as paths relative to the data roots.
struct DomainDefaults {
  std::string domain;               // PDDL name, lower case: "mazenamo"
  std::string display_name;         // "MazeNamo", for messages
  std::string relaxation_rules;     // "rules/mazenamo_relaxation_rules_1.json"
  std::string complementary_rules;  // "rules/mazenamo_complementary_rules.json"
  // Method options of the domain that differ from MethodOptions' defaults, for flax when the
  // caller does not set them (docs/adding-a-domain.md, "Defaults"): the full task alongside the
  // last pruned step (MethodOptions::full_task_alongside), and from step 1 on
  // (MethodOptions::full_task_from_step1).
  bool full_task_alongside = false;
  bool full_task_from_step1 = false;
  double full_task_weight = 1.0;  // MethodOptions::full_task_weight
  double full_task_weight_step1 = 1.0;
  int64_t full_task_alongside_above = 0;  // MethodOptions::full_task_alongside_above
  int64_t full_task_alongside_up_to = 0;  // and full_task_alongside_up_to
  // MethodOptions::alongside_turns is kWork (else kExpansions).
  bool turns_in_work = false;
};

// MazeNamo, SokomindPlus and DifficultLogistics (whose relaxation rules are Flax's corrected
// file, docs/rules.md). Models follow default_model_name() for every domain.
const std::vector<DomainDefaults>& shipped_domains();
// The entry of a known domain; for any other, the naming convention docs/adding-a-domain.md
// describes (rules/NAME_relaxation_rules_1.json, rules/NAME_complementary_rules.json), so a
// domain added under $FLAX_DATA_DIR gets its defaults without a rebuild.
DomainDefaults domain_defaults(const std::string& domain_name);

// The shipped importance model of a domain trained with `seed` (the paper's seeds are training
// seeds): models/DOMAIN.json for seed 0, the default; models/DOMAIN_seedS.json for the others.
std::optional<std::string> default_model_path(const std::string& domain_name, int seed = 0);
std::string default_model_name(const std::string& domain_name, int seed);
std::optional<std::string> default_relaxation_rules_path(const std::string& domain_name);
std::optional<std::string> default_complementary_rules_path(const std::string& domain_name);

// What a caller asked for; empty strings mean "the domain's default".
struct MethodRequest {
  std::string method;  // empty: flax where the domain ships a model and both rule files, else pure
  std::string model, relax_rules, comp_rules;
  int seed = 0;        // selects the shipped model trained with this seed
};

// How the caller names itself and its options in error messages ("flax plan" and "--model";
// "flax.plan" and "model="). An empty option means the caller has none to offer (scenes): a
// missing default is then bad input (the install is incomplete) rather than a usage error.
struct MethodCaller {
  std::string name = "flax plan";
  std::string model_option = "--model";
  std::string relax_option = "--relax-rules";
  std::string comp_option = "--comp-rules";
};

// Everything a method needs besides the task, loaded and checked.
struct MethodInputs {
  Method method = Method::kPure;
  std::optional<ImportanceModel> model;
  std::string model_path;
  std::string relax_path, comp_path;  // the rule files loaded, "" when none
  std::string defaulted_to_pure;      // why no method asked for became pure rather than flax
  // The domain's own method defaults (DomainDefaults), for flax only; the callers apply them
  // unless their user set the option.
  bool full_task_alongside = false;
  bool full_task_from_step1 = false;
  int64_t full_task_alongside_above = 0;
  int64_t full_task_alongside_up_to = 0;
  double full_task_weight = 1.0;
  double full_task_weight_step1 = 1.0;
  bool turns_in_work = false;  // DomainDefaults::turns_in_work
  std::optional<RelaxationRules> relaxation;
  std::optional<ComplementaryRules> complementary;
};

// Explicit files first, else the domain's shipped defaults; loads the model (checked against
// the domain's name) and the rule files (checked against the domain). Throws FlaxError: kUsage
// for an unknown method, a seed without a model, or a method whose input is missing; kBadInput
// for a file that does not load (the reader's message: file, rule, predicate).
// = locate_method_inputs() then load_method_inputs().
MethodInputs resolve_method_inputs(const MethodRequest& request, const Domain& domain,
                                   const MethodCaller& caller = {});

// The first half: the method and the paths of the files it needs (model_path, relax_path,
// comp_path: "" for what the method does not use), nothing read. Throws the kUsage errors above
// and kBadInput for a shipped file that is missing.
MethodInputs locate_method_inputs(const MethodRequest& request, const Domain& domain,
                                  const MethodCaller& caller = {});

// The second half: reads the files `inputs` names (the model, checked against the domain's
// name; the rule files, checked against the domain) into its optionals. kBadInput for a file
// that does not load. Lets a portfolio load a model on the thread of the member that needs it,
// so that a member that needs nothing (pure) starts at once.
void load_method_inputs(MethodInputs& inputs, const Domain& domain);

// Where the full task runs beside the method's pruned steps, into `options`: the user's choice
// `full_task` ("after", "alongside", "throughout"; any other value is the caller's to refuse) or,
// when it is "", the domain's defaults in `inputs` (full_task_alongside, full_task_from_step1 and
// MazeNamo's size rule, full_task_alongside_above/_up_to, which an explicit choice replaces); and
// the domain's turn weights (full_task_weight, full_task_weight_step1), which a caller may then
// override. `flax plan` and `flax.plan` both go through it.
void apply_full_task_choice(MethodOptions& options, const MethodInputs& inputs,
                            const std::string& full_task);

}  // namespace flax
