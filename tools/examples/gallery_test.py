#!/usr/bin/env python3
"""The numbers in the captions of docs/gallery.md's Pictures section against
sdg's runs of the examples they name (CTest label docs): the cup's rings,
paths and stage edges, the linked tori's objects and pieces, the legacy
failures' loops and bow-ties and that `paper` closes them. Fails when a
caption and the output disagree.
Usage: gallery_test.py SOURCE_DIR BUILD_DIR
"""
import json
import os
import re
import subprocess
import sys
import tempfile

source, build = sys.argv[1:3]
doc = open(os.path.join(source, "docs", "gallery.md"), encoding="utf-8").read()
doc = doc[doc.index("## Pictures"):doc.index("## The mask")]
work = tempfile.mkdtemp(prefix="gallery-")
rows = {}
for line in open(os.path.join(source, "tools", "examples", "examples.tsv"), encoding="utf-8"):
    if not line.startswith("#"):
        f = line.rstrip("\n").split("\t")
        rows[f[0]] = f
failures = 0


def check(what, said, got):
    global failures
    if said != got:
        failures += 1
        print(f"FAIL: {what}: the gallery says {said}, the output gives {got}")
    else:
        print(f"ok: {what}: {got}")


def said(pattern):
    m = re.search(pattern, doc, re.S)
    if not m:
        global failures
        failures += 1
        print(f"FAIL: the gallery no longer says {pattern!r}")
        return None
    return [int(g.replace(",", "")) for g in m.groups()]


def run(name, *args):
    _, shape, count, seed = rows[name][:4]
    xyz = f"{work}/{name}.xyz"
    sample = [f"{build}/sdg-sample", shape, count] + ([] if shape.startswith("even-") else ["--seed", seed])
    subprocess.run(sample + ["-o", xyz], check=True, capture_output=True)
    trace = f"{work}/{name}{len(args)}.jsonl"
    out = subprocess.run([f"{build}/sdg", "reconstruct", xyz, "-o", f"{work}/{name}.off", "--trace", trace, "--quiet",
                          *args], capture_output=True, text=True).stdout
    summary = {
        "edges": {int(k): int(n) for k, n in re.findall(r"SDG\((\d)\): (\d+) edges", out)},
        "objects": int(re.search(r"objects after Step 4: (\d+)", out).group(1)),
    }
    m = re.search(r"mesh: (\d+) faces, (\d+) piece\(s\), (\d+) boundary loop\(s\), (\d+) bow-tie", out)
    summary["faces"], summary["pieces"], summary["loops"], summary["bowties"] = map(int, m.groups())
    summary["trace"] = [json.loads(l) for l in open(trace, encoding="utf-8")]
    return summary


cup = run("cup-pd-sparse")
step3 = [e for e in cup["trace"] if e["step"] == 3]
rings = sum(e["rule"] == "def1_ring" for e in step3)
paths = [e for e in step3 if e["rule"] == "def2_path"]
check("cup: rings, paths (text)", said(r"\*\*(\d+) rings\*\*: SDG\(3\) has (\d+) paths"), [rings, len(paths)])
check("cup: rings, paths (caption)", said(r"SDG\(3\) rings, paths: (\d+) rings, (\d+) paths"), [rings, len(paths)])
check("cup: closed paths (none)", 0, sum(e.get("note") == "a closed path" for e in paths))
e = cup["edges"]
check("cup: SDG(2) .. SDG(5) edges", said(r"\((\d+) edges in SDG\(2\) to SDG\(5\)\)") * 4, [e[2], e[3], e[4], e[5]])
check("cup: Step 4 deletes no edge", 0, sum(x["step"] == 4 and x["verdict"] == "rejected" for x in cup["trace"]))
check("cup: Step 6 adds", said(r"Step 6 adds (\d+)\.") + said(r"SDG\(6\) quadrilaterals: (\d+) new edges"),
      [e[6] - e[5]] * 2)
check("cup: mesh faces, loops", said(r"mesh: (\d+) faces, (\d+) loop \(the rim\)"), [cup["faces"], cup["loops"]])

tori = run("even-linked-tori")
check("linked tori: points, objects after Step 4, closed tori, faces",
      said(r"`even-linked-tori`, (\d+) points; defaults, `paper`, `clustering_factormax` = 3\): Step 4 leaves "
           r"(\d+) object, the mesh is (\d+) closed tori of genus 1, (\d+) faces"),
      [int(rows["even-linked-tori"][2]), tori["objects"], tori["pieces"] if tori["loops"] == 0 else -1, tori["faces"]])

cube_legacy, cube_paper = run("cube-pd", "--profile", "legacy"), run("cube-pd")
check("cube-pd: legacy boundary loops", said(r"`cube-pd`, (\d+) boundary loops along the edges"), [cube_legacy["loops"]])
check("cube-pd: closed under paper", 0, cube_paper["loops"])
torus_legacy, torus_paper = run("torus-pd-sparse", "--profile", "legacy"), run("torus-pd-sparse")
check("torus-pd-sparse: legacy loops, bow-ties", said(r"Step 6 chords: (\d+) loops, (\d+) bow-ties"),
      [torus_legacy["loops"], torus_legacy["bowties"]])
check("torus-pd-sparse: closed under paper", [0, 0], [torus_paper["loops"], torus_paper["bowties"]])
joined = run("linked-tori-pd")
check("linked-tori-pd: joined (one piece) under paper", 1, joined["pieces"])

print(f"{failures} failure(s)" if failures else "the gallery's captions agree with the runs")
sys.exit(1 if failures else 0)
