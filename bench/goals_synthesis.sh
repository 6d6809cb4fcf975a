#!/usr/bin/env bash
# Synthesis time of scenarios/uncertain_goals.yaml (7x7, 2 uncertain cells + 2 goal candidates,
# tf = 30) next to the same map with only the obstacles (one certain goal [6, 6]): median of RUNS
# runs of dtpp_policy, CPU (user + sys) and wall. Usage: bench/goals_synthesis.sh DTPP_POLICY [RUNS]
set -euo pipefail
tool=${1:?path to dtpp_policy}; runs=${2:-7}
here=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp "$here/scenarios/uncertain_goals.yaml" "$tmp/goals.yaml"
python3 - "$tmp" <<'PY'
import sys, re
d = sys.argv[1]
t = open(d + "/goals.yaml").read()
i = t.index("tasks:")
open(d + "/obstacles.yaml", "w").write(t[:i] + "tasks:\n  - {id: 1, goal: [[6, 6]], tf: 30, reward: [0, 50], secondary: time}\n")
PY
for f in goals obstacles; do
  for i in $(seq "$runs"); do
    /usr/bin/time -f "%U %S %e" -o "$tmp/t" "$tool" --scenario "$tmp/$f.yaml" > /dev/null
    cat "$tmp/t"
  done | sort -n -k1 | python3 -c "
import sys, statistics
rows = [list(map(float, l.split())) for l in sys.stdin if l.strip()]
cpu = statistics.median(r[0] + r[1] for r in rows); wall = statistics.median(r[2] for r in rows)
print(f'$f runs {len(rows)}  median CPU {cpu:.3f} s  median wall {wall:.3f} s')"
done
