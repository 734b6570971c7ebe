#!/usr/bin/env python3
"""docs/course.md's blocks run as written (CTest label docs).

Every ```console block of the worksheet is run in one fresh folder (with
build/ the build directory and fixtures/ the source's): each "$ " line is a
bash command; the lines after it, up to the next "$ ", must appear in its
output (stdout and stderr) in that order, a line ending in "…" as a prefix,
a line "…" skipping any. A command that fails fails the test.
Usage: course_test.py SOURCE_DIR BUILD_DIR
"""
import os
import re
import subprocess
import sys
import tempfile

source, build = (os.path.abspath(a) for a in sys.argv[1:3])
doc = open(os.path.join(source, "docs", "course.md"), encoding="utf-8").read()
work = tempfile.mkdtemp(prefix="course-")
os.symlink(build, os.path.join(work, "build"))
os.symlink(os.path.join(source, "fixtures"), os.path.join(work, "fixtures"))
failures = commands = 0
for block in re.findall(r"```console\n(.*?)```", doc, re.S):
    steps = []
    for line in block.splitlines():
        if line.startswith("$ "):
            steps.append((line[2:], []))
        elif steps:
            steps[-1][1].append(line)
    for command, expected in steps:
        commands += 1
        r = subprocess.run(["bash", "-c", command], cwd=work, capture_output=True, text=True)
        out = (r.stdout + r.stderr).splitlines()
        if r.returncode not in (0, 1) or (r.returncode == 1 and " diff " not in f" {command} "):
            print(f"FAIL: $ {command}: exit status {r.returncode}\n  " + "\n  ".join(out[-5:]))
            failures += 1
            continue
        at, missing = 0, None
        for line in expected:
            if line.strip() == "…":
                continue
            prefix = line.endswith("…")
            want = line[:-1].rstrip() if prefix else line
            while at < len(out) and not (out[at].startswith(want) if prefix else out[at] == line):
                at += 1
            if at == len(out):
                missing = line
                break
            at += 1
        if missing is not None:
            print(f"FAIL: $ {command}: this line is not in the output (in order):\n  {missing}\n  output:\n    "
                  + "\n    ".join(out[:12]))
            failures += 1
        else:
            print(f"ok: $ {command} ({len([l for l in expected if l.strip() != '…'])} lines as shown)")
if commands < 10:
    print(f"FAIL: only {commands} commands in the worksheet")
    failures += 1
print(f"{failures} failure(s)" if failures else f"all {commands} commands of the worksheet as shown")
sys.exit(1 if failures else 0)
