"""Robot scenes: from a metric floor plan to skills (docs/scene.md).

    from flax import scene
    result = scene.plan("data/examples/scene_stacked.json", time_limit=20)
    for skill in result.skills:
        print(skill["skill"], skill["targets"])

A scene is a path to a scene file, its JSON text, or the same document as a dict. abstract() turns
it into a MazeNamo problem (positions from obstacles, seeded stepping stones, directional
adjacency) with the mapping that traces every symbol back to metres and scene ids; plan() runs the
default method (flax with the shipped MazeNamo model) on it, re-packing with new seeds at most
``max_packings`` times, and returns the skills of a plan validated on the abstracted task. The
same scene and seed give the same positions, plan and skills on every run.
"""

from __future__ import annotations

import dataclasses
import json
import os
from typing import Mapping, Optional, Tuple, Union

from . import _flax
from . import Status, _seconds, _shown, _usage
from . import mazenamo as _mazenamo

_sc = _flax.scene

SceneSource = Union[str, "os.PathLike[str]", Mapping]

_STATUS_OF_EXIT = {0: Status.SOLVED, 11: Status.UNSOLVABLE, 12: Status.EXHAUSTED,
                   22: Status.MEMORY_LIMIT, 23: Status.TIME_LIMIT}


def _source(scene: SceneSource) -> str:
    if isinstance(scene, Mapping):
        return json.dumps(scene)
    if isinstance(scene, os.PathLike):
        return os.fspath(scene)
    if isinstance(scene, str):
        return scene
    raise _usage(f"scene {_shown(scene)}: expected a path, JSON text or a dict")


@dataclasses.dataclass(frozen=True)
class Abstraction:
    """One packing of a scene: the MazeNamo problem and what its symbols mean."""

    problem: str           # PDDL problem text for the MazeNamo domain (flax.mazenamo.DOMAIN)
    mapping: dict          # position -> metres, obstacle -> scene id (docs/scene.md)
    positions: int
    stepping_stones: int
    edges: int
    seed: int
    seconds: float

    def task(self):
        """The abstracted task as a flax.Task (the shipped MazeNamo domain and this problem)."""
        from . import parse
        return parse(_mazenamo.DOMAIN, self.problem)


def _abstraction(d: dict) -> Abstraction:
    return Abstraction(problem=d["problem"], mapping=json.loads(d["mapping"]),
                       positions=d["positions"], stepping_stones=d["stepping_stones"],
                       edges=d["edges"], seed=d["seed"], seconds=d["seconds"])


@dataclasses.dataclass(frozen=True)
class SceneResult:
    """What scene.plan() found: the skills, or why every packing failed."""

    status: Status
    exit_code: int         # what `flax scene plan` exits with (docs/exit-codes.md)
    message: str           # why it failed; empty when solved
    method: str
    skills: Tuple[dict, ...]     # the skill file's entries (docs/scene.md)
    skills_json: str             # the skill file itself, as `flax scene plan --out` writes it
    plan: str                    # the symbolic plan (IPC format) behind the skills
    attempts: Tuple[dict, ...]   # one per packing tried: seed, positions, edges, status, ...
    abstraction: Optional[Abstraction]  # the last packing's
    seconds: float

    @property
    def solved(self) -> bool:
        return self.status is Status.SOLVED


def load(scene: SceneSource) -> dict:
    """The scene as a dict, after the checks of the scene reader (BadInputError names the path)."""
    return json.loads(_sc.load(_source(scene)))


def abstract(scene: SceneSource, seed: int = 0) -> Abstraction:
    """Positions, stepping stones (packed with `seed`) and adjacency: as `flax scene abstract`."""
    return _abstraction(_sc.abstract(_source(scene), seed))


def plan(scene: SceneSource, time_limit=None, seed: int = 0, max_packings: int = 3,
         method: Optional[str] = None) -> SceneResult:
    """Abstract, plan, validate and export skills: as `flax scene plan`.

    time_limit covers the whole call (all packings), in seconds or as "30s", "5m"; None: none.
    A scene that cannot be abstracted raises BadInputError; a failure to plan is a result whose
    status and message say why (the last packing's reason).
    """
    seconds = _seconds(time_limit)
    d = _sc.plan(_source(scene), seconds or 0.0, seed, max_packings, method or "")
    skills_json = d["skills"]
    skills = tuple(json.loads(skills_json)["skills"]) if skills_json else ()
    status = _STATUS_OF_EXIT[d["exit_code"]]  # the extension raises for any other code
    return SceneResult(status=status, exit_code=d["exit_code"], message=d["message"],
                       method=d["method"], skills=skills, skills_json=skills_json, plan=d["plan"],
                       attempts=tuple(d["attempts"]),
                       abstraction=_abstraction(d["abstraction"]) if "abstraction" in d else None,
                       seconds=d["seconds"])


def generate(size: int = 10, seed: int = 0, boxes: Optional[int] = None,
             unit: float = 1.0) -> dict:
    """A warehouse-like scene of size x size units (10 .. 30): as `flax scene generate`."""
    return json.loads(_sc.generate(size, seed, -1 if boxes is None else boxes, unit))


def render(scene: SceneSource, skills: Union[None, str, "os.PathLike[str]", SceneResult] = None,
           out: Union[str, "os.PathLike[str]"] = "scene.png", pixels_per_unit: float = 48,
           graph: bool = True) -> str:
    """Draw the scene to `out` (.png, .svg, or .html for the skill player); returns `out`.

    skills: a skill file's path, or a SceneResult (its skill file is written beside `out`).
    """
    out = os.fspath(out)
    skills_path = ""
    if isinstance(skills, SceneResult):
        if not skills.skills_json:
            raise _usage("render: the SceneResult has no skills (its plan failed)")
        skills_path = os.path.splitext(out)[0] + ".skills.json"
        with open(skills_path, "w", encoding="utf-8") as file:
            file.write(skills.skills_json)
    elif skills is not None:
        skills_path = os.fspath(skills)
    _sc.render(_source(scene), skills_path, out, pixels_per_unit, graph)
    return out
