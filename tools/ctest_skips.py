#!/usr/bin/env python3
"""Lists the tests a CTest run skipped and why (the last line of each one's
output), from the JUnit file of `ctest --output-junit`. Exit 0 when nothing was
skipped, or when something was and the run is not CI; exit 1 when CI=true and
a test was skipped (CI must run every test: a skip there is a lost test)."""
import os
import sys
import xml.etree.ElementTree as ET


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: ctest_skips.py JUNIT_XML")
    skipped = []
    for case in ET.parse(sys.argv[1]).getroot().iter("testcase"):
        if case.get("status") not in ("notrun", "disabled"):
            continue
        lines = [l.strip() for l in (case.findtext("system-out") or "").splitlines() if l.strip()]
        marker = case.find("skipped")
        why = lines[-1] if lines else (marker.get("message") if marker is not None else "no output")
        skipped.append((case.get("name"), why))
    if not skipped:
        print("tools/test: no test skipped")
        return 0
    print(f"tools/test: {len(skipped)} test(s) skipped:")
    for name, why in skipped:
        print(f"  {name}: {why}")
    if os.environ.get("CI") == "true":
        print("tools/test: CI=true, and under CI every test must run: failing the run")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
