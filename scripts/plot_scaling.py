#!/usr/bin/env python3
"""Plots bench_scaling --json output: synthesis CPU against the number of states (factored,
2 threads, reference) and the closed-loop step time and synthesis time against the fleet size.

  scripts/plot_scaling.py scaling.json bench/scaling.png
"""
import json
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    data = json.load(open(sys.argv[1]))
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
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
    loop = data['loop']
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
    fig.text(0.5, 0.005, 'message volume not measured (decentralized runtime not in this bench)',
             ha='center', fontsize=7)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == '__main__':
    main()
