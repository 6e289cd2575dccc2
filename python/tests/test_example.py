"""python/examples/planning_loop.py (the example of docs/python.md) runs and prints one row per
maze and method."""

import os
import subprocess
import sys
import unittest

from common import REPO

EXAMPLE = REPO / "python" / "examples" / "planning_loop.py"


class PlanningLoopExample(unittest.TestCase):
    def test_runs(self):
        run = subprocess.run([sys.executable, str(EXAMPLE), "--count", "3", "--size", "8",
                              "--seed", "2", "--time-limit", "10"],
                             capture_output=True, text=True, timeout=300, env=dict(os.environ))
        self.assertEqual(run.returncode, 0, run.stderr)
        lines = run.stdout.splitlines()
        self.assertTrue(lines[0].split()[:3] == ["maze", "method", "status"], lines[0])
        rows = [line.split() for line in lines[1:-1]]
        self.assertEqual(len(rows), 6)
        self.assertEqual([row[1] for row in rows], ["flax", "pure"] * 3)
        for row in rows:
            self.assertIn(row[2], ("solved", "unsolvable", "time-limit"))
        self.assertTrue(lines[-1].startswith("solved: flax "), lines[-1])


if __name__ == "__main__":
    unittest.main()
