"""Reader of planner_node ~record files (JSON Lines), shared by the Python checkers.

A record file holds one line per planning step ({"t": ..., "robot": ..., ...}) and, once the
planner has finished, one final status line without "t" ({"done": true, ...}: the
/dtpp/planner_status JSON). A file may be read while the planner writes it: a line that is not
(yet) a complete JSON object is skipped, and a file that does not exist yet reads as empty.
Import it as the checkers import dtpp_rviz: sys.path gets <package>/scripts.
"""
import json


def read_lines(path):
    """Every complete JSON object of the file, in file order ([] if it cannot be read)."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError:
        return []
    out = []
    for line in text.split("\n"):
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except ValueError:
            continue
    return out


def is_step(record):
    """True for a step line, False for the final status line (or anything else)."""
    return isinstance(record, dict) and "t" in record


def step_records(path, max_t=None):
    """The step lines of the file (the final status line left out), those with t <= max_t only
    when max_t is given."""
    return [r for r in read_lines(path) if is_step(r) and (max_t is None or r["t"] <= max_t)]


def last_step_record(path):
    """The last complete step line, or None if there is none yet."""
    steps = step_records(path)
    return steps[-1] if steps else None


def final_status(path):
    """The planner's final status line ({"done": true, ...}) if it has finished, else None."""
    for r in reversed(read_lines(path)):
        if not is_step(r) and isinstance(r, dict) and r.get("done") is True:
            return r
    return None
