#!/usr/bin/env python3
"""The rule-ablation table of docs/spec/rules.md: every shape reconstructed
with the default rule set and with each rule (or definition) disabled, the
mesh certified by `sdg verify --json`, and the topology compared with the
shape's true one.

Usage: tools/ablation/ablation_table.py SDG OUT_DIR SHAPE=POINTS:COMPONENTS:LOOPS:GENERA:ORIENTABLE ...
  GENERA: per component, sorted, comma separated ("-" for a non-orientable one)
Prints the markdown table; the meshes and certificates stay in OUT_DIR.
"""
import json
import os
import subprocess
import sys

# The rule sets: one disabled entry each, with what it cannot run without
# (rule14 needs def5 and rule09; rule04 needs def3).
ABLATIONS = [
    ("default", []),
    ("rule01", ["rule01"]), ("rule02", ["rule02"]), ("rule03", ["rule03"]), ("rule04", ["rule04"]),
    ("rule06", ["rule06"]), ("rule07", ["rule07"]), ("rule08", ["rule08"]),
    ("rule09", ["rule09", "rule14"]), ("rule10", ["rule10"]), ("rule11", ["rule11"]),
    ("rule12", ["rule12"]), ("rule13", ["rule13"]), ("rule14", ["rule14"]),
    ("def1", ["def1"]), ("def2", ["def2"]),
]


def summary(cert, truth):
    """'ok' when valid with the true topology, else what differs."""
    topo = cert["topology"]
    comps = topo["per_component"]
    genera = sorted("-" if not c["orientable"] else "?" if c["genus"] is None else str(c["genus"]) for c in comps)
    parts = []
    if topo["components"] != truth["components"]:
        parts.append("%d objects" % topo["components"])
    if topo["boundary_loops"] != truth["loops"]:
        parts.append("%d holes" % topo["boundary_loops"] if truth["loops"] == 0 else "%d loops" % topo["boundary_loops"])
    if topo["components"] == truth["components"] and genera != truth["genera"]:
        parts.append("genus " + ",".join(genera))
    for v in cert["violations"]:
        name = {"interpolation_missing_point": "points left out", "face_intersection": "intersections",
                "non_manifold_edge": "non-manifold edges", "non_manifold_vertex": "non-manifold vertices",
                "thin_triangle": "thin triangles", "overlaying_face": "overlaying faces"}.get(
                    v["check"], v["check"].replace("_", " "))
        parts.append("%d %s" % (v["count"], name))
    return "ok" if not parts else ", ".join(parts)


def main():
    sdg, out = sys.argv[1], sys.argv[2]
    shapes = []
    for arg in sys.argv[3:]:
        name, spec = arg.split("=", 1)
        points, comps, loops, genera, orientable = spec.split(":")
        shapes.append((name, points, {"components": int(comps), "loops": int(loops),
                                      "genera": sorted(genera.split(","))}))
    os.makedirs(out, exist_ok=True)
    rows, refusals = {}, {}
    for name, points, truth in shapes:
        default_faces = None
        for label, disabled in ABLATIONS:
            mesh = os.path.join(out, "%s_%s.obj" % (name, label))
            cert = os.path.join(out, "%s_%s.json" % (name, label))
            trace = os.path.join(out, "%s_%s.jsonl" % (name, label))
            args = [sdg, "reconstruct", points, "-o", mesh]
            if label == "default":
                args += ["--trace", trace]
            for d in disabled:
                args += ["--disable", d]
            subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
            subprocess.run([sdg, "verify", mesh, "--points", points, "--json", cert], stdout=subprocess.DEVNULL)
            with open(cert) as f:
                c = json.load(f)
            faces = c["mesh"]["faces"]
            if label == "default":
                default_faces = faces
                cell = "%s (%d faces)" % (summary(c, truth), faces)
                with open(trace) as f:
                    for line in f:
                        d = json.loads(line)
                        rule = d["rule"][:6] if d["rule"].startswith("rule") else d["rule"]
                        if d["verdict"] == "rejected" and rule.startswith("rule"):
                            refusals.setdefault(rule, {}).setdefault(name, 0)
                            refusals[rule][name] += 1
                os.remove(trace)
            elif faces == default_faces and summary(c, truth) == rows["default"][-1].split(" (")[0]:
                cell = "="
            else:
                cell = "%s (%+d faces)" % (summary(c, truth), faces - default_faces)
            rows.setdefault(label, []).append(cell)
    print("| disabled | " + " | ".join(name for name, _, _ in shapes) + " |")
    print("|---" * (len(shapes) + 1) + "|")
    for label, disabled in ABLATIONS:
        print("| %s | %s |" % (", ".join(disabled) or "— (default)", " | ".join(rows[label])))
    print()
    print("| rule | " + " | ".join(name for name, _, _ in shapes) + " |")
    print("|---" * (len(shapes) + 1) + "|")
    for rule in sorted(refusals):
        print("| %s | %s |" % (rule, " | ".join(str(refusals[rule].get(name, 0)) for name, _, _ in shapes)))


if __name__ == "__main__":
    main()
