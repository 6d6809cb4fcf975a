#!/usr/bin/env python3
"""Monte Carlo check of uncertain-goal tasks in the closed loop (issue 17): reach rate vs V_G.

For each prior p (both shelves of scenarios/uncertain_goals.yaml) and deadline tf, V_G at t = 0 is
read from dtpp_policy; then SEEDS episodes of dtpp_run draw the shelves' truths from the prior
(seeded) and count the episodes whose task paid. Usage:
    bench/goals_monte_carlo.py DEVEL_LIB_DIR [SEEDS] [REWARD]
REWARD (r_1, default 50): with a small reward the allocation may drop a task whose expected pure
reward turns negative (the robot then stops short of a goal that V_G still counts).
Prints a Markdown table (the rate's standard error is sqrt(V_G (1 - V_G) / SEEDS)).
"""
import json
import math
import os
import random
import subprocess
import sys
import tempfile

lib = sys.argv[1]
seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 50
reward = sys.argv[3] if len(sys.argv) > 3 else "50"
here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
base = open(os.path.join(here, "scenarios", "uncertain_goals.yaml")).read()
head = base[: base.index("tasks:")]


def scenario(p, tf, near, far):
    return head + (
        "tasks:\n  - id: 1\n    goal:\n"
        f"      - {{cell: [2, 2], prior: {p}, truth: {str(near).lower()}}}\n"
        f"      - {{cell: [6, 6], prior: {p}, truth: {str(far).lower()}}}\n"
        f"    tf: {tf}\n    reward: [0, {reward}]\n    secondary: time\n")


print("| prior p | tf | V_G (dtpp_policy) | reach rate | episodes | |rate - V_G| / s.e. |")
print("|---|---|---|---|---|---|")
with tempfile.TemporaryDirectory() as tmp:
    path, summary = os.path.join(tmp, "s.yaml"), os.path.join(tmp, "sum.json")
    for tf in (10, 30):
        for p in (0.2, 0.5, 0.8):
            open(path, "w").write(scenario(p, tf, False, False))
            out = subprocess.run([os.path.join(lib, "dtpp_policy"), "--scenario", path, "--json"],
                                 check=True, capture_output=True, text=True).stdout
            vg = json.loads(out)["values"][0]["reach_probability"]
            rng = random.Random(1000 * tf + int(10 * p))
            paid = 0
            for seed in range(1, seeds + 1):
                open(path, "w").write(scenario(p, tf, rng.random() < p, rng.random() < p))
                subprocess.run([os.path.join(lib, "dtpp_run"), "--scenario", path, "--seed",
                                str(seed), "--quiet", "--summary", summary], check=True)
                paid += json.load(open(summary))["tasks_paid"] > 0 and \
                    json.load(open(summary))["collected_reward"] > 0
            rate = paid / seeds
            se = math.sqrt(max(vg * (1 - vg), 1e-12) / seeds)
            print(f"| {p} | {tf} | {vg:.4f} | {rate:.3f} | {seeds} | {abs(rate - vg) / se:.2f} |")
