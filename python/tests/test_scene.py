"""flax.scene: the scene path from Python, checked against the `flax scene` command."""

import json
import os
import subprocess
import tempfile
import unittest

import flax
from flax import scene

from common import DATA, flax_binary

AISLE = DATA / "examples" / "scene_aisle.json"
STACKED = DATA / "examples" / "scene_stacked.json"

# The goal inside a closed vault of walls: no packing can reach it.
VAULT = {
    "format": "flax-scene", "version": 1, "name": "vault", "unit": 1.0,
    "bounds": {"min": [0, 0], "max": [8, 5]},
    "fixed": [
        {"id": "vault_w", "kind": "wall", "center": [4.5, 2.5], "size": [0.2, 3.2]},
        {"id": "vault_e", "kind": "wall", "center": [7.5, 2.5], "size": [0.2, 3.2]},
        {"id": "vault_s", "kind": "wall", "center": [6, 1], "size": [3.2, 0.2]},
        {"id": "vault_n", "kind": "wall", "center": [6, 4], "size": [3.2, 0.2]}],
    "movable": [],
    "robot": {"pose": [1, 1, 0], "footprint": [0.6, 0.6]},
    "goal": {"point": [6, 2.5]},
}


class SceneTest(unittest.TestCase):
    def test_abstract_matches_the_command_and_is_deterministic(self):
        a = scene.abstract(AISLE, seed=4)
        again = scene.abstract(str(AISLE), seed=4)
        self.assertEqual((a.problem, a.mapping, a.positions, a.edges),
                         (again.problem, again.mapping, again.positions, again.edges))
        self.assertEqual(a.problem, scene.abstract(AISLE.read_text(), seed=4).problem)
        self.assertGreater(a.stepping_stones, 0)
        self.assertLessEqual(a.stepping_stones, a.positions)
        task = a.task()
        self.assertEqual(len(task.objects), len(set(task.objects)))
        binary = flax_binary()
        if binary is None:
            self.skipTest("no flax binary (FLAX_BINARY unset and flax not on PATH)")
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.pddl")
            subprocess.run([binary, "scene", "abstract", str(AISLE), "--out", out, "--seed", "4"],
                           check=True, capture_output=True)
            with open(out, encoding="utf-8") as file:
                self.assertEqual(file.read(), a.problem)

    def test_plan_gives_skills_whose_targets_are_mapping_coordinates(self):
        result = scene.plan(STACKED, time_limit="20s")
        self.assertTrue(result.solved, result.message)
        self.assertEqual(result.exit_code, 0)
        self.assertTrue(result.skills)
        kinds = {skill["skill"] for skill in result.skills}
        self.assertIn("pick_up", kinds)
        positions = result.abstraction.mapping["positions"]
        targets = 0
        for skill in result.skills:
            for target in skill.get("targets", {}).values():
                self.assertEqual(target["at"], positions[target["position"]]["at"])
                targets += 1
        self.assertGreater(targets, 0)
        # The symbolic plan behind the skills holds on the abstracted task.
        check = flax.validate(result.abstraction.task(), result.plan)
        self.assertTrue(check.valid, check.message)
        self.assertEqual(json.loads(result.skills_json)["skills"], list(result.skills))

    def test_a_closed_vault_is_proven_unsolvable_on_every_packing(self):
        result = scene.plan(VAULT, max_packings=2)
        self.assertEqual(result.status, flax.Status.UNSOLVABLE)
        self.assertEqual(result.exit_code, 11)
        self.assertEqual([a["seed"] for a in result.attempts], [0, 1])
        self.assertIn("every packing tried", result.message)
        self.assertEqual(result.skills, ())

    def test_bad_scenes_raise_with_the_json_path(self):
        broken = dict(VAULT, movable=[{"id": "b", "class": "feather", "center": [2, 2],
                                       "size": [0.5, 0.5]}])
        with self.assertRaises(flax.BadInputError) as caught:
            scene.abstract(broken)
        self.assertEqual(caught.exception.exit_code, 33)
        self.assertIn("movable[0].class", str(caught.exception))
        with self.assertRaises(flax.UsageError):
            scene.plan(VAULT, max_packings=0)

    def test_generate_is_deterministic_and_renders(self):
        first = scene.generate(12, seed=5)
        self.assertEqual(first, scene.generate(12, seed=5))
        self.assertNotEqual(first, scene.generate(12, seed=6))
        self.assertEqual(scene.load(first), first)
        with tempfile.TemporaryDirectory() as tmp:
            result = scene.plan(AISLE, time_limit=20)
            self.assertTrue(result.solved, result.message)
            png = scene.render(AISLE, result, out=os.path.join(tmp, "aisle.png"))
            with open(png, "rb") as file:
                self.assertEqual(file.read(8), b"\x89PNG\r\n\x1a\n")
            html = scene.render(AISLE, result, out=os.path.join(tmp, "aisle.html"))
            self.assertGreater(os.path.getsize(html), 1000)


if __name__ == "__main__":
    unittest.main()
