#!/usr/bin/python3
"""Plot a dtpp_run trace (JSON Lines) in the style of the paper's Fig. 8.

Top panel: the task assignment of every robot over time (a step plot of its commitment, idle at
the bottom), drawn over grey bars that show when each task is alive; a star marks a payout with
the reward collected. Bottom panel: the team's expected pure reward sum_k F_k of the allocation
made at every t (magenta), and the pure reward collected so far (dashed).

    scripts/plot_trace.py trace.jsonl -o trace.png [--title TEXT] [--t-max T] [--dpi 150]
                          [--move-cost 1] [--no-cumulative]

The trace format is documented in docs/loop.md ("Trace format").
"""

import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

IDLE_LEVEL = 0  # y position of "idle" in the assignment panel
PAID = "#1b9e77"
UNPAID = "0.55"


def load_trace(path):
    steps = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                steps.append(json.loads(line))
            except json.JSONDecodeError as e:
                raise SystemExit(f"{path}:{number}: not a JSON object: {e}")
    if not steps:
        raise SystemExit(f"{path}: the trace is empty")
    for key in ("t", "robots", "tasks", "expected_pure_reward", "rewards_collected"):
        if key not in steps[0]:
            raise SystemExit(f"{path}:1: field '{key}' missing: is this a dtpp_run trace?")
    return steps


def collect(steps, t_max):
    """Per-robot commitment series, task lifetimes and payouts from the trace records."""
    steps = [s for s in steps if t_max is None or s["t"] <= t_max]
    times = [s["t"] for s in steps]
    robot_ids = sorted({r["id"] for s in steps for r in s["robots"]})
    commitments = {i: [] for i in robot_ids}
    for s in steps:
        by_id = {r["id"]: r["commitment"] for r in s["robots"]}
        for i in robot_ids:
            commitments[i].append(by_id.get(i))
    tasks = {}  # id -> dict(t0, tf, goal)
    for s in steps:
        for k in s["tasks"]:
            tasks.setdefault(k["id"], {"t0": k["t0"], "tf": k["tf"], "goal": k["goal"]})
    payouts = [(s["t"], c["task"], c["reward"], c["arrivals"]) for s in steps
               for c in s["rewards_collected"]]
    expected = [s["expected_pure_reward"] for s in steps]
    return times, robot_ids, commitments, tasks, payouts, expected, steps


def cumulative_pure_reward(steps, move_cost):
    """Collected reward minus the cost of every move so far."""
    total, out = 0.0, []
    for s in steps:
        total += sum(c["reward"] for c in s["rewards_collected"])
        total -= move_cost * sum(1 for r in s["robots"] if r.get("action") not in (None, "IDLE"))
        out.append(total)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("trace", help="trace written by dtpp_run --trace (JSON Lines)")
    ap.add_argument("-o", "--output", required=True, help="PNG file to write")
    ap.add_argument("--title", default=None, help="figure title (default: the trace file name)")
    ap.add_argument("--t-max", type=int, default=None, help="last time step to show")
    ap.add_argument("--dpi", type=int, default=150, help="resolution of the PNG (default 150)")
    ap.add_argument("--move-cost", type=float, default=1.0,
                    help="cost of one move, the scenario's model.move_cost (default 1)")
    ap.add_argument("--no-cumulative", action="store_true",
                    help="do not draw the collected pure reward in the lower panel")
    args = ap.parse_args(argv)

    times, robot_ids, commitments, tasks, payouts, expected, steps = collect(
        load_trace(args.trace), args.t_max)
    t_end = times[-1]

    # Tasks get consecutive levels 1..n in order of appearance, labelled with their ids.
    task_order = sorted(tasks, key=lambda k: (tasks[k]["t0"], k))
    level = {k: n + 1 for n, k in enumerate(task_order)}
    n_levels = len(task_order)

    cmap = plt.get_cmap("tab10")
    colors = {i: cmap(n % 10) for n, i in enumerate(robot_ids)}
    # Robots on the same task are drawn side by side instead of on top of each other.
    spread = 0.28 if len(robot_ids) > 1 else 0.0
    offsets = {i: (spread * (n / (len(robot_ids) - 1) - spread / 2) if len(robot_ids) > 1 else 0.0)
               for n, i in enumerate(robot_ids)}

    n_rows = max(n_levels, 3)
    top_h = 1.3 + 0.17 * n_rows
    fig, (ax_a, ax_r) = plt.subplots(
        2, 1, sharex=True, figsize=(10.0, top_h + 2.6), constrained_layout=True,
        gridspec_kw={"height_ratios": [top_h, 2.2]})
    line_width = 1.8 if t_end <= 40 else 1.3

    # Task lifetimes [t0, tf] as light bars.
    for k in task_order:
        t0, tf = tasks[k]["t0"], min(tasks[k]["tf"], t_end)
        ax_a.barh(level[k], tf - t0, left=t0, height=0.62, color="0.91", edgecolor="0.72",
                  linewidth=0.6, zorder=1)
    for t, k, reward, arrivals in payouts:
        if k in level:
            ax_a.plot(t, level[k], marker="*", markersize=10 if n_levels <= 20 else 8,
                      color=PAID if reward > 0 else UNPAID, zorder=4, markeredgecolor="white",
                      markeredgewidth=0.5)
            if reward > 0 and n_levels <= 40:
                ax_a.annotate(f"{reward:g}", (t, level[k]), xytext=(4, 2),
                              textcoords="offset points", fontsize=7, color=PAID)

    for i in robot_ids:
        ys = [(level[c] if c in level else IDLE_LEVEL) + offsets[i] for c in commitments[i]]
        # steps-post needs one more point so the last record is drawn (for half a step).
        ax_a.step(times + [t_end + 0.5], ys + [ys[-1]], where="post", color=colors[i],
                  linewidth=line_width, zorder=3, solid_joinstyle="miter")

    ax_a.set_ylim(IDLE_LEVEL - 0.7, n_levels + 0.7)
    keep = 1 if n_levels <= 24 else -(-n_levels // 20)  # at most ~20 task labels
    ticks = [IDLE_LEVEL] + [level[k] for n, k in enumerate(task_order) if n % keep == 0]
    labels = ["idle"] + [f"task {k}" for n, k in enumerate(task_order) if n % keep == 0]
    ax_a.set_yticks(ticks)
    ax_a.set_yticklabels(labels, fontsize=8)
    ax_a.set_ylabel("commitment $m^i$")
    ax_a.grid(axis="x", color="0.93", linewidth=0.6)
    ax_a.set_axisbelow(True)
    handles = [Line2D([], [], color=colors[i], linewidth=1.8, label=f"robot {i}") for i in robot_ids]
    handles += [Patch(facecolor="0.91", edgecolor="0.72", label="task alive [$t_0$, $t_f$]"),
                Line2D([], [], marker="*", color=PAID, linestyle="", markersize=9,
                       label="reward paid at $t_f$"),
                Line2D([], [], marker="*", color=UNPAID, linestyle="", markersize=9,
                       label="expired unpaid")]
    ax_a.legend(handles=handles, loc="lower left", bbox_to_anchor=(0.0, 1.01),
                ncol=min(len(handles), 7), fontsize=8, frameon=False, handlelength=1.6,
                columnspacing=1.2, borderaxespad=0.0)

    ax_r.step(times + [t_end + 0.5], expected + [expected[-1]], where="post", color="magenta",
              linewidth=1.8)
    ax_r.set_ylabel("expected pure reward")
    ax_r.set_xlabel("time step $t$")
    ax_r.grid(color="0.93", linewidth=0.6)
    ax_r.set_axisbelow(True)
    r_handles = [Line2D([], [], color="magenta", linewidth=1.8,
                        label="expected pure reward $\\Sigma_k F_k$ of the allocation at $t$")]
    if not args.no_cumulative:
        ax_c = ax_r.twinx()
        cumulative = cumulative_pure_reward(steps, args.move_cost)
        ax_c.step(times + [t_end + 0.5], cumulative + [cumulative[-1]], where="post",
                  color="0.35", linestyle="--", linewidth=1.2)
        ax_c.set_ylabel("collected so far", color="0.35")
        ax_c.tick_params(axis="y", colors="0.35")
        r_handles.append(Line2D([], [], color="0.35", linestyle="--", linewidth=1.2,
                                label="pure reward collected so far (right axis)"))
    ax_r.legend(handles=r_handles, loc="lower left", bbox_to_anchor=(0.0, 1.01), ncol=2,
                fontsize=8, frameon=False, borderaxespad=0.0)
    ax_r.set_xlim(times[0] - 0.3, t_end + 0.5)

    collected = sum(p[2] for p in payouts)
    moves = sum(1 for s in steps for r in s["robots"] if r.get("action") not in (None, "IDLE"))
    vertex = sum(s.get("collisions", {}).get("vertex", 0) for s in steps)
    swap = sum(s.get("collisions", {}).get("swap", 0) for s in steps)
    title = args.title if args.title is not None else args.trace
    plural = lambda n, word: f"{n} {word}" + ("" if n == 1 else "s")  # noqa: E731
    subtitle = (f"{plural(len(robot_ids), 'robot')}, {plural(len(tasks), 'task')}, "
                f"t = {times[0]}..{t_end}:  collected "
                f"{collected:g}, cost {args.move_cost * moves:g}, pure reward "
                f"{collected - args.move_cost * moves:g}, collisions {vertex} vertex / {swap} swap")
    fig.suptitle(title, fontsize=12, fontweight="bold")
    ax_a.set_title(subtitle, fontsize=9, color="0.3", pad=22)
    fig.savefig(args.output, dpi=args.dpi, bbox_inches="tight")
    return 0


if __name__ == "__main__":
    sys.exit(main())
