#!/usr/bin/env python3
"""Compares planner_node step records (JSON Lines, one file per robot) with a dtpp_run trace:
prints how many (step, robot) decisions are identical and exits 1 if any differs."""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))  # dtpp_records.py lies beside
import dtpp_records  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("trace", help="dtpp_run trace (JSON Lines)")
    ap.add_argument("records", nargs="+", help="planner record files (JSON Lines)")
    args = ap.parse_args()
    offline = {}
    with open(args.trace) as f:
        for line in f:
            rec = json.loads(line)
            for r in rec["robots"]:
                offline[(rec["t"], r["id"])] = (r["cell"], r["commitment"], r["next_action"])
    same = total = 0
    for path in args.records:
        for r in dtpp_records.step_records(path):
            key = (r["t"], r["robot"])
            if key not in offline:
                continue
            total += 1
            same += offline[key] == (r["cell"], r["commitment"], r["action"])
    print(f"decentralized vs offline: {same}/{total} decisions identical")
    sys.exit(0 if total and same == total else 1)


if __name__ == "__main__":
    main()
