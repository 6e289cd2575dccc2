"""Flax, the fast task planner, from Python.

    import flax
    result = flax.plan("domain.pddl", "problem.pddl", time_limit=5)
    if result.solved:
        print(result.cost, [str(a) for a in result.plan])

Every function takes the domain and the problem either as file paths (str or os.PathLike) or as
PDDL text: a str whose first character, after blanks and ';' comments, is '(' is text, any other
str is a path. Where a parsed Task is at hand, pass it instead of the pair.

The planner is the C++ library of the `flax` command (include/flax/); these functions call it as
`flax plan`, `flax validate` and `flax score` do, with the same defaults: the shipped model and
rules of the task's domain (data/models/DOMAIN.json, data/rules/...), looked up in
$FLAX_DATA_DIR, then the source tree's data/. Long calls release the GIL, so other threads run
while one plans. Failures raise FlaxError (or a subclass) carrying the command's exit code;
outcomes of planning (unsolvable, time limit, ...) are not failures: they are the result's status.
docs/python.md is the reference.
"""

from __future__ import annotations

import dataclasses
import enum
import math
import os
import re
import time
from typing import Iterator, Mapping, Optional, Sequence, Tuple, Union

from . import _flax
from ._flax import (BadInputError, FlaxError, InternalError, InvalidPlanError, ParseError, Task,
                    UnsupportedError, UsageError)

__version__ = _flax.__version__

__all__ = [
    "Action", "AddedObject", "BadInputError", "FlaxError", "InternalError", "InvalidPlanError",
    "ParseError", "Plan", "PlanResult", "Status", "Step", "Task", "UnsupportedError",
    "UsageError", "Validation", "engines", "mazenamo", "methods", "parse", "plan", "scene",
    "score", "validate",
]

Source = Union[str, "os.PathLike[str]"]


class Status(str, enum.Enum):
    """How a planning call or one of its steps ended (the vocabulary of docs/stats-json.md).

    A str subclass: ``result.status == "solved"`` holds as well as ``is Status.SOLVED``.
    """

    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"        # proven: no plan exists
    TIME_LIMIT = "time-limit"
    MEMORY_LIMIT = "memory-limit"
    NODE_LIMIT = "node-limit"
    EXHAUSTED = "exhausted"          # the search gave up without a proof of unsolvability

    def __str__(self) -> str:
        return self.value

    @property
    def exit_code(self) -> int:
        """The code `flax plan` exits with for this status (docs/exit-codes.md)."""
        return _EXIT_CODES[self]


_EXIT_CODES = {Status.SOLVED: 0, Status.UNSOLVABLE: 11, Status.EXHAUSTED: 12,
               Status.NODE_LIMIT: 12, Status.MEMORY_LIMIT: 22, Status.TIME_LIMIT: 23}


@dataclasses.dataclass(frozen=True)
class Action:
    """One plan step: an action schema's name and its arguments (object names)."""

    name: str
    args: Tuple[str, ...]

    def __str__(self) -> str:
        return "(" + " ".join((self.name,) + self.args) + ")"


@dataclasses.dataclass(frozen=True)
class Plan:
    """A plan validated on the full task. ``text`` is the IPC format `flax plan` prints."""

    actions: Tuple[Action, ...]
    cost: int
    text: str

    def __len__(self) -> int:
        return len(self.actions)

    def __iter__(self) -> Iterator[Action]:
        return iter(self.actions)

    def __getitem__(self, index):
        return self.actions[index]


@dataclasses.dataclass(frozen=True)
class AddedObject:
    """An object new in a step's object set, and why: "goal", "score 0.93", "rough plan",
    "rule oat"."""

    name: str
    reason: str


@dataclasses.dataclass(frozen=True)
class Step:
    """One planning attempt of a method (include/flax/methods.hpp, StepReport).

    ``step`` is "ploi", "relax", "complement", "full" or "fallback"; ``objects`` the number of
    objects of the task searched; ``threshold`` the score threshold of a ploi attempt (else None);
    ``started_at`` and ``seconds`` are seconds since the method started and of the attempt
    (restrict, ground, search, validate). ``grounding`` holds atoms, static_atoms, operators,
    variables, mutex_groups, state_bytes and seconds; ``search`` holds expansions, evaluations,
    generated, registered_states, work (search work units, docs/stats-json.md), seconds,
    peak_memory_kb and state_bytes.
    """

    step: str
    objects: int
    threshold: Optional[float]
    started_at: float
    seconds: float
    ground_seconds: float
    status: Status
    plan_valid_on_full: bool
    added: Tuple[AddedObject, ...]
    detail: str
    grounding: Mapping[str, float]
    search: Mapping[str, float]


@dataclasses.dataclass(frozen=True)
class PlanResult:
    """What flax.plan() found.

    ``plan`` is set exactly when ``status`` is SOLVED, and that plan has been validated against
    the full task. ``exit_code`` is the code `flax plan` would exit with. ``seconds`` covers the
    whole call (parsing included when paths or text were given); ``steps`` lists the method's
    attempts in order. ``final_objects`` names the objects of the last attempt's task.
    """

    status: Status
    exit_code: int
    plan: Optional[Plan]
    method: str
    model: Optional[str]
    relax_rules: Optional[str]
    comp_rules: Optional[str]
    engine: str
    time_limit: Optional[float]
    seconds: float
    objects_total: int
    steps: Tuple[Step, ...]
    final_objects: Tuple[str, ...]
    peak_memory_kb: int
    detail: str

    @property
    def solved(self) -> bool:
        return self.status is Status.SOLVED

    @property
    def cost(self) -> Optional[int]:
        """The plan's cost (action costs where the task minimises total-cost, else its length),
        or None without a plan."""
        return self.plan.cost if self.plan is not None else None

    @property
    def expansions(self) -> int:
        """States expanded over all steps."""
        return sum(int(s.search["expansions"]) for s in self.steps)


@dataclasses.dataclass(frozen=True)
class Validation:
    """What flax.validate() found. True in a boolean context exactly when the plan is valid.

    ``failed_step`` is the 0-based index of the first step that does not apply (None when every
    step applies), ``failed_action`` its text, ``unsatisfied`` its unmet preconditions
    ("(not ...)" for a negative one, "(= a b)" for equality), ``step_problem`` why it is malformed
    when no literal is to blame. ``unmet_goals`` lists the goal literals that do not hold when
    every step applied. ``cost`` is the cost of the applied prefix (of the plan when valid).
    """

    valid: bool
    cost: int
    length: int
    message: str
    failed_step: Optional[int]
    failed_action: Optional[str]
    step_problem: str
    unsatisfied: Tuple[str, ...]
    unmet_goals: Tuple[str, ...]

    @property
    def ok(self) -> bool:
        return self.valid

    def __bool__(self) -> bool:
        return self.valid


# ---- arguments -------------------------------------------------------------------------------

def _usage(message: str) -> UsageError:
    error = UsageError(message)
    error.exit_code = 2
    error.message = message
    return error


_COMMENT_OR_BLANK = re.compile(r"(?:\s+|;[^\n]*(?:\n|$))*")


def _is_text(value: str) -> bool:
    """PDDL or plan text: the first meaningful character is '(' (or there is none)."""
    rest = value[_COMMENT_OR_BLANK.match(value).end():]
    return rest == "" or rest.startswith("(")


def _source(value, label: str, what: str) -> Tuple[Optional[str], str]:
    """(text, label) for text, (None, path) for a file."""
    if isinstance(value, os.PathLike):
        return None, os.fspath(value)
    if isinstance(value, str):
        return (value, label) if _is_text(value) else (None, value)
    raise TypeError(f"{what}: expected a path or PDDL text, got {type(value).__name__}")


def _task(domain, problem, caller: str) -> Task:
    if isinstance(domain, Task):
        if problem is not None:
            raise _usage(f"flax.{caller}: give a Task or a domain and a problem, not both")
        return domain
    if problem is None:
        raise _usage(f"flax.{caller}: the problem is missing (give a domain and a problem, "
                     f"or a Task)")
    return parse(domain, problem)


_DURATION = re.compile(r"^\s*(\d+(?:\.\d*)?|\.\d+)\s*([smh]?)\s*$")
_MEMORY = re.compile(r"^\s*(\d+(?:\.\d*)?|\.\d+)\s*([KMGT]?)B?\s*$", re.IGNORECASE)


def _shown(value) -> str:
    """A value quoted in a one-line message, cut short when long."""
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _seconds(value) -> Optional[float]:
    """A time limit: seconds as a number, or "30", "30s", "5m", "1h"; None: no limit."""
    if value is None:
        return None
    if isinstance(value, str):
        match = _DURATION.match(value)
        if not match:
            raise _usage(f"time_limit {_shown(value)}: expected seconds, e.g. 30, 30s, 5m or 1h")
        seconds = float(match.group(1)) * {"": 1, "s": 1, "m": 60, "h": 3600}[match.group(2)]
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        seconds = float(value)
    else:
        raise _usage(f"time_limit: expected seconds (a number or e.g. '5m'), "
                     f"got {type(value).__name__}")
    if math.isinf(seconds) and seconds > 0:
        return None
    if not seconds > 0 or seconds > 1e9:
        raise _usage(f"time_limit {_shown(value)}: expected a positive number of seconds up to 1e9 "
                     f"(None: no limit)")
    return seconds


def _megabytes(value) -> int:
    """A memory limit in MB: a number of MB, or "512M", "4G", "2048" (MB); None: no limit."""
    if value is None:
        return 0
    if isinstance(value, str):
        match = _MEMORY.match(value)
        if not match:
            raise _usage(f"memory_limit {_shown(value)}: expected megabytes, e.g. 512, 512M or 4G")
        scale = {"": 1, "K": 1 / 1024, "M": 1, "G": 1024, "T": 1024 * 1024}
        megabytes = float(match.group(1)) * scale[match.group(2).upper()]
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        megabytes = float(value)
    else:
        raise _usage(f"memory_limit: expected megabytes (a number or e.g. '4G'), "
                     f"got {type(value).__name__}")
    if not 0 < megabytes <= 2 ** 40 or math.isnan(megabytes):
        raise _usage(f"memory_limit {_shown(value)}: expected between 1 MB and 1 EB (None: no "
                     f"limit)")
    return max(1, math.ceil(megabytes))


def _path_or_empty(value, what: str) -> str:
    if value is None:
        return ""
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    raise TypeError(f"{what}: expected a file path, got {type(value).__name__}")


# ---- the API ---------------------------------------------------------------------------------

def parse(domain: Source, problem: Source) -> Task:
    """Parses a domain and a problem (paths or PDDL text) into a Task.

    Raises ParseError (exit code 33; .file, .line, .column; the message starts with
    file:line:column, "<domain>" or "<problem>" for text), UnsupportedError (34) for PDDL
    features Flax refuses, BadInputError (33) for a file that cannot be read.
    """
    domain_text, domain_label = _source(domain, "<domain>", "domain")
    problem_text, problem_label = _source(problem, "<problem>", "problem")
    return _flax.parse(domain_text, domain_label, problem_text, problem_label)


def plan(domain: Union[Source, Task], problem: Optional[Source] = None,
         method: Optional[str] = None, time_limit=5, seed: int = 0,
         engine: Optional[str] = None, memory_limit=None, model: Optional[Source] = None, *,
         node_limit: Optional[int] = None, relax_rules: Optional[Source] = None,
         comp_rules: Optional[Source] = None, fallback: bool = True,
         probe_nodes: Optional[int] = None, full_task: Optional[str] = None) -> PlanResult:
    """Plans on a task, as `flax plan DOMAIN PROBLEM` does, and returns a PlanResult.

    method       "flax", "ploi", "ploi+comp", "ploi+relax" or "pure" (docs/methods.md); None:
                 flax where the domain ships a model and rules, else pure (result.method says
                 which ran)
    time_limit   seconds for the whole call (a number or "30s", "5m", "1h"); None: no limit
    seed         which shipped model: 0 is data/models/DOMAIN.json, S > 0 DOMAIN_seedS.json
                 (the search itself is deterministic)
    engine       "bfws" (default), "lama-first", "gbfs-ff", "astar-lmcut", "astar-lmcut-pdb",
                 "astar-cegar-pdb", "astar-auto", "astar-blind", "astar-hmax" (engines() lists them)
    memory_limit resident memory of this process in MB (a number or "512M", "4G"); the search
                 stops with status MEMORY_LIMIT beyond it. None: no limit
    model        an importance model file (default: the shipped one, see seed)
    node_limit   expansions per attempt (status NODE_LIMIT when reached)
    relax_rules, comp_rules  rule files (default: data/rules/DOMAIN_*.json)
    fallback     False: paper-faithful, never fall back to the full task
    probe_nodes  flax: first try the full task for at most this many expansions on tasks of at
                 most 300 objects (None: the default, 3000; 0: no probe, the paper's Flax)

    full_task    with fallback, when the full task runs (`flax plan --full-task`): "after" the
                 last pruned step, "alongside" it, or "throughout" the pipeline from step 1,
                 taking turns on one core (docs/methods.md, "The full task alongside"); None:
                 the domain's default (SokomindPlus: "throughout" for flax; elsewhere "after")

    The GIL is released while planning. Raises UsageError for a bad argument or a method whose
    model or rules the domain does not ship, ParseError/UnsupportedError/BadInputError for bad
    input; an unsolvable task or a spent budget is a status, not an exception.
    """
    start = time.monotonic()
    budget = _seconds(time_limit)
    megabytes = _megabytes(memory_limit)
    if node_limit is not None and (isinstance(node_limit, bool) or not isinstance(node_limit, int)
                                   or node_limit < 0):
        raise _usage(f"node_limit {_shown(node_limit)}: expected a non-negative integer")
    if probe_nodes is not None and (isinstance(probe_nodes, bool)
                                    or not isinstance(probe_nodes, int) or probe_nodes < 0):
        raise _usage(f"probe_nodes {_shown(probe_nodes)}: expected a non-negative integer")
    if full_task is not None and full_task not in ("after", "alongside", "throughout"):
        raise _usage(f"full_task {_shown(full_task)}: expected 'after', 'alongside' or 'throughout'")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise _usage(f"seed {_shown(seed)}: expected a non-negative integer")
    if method is not None and method not in _flax.methods():
        raise _usage(f"unknown method '{method}', expected one of: {', '.join(_flax.methods())}")
    task = _task(domain, problem, "plan")
    remaining = None if budget is None else max(budget - (time.monotonic() - start), 1e-6)
    raw = _flax.plan(task, method or "", engine or _flax.default_engine(), remaining, megabytes,
                     node_limit or 0, seed, _path_or_empty(model, "model"),
                     _path_or_empty(relax_rules, "relax_rules"),
                     _path_or_empty(comp_rules, "comp_rules"), bool(fallback),
                     _flax.default_probe_nodes() if probe_nodes is None else probe_nodes,
                     full_task or "")
    raw_plan = raw["plan"]
    result_plan = None
    if raw_plan is not None:
        result_plan = Plan(actions=tuple(Action(name, tuple(args))
                                         for name, args in raw_plan["actions"]),
                           cost=raw_plan["cost"], text=raw_plan["text"])
    steps = tuple(
        Step(step=s["step"], objects=s["objects"], threshold=s["threshold"],
             started_at=s["started_at"], seconds=s["seconds"], ground_seconds=s["ground_seconds"],
             status=Status(s["status"]), plan_valid_on_full=s["plan_valid_on_full"],
             added=tuple(AddedObject(n, r) for n, r in s["added"]), detail=s["detail"],
             grounding=s["grounding"], search=s["search"])
        for s in raw["steps"])
    return PlanResult(status=Status(raw["status"]), exit_code=raw["exit_code"], plan=result_plan,
                      method=raw["method"], model=raw["model"], relax_rules=raw["relax_rules"],
                      comp_rules=raw["comp_rules"], engine=raw["engine"], time_limit=budget,
                      seconds=time.monotonic() - start, objects_total=raw["objects_total"],
                      steps=steps, final_objects=tuple(raw["final_objects"]),
                      peak_memory_kb=raw["peak_memory_kb"], detail=raw["detail"])


def _plan_source(value) -> Tuple[Optional[str], str]:
    """A plan as (text, label) or (None, path): IPC text or a file, a Plan, a PlanResult, or a
    sequence of Actions or "(action arg ...)" strings."""
    if isinstance(value, PlanResult):
        if value.plan is None:
            raise _usage(f"the plan result holds no plan (status {value.status})")
        value = value.plan
    if isinstance(value, Plan):
        return value.text, "<plan>"
    if isinstance(value, (str, os.PathLike)):
        return _source(value, "<plan>", "plan")
    if isinstance(value, Sequence):
        lines = []
        for step in value:
            if not isinstance(step, (Action, str)):
                raise TypeError(f"plan: expected Actions or '(action arg ...)' strings, got "
                                f"{type(step).__name__}")
            lines.append(str(step))
        return "".join(line + "\n" for line in lines), "<plan>"
    raise TypeError(f"plan: expected a path, IPC text, a Plan or a list of actions, got "
                    f"{type(value).__name__}")


def validate(domain: Union[Source, Task], problem=None, plan=None) -> Validation:
    """Checks a plan against a task, as `flax validate` does: ``validate(domain, problem, plan)``
    or ``validate(task, plan)``.

    The plan is an IPC plan file or text, a Plan, a PlanResult, or a list of Actions or
    "(action arg ...)" strings. A plan naming an unknown action or object, or with a wrong
    number of arguments, raises ParseError (exit code 33); a well-formed plan that does not
    reach the goal is an invalid Validation, not an exception.
    """
    if isinstance(domain, Task) and plan is None:
        task, plan = domain, problem
    else:
        task = _task(domain, problem, "validate")
    if plan is None:
        raise _usage("flax.validate: the plan is missing")
    plan_text, plan_label = _plan_source(plan)
    raw = _flax.validate(task, plan_text, plan_label)
    return Validation(valid=raw["valid"], cost=raw["cost"], length=raw["length"],
                      message=raw["message"], failed_step=raw["failed_step"],
                      failed_action=raw["failed_action"], step_problem=raw["step_problem"],
                      unsatisfied=tuple(raw["unsatisfied"]), unmet_goals=tuple(raw["unmet_goals"]))


def score(domain: Union[Source, Task], problem: Optional[Source] = None,
          model: Optional[Source] = None) -> dict:
    """The GNN importance score in [0, 1] of every object, as `flax score` prints it: a dict
    object name -> score in the task's object order (constants first).

    model defaults to the shipped data/models/DOMAIN.json; a domain without one raises
    BadInputError (exit code 33).
    """
    task = _task(domain, problem, "score")
    _, pairs = _flax.score(task, _path_or_empty(model, "model"))
    return dict(pairs)


def methods() -> list:
    """The method names plan() accepts."""
    return list(_flax.methods())


def engines() -> list:
    """The search engine names plan() accepts."""
    return list(_flax.engines())


from . import mazenamo  # noqa: E402  (needs the names above)
from . import scene  # noqa: E402
