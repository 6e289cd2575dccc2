#!/usr/bin/env python3
"""A planning loop: generate MazeNamo mazes, plan each with Flax and with the full task, and
print what each method kept, its cost and its time.

    PYTHONPATH=build/release/python python3 python/examples/planning_loop.py --count 5 --size 12
"""

import argparse
import sys

import flax
from flax import mazenamo


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=5, help="mazes to generate")
    parser.add_argument("--size", type=int, default=12, help="maze side, border included")
    parser.add_argument("--seed", type=int, default=0, help="data set seed")
    parser.add_argument("--time-limit", type=float, default=5.0, help="seconds per plan")
    parser.add_argument("--methods", default="flax,pure", help="comma-separated methods")
    args = parser.parse_args(argv)
    methods = args.methods.split(",")

    print(f"{'maze':>4}  {'method':<6}  {'status':<12}  {'cost':>4}  {'kept':>9}  "
          f"{'steps':>5}  {'seconds':>7}")
    solved = {method: 0 for method in methods}
    for index in range(args.count):
        # Maze i of the data set, as `flax mazenamo generate --seed S` would draw it.
        maze = mazenamo.generate(args.size, mazenamo.maze_seed(args.seed, index))
        task = maze.task(f"maze_{index}")
        for method in methods:
            result = flax.plan(task, method=method, time_limit=args.time_limit)
            kept = f"{result.steps[-1].objects}/{result.objects_total}" if result.steps else "-"
            cost = result.cost if result.solved else "-"
            print(f"{index:>4}  {result.method:<6}  {result.status:<12}  {cost:>4}  {kept:>9}  "
                  f"{len(result.steps):>5}  {result.seconds:>7.3f}")
            if result.solved:
                # Redundant (every returned plan was validated), but shows the validator.
                assert flax.validate(task, result.plan)
                solved[method] += 1
    print("solved: " + ", ".join(f"{m} {n}/{args.count}" for m, n in solved.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
