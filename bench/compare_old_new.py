#!/usr/bin/env python3
"""Summary of bench/compare_old_new.sh: per case the median over rounds of each side's figure,
and the ratio old/new (> 1: new is faster).
  python3 bench/compare_old_new.py OUT_DIR"""
import glob
import os
import re
import statistics
import sys


def allocation(path):
    """(agents, tasks) -> (max-sum CPU ms, max-sum wall ms) from a bench_allocation table."""
    out = {}
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) > 5 and cells[0].isdigit():
            out[(int(cells[0]), int(cells[1]))] = (float(cells[3]), float(cells[4]))
    return out


def team(path):
    """robots -> (steady step wall ms, steady step process CPU ms), medians over every robot."""
    out, n, wall = {}, None, None
    for line in open(path):
        m = re.match(r"## (\d+) robots", line)
        if m:
            n = int(m.group(1))
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if n and len(cells) == 5 and cells[0] == "steady steps, every robot":
            wall = float(cells[2])
        if n and len(cells) == 5 and cells[0].endswith("process CPU time per step"):
            out[n] = (wall, float(cells[2]))
    return out


def synthesis(path):
    """scenario -> (user CPU s, wall s) of one dtpp_policy run (compare_old_new.sh synthesis)."""
    out = {}
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 3:
            out[cells[0]] = (float(cells[1]), float(cells[2]))
    return out


def table(kind, reader, label):
    rows = {}
    for side in ("old", "new"):
        for path in sorted(glob.glob(os.path.join(sys.argv[1], "%s_%s_*.md" % (kind, side)))):
            for case, figures in reader(path).items():
                rows.setdefault(case, {"old": [], "new": []})[side].append(figures)
    if not rows:
        return
    print("\n| %s | runs old/new | old CPU | new CPU | old/new | old wall | new wall | old/new | "
          "median of per-round old/new (CPU, wall) |" % label)
    print("|---|---|---|---|---|---|---|---|---|")
    for case in sorted(rows):
        o, n = rows[case]["old"], rows[case]["new"]
        if not o or not n:
            continue
        oc, nc = statistics.median(x[1 if kind == "team" else 0] for x in o), \
            statistics.median(x[1 if kind == "team" else 0] for x in n)
        ow, nw = statistics.median(x[0 if kind == "team" else 1] for x in o), \
            statistics.median(x[0 if kind == "team" else 1] for x in n)
        ci, wi = (1, 0) if kind == "team" else (0, 1)
        per_round = [(a[ci] / b[ci], a[wi] / b[wi]) for a, b in zip(o, n) if b[ci] > 0 and b[wi] > 0]
        rc = statistics.median(r[0] for r in per_round) if per_round else float("nan")
        rw = statistics.median(r[1] for r in per_round) if per_round else float("nan")
        name = ("%d x %d" % case if isinstance(case, tuple) else
                "%d robots" % case if isinstance(case, int) else case)
        print("| %s | %d/%d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f, %.3f |"
              % (name, len(o), len(n), oc, nc, oc / nc, ow, nw, ow / nw, rc, rw))


table("allocation", allocation, "agents x tasks (max-sum, ms)")
table("team", team, "team (steady step, ms)")
table("synthesis", synthesis, "one policy (dtpp_policy, s)")
