"""flax.mazenamo: the generator, the map formats and the renderer."""

import os
import pickle
import struct
import subprocess
import tempfile
import unittest

import flax
from flax import mazenamo
from common import DOMAIN, MAP_10, PLAN_10, PROBLEM_10, flax_binary

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_size(data):
    """(width, height) from a PNG's IHDR chunk."""
    assert data[:8] == PNG_SIGNATURE
    return struct.unpack(">II", data[16:24])


class Generate(unittest.TestCase):
    def test_deterministic_by_seed(self):
        a = mazenamo.generate(12, seed=5)
        b = mazenamo.generate(12, seed=5)
        self.assertEqual(a, b)
        self.assertEqual(a.text, b.text)
        self.assertEqual(a.pddl(), b.pddl())
        others = {mazenamo.generate(12, seed=s).text for s in range(6, 12)}
        self.assertNotIn(a.text, others)
        self.assertEqual(a.size, 12)
        self.assertEqual(len(a.text.splitlines()), 12)
        self.assertNotEqual(a.robot, a.goal)
        self.assertIn(a.heading, ("up", "right", "down", "left"))

    def test_same_mazes_as_the_command(self):
        binary = flax_binary()
        if binary is None:
            self.skipTest("no flax binary (FLAX_BINARY unset)")
        with tempfile.TemporaryDirectory() as tmp:
            run = subprocess.run([binary, "mazenamo", "generate", "--size", "8", "--count", "3",
                                  "--seed", "4", "--out", tmp, "--no-solve", "--quiet"],
                                 capture_output=True, text=True, timeout=120)
            self.assertEqual(run.returncode, 0, run.stderr)
            for i in range(3):
                maze = mazenamo.generate(8, mazenamo.maze_seed(4, i))
                with open(os.path.join(tmp, "generated", f"mazenamo_{i}.pddl")) as f:
                    self.assertEqual(f.read(), maze.pddl(f"mazenamo_{i}"))

    def test_probabilities_and_bad_arguments(self):
        open_maze = mazenamo.generate(9, seed=1, wall=0, heavy=0, light=0)
        inner = [row[1:-1] for row in open_maze.text.splitlines()[1:-1]]
        self.assertTrue(all(set(row) <= set(".G^>v<NESW") for row in inner), inner)
        for kwargs in (dict(size=2), dict(size=1001), dict(size=10, wall=1.5),
                       dict(size=10, wall=0.6, heavy=0.6), dict(size="10")):
            with self.subTest(**kwargs), self.assertRaises(flax.UsageError) as caught:
                mazenamo.generate(**kwargs)
            self.assertEqual(caught.exception.exit_code, 2)

    def test_generated_maze_plans(self):
        maze = mazenamo.generate(8, seed=2)
        from_text = flax.plan(mazenamo.DOMAIN, maze.pddl(), time_limit=30)
        from_task = flax.plan(maze.task(), time_limit=30)
        self.assertEqual(from_text.status, from_task.status)
        self.assertEqual(from_text.plan, from_task.plan)
        self.assertEqual(maze.task().objects, flax.parse(DOMAIN, maze.pddl()).objects)

    def test_a_blocked_maze_is_proved_unsolvable(self):
        # Two heavy boxes block each other in the corridor to the goal: box reachability proves
        # it (as `flax plan` does), without grounding or searching.
        text = "#########\n#>.L.HHG#\n" + "#########\n" * 7
        maze = mazenamo.parse_map(text)
        for method in ("pure", "flax"):
            r = flax.plan(maze.task(), method=method, time_limit=30)
            self.assertIs(r.status, flax.Status.UNSOLVABLE, method)
            self.assertEqual(r.exit_code, 11)
            self.assertIn("box reachability: the goal cell (row 1, column 7)", r.detail)
            self.assertEqual(r.steps, ())


class Maps(unittest.TestCase):
    def test_load_from_every_form(self):
        from_map = mazenamo.load(MAP_10)
        self.assertEqual(from_map.text, MAP_10.read_text())
        self.assertEqual(mazenamo.load(str(PROBLEM_10)), from_map)
        self.assertEqual(mazenamo.load(PROBLEM_10.read_text()), from_map)
        self.assertEqual(mazenamo.load(from_map.json), from_map)
        self.assertEqual(mazenamo.parse_map(from_map.text), from_map)
        self.assertEqual(mazenamo.load(flax.parse(DOMAIN, PROBLEM_10)), from_map)
        self.assertEqual(pickle.loads(pickle.dumps(from_map)), from_map)
        self.assertEqual(from_map.robot, (1, 1))
        self.assertEqual(from_map.goal, (3, 1))
        self.assertEqual(from_map.heading, "right")

    def test_bad_map_names_the_place(self):
        with self.assertRaises(flax.ParseError) as caught:
            mazenamo.parse_map("#####\n#>?G#\n#####\n")
        self.assertTrue(str(caught.exception).startswith("<map>:2:3:"), str(caught.exception))
        self.assertEqual(caught.exception.exit_code, 33)


class Render(unittest.TestCase):
    def test_png_file_and_bytes(self):
        maze = mazenamo.load(MAP_10)
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "maze.png")
            self.assertEqual(mazenamo.render(maze, out=out), out)
            with open(out, "rb") as f:
                data = f.read()
        self.assertEqual(png_size(data), (320, 320))
        self.assertEqual(mazenamo.render(maze), data)
        self.assertEqual(png_size(mazenamo.render(maze, cell=8)), (80, 80))

    def test_plan_player_frames_and_sets(self):
        result = flax.plan(DOMAIN, PROBLEM_10, time_limit=30)
        with tempfile.TemporaryDirectory() as tmp:
            page = os.path.join(tmp, "maze.html")
            mazenamo.render(PROBLEM_10, result, out=page)
            with open(page) as f:
                html = f.read()
            self.assertIn("<canvas", html)
            self.assertIn(str(result.plan[0]), html)
            frames = os.path.join(tmp, "frames")
            mazenamo.render(PROBLEM_10, result.plan, frames=frames)
            self.assertEqual(len(os.listdir(frames)), len(result.plan) + 1)
            svg = os.path.join(tmp, "maze.svg")
            mazenamo.render(str(PROBLEM_10), PLAN_10, out=svg)
            with open(svg) as f:
                self.assertIn("<svg", f.read())
        final = mazenamo.render(PROBLEM_10, result)
        self.assertNotEqual(final, mazenamo.render(PROBLEM_10))
        with_sets = mazenamo.render(PROBLEM_10, sets=result)
        width, height = png_size(with_sets)
        self.assertEqual(width, 320)
        self.assertGreater(height, 320)  # the legend under the maze

    def test_invalid_plan(self):
        steps = [line for line in PLAN_10.read_text().splitlines() if line.startswith("(")]
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "maze.png")
            with self.assertRaises(flax.InvalidPlanError) as caught:
                mazenamo.render(PROBLEM_10, steps[1:], out=out)
            self.assertEqual(caught.exception.exit_code, 1)
            self.assertIn("step 1 (pushobstaclewhenright r o14 p12 p13 p14)", str(caught.exception))
            self.assertFalse(os.path.exists(out))
        with self.assertRaises(flax.UsageError):
            mazenamo.render(PROBLEM_10, out="maze.bmp")


if __name__ == "__main__":
    unittest.main()
