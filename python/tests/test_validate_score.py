"""flax.validate(), flax.score() and flax.parse() against the command's answers."""

import pickle
import subprocess
import unittest

import flax
from common import (COURIER_DOMAIN, COURIER_PROBLEM, DOMAIN, PLAN_10, PROBLEM_10,
                    flax_binary)


class Validate(unittest.TestCase):
    def test_shipped_plan_file_is_valid(self):
        check = flax.validate(DOMAIN, PROBLEM_10, PLAN_10)
        self.assertTrue(check)
        self.assertTrue(check.ok)
        self.assertIsNone(check.failed_step)
        self.assertEqual(check.length, 19)
        self.assertEqual(check.cost, 19)
        self.assertEqual(check.message, "valid, cost 19")

    def test_plan_as_text_list_and_task(self):
        text = PLAN_10.read_text()
        task = flax.parse(DOMAIN, PROBLEM_10)
        steps = [line for line in text.splitlines() if line.startswith("(")]
        self.assertTrue(flax.validate(task, text))
        self.assertTrue(flax.validate(task, steps))
        self.assertTrue(flax.validate(task, plan=steps))
        actions = [flax.Action(s[1:-1].split()[0], tuple(s[1:-1].split()[1:])) for s in steps]
        self.assertEqual(flax.validate(task, actions).cost, 19)

    def test_inapplicable_step(self):
        steps = [line for line in PLAN_10.read_text().splitlines() if line.startswith("(")]
        broken = steps[:1] + steps[2:]  # skips the first push: the box is still in the way
        check = flax.validate(DOMAIN, PROBLEM_10, broken)
        self.assertFalse(check)
        self.assertEqual(check.failed_step, 1)
        self.assertEqual(check.failed_action, broken[1])
        self.assertGreater(len(check.unsatisfied), 0)
        self.assertEqual(check.cost, 1)
        self.assertIn("step 2", check.message)

    def test_goal_not_reached(self):
        check = flax.validate(COURIER_DOMAIN, COURIER_PROBLEM,
                              ["(pick box kitchen)", "(move kitchen hall)"])
        self.assertFalse(check.valid)
        self.assertIsNone(check.failed_step)
        self.assertEqual(check.unmet_goals, ("(at box office)",))
        empty = flax.validate(COURIER_DOMAIN, COURIER_PROBLEM, "")
        self.assertFalse(empty)
        self.assertEqual((empty.length, empty.cost), (0, 0))
        self.assertEqual(empty.unmet_goals, ("(at box office)",))

    def test_malformed_plan_is_a_parse_error(self):
        with self.assertRaises(flax.ParseError) as caught:
            flax.validate(COURIER_DOMAIN, COURIER_PROBLEM, "(teleport box office)\n")
        self.assertEqual(caught.exception.exit_code, 33)
        self.assertTrue(str(caught.exception).startswith("<plan>:1:"), str(caught.exception))


class Score(unittest.TestCase):
    def test_every_object_scored_as_the_command_does(self):
        scores = flax.score(DOMAIN, PROBLEM_10)
        task = flax.parse(DOMAIN, PROBLEM_10)
        self.assertEqual(list(scores), task.objects)
        for name, value in scores.items():
            self.assertTrue(0.0 <= value <= 1.0, (name, value))
        binary = flax_binary()
        if binary is None:
            self.skipTest("no flax binary (FLAX_BINARY unset)")
        run = subprocess.run([binary, "score", str(DOMAIN), str(PROBLEM_10)], capture_output=True,
                             text=True, timeout=120)
        self.assertEqual(run.returncode, 0, run.stderr)
        expected = [line.split() for line in run.stdout.splitlines()]
        self.assertEqual([name for name, _ in expected], list(scores))
        for (name, text), value in zip(expected, scores.values()):
            self.assertEqual(text, f"{value:.6f}", name)

    def test_model_seed_files_differ(self):
        default = flax.score(DOMAIN, PROBLEM_10)
        seed1 = flax.score(DOMAIN, PROBLEM_10,
                           model=flax.plan(DOMAIN, PROBLEM_10, seed=1).model)
        self.assertEqual(list(default), list(seed1))
        self.assertNotEqual(default, seed1)


class Parse(unittest.TestCase):
    def test_task_tables(self):
        task = flax.parse(COURIER_DOMAIN, COURIER_PROBLEM)
        self.assertEqual(task.name, "deliver")
        self.assertEqual(task.domain_name, "courier")
        self.assertEqual(task.domain_file, "<domain>")
        self.assertEqual(task.objects, ["kitchen", "hall", "office", "box"])
        self.assertEqual(task.object_types["box"], "parcel")
        self.assertEqual(task.types, {"object": None, "room": "object", "parcel": "object"})
        self.assertEqual(task.actions, ["move", "pick", "drop"])
        self.assertEqual(task.action_parameters["pick"], [("?p", "parcel"), ("?r", "room")])
        self.assertEqual(task.predicates["door"], ("room", "room"))
        self.assertEqual(task.predicates["free"], ())
        self.assertEqual(task.goal, ["(at box office)"])
        self.assertEqual(task.goal_objects, ["office", "box"])
        self.assertIn("(at-robot kitchen)", task.init)
        self.assertEqual(task.requirements, [":strips", ":typing"])
        self.assertFalse(task.metric_total_cost)
        self.assertIn("courier", repr(task))

    def test_written_pddl_and_pickle_round_trip(self):
        task = flax.parse(DOMAIN, PROBLEM_10)
        again = flax.parse(task.domain_pddl(), task.problem_pddl())
        self.assertEqual(again.objects, task.objects)
        self.assertEqual(again.init, task.init)
        restored = pickle.loads(pickle.dumps(task))
        self.assertEqual(restored.goal, task.goal)
        self.assertEqual(restored.problem_file, str(PROBLEM_10))
        self.assertEqual(flax.plan(restored, method="pure").plan,
                         flax.plan(task, method="pure").plan)


if __name__ == "__main__":
    unittest.main()
