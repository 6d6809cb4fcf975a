#!/usr/bin/env bash
# Runs one shell test and writes its JUnit result, so that `catkin_make run_tests` (test.sh's
# "N passed, N failed") counts it: one testcase, failed when the command exits non-zero, with
# the last 200 lines of its output.
# Usage: test/shell/junit_run.sh RESULT.xml NAME COMMAND [ARG...]
set -uo pipefail
xml=$1 name=$2
shift 2
mkdir -p "$(dirname "$xml")"
log=$(mktemp)
SECONDS=0
"$@" > "$log" 2>&1
rc=$?
elapsed=$SECONDS
tail -n 200 "$log"
/usr/bin/python3 - "$xml" "$name" "$rc" "$elapsed" "$log" <<'PY'
import sys
from xml.sax.saxutils import escape
xml, name, rc, elapsed, log = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5]
text = "".join(open(log, errors="replace").readlines()[-200:])
body = "" if rc == 0 else f'<failure message="exit status {rc}">{escape(text)}</failure>'
with open(xml, "w") as f:
    f.write(f'<?xml version="1.0"?>\n<testsuite name="{name}" tests="1" failures="{int(rc != 0)}" '
            f'errors="0" skipped="0">'
            f'<testcase classname="shell" name="{name}" time="{elapsed}">{body}'
            f'<system-out>{escape(text)}</system-out></testcase></testsuite>\n')
PY
rm -f "$log"
exit $rc
