#!/usr/bin/env python3
"""docs/tutorial.md against its own example (CTest label docs).

Regenerates the tutorial's example (tools/tutorial/example.sh) under the
default parameters and reading set and under --profile legacy, and fails when
a number the text quotes disagrees with the output:
  - the reconstruct block: every "SDG(k): N edges", the objects and mesh lines;
  - the numbers in the prose: edges per step, rings and paths of Step 3 (and
    that every ring is also a closed path), objects, Step 7's pair counts by
    rule, the legacy comparisons (Step 6 edges, common faces, Step 6's
    partner of the leaf edge 24-0);
  - every quoted `$ build/sdg explain|diff ...` block: the command is run and
    each quoted line must appear in its output in order (a line ending in
    "…" as a prefix, a line "…" skips).
Usage: tutorial_test.py SOURCE_DIR BUILD_DIR SDG_AFSR
"""
import json
import os
import re
import subprocess
import sys
import tempfile

source, build, afsr = sys.argv[1:4]
doc_path = os.path.join(source, "docs", "tutorial.md")
doc = open(doc_path, encoding="utf-8").read()
work = tempfile.mkdtemp(prefix="tutorial-")
failures = 0


def fail(msg):
    global failures
    failures += 1
    print("FAIL: " + msg)


def ok(msg):
    print("ok: " + msg)


def run(args, check=True):
    r = subprocess.run(args, capture_output=True, text=True, cwd=work)
    if check and r.returncode != 0:
        fail(f"{' '.join(args)}: exit status {r.returncode}: {r.stderr[-500:]}")
    return r.stdout


def number(text):
    return int(text.replace(",", ""))


def quoted(pattern, what):
    """The numbers the text says at PATTERN (a regex with groups), or None."""
    m = re.search(pattern, doc, re.S)
    if not m:
        fail(f"the tutorial no longer says {what!r} (pattern {pattern!r})")
        return None
    return [number(g) for g in m.groups()]


def agree(pattern, what, *expected):
    said = quoted(pattern, what)
    if said is None:
        return
    if said != list(expected):
        fail(f"{what}: the tutorial says {said}, the output gives {list(expected)}")
    else:
        ok(f"{what}: {said}")


subprocess.run(["bash", os.path.join(source, "tools", "tutorial", "example.sh"), build, work], check=True)
summary = open(os.path.join(work, "reconstruct.txt"), encoding="utf-8").read()
trace = [json.loads(line) for line in open(os.path.join(work, "trace.jsonl"), encoding="utf-8")]
sdg = os.path.abspath(os.path.join(build, "sdg"))
legacy_summary = run([sdg, "reconstruct", f"{work}/two.xyz", "-o", f"{work}/legacy.off", "--profile", "legacy",
                      "--trace", f"{work}/legacy.jsonl", "--quiet"])
legacy_trace = [json.loads(line) for line in open(f"{work}/legacy.jsonl", encoding="utf-8")]
run([os.path.abspath(afsr), "two.xyz", "afsr.off"])


def edges(text):
    return {int(k): int(n) for k, n in re.findall(r"SDG\((\d)\): (\d+) edges", text)}


def step7(text):
    line = re.search(r"^step 7: (\d+) edge pairs considered: (.*)$", text, re.M)
    counts = dict((k, int(v)) for k, v in re.findall(r"(\w+) (\d+)", line.group(2)))
    return int(line.group(1)), counts


e, le = edges(summary), edges(legacy_summary)

# The reconstruct block.
block = re.search(r"`reconstruct` prints one line per stage:\n\n```\n(.*?)```", doc, re.S)
if not block:
    fail("no reconstruct block")
else:
    said = edges(block.group(1))
    if said != e:
        fail(f"reconstruct block: the tutorial says {said}, reconstruct printed {e}")
    else:
        ok(f"reconstruct block: the edges of SDG(1..7) {said}")
    for key in ("objects after Step 4:", "mesh:"):
        out = [l for l in summary.splitlines() if l.startswith(key)]
        if not out or out[0] not in block.group(1).splitlines():
            fail(f"reconstruct block: the line {out[0] if out else key!r} is not quoted as printed")
        else:
            ok(f"reconstruct block: {out[0]}")

# Step by step.
points = sum(1 for _ in open(f"{work}/two.xyz"))
agree(r"SDG\(1\) is the EMST: ([\d,]+)\s+points, ([\d,]+) edges", "SDG(1): points and edges", points, e[1])
agree(r"The ([\d,]+) new edges\s+are blue", "Step 2: new edges", e[2] - e[1])
rings = [ev["candidate"] for ev in trace if ev["step"] == 3 and ev["rule"] == "def1_ring"]
paths = [ev for ev in trace if ev["step"] == 3 and ev["rule"] == "def2_path"]
agree(r"Here the trace has (\d+) rings", "Step 3: rings", len(rings))
sizes = sorted({len(r) for r in rings})
agree(r"circles\s+of (\d+) points", "Step 3: points of every ring", *sizes)
closed = {frozenset(p["candidate"]) for p in paths if p.get("note") == "a closed path"}
also = sum(frozenset(r) in closed for r in rings)
agree(r"Each of\s+the (\d+) rings is also a closed path", "Step 3: rings that are also closed paths", also)
agree(r"there are (\d+) paths in\s+all", "Step 3: paths", len(paths))
# "all around the hole" (the torus's axis is z, R = 1, r = 0.35): a ring around the hole keeps its
# height and its distance from the axis; one around the tube would not.
xyz = [list(map(float, l.split())) for l in open(f"{work}/two.xyz")]
around_hole = 0
for r in rings:
    zs = [xyz[i][2] for i in r]
    rs = [(xyz[i][0] ** 2 + xyz[i][1] ** 2) ** 0.5 for i in r]
    around_hole += max(zs) - min(zs) < 1e-3 and max(rs) - min(rs) < 1e-3 and max(rs) < 1.0
if "all around the hole" in doc and around_hole != len(rings):
    fail(f"Step 3: the tutorial says all rings go around the hole (inner side); {around_hole} of {len(rings)} do")
else:
    ok(f"Step 3: {around_hole} of {len(rings)} rings around the hole on the inner side of the tube")
objects = int(re.search(r"objects after Step 4: (\d+)", summary).group(1))
agree(r"the paper's \"objects\": (\d+) here", "Step 4: objects", objects)
agree(r"(\d+) new edges here", "Step 5: new edges", e[5] - e[4])
agree(r"This closes the wire frame: ([\d,]+) light-green edges \(Figure 9; ([\d,]+) under `--profile legacy`\)",
      "Step 6: new edges (paper, legacy)", e[6] - e[5], le[6] - le[5])
agree(r"Under `--profile legacy` Step 6 adds\s+([\d,]+) more edges, ([\d,]+) in SDG\(6\)",
      "legacy: more Step 6 edges, SDG(6)", le[6] - e[6], le[6])
faces = int(re.search(r"mesh: (\d+) faces", summary).group(1))
legacy_faces = int(re.search(r"mesh: (\d+) faces", legacy_summary).group(1))
common = run([sdg, "diff", f"{work}/two.off", f"{work}/legacy.off", "--points", f"{work}/two.xyz"], check=False)
common = int(re.search(r"(\d+) common", common).group(1))
agree(r"Both\s+meshes are closed and have ([\d,]+) faces; ([\d,]+) of those faces are the same",
      "legacy: faces, common faces", faces, common)
if legacy_faces != faces:
    fail(f"legacy: {legacy_faces} faces, the paper reading set {faces}: the tutorial says both have {faces}")
pairs, by = step7(summary)
agree(r"Here ([\d,]+) pairs were considered: ([\d,]+)\s+inserted, ([\d,]+) whose face was already there, "
      r"([\d,]+) refused by Rule 9 and ([\d,]+)\s+by Rule 12\.",
      "Step 7: pairs, inserted, already there, Rule 9, Rule 12",
      pairs, by.get("accepted", 0), by.get("face_exists", 0), by.get("rule09", 0), by.get("rule12", 0))
others = {k: v for k, v in by.items() if k not in ("accepted", "face_exists", "rule09", "rule12")}
if others:
    fail(f"Step 7: the tutorial names no other refusals, the run has {others}")
if "Rule 13 refuses none" in doc and by.get("rule13", 0):
    fail(f"Step 7: the tutorial says Rule 13 refuses none, it refused {by['rule13']}")
lpairs, lby = step7(legacy_summary)
agree(r"\(Under `--profile legacy` ([\d,]+) pairs:\s+([\d,]+) refused by Rule 13, ([\d,]+) by Rule 9, ([\d,]+) by Rule 12\.\)",
      "Step 7 under legacy: pairs, Rule 13, Rule 9, Rule 12",
      lpairs, lby.get("rule13", 0), lby.get("rule09", 0), lby.get("rule12", 0))
partner = [ev for ev in legacy_trace if ev["step"] == 6 and ev["verdict"] == "accepted"
           and sorted(ev["candidate"]) == [0, 1175] and "e = [24,0] and e1 = [1199,1175]" in ev.get("note", "")]
if "pair 24–0 with the nearest almost parallel\nedge instead, 1199–1175, and add the edge 1175–0" in doc.replace("\n", "\n"):
    if not partner:
        fail("legacy: Step 6 does not add 1175–0 from the quadrilateral of 24–0 and 1199–1175")
    else:
        ok("legacy: Step 6 adds 1175–0 from the quadrilateral of 24–0 and 1199–1175")
else:
    fail("the tutorial no longer says what legacy's Step 6 does with 24–0 (update this test)")

# The quoted commands and their outputs.
blocks = re.findall(r"```\n\$ (build/sdg (?:explain|diff) [^\n]*)\n(.*?)```", doc, re.S)
if len(blocks) < 3:
    fail(f"expected the explain --edge, explain --point and diff blocks, found {len(blocks)}")
for command, text in blocks:
    args = [sdg] + command.split()[1:]  # in the example's folder: trace.jsonl, two.xyz, two.off, afsr.off
    out = run(args, check=False).splitlines()
    at, bad = 0, None
    for line in text.splitlines():
        if line.strip() == "…":
            continue
        prefix = line.endswith("…")
        want = line[:-1].rstrip() if prefix else line
        while at < len(out) and not (out[at].startswith(want) if prefix else out[at] == line):
            at += 1
        if at == len(out):
            bad = line
            break
        at += 1
    if bad is not None:
        fail(f"$ {command}: the quoted line is not in the output (in order):\n  {bad}\n  output begins:\n    "
             + "\n    ".join(out[:8]))
    else:
        ok(f"$ {command}: {len(text.splitlines())} quoted lines as printed")
agree(r"there are (\d+) of them, of average\s+length", "Step 4: the edges of Nbhd(0)",
      int(re.search(r"the (\d+) edges of Nbhd", run([sdg, "explain", f"{work}/trace.jsonl", "--edge", "0", "1416"])).group(1)))

said = re.search(r"their lines make ([0-9.]+)°", doc)
quote = re.search(r"line_angle = ([0-9.]+)° at 1198–1199", doc)
if not said or not quote or said.group(1) != quote.group(1):
    fail("the prose's angle between the lines of 24–0 and 1198–1199 is not the quoted line_angle")
else:
    ok(f"the prose's line angle {said.group(1)}° is the quoted one")

print(f"{failures} failure(s)" if failures else "the tutorial agrees with its example")
sys.exit(1 if failures else 0)
