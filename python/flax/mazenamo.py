"""MazeNamo: maze navigation among movable obstacles, Flax's benchmark domain (docs/mazenamo.md).

    from flax import mazenamo
    maze = mazenamo.generate(10, seed=3)
    result = flax.plan(mazenamo.DOMAIN, maze.pddl())
    mazenamo.render(maze, result, out="maze.png")

generate() is the paper's generator (border walls; each interior cell a wall, heavy box, light box
or floor with probabilities 0.2 / 0.1 / 0.15 / 0.55; robot and goal on distinct floor cells) and
depends only on its arguments: the same seed gives the same maze on every platform.
"""

from __future__ import annotations

import os
from typing import Mapping, Optional, Union

from . import _flax
from . import (Action, Plan, PlanResult, Task, _plan_source, _source, _usage)  # noqa: F401

_mz = _flax.mazenamo

#: The MazeNamo domain as PDDL text (identical to data/domains/mazenamo.pddl).
DOMAIN: str = _mz.domain_pddl()

#: A MazeNamo map (flax._flax.mazenamo.Maze): .size, .robot and .goal as (row, col), .heading,
#: .holding_light, .text and .json (the map formats), .pddl(name) (a problem for DOMAIN) and
#: .task(name) (a flax.Task). Equal mazes compare equal; mazes pickle.
Maze = _mz.Maze

# Object sets of a method's run, as drawn by render(sets=...): the values of ObjectSet in
# include/flax/mazenamo.hpp.
_SET_CODES = {"pruned": 0, "kept": 1, "rough plan": 2, "rule": 3}


def _ppm(probability: float, what: str) -> int:
    if isinstance(probability, bool) or not isinstance(probability, (int, float)) \
            or not 0 <= probability <= 1:
        raise _usage(f"{what} {probability!r}: expected a probability in [0, 1]")
    return round(probability * 1_000_000)


def generate(size: int = 10, seed: int = 0, *, wall: float = 0.2, heavy: float = 0.1,
             light: float = 0.15) -> Maze:
    """A random size x size maze (border included) drawn from ``seed``.

    wall, heavy and light are the probabilities of an interior cell (the rest is floor). Raises
    UsageError for size < 3 or > 1000 or probabilities outside [0, 1] or summing above 1.
    Not every maze is solvable; flax.plan() tells.
    """
    if isinstance(size, bool) or not isinstance(size, int):
        raise _usage(f"size {size!r}: expected an integer between 3 and 1000")
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2 ** 64:
        raise _usage(f"seed {seed!r}: expected an integer in [0, 2**64)")
    return _mz.generate(size, seed, _ppm(wall, "wall"), _ppm(heavy, "heavy"),
                        _ppm(light, "light"))


def maze_seed(dataset_seed: int, index: int) -> int:
    """The seed of the index-th maze of a data set seeded with dataset_seed, as
    `flax mazenamo generate --seed` uses: generate(size, maze_seed(s, i)) is maze i."""
    return _mz.maze_seed(dataset_seed, index)


def _domain_source(domain):
    if domain is None:
        return None, ""
    return _source(domain, "<domain>", "domain")


def task(source, domain=None) -> Task:
    """A flax.Task from a Maze, a PDDL problem or a map: a file path or text (PDDL when it starts
    with '(', a JSON map with '{', a text map otherwise). A problem is read against ``domain``
    (path or text), by default the built-in MazeNamo domain."""
    if isinstance(source, Task):
        return source
    if isinstance(source, Maze):
        return source.task()
    if isinstance(source, os.PathLike):
        text, label = None, os.fspath(source)
    elif isinstance(source, str):
        # A map has several lines, a path none; PDDL text may be a single line.
        stripped = source.lstrip()
        is_text = "\n" in source or stripped.startswith("(") or stripped.startswith("{")
        text, label = (source, "<task>") if is_text else (None, source)
    else:
        raise TypeError(f"task: expected a Maze, Task, path or text, got {type(source).__name__}")
    domain_text, domain_label = _domain_source(domain)
    return _mz.load_task(text, label, domain_text, domain_label)


def load(source, domain=None) -> Maze:
    """The map of a task's initial state (a Maze, Task, path or text as task() takes). Raises
    BadInputError when the task is not a MazeNamo grid task."""
    if isinstance(source, Maze):
        return source
    return _mz.map_from_task(task(source, domain))


def parse_map(text: str) -> Maze:
    """A Maze from the text or JSON map format (docs/mazenamo.md)."""
    return _mz.parse_map(text, "<map>")


def _sets_of(sets, step: Optional[int]):
    """(object name, set code) pairs: from a PlanResult's steps as `flax render --sets` reads a
    stats file, or from a mapping name -> "kept" / "rough plan" / "rule" / "pruned"."""
    if isinstance(sets, PlanResult):
        steps = sets.steps
        if not steps:
            raise _usage("sets: the plan result has no steps")
        last = len(steps)
        if step is not None:
            if not 1 <= step <= len(steps):
                raise _usage(f"step {step}: the run has {len(steps)} steps")
            last = step
        else:
            # The fallback to the full task keeps everything: show the sets the method built.
            for i, s in enumerate(steps):
                if s.step in ("full", "fallback") and i > 0:
                    last = i
                    break
        pairs = []
        for s in steps[:last]:
            for added in s.added:
                if added.reason.startswith("rough plan"):
                    code = 2
                elif added.reason.startswith("rule"):
                    code = 3
                else:
                    code = 1
                pairs.append((added.name, code))
        return pairs
    if isinstance(sets, Mapping):
        pairs = []
        for name, set_name in sets.items():
            if set_name not in _SET_CODES:
                raise _usage(f"sets: '{set_name}' for {name}: expected one of "
                             f"{', '.join(_SET_CODES)}")
            pairs.append((name, _SET_CODES[set_name]))
        return pairs
    raise TypeError(f"sets: expected a PlanResult or a mapping, got {type(sets).__name__}")


def render(source, plan=None, out: Optional[Union[str, "os.PathLike[str]"]] = None, *,
           domain=None, sets=None, step: Optional[int] = None, cell: int = 32,
           frames: Optional[Union[str, "os.PathLike[str]"]] = None, frame_format: str = "png",
           title: Optional[str] = None):
    """Draws a MazeNamo task, as `flax render` does.

    source  a Maze, Task, path or text (see task())
    plan    None (the initial state), or a plan (PlanResult, Plan, list of actions, IPC path or
            text): images show the final state, the HTML player every step. A step that does
            not apply raises InvalidPlanError (exit code 1).
    out     .png, .svg or .html (the plan player); None: return the PNG as bytes
    sets    a PlanResult (its object sets, as `flax render --sets` draws a stats file; ``step``
            picks the sets as of that 1-based step) or a mapping name -> "kept" / "rough plan" /
            "rule" / "pruned"; unnamed objects are drawn as pruned
    frames  a directory: one image per state, DIR/frame_0000.png, ...
    Returns the PNG bytes when out is None, else out.
    """
    the_task = task(source, domain)
    plan_text, plan_label = (None, None) if plan is None else _plan_source(plan)
    marks = None if sets is None else _sets_of(sets, step)
    if out is None and frames is None:
        return _mz.render_png(the_task, plan_text, plan_label, cell, marks)
    out_path = "" if out is None else os.fspath(out)
    if title is None:
        label = the_task.problem_file
        title = os.path.basename(label) if not label.startswith("<") else the_task.name
    _mz.render(the_task, plan_text, plan_label, out_path,
               "" if frames is None else os.fspath(frames), frame_format, cell, marks, title)
    return out if out is not None else None
