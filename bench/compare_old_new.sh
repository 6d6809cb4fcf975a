#!/usr/bin/env bash
# Old against new, interleaved (old new new old old new ...) so that both see the same machine load: runs
# bench_allocation and/or bench_team of two workspaces ROUNDS times each and keeps every output.
#   bench/compare_old_new.sh OLD_WS NEW_WS OUT_DIR [ROUNDS (3)] [allocation|team|both|synthesis (both)]
# synthesis: dtpp_policy on every bench/data/synthesis_*.yaml (one policy each), process user CPU
# and wall seconds from /usr/bin/time (the model build and start-up included).
# bench_team runs inside the private network namespace (launch_scripts/netns_run.sh).
# Summarize with: python3 bench/compare_old_new.py OUT_DIR
set -euo pipefail
old=$1 new=$2 out=$3 rounds=${4:-3} what=${5:-both}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)
mkdir -p "$out"
for i in $(seq 1 "$rounds"); do
  order="old new"; [ $((i % 2)) = 0 ] && order="new old"  # A B B A A B ...: drift cancels
  for side in $order; do
    ws=$old; [ "$side" = new ] && ws=$new
    if [ "$what" = synthesis ]; then
      for f in "$repo"/bench/data/synthesis_*.yaml; do
        name=$(basename "$f" .yaml)
        echo "$(date -u +%T) $name $side $i (load $(cut -d' ' -f1 /proc/loadavg))" >&2
        /usr/bin/time -f "| ${name#synthesis_} | %U | %e |" -a -o "$out/synthesis_${side}_$i.md" \
          "$ws/devel/lib/dtpp/dtpp_policy" --scenario "$f" --max-memory 100000 --json \
          > "$out/${name}_${side}_$i.json"
      done
      continue
    fi
    if [ "$what" != team ]; then
      echo "$(date -u +%T) allocation $side $i (load $(cut -d' ' -f1 /proc/loadavg))" >&2
      "$ws/devel/lib/dtpp/bench_allocation" 5 3 > "$out/allocation_${side}_$i.md"
    fi
    if [ "$what" != allocation ]; then
      echo "$(date -u +%T) team $side $i (load $(cut -d' ' -f1 /proc/loadavg))" >&2
      "$repo/launch_scripts/netns_run.sh" "$ws/devel/lib/dtpp/bench_team" --robots 2,4,8 \
        --steps 60 > "$out/team_${side}_$i.md"
    fi
  done
done
