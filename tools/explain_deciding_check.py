#!/usr/bin/env python3
"""The deciding numbers of `sdg explain` against an independent computation.

For the first refusal by RULE (a trace rule name prefix, e.g. rule02) in
Step STEP of TRACE, runs `sdg explain TRACE --edge|--face ... --points XYZ`,
finds the sentence of that trace line and its "QUANTITY = X° at ... REL Y°
(PARAMETER)", recomputes the quantity in doubles from the points (the
formulas of docs/spec/explain.md, "Deciding numbers"), and fails unless the
printed value agrees within 0.01°, the threshold is the parameter's default
and the value lies beyond it. Prints the sentence's number.
Usage: explain_deciding_check.py SDG TRACE XYZ RULE STEP
"""
import json
import math
import re
import subprocess
import sys

sdg, trace, xyz, rule, step = sys.argv[1:6]
step = int(step)
P = [list(map(float, l.split()[:3])) for l in open(xyz) if l.strip()]
DEFAULTS = {"edge_overlay_anglemin": 25, "thin_triangle_anglemin": 10, "overlay_anglemin": 45,
            "quadri_edge_anglemin": 20, "almost_parallel_classifier_anglemax": 30,
            "facepair_anglemin": 60, "edgepair_anglemax": 120}


def sub(a, b): return [a[i] - b[i] for i in range(3)]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def angle(u, v): return math.degrees(math.atan2(math.sqrt(dot(cross(u, v), cross(u, v))), dot(u, v)))
def dihedral(a, b, c, d):  # interior, at ab between abc and abd
    return angle(cross(sub(P[b], P[a]), sub(P[c], P[a])), cross(sub(P[b], P[a]), sub(P[d], P[a])))


def judged_edge(c): return (c[0], c[1]) if len(c) == 2 else (c[1], c[2])


def expected(e):
    """(quantity, value, relation, parameter) of the refusal e, computed here."""
    c, w = e["candidate"], e.get("witness", [])
    if e["rule"].startswith("rule01"):
        a, b = judged_edge(c)
        return "overlay_plane_angle", min(180 - dihedral(a, b, w[0], w[1]), 180 - dihedral(w[0], w[1], a, b)), "<", \
            "edge_overlay_anglemin"
    if e["rule"].startswith("rule02"):
        a, b = judged_edge(c)
        q = w[0]
        return "thin_angle", min(angle(sub(P[b], P[a]), sub(P[q], P[a])), angle(sub(P[a], P[b]), sub(P[q], P[b]))), \
            "<", "thin_triangle_anglemin"
    if e["rule"].startswith("rule06"):
        x = (set(c) & set(w)).pop()
        y = (set(c) - {x}).pop()
        z = (set(w) - {x}).pop()
        return "quadri_edge_angle", angle(sub(P[y], P[x]), sub(P[z], P[x])), "<", "quadri_edge_anglemin"
    if e["rule"] == "def4":
        alpha = angle(sub(P[c[1]], P[c[0]]), sub(P[w[1]], P[w[0]]))
        return "line_angle", min(alpha, 180 - alpha), ">=", "almost_parallel_classifier_anglemax"
    if e["rule"].startswith("rule11"):
        t, q = c, w[0]
        values = [dihedral(t[k], t[(k + 1) % 3], t[(k + 2) % 3], q) for k in range(3)]
        return "overlay_dihedral", min(values), "<=", "overlay_anglemin"
    if e["rule"].startswith("rule12"):
        shared = sorted(set(c) & set(w))
        z = (set(c) - set(shared)).pop()
        y = (set(w) - set(shared)).pop()
        return "fold_dihedral", dihedral(shared[0], shared[1], z, y), "<", "facepair_anglemin"
    if e["rule"].startswith("rule13"):
        p, a, b = c
        return "edge_pair_angle", angle(sub(P[a], P[p]), sub(P[b], P[p])), ">", "edgepair_anglemax"
    raise SystemExit(f"no formula for {e['rule']}")


events = [json.loads(l) for l in open(trace)]
lines = [i + 1 for i, e in enumerate(events) if e["step"] == step and e["rule"].startswith(rule)
         and e["verdict"] == "rejected"]
if not lines:
    print(f"FAIL: no Step {step} refusal by {rule} in {trace}")
    sys.exit(1)
line = lines[0]
e = events[line - 1]
what = ["--edge"] if len(e["candidate"]) == 2 else ["--face"]
out = subprocess.run([sdg, "explain", trace, *what, *map(str, e["candidate"]), "--points", xyz],
                     capture_output=True, text=True, check=True).stdout
sentence = next((l for l in out.splitlines() if f"[trace line {line}]" in l), None)
if sentence is None:
    print(f"FAIL: explain does not tell trace line {line}:\n{out}")
    sys.exit(1)
quantity, value, relation, parameter = expected(e)
m = re.search(re.escape(quantity) + r" = ([0-9.e+-]+)° at ([0-9–]+) (<=|<|>=|>) ([0-9.]+)° \((\w+)\)", sentence)
if not m:
    print(f"FAIL: no '{quantity} = X° at I {relation} Y° ({parameter})' in:\n  {sentence}")
    sys.exit(1)
said, at, said_relation, threshold, said_parameter = m.groups()
problems = []
if abs(float(said) - value) > 0.01:
    problems.append(f"value {said}°, computed here {value:.4f}°")
if said_relation != relation or said_parameter != parameter or float(threshold) != DEFAULTS[parameter]:
    problems.append(f"threshold {said_relation} {threshold}° ({said_parameter}), expected {relation} "
                    f"{DEFAULTS[parameter]}° ({parameter})")
beyond = {"<": value < DEFAULTS[parameter], "<=": value <= DEFAULTS[parameter], ">": value > DEFAULTS[parameter],
          ">=": value >= DEFAULTS[parameter]}
if not beyond[relation]:
    problems.append(f"the value {value:.4f}° is not {relation} {DEFAULTS[parameter]}°")
if problems:
    print(f"FAIL: trace line {line} ({e['rule']}): " + "; ".join(problems) + f"\n  {sentence}")
    sys.exit(1)
print(f"trace line {line} ({e['rule']}, Step {step}): {m.group(0)} (computed here {value:.4f}°)")
