#!/usr/bin/env python3
"""Every CTest test of the build has a label (so tools/test's -LE long and the
label summary place it) and a time limit (its TIMEOUT property: CTest's own
default is 10^7 s, and a hang must fail its test, not block CI).
Usage: suite_test.py CTEST BUILD_DIR"""
import json
import subprocess
import sys


def main():
    ctest, build = sys.argv[1], sys.argv[2]
    listing = subprocess.run([ctest, "--test-dir", build, "--show-only=json-v1"], check=True,
                             capture_output=True, text=True).stdout
    tests = json.loads(listing)["tests"]
    failures = 0
    for test in tests:
        properties = {p["name"]: p["value"] for p in test.get("properties", [])}
        missing = [p for p in ("LABELS", "TIMEOUT") if not properties.get(p)]
        if missing:
            print(f"FAIL: {test['name']}: no {' and no '.join(missing)}")
            failures += 1
    print(f"{len(tests)} tests, {failures} without a label or a time limit")
    return 1 if failures or not tests else 0


if __name__ == "__main__":
    sys.exit(main())
