"""flax.plan(): paths and text, results and statistics, statuses and limits."""

import subprocess
import unittest

import flax
from common import (COURIER_DOMAIN, COURIER_PROBLEM, COURIER_UNSOLVABLE, DOMAIN, PROBLEM_10,
                    PROBLEM_15, flax_binary)


class PlanExample(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.result = flax.plan(str(DOMAIN), str(PROBLEM_10), time_limit=30, probe_nodes=0)
        cls.probed = flax.plan(str(DOMAIN), str(PROBLEM_10), time_limit=30)

    def test_solved_with_the_shipped_model(self):
        r = self.result
        self.assertIs(r.status, flax.Status.SOLVED)
        self.assertEqual(r.status, "solved")
        self.assertTrue(r.solved)
        self.assertEqual(r.exit_code, 0)
        self.assertEqual(r.method, "flax")
        self.assertTrue(r.model.endswith("models/mazenamo.json"), r.model)
        self.assertTrue(r.relax_rules.endswith("mazenamo_relaxation_rules_1.json"))
        self.assertTrue(r.comp_rules.endswith("mazenamo_complementary_rules.json"))
        self.assertEqual(r.engine, "bfws")
        self.assertEqual(r.time_limit, 30)

    def test_plan_actions_text_and_cost(self):
        plan = self.result.plan
        self.assertGreater(len(plan), 0)
        self.assertEqual(plan.cost, self.result.cost)
        self.assertEqual(plan.cost, len(plan))  # unit costs: no total-cost metric
        first = plan.actions[0]
        self.assertIsInstance(first, flax.Action)
        self.assertIsInstance(first.args, tuple)
        lines = plan.text.splitlines()
        self.assertEqual(lines[:len(plan)], [str(a) for a in plan])
        self.assertEqual(lines[-1], f"; cost = {plan.cost} (unit cost)")

    def test_plan_validates(self):
        check = flax.validate(DOMAIN, PROBLEM_10, self.result)
        self.assertTrue(check.valid, check.message)
        self.assertEqual(check.cost, self.result.cost)

    def test_the_probe_solves_the_small_example_on_the_full_task(self):
        # The default probe: the 10x10 example's full task needs far fewer than 3000 expansions.
        r = self.probed
        self.assertIs(r.status, flax.Status.SOLVED)
        self.assertEqual([s.step for s in r.steps], ["full"])
        self.assertEqual(r.steps[0].objects, r.objects_total)
        self.assertTrue(flax.validate(DOMAIN, PROBLEM_10, r).valid)

    def test_probe_nodes_must_be_a_count(self):
        for bad in (-1, 1.5, True, "3"):
            with self.assertRaises(flax.UsageError):
                flax.plan(str(DOMAIN), str(PROBLEM_10), probe_nodes=bad)

    def test_full_task_picks_when_the_full_task_runs(self):
        # MazeNamo's default is "after": the same steps and plan as asking for it.
        after = flax.plan(DOMAIN, PROBLEM_10, time_limit=30, probe_nodes=0, full_task="after")
        self.assertEqual([(s.step, s.objects) for s in after.steps],
                         [(s.step, s.objects) for s in self.result.steps])
        self.assertEqual(after.plan.text, self.result.plan.text)
        # Beside the whole pipeline: a plan valid on the full task, the same on a second call.
        beside = [flax.plan(DOMAIN, PROBLEM_10, time_limit=30, probe_nodes=0,
                            full_task="throughout") for _ in range(2)]
        for r in beside:
            self.assertIs(r.status, flax.Status.SOLVED)
            self.assertTrue(flax.validate(DOMAIN, PROBLEM_10, r).valid)
        self.assertEqual(beside[0].plan.text, beside[1].plan.text)
        self.assertEqual([(s.step, s.objects) for s in beside[0].steps],
                         [(s.step, s.objects) for s in beside[1].steps])
        for bad in ("sideways", "", 1):
            with self.assertRaises(flax.UsageError):
                flax.plan(DOMAIN, PROBLEM_10, full_task=bad)

    def test_per_step_statistics(self):
        r = self.result
        self.assertEqual(r.objects_total, len(flax.parse(DOMAIN, PROBLEM_10).objects))
        self.assertGreater(len(r.steps), 0)
        first = r.steps[0]
        self.assertEqual(first.step, "ploi")
        self.assertAlmostEqual(first.threshold, 0.81)
        self.assertIn("goal", {a.reason for a in first.added})
        last = r.steps[-1]
        self.assertIs(last.status, flax.Status.SOLVED)
        self.assertTrue(last.plan_valid_on_full)
        for step in r.steps:
            self.assertIsInstance(step.status, flax.Status)
            self.assertGreater(step.objects, 0)
            self.assertLessEqual(step.objects, r.objects_total)
            self.assertGreaterEqual(step.seconds, 0)
            self.assertGreaterEqual(step.started_at, 0)
            for key in ("atoms", "operators", "variables", "state_bytes", "seconds"):
                self.assertIn(key, step.grounding)
            for key in ("expansions", "evaluations", "generated", "work", "goal_dead_ends",
                        "seconds"):
                self.assertIn(key, step.search)
        self.assertGreater(last.grounding["operators"], 0)
        # The search work counted grows with the expansions (docs/stats-json.md).
        if last.search["expansions"] > 0:
            self.assertGreater(last.search["work"], 32 * last.search["expansions"] - 1)
        self.assertGreater(r.expansions, 0)
        self.assertEqual(len(r.final_objects), last.objects)
        self.assertGreater(r.seconds, 0)
        self.assertGreater(r.peak_memory_kb, 0)

    def test_same_plan_as_the_command(self):
        binary = flax_binary()
        if binary is None:
            self.skipTest("no flax binary (FLAX_BINARY unset)")
        run = subprocess.run([binary, "plan", str(DOMAIN), str(PROBLEM_10), "--time-limit", "30",
                              "-q"], capture_output=True, text=True, timeout=120)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertEqual(run.stdout, self.result.plan.text)

    def test_deterministic(self):
        for first, probe_nodes in ((self.result, 0), (self.probed, None)):
            again = flax.plan(DOMAIN, PROBLEM_10, time_limit=30, probe_nodes=probe_nodes)
            self.assertEqual(again.plan, first.plan)
            self.assertEqual([s.objects for s in again.steps], [s.objects for s in first.steps])


class PlanInputs(unittest.TestCase):
    def test_pddl_strings_and_paths_agree(self):
        domain_text = DOMAIN.read_text()
        problem_text = PROBLEM_10.read_text()
        from_text = flax.plan(domain_text, problem_text, method="pure", time_limit=30)
        from_paths = flax.plan(DOMAIN, PROBLEM_10, method="pure", time_limit=30)
        self.assertTrue(from_text.solved)
        self.assertEqual(from_text.plan, from_paths.plan)
        self.assertEqual(from_text.method, "pure")
        self.assertIsNone(from_text.model)

    def test_a_parsed_task(self):
        task = flax.parse(COURIER_DOMAIN, COURIER_PROBLEM)
        result = flax.plan(task)
        self.assertTrue(result.solved)
        self.assertEqual([str(a) for a in result.plan],
                         ["(pick box kitchen)", "(move kitchen hall)", "(move hall office)",
                          "(drop box office)"])
        with self.assertRaises(flax.UsageError):
            flax.plan(task, COURIER_PROBLEM)

    def test_no_shipped_model_means_pure(self):
        result = flax.plan(COURIER_DOMAIN, COURIER_PROBLEM)
        self.assertEqual(result.method, "pure")
        self.assertEqual([s.step for s in result.steps], ["full"])
        self.assertEqual(result.steps[0].objects, 4)

    def test_every_method_and_engine(self):
        for method in flax.methods():
            with self.subTest(method=method):
                r = flax.plan(DOMAIN, PROBLEM_10, method=method, time_limit=30)
                self.assertTrue(r.solved, r.status)
                self.assertEqual(r.method, method)
        for engine in flax.engines():
            with self.subTest(engine=engine):
                r = flax.plan(COURIER_DOMAIN, COURIER_PROBLEM, engine=engine)
                self.assertTrue(r.solved)
                self.assertEqual(r.cost, 4)
                self.assertEqual(r.engine, engine)

    def test_seed_picks_the_shipped_model(self):
        r = flax.plan(DOMAIN, PROBLEM_10, seed=1, time_limit=30)
        self.assertTrue(r.model.endswith("mazenamo_seed1.json"), r.model)
        self.assertTrue(r.solved)


class PlanOutcomes(unittest.TestCase):
    def test_unsolvable(self):
        r = flax.plan(COURIER_DOMAIN, COURIER_UNSOLVABLE)
        self.assertIs(r.status, flax.Status.UNSOLVABLE)
        self.assertEqual(r.exit_code, 11)
        self.assertIsNone(r.plan)
        self.assertIsNone(r.cost)

    def test_time_limit(self):
        r = flax.plan(DOMAIN, PROBLEM_15, method="pure", engine="astar-blind", time_limit="0.3s")
        self.assertIs(r.status, flax.Status.TIME_LIMIT)
        self.assertEqual(r.exit_code, 23)
        self.assertEqual(r.time_limit, 0.3)
        self.assertIsNone(r.plan)
        self.assertLess(r.seconds, 10)  # bounded by the limit, with room for a loaded machine

    def test_node_limit(self):
        r = flax.plan(DOMAIN, PROBLEM_15, method="pure", engine="astar-blind", node_limit=50,
                      time_limit=None)
        self.assertIs(r.status, flax.Status.NODE_LIMIT)
        self.assertEqual(r.exit_code, 12)
        # The search stops on the expansion that passes the limit (as `flax plan --node-limit`).
        self.assertIn(r.steps[-1].search["expansions"], (50, 51))

    def test_limits_in_units(self):
        r = flax.plan(COURIER_DOMAIN, COURIER_PROBLEM, time_limit="1m", memory_limit="4G")
        self.assertTrue(r.solved)
        self.assertEqual(r.time_limit, 60)
        for bad in ("soon", -1, 0, float("nan"), "5 min"):
            with self.subTest(time_limit=bad), self.assertRaises(flax.UsageError) as caught:
                flax.plan(COURIER_DOMAIN, COURIER_PROBLEM, time_limit=bad)
            self.assertEqual(caught.exception.exit_code, 2)
            self.assertNotIn("\n", str(caught.exception))
        for bad in ("lots", -5, "1" * 300, "4X"):
            with self.subTest(memory_limit=bad), self.assertRaises(flax.UsageError) as caught:
                flax.plan(COURIER_DOMAIN, COURIER_PROBLEM, memory_limit=bad)
            self.assertLess(len(str(caught.exception)), 120)


if __name__ == "__main__":
    unittest.main()
