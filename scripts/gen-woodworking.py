#!/usr/bin/env python3
"""Writes woodworking tasks (the IPC 2008 optimal-track domain, action costs) of a chosen size.

Usage: gen-woodworking.py PARTS BOARDS SEED > task.pddl

The shape follows the competition's tasks (../shared/ipc/woodworking-opt08-strips): one machine
of each kind, four colours, two woods, parts of goal size small, medium or large whose treatment
costs grow with the size, boards with about 140% of the wood the unused parts need, one part in
five already cut (available, with a colour, a surface and a treatment). Each part's goal asks for
it to be available and for two or three of colour, wood, surface and treatment. Same arguments,
same task (Python's random with the seed). Written for issue 14's larger-task comparison; the
goals are reachable because every unused part can be cut from a board of its goal's wood.
"""
import random
import sys

COLOURS = ["mauve", "white", "black", "blue"]
WOODS = ["pine", "oak"]
SIZES = ["small", "medium", "large"]
UNITS = {"small": 1, "medium": 2, "large": 3}
COSTS = {  # spray-varnish, glaze, grind, plane
    "small": (5, 10, 15, 10),
    "medium": (10, 15, 30, 20),
    "large": (15, 20, 45, 30),
}


def main() -> None:
    if len(sys.argv) != 4:
        sys.exit("usage: gen-woodworking.py PARTS BOARDS SEED")
    parts, boards, seed = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
    if parts < 1 or boards < 1:
        sys.exit("gen-woodworking.py: PARTS and BOARDS must be at least 1")
    rng = random.Random(seed)
    size = {f"p{i}": rng.choice(SIZES) for i in range(parts)}
    cut = {p for p in size if rng.random() < 0.2}
    unused = [p for p in size if p not in cut]
    # Wood per unused part: its goal's wood where it asks for one.
    wood_goal = {p: rng.choice(WOODS) for p in size}
    need = {w: 0 for w in WOODS}
    for p in unused:
        need[wood_goal[p]] += UNITS[size[p]]
    board_wood = [WOODS[b % len(WOODS)] for b in range(boards)]
    board_size = [0] * boards
    for w in WOODS:
        mine = [b for b in range(boards) if board_wood[b] == w]
        if not mine:
            continue
        total = (need[w] * 14 + 9) // 10
        for k, b in enumerate(mine):
            board_size[b] = total // len(mine) + (1 if k < total % len(mine) else 0)
    for p in unused:  # a wood without a board: the part's goal takes the first board's wood
        if not any(board_wood[b] == wood_goal[p] for b in range(boards)):
            wood_goal[p] = board_wood[0]
            board_size[0] += UNITS[size[p]] * 2
    max_size = max(board_size + [1])
    out = []
    out.append(f"; woodworking task with {parts} parts and {boards} boards, seed {seed}")
    out.append("; written by scripts/gen-woodworking.py")
    out.append("(define (problem wood-prob)")
    out.append("  (:domain woodworking)")
    out.append("  (:objects")
    out.append("    grinder0 - grinder")
    out.append("    glazer0 - glazer")
    out.append("    immersion-varnisher0 - immersion-varnisher")
    out.append("    planer0 - planer")
    out.append("    highspeed-saw0 - highspeed-saw")
    out.append("    spray-varnisher0 - spray-varnisher")
    out.append("    saw0 - saw")
    out.append("    " + " ".join(COLOURS) + " - acolour")
    out.append("    " + " ".join(WOODS) + " - awood")
    out.append("    " + " ".join(size) + " - part")
    out.append("    " + " ".join(f"b{b}" for b in range(boards)) + " - board")
    out.append("    " + " ".join(f"s{s}" for s in range(max_size + 1)) + " - aboardsize")
    out.append("  )")
    init = [
        "(grind-treatment-change varnished colourfragments)",
        "(grind-treatment-change glazed untreated)",
        "(grind-treatment-change untreated untreated)",
        "(grind-treatment-change colourfragments untreated)",
        "(is-smooth smooth)",
        "(is-smooth verysmooth)",
        "(= (total-cost) 0)",
    ]
    init += [f"(boardsize-successor s{s} s{s + 1})" for s in range(max_size)]
    glazer = rng.sample(COLOURS, 3)
    init += [f"(has-colour glazer0 {c})" for c in glazer]
    init.append(f"(has-colour immersion-varnisher0 {rng.choice(COLOURS)})")
    init.append("(empty highspeed-saw0)")
    init.append(f"(has-colour spray-varnisher0 {rng.choice(COLOURS)})")
    varnish = sorted({c for c in COLOURS if f"(has-colour spray-varnisher0 {c})" in init
                      or f"(has-colour immersion-varnisher0 {c})" in init})
    goals = []
    for p in size:
        spray, glaze, grind, plane = COSTS[size[p]]
        if p in cut:
            init += [f"(available {p})", f"(colour {p} {rng.choice(COLOURS)})",
                     f"(wood {p} {wood_goal[p]})",
                     f"(surface-condition {p} {rng.choice(['verysmooth', 'smooth', 'rough'])})",
                     f"(treatment {p} {rng.choice(['glazed', 'varnished', 'untreated'])})"]
        else:
            init.append(f"(unused {p})")
        init.append(f"(goalsize {p} {size[p]})")
        init += [f"(= (spray-varnish-cost {p}) {spray})", f"(= (glaze-cost {p}) {glaze})",
                 f"(= (grind-cost {p}) {grind})", f"(= (plane-cost {p}) {plane})"]
        goals.append(f"(available {p})")
        kinds = rng.sample(["colour", "wood", "surface", "treatment"], rng.choice([2, 3]))
        treatment = None
        if "treatment" in kinds:
            treatment = rng.choice(["glazed", "varnished"])
            goals.append(f"(treatment {p} {treatment})")
        if "colour" in kinds:
            palette = glazer if treatment == "glazed" else (varnish if treatment else glazer)
            goals.append(f"(colour {p} {rng.choice(palette)})")
        if "wood" in kinds:
            goals.append(f"(wood {p} {wood_goal[p]})")
        if "surface" in kinds:
            goals.append(f"(surface-condition {p} {rng.choice(['verysmooth', 'smooth'])})")
    for b in range(boards):
        init += [f"(boardsize b{b} s{board_size[b]})", f"(wood b{b} {board_wood[b]})",
                 f"(surface-condition b{b} rough)", f"(available b{b})"]
    out.append("  (:init")
    out += [f"    {fact}" for fact in init]
    out.append("  )")
    out.append("  (:goal")
    out.append("    (and")
    out += [f"      {g}" for g in goals]
    out.append("    )")
    out.append("  )")
    out.append("  (:metric minimize (total-cost))")
    out.append(")")
    print("\n".join(out))


if __name__ == "__main__":
    main()
