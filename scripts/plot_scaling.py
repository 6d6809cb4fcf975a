#!/usr/bin/env python3
"""Plots bench_scaling --json output: synthesis CPU against the number of states (factored,
2 threads, reference), the closed-loop step time and synthesis time against the fleet size, and
the decentralized team's message volume and per-robot CPU per step against the number of robots
(with power-law fits, printed too). Later files add their 'team' rows (runs split over processes).

  scripts/plot_scaling.py scaling.json [team.json ...] bench/scaling.png
"""
import json
import math
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt


def fit(xs, ys):
    """Least-squares k, c of y = c * x^k in log-log (points with y > 0)."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if y > 0]
    if len(pts) < 2:
        return float('nan'), float('nan')
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    k = sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx
    return k, math.exp(my - k * mx)


def plot_synthesis(a, data):
    syn = [r for r in data['synthesis'] if r['uncertain'] == 4]
    x = [r['states'] for r in syn]
    a.plot(x, [r['factored_cpu_s'] for r in syn], 'o-', label='factored, 1 thread (CPU)')
    a.plot(x, [r['factored_2t_wall_s'] for r in syn], 's--', label='factored, 2 threads (wall, busy machine)')
    ref = [r for r in syn if 'reference_cpu_s' in r]
    a.plot([r['states'] for r in ref], [r['reference_cpu_s'] for r in ref], '^-', label='reference solver (CPU)')
    for r in data['synthesis']:
        a.annotate(r['case'] + (' N_u=%d' % r['uncertain'] if r['uncertain'] != 4 else ''),
                   (r['states'], r['factored_cpu_s']), fontsize=7, xytext=(3, -10),
                   textcoords='offset points')
    six = [r for r in data['synthesis'] if r['uncertain'] != 4]
    a.plot([r['states'] for r in six], [r['factored_cpu_s'] for r in six], 'x', color='k',
           label='factored, N_u = 6')
    a.set_xscale('log')
    a.set_yscale('log')
    a.set_xlabel('free cells (states), tf = map side (warehouse: 80)')
    a.set_ylabel('one task policy, seconds')
    a.set_title('MOMDP synthesis, N_u = 4')
    a.legend(fontsize=7)


def plot_loop(b, loop):
    r = [l['robots'] for l in loop]
    b.plot(r, [l['warm_step_ms_median'] for l in loop], 'o-', label='warm step (allocation + local), ms median')
    b.plot(r, [l['step_ms_median'] for l in loop], 's-', label='any step, ms median (CPU)')
    b.plot(r, [1e3 * l['synthesis_s_total'] / max(1, l['policies']) for l in loop], '^-',
           label='synthesis per new task, ms (wall)')
    b.set_xlabel('robots (warehouse 161x63, min(20, robots) live tasks)')
    b.set_ylabel('ms')
    b.set_yscale('log')
    b.set_title('closed loop (dtpp_run), %d steps' % loop[0]['steps'])
    b.legend(fontsize=7)


def by_map(team):
    maps = {}
    for row in team:
        resend = row.get('resend_period_ms', 20)
        name = row['case'] + ('' if resend == 20 else ', %d ms resends' % resend)
        maps.setdefault(name, []).append(row)
    return maps


def plot_team(c, d, team):
    for name, rows in by_map(team).items():
        rows.sort(key=lambda r: r['robots'])
        n = [r['robots'] for r in rows]
        by = [r['bytes_per_robot_step'] for r in rows]
        k, _ = fit(n, by)
        line, = c.plot(n, by, 'o-', label='%s: bytes ~ N^%.2f' % (name, k))
        c.plot(n, [r['team_bytes_per_step'] for r in rows], 's:', color=line.get_color())
        cpu = [r['cpu_ms_steady_median'] for r in rows]
        kc, _ = fit(n, cpu)
        d.plot(n, cpu, 'o-', color=line.get_color(), label='%s steady: ~ N^%.2f' % (name, kc))
        d.plot(n, [r['cpu_ms_mean'] for r in rows], '^:', color=line.get_color())
        km, _ = fit(n, [r['cpu_ms_mean'] for r in rows])
        print('%s: bytes/robot-step ~ N^%.2f, steady CPU/robot-step ~ N^%.2f, mean CPU (synthesis '
              'incl.) ~ N^%.2f' % (name, k, kc, km))
    steps = team[0]['steps']
    for ax in (c, d):
        ax.set_xscale('log')
        ax.set_yscale('log')
        ax.set_xlabel('robots N (in-process team, MemoryTransport, %d steps)' % steps)
        ax.legend(fontsize=6)
    c.set_ylabel('bytes published per step')
    c.set_title('bytes per step: per robot (solid), whole team (dotted)')
    d.set_ylabel('thread CPU ms per robot per step')
    d.set_title('CPU per robot-step: steady median (solid), with synthesis (dotted)')


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    data = json.load(open(sys.argv[1]))
    team = list(data.get('team', []))
    for extra in sys.argv[2:-1]:
        team += json.load(open(extra)).get('team', [])
    fig, axes = plt.subplots(2, 2, figsize=(13, 8.4))
    plot_synthesis(axes[0][0], data)
    plot_loop(axes[0][1], data['loop'])
    if team:
        plot_team(axes[1][0], axes[1][1], team)
    fig.tight_layout()
    fig.savefig(sys.argv[-1], dpi=100)


if __name__ == '__main__':
    main()
