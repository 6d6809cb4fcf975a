#!/usr/bin/python3
"""Chart the Monte Carlo comparison of allocators written by bench_loop --json.

Left: mean pure reward per episode with its 95 % confidence interval, one group of bars per
setting, one bar per allocator. Right: the paired difference of every allocator to the exact
allocator (same seeds), with its 95 % interval; zero means "as good as exact".

    scripts/plot_montecarlo.py results.json -o montecarlo.png [--title TEXT] [--dpi 150]

The JSON format is documented in docs/loop.md ("Monte Carlo JSON").
"""

import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLORS = {"maxsum": "#4c72b0", "exact": "#55a868", "greedy": "#dd8452", "bounded": "#8172b3"}
LABELS = {"maxsum": "max-sum", "exact": "exact", "greedy": "greedy", "bounded": "bounded max-sum"}


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise SystemExit(f"{path}: cannot read the benchmark JSON: {e}")
    settings = data.get("settings")
    if not settings:
        raise SystemExit(f"{path}: field 'settings' missing or empty (run bench_loop without "
                         "--speed-only)")
    return data, settings


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", help="JSON written by bench_loop --json")
    ap.add_argument("-o", "--output", required=True, help="PNG file to write")
    ap.add_argument("--title", default="Allocators in the closed loop: pure reward per episode",
                    help="figure title")
    ap.add_argument("--dpi", type=int, default=150, help="resolution of the PNG (default 150)")
    args = ap.parse_args(argv)
    data, settings = load(args.results)

    names = []
    for s in settings:
        for a in s["allocators"]:
            if a["name"] not in names:
                names.append(a["name"])
    fig, (ax_m, ax_d) = plt.subplots(1, 2, figsize=(11.0, 4.3), constrained_layout=True,
                                     gridspec_kw={"width_ratios": [1.25, 1.0]})

    width = 0.8 / len(names)
    for gi, s in enumerate(settings):
        by_name = {a["name"]: a for a in s["allocators"]}
        for ni, n in enumerate(names):
            if n not in by_name:
                continue
            p = by_name[n]["pure_reward"]
            x = gi + (ni - (len(names) - 1) / 2) * width
            lo, hi = p["ci95"]
            ax_m.bar(x, p["mean"], width * 0.92, color=COLORS.get(n, "0.5"),
                     label=LABELS.get(n, n) if gi == 0 else None, zorder=2)
            ax_m.errorbar(x, p["mean"], yerr=[[p["mean"] - lo], [hi - p["mean"]]], color="0.15",
                          capsize=4, linewidth=1.1, zorder=3)
            ax_m.annotate(f"{p['mean']:.1f}", (x, hi), xytext=(0, 3), textcoords="offset points",
                          ha="center", va="bottom", fontsize=8)
    ax_m.set_xticks(range(len(settings)))
    ax_m.set_xticklabels([f"{s['scenario']}\n{s['episodes']} episodes x {s['steps']} steps"
                          for s in settings], fontsize=9)
    ax_m.set_ylabel("mean pure reward per episode")
    ax_m.set_title("mean with 95 % confidence interval", fontsize=10)
    ax_m.grid(axis="y", color="0.92")
    ax_m.set_axisbelow(True)
    top = max(a["pure_reward"]["ci95"][1] for s in settings for a in s["allocators"])
    ax_m.set_ylim(0, top * 1.22)
    ax_m.legend(fontsize=8, frameon=False, loc="upper center", ncol=len(names))

    # Paired differences to exact: one row per (setting, allocator).
    rows = []
    for s in settings:
        for p in s.get("paired", []):
            rows.append((f"{s['scenario']}\n{LABELS.get(p['a'], p['a'])} - {p['b']}", p))
    for y, (label, p) in enumerate(rows):
        lo, hi = p["ci95"]
        color = COLORS.get(p["a"], "0.5")
        ax_d.plot([lo, hi], [y, y], color=color, linewidth=2.4, solid_capstyle="butt")
        ax_d.plot(p["mean"], y, "o", color=color, markersize=6, markeredgecolor="white")
        # The numbers go in a column right of the axes, where no interval can reach them.
        ax_d.annotate(f"{p['mean']:+.2f}\n[{lo:+.2f}, {hi:+.2f}]", (1.02, y),
                      xycoords=("axes fraction", "data"), va="center", ha="left", fontsize=8,
                      color=color)
    ax_d.axvline(0.0, color="0.3", linewidth=0.9, linestyle="--")
    ax_d.set_yticks(range(len(rows)))
    ax_d.set_yticklabels([r[0] for r in rows], fontsize=8)
    ax_d.invert_yaxis()
    ax_d.set_xlabel("paired difference of pure reward per episode (same seeds)")
    ax_d.set_title("difference to the exact allocator, 95 % interval", fontsize=10)
    ax_d.grid(axis="x", color="0.92")
    ax_d.set_axisbelow(True)
    if rows:
        lo = min(0.0, min(r[1]["ci95"][0] for r in rows))
        hi = max(0.0, max(r[1]["ci95"][1] for r in rows))
        pad = max(0.08 * (hi - lo), 0.25)
        ax_d.set_xlim(lo - pad, hi + pad)
    ax_d.set_ylim(len(rows) - 0.5, -0.5)

    fig.suptitle(args.title, fontsize=12, fontweight="bold")
    fig.savefig(args.output, dpi=args.dpi, bbox_inches="tight")
    return 0


if __name__ == "__main__":
    sys.exit(main())
