"""Planning releases the GIL: Python threads run meanwhile, and plans in threads agree with
plans made one after the other."""

import concurrent.futures
import threading
import time
import unittest

import flax
from common import COURIER_DOMAIN, COURIER_PROBLEM, DOMAIN, PROBLEM_10, PROBLEM_15


class Gil(unittest.TestCase):
    def test_python_runs_while_a_plan_is_searched(self):
        # A blind search that cannot finish: the call lasts its time limit, in C++.
        task = flax.parse(DOMAIN, PROBLEM_15)
        ticks = [0]
        window = {}
        done = threading.Event()

        def plan():
            window["before"] = ticks[0]
            result = flax.plan(task, method="pure", engine="astar-blind", time_limit=1.0)
            window["after"] = ticks[0]
            window["status"] = result.status
            done.set()

        worker = threading.Thread(target=plan)
        worker.start()
        # Each tick sleeps (dropping the GIL) and then needs the GIL back to count: with the GIL
        # held through the search, no tick could complete inside the call.
        while not done.is_set():
            time.sleep(0.001)
            ticks[0] += 1
        worker.join()
        self.assertIs(window["status"], flax.Status.TIME_LIMIT)
        self.assertGreater(window["after"] - window["before"], 20, window)

    def test_plans_in_threads_match_plans_in_sequence(self):
        jobs = [(DOMAIN, PROBLEM_10, "flax"), (DOMAIN, PROBLEM_10, "pure"),
                (COURIER_DOMAIN, COURIER_PROBLEM, None), (DOMAIN, PROBLEM_10, "ploi")]

        def run(job):
            domain, problem, method = job
            return flax.plan(domain, problem, method=method, time_limit=60)

        sequential = [run(job) for job in jobs]
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            parallel = list(pool.map(run, jobs))
        for job, one, other in zip(jobs, sequential, parallel):
            with self.subTest(method=job[2]):
                self.assertTrue(other.solved)
                self.assertEqual(one.plan, other.plan)
                self.assertTrue(flax.validate(job[0], job[1], other))

    def test_one_task_shared_by_threads(self):
        task = flax.parse(DOMAIN, PROBLEM_10)
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            results = list(pool.map(lambda _: flax.plan(task, time_limit=60), range(4)))
        self.assertTrue(all(r.solved for r in results))
        self.assertEqual(len({r.plan for r in results}), 1)


if __name__ == "__main__":
    unittest.main()
