#!/usr/bin/env python3
"""Counts JUnit results (gtest and rostest) under a directory and prints 'N passed, N failed'.

Exit status 1 when any test failed or when no test ran at all."""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def count(root: Path):
    passed, failed, skipped, failures = 0, 0, 0, []
    for path in sorted(root.rglob("*.xml")):
        try:
            tree = ET.parse(path)
        except ET.ParseError:
            failed += 1
            failures.append(f"{path.name}: unreadable result file")
            continue
        for case in tree.getroot().iter("testcase"):
            name = f"{case.get('classname', '')}.{case.get('name', '')}"
            if case.find("failure") is not None or case.find("error") is not None:
                failed += 1
                failures.append(f"{path.name}: {name}")
            elif case.find("skipped") is not None or case.get("status") == "notrun":
                skipped += 1
            else:
                passed += 1
    return passed, failed, skipped, failures


def main():
    root = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    passed, failed, skipped, failures = count(root)
    for f in failures:
        print(f"FAILED: {f}")
    line = f"{passed} passed, {failed} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(line)
    sys.exit(1 if failed or passed == 0 else 0)


if __name__ == "__main__":
    main()
