#!/usr/bin/env python3
"""Statistics of SokomindPlus or DifficultLogistics task files, to compare generated suites
with the reference training sets (docs/domains.md, "Profiles").

  scripts/domain-task-stats.py sokomindplus FILE.pddl ...
  scripts/domain-task-stats.py difficultlogistics FILE.pddl ...

Prints min / mean / max over the files. Reads the reference layout only (p<i> cells, pkgC_K)."""
import re
import statistics as st
import sys
from collections import deque


def bfs(n, open_cells, blocked, start, target):
    seen = {start: 0}
    queue = deque([start])
    while queue:
        cell = queue.popleft()
        if cell == target:
            return seen[cell]
        row, col = divmod(cell, n)
        for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            r, c = row + dr, col + dc
            if 0 <= r < n and 0 <= c < n:
                x = r * n + c
                if x in open_cells and x not in blocked and x not in seen:
                    seen[x] = seen[cell] + 1
                    queue.append(x)
    return None


def sections(text):
    return text[text.index(":init"):text.index(":goal")], text[text.index(":goal"):]


def soko(path):
    text = open(path).read()
    cells = {int(x) for x in re.findall(r"\bp(\d+) - pos", text)}
    n = int(round(len(cells) ** 0.5))
    init, goal = sections(text)
    empty = {int(x) for x in re.findall(r"\(posEmpty p(\d+)\)", init, re.I)}
    boxes = {b: int(c) for b, c in re.findall(r"\(oAt (b\d+) p(\d+)\)", init, re.I)}
    robot = int(re.search(r"\(rAt r p(\d+)\)", init, re.I).group(1))
    goals = {b: int(c) for b, c in re.findall(r"\(oAt (b\d+) p(\d+)\)", goal, re.I)}
    open_cells = empty | set(boxes.values()) | {robot}
    distance, blocked, detour = [], 0, 0
    for box, cell in goals.items():
        walls_only = bfs(n, open_cells, set(), boxes[box], cell)
        others = {c for b, c in boxes.items() if b != box}
        with_clutter = bfs(n, open_cells, others, boxes[box], cell)
        distance.append(walls_only if walls_only is not None else 0)
        blocked += with_clutter is None
        detour += with_clutter is not None and with_clutter > walls_only
    return {
        "side": n,
        "wall share": (n * n - len(open_cells)) / (n * n),
        "boxes": len(boxes),
        "goal boxes": len(goals),
        "boxes per cell": len(boxes) / (n * n),
        "goal distance (walls only)": st.mean(distance),
        "goal boxes whose way clutter blocks": blocked / len(goals),
        "goal boxes clutter makes detour": detour / len(goals),
    }


def logistics(path):
    text = open(path).read()
    init, goal = sections(text)
    cities = re.findall(r"\(CITY (\S+)\)", init)
    packages = re.findall(r"\(OBJ (\S+)\)", init)
    keys = set(re.findall(r"\(key-package (\S+)\)", init))
    locked = set(re.findall(r"\(locked (\S+)\)", init))
    on = dict(re.findall(r"\(on (\S+) (\S+)\)", init))
    at = dict(re.findall(r"\(at (\S+) (\S+)\)", init))
    goals = re.findall(r"\(at (\S+) (\S+)\)", goal)
    carries = set(on.values())
    heights = []
    for p in re.findall(r"\(on-ground (\S+)\)", init):
        h, q = 1, p
        above = {b: a for a, b in on.items()}
        while q in above:
            q, h = above[q], h + 1
        heights.append(h)
    city = lambda loc: loc.split("_")[0]
    return {
        "cities": len(cities),
        "locations per city": len(re.findall(r"\(LOCATION (\S+)\)", init)) / len(cities),
        "packages per city": len(packages) / len(cities),
        "goals": len(goals),
        "locked hubs": len(locked),
        "key packages": len(keys),
        "tallest stack": max(heights),
        "goal packages buried": sum(p in carries for p, _ in goals) / len(goals),
        "goals in another city": sum(city(at[p]) != city(l) for p, l in goals) / len(goals),
        "goal packages that are keys": sum(p in keys for p, _ in goals) / len(goals),
        "goals in a locked hub": sum(l in locked for _, l in goals) / len(goals),
    }


def main():
    if len(sys.argv) < 3 or sys.argv[1] not in ("sokomindplus", "difficultlogistics"):
        sys.exit(__doc__)
    stats = [(soko if sys.argv[1] == "sokomindplus" else logistics)(f) for f in sys.argv[2:]]
    print(f"{len(stats)} tasks")
    for key in stats[0]:
        values = [s[key] for s in stats]
        print(f"  {key:38s} {min(values):7.2f} {st.mean(values):7.2f} {max(values):7.2f}")


if __name__ == "__main__":
    main()
