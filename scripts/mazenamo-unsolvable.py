#!/usr/bin/env python3
"""Prove a MazeNamo maze unsolvable (or find that it may be solvable), by two sound checks.

Usage: scripts/mazenamo-unsolvable.py MAZE.map [--flax build/release/flax] [--work DIR]
                                      [--nodes N] [--radius K | --keep "R,C R,C ..."]

1. Box reachability (`reach`): a monotone over-approximation that, unlike the delete relaxation
   of the PDDL task, keeps a box's position and the emptiness of its cell together. Sets grow
   only: R (cells the robot can stand on), E (cells that can be empty), P[b] (cells box b can
   stand on, on the ground), and H (light boxes that can be held). Rules, for a robot cell p and
   a neighbour q in direction d: q in E gives q in R; q in P[b] and q+d in E (a push) gives
   q+d in P[b], q in E, q in R; q in P[b], b light (a pick-up) gives q in E and b in H; b in H
   and q in E (a placement) gives q in P[b]. By induction over the domain's actions, every
   reachable state has its robot cell in R, its empty cells in E and each ground box's cell in
   P[b] (turns, stacking a light box on a heavy one and lifting it off change none of these), so
   a goal cell outside R proves the maze unsolvable. The delete relaxation misses this: there a
   light box placed on a heavy box at p makes (oAt light p) true, and with (onGround light) still
   true from before, "picking it up from the ground" adds (posEmpty p), emptying the heavy box's
   cell.
2. Box removal (`abstract`): removing boxes (their cells become floor) gives a task that can
   follow every plan of the original (more empty cells, clearer boxes and a free hand only widen
   preconditions; a push of a removed box becomes a move into its cell), so if the reduced maze is
   proven unsolvable by a complete search, so is the original. Kept are the boxes within
   Manhattan distance K of the goal, K = 1, 2, ... (or only --radius K, or exactly the boxes at
   the cells --keep names, row,column from the map's top left); each reduced maze goes to
   `flax plan --method pure --search astar-blind --node-limit N` (blind A* prunes nothing: exit 11
   means its reachable space was exhausted without a goal). A plan of a reduced maze that names no
   removed box's cell is a plan of the original.

Exit status: 0 proven unsolvable, 1 a plan of the original was found, 2 undecided, 3 bad input.
"""
import argparse
import os
import re
import subprocess
import sys

DIRS = [(0, 1), (0, -1), (1, 0), (-1, 0)]


def read_map(path):
    rows = [line.rstrip("\n") for line in open(path) if line.strip()]
    if not rows or any(len(r) != len(rows[0]) for r in rows):
        raise ValueError("not a rectangular map")
    return rows


def box_reachability(rows):
    robot = set()
    empty = set()
    where = {}
    light = {}
    goal = None
    for r, line in enumerate(rows):
        for c, ch in enumerate(line):
            cell = (r, c)
            if ch in "<>^v":
                robot.add(cell)
                empty.add(cell)
            elif ch == ".":
                empty.add(cell)
            elif ch == "G":
                empty.add(cell)
                goal = cell
            elif ch in "HL":
                where[len(where)] = {cell}
                light[len(light)] = ch == "L"
    if goal is None or not robot:
        raise ValueError("map without a robot or a goal")
    held = set()
    changed = True
    while changed:
        changed = False
        for p in list(robot):
            for d in DIRS:
                q = (p[0] + d[0], p[1] + d[1])
                if q in empty and q not in robot:
                    robot.add(q)
                    changed = True
                for b, cells in where.items():
                    if q in cells:
                        beyond = (q[0] + d[0], q[1] + d[1])
                        if beyond in empty:
                            for s, item in ((cells, beyond), (empty, q), (robot, q)):
                                if item not in s:
                                    s.add(item)
                                    changed = True
                        if light[b]:
                            if q not in empty:
                                empty.add(q)
                                changed = True
                            if b not in held:
                                held.add(b)
                                changed = True
                for b in held:
                    if q in empty and q not in where[b]:
                        where[b].add(q)
                        changed = True
    return goal in robot, len(robot)


def run_reduced(args, rows, keep, name):
    width = len(rows[0])
    reduced = ["".join(ch if ch not in "HL" or (r, c) in keep else "." for c, ch in enumerate(line))
               for r, line in enumerate(rows)]
    stem = os.path.join(args.work, name)
    with open(stem + ".map", "w") as f:
        f.write("\n".join(reduced) + "\n")
    subprocess.run([args.flax, "mazenamo", "convert", stem + ".map", "--out", stem + ".pddl"],
                   check=True, capture_output=True)
    res = subprocess.run([args.flax, "plan", args.domain, stem + ".pddl", "--method", "pure",
                          "--search", "astar-blind", "--node-limit", str(args.nodes),
                          "--memory-limit", "4G", "--quiet", "--plan-file", stem + ".plan"],
                         capture_output=True, text=True)
    touched = set()
    if res.returncode == 0:
        for line in open(stem + ".plan"):
            for n in re.findall(r"\bp(\d+)\b", line):
                touched.add(divmod(int(n), width))
    return res.returncode, res.stderr.strip().splitlines()[-1:], touched


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("map")
    ap.add_argument("--flax", default="build/release/flax")
    ap.add_argument("--domain", default="data/domains/mazenamo.pddl")
    ap.add_argument("--work", default=None)
    ap.add_argument("--nodes", type=int, default=5000000)
    ap.add_argument("--radius", type=int, default=None)
    ap.add_argument("--keep", default=None, help='boxes to keep, "R,C R,C ..."')
    args = ap.parse_args()
    try:
        rows = read_map(args.map)
        reachable, cells = box_reachability(rows)
    except (OSError, ValueError) as e:
        print(f"mazenamo-unsolvable: {args.map}: {e}", file=sys.stderr)
        return 3
    if not reachable:
        print(f"{args.map}: unsolvable (box reachability: goal outside the {cells} cells the robot can reach)")
        return 0
    args.work = args.work or os.path.splitext(args.map)[0] + "_reduced"
    os.makedirs(args.work, exist_ok=True)
    goal = [(r, c) for r, line in enumerate(rows) for c, ch in enumerate(line) if ch == "G"][0]
    boxes = {(r, c) for r, line in enumerate(rows) for c, ch in enumerate(line) if ch in "HL"}
    if args.keep is not None:
        try:
            cells = {tuple(int(x) for x in item.split(",")) for item in args.keep.split()}
        except ValueError:
            print(f"mazenamo-unsolvable: --keep {args.keep!r}: expected R,C pairs", file=sys.stderr)
            return 3
        if not cells <= boxes:
            print(f"mazenamo-unsolvable: --keep names cells without a box: {sorted(cells - boxes)}",
                  file=sys.stderr)
            return 3
        rc, last, touched = run_reduced(args, rows, cells, "keep")
        print(f"{args.map}: {len(cells)} of {len(boxes)} boxes kept: exit {rc} {' '.join(last)}")
        if rc == 11:
            print(f"{args.map}: unsolvable (the maze reduced to the kept boxes is)")
            return 0
        if rc == 0 and not (touched & (boxes - cells)):
            print(f"{args.map}: solvable (the reduced maze's plan touches no removed box)")
            return 1
        print(f"{args.map}: undecided")
        return 2
    radii = [args.radius] if args.radius is not None else range(1, 2 * len(rows))
    for k in radii:
        keep = {b for b in boxes if abs(b[0] - goal[0]) + abs(b[1] - goal[1]) <= k}
        rc, last, touched = run_reduced(args, rows, keep, f"k{k}")
        print(f"{args.map}: radius {k}, {len(keep)} of {len(boxes)} boxes kept: exit {rc} {' '.join(last)}")
        if rc == 11:
            print(f"{args.map}: unsolvable (the maze reduced to the boxes within {k} of the goal is)")
            return 0
        if rc != 0:
            break
        if not (touched & (boxes - keep)):
            print(f"{args.map}: solvable (the reduced maze's plan touches no removed box)")
            return 1
        if len(keep) == len(boxes):
            return 1
    print(f"{args.map}: undecided")
    return 2


if __name__ == "__main__":
    sys.exit(main())
