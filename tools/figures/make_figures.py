#!/usr/bin/env python3
"""The figure set of docs/figures/: the paper's figures redone on small point sets.

Each entry of FIGURES is a small hand-made point set (or a named fixture) in
which one rule of Mencl & Müller visibly decides, with the paper's labels for
its points where the paper names them. For each, this script
  1. writes the points to docs/figures/inputs/NAME.xyz (the committed inputs),
  2. reconstructs them with the trace (`sdg reconstruct … --trace`),
  3. finds the decision to show: the first trace line of the figure's rule
     (and step), or of the element the figure names,
  4. with --render, draws it with `sdg render IN --decision LINE --label …`
     into docs/figures/NAME.png,
  5. takes the `sdg explain` excerpt: the summary line of the element and the
     line of that decision, with its deciding number.
docs/figures/README.md carries each excerpt between `<!-- excerpt NAME -->`
and `<!-- /excerpt -->`. --write replaces them with the program's output;
--check (the CTest, label docs) fails when one differs.

Usage: make_figures.py SDG SOURCE_DIR (--check | --write) [--render]
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile


def crown(k, radius=1.0, height=0.0):
    return [(radius * math.cos(2 * math.pi * i / k), radius * math.sin(2 * math.pi * i / k), height) for i in range(k)]


def dented_24gon():
    """A regular 24-gon with one vertex pulled in: every angle >= 135°, one turn the other way."""
    return [((0.95 if k == 0 else 1.0) * math.cos(2 * math.pi * k / 24),
             (0.95 if k == 0 else 1.0) * math.sin(2 * math.pi * k / 24), 0.0) for k in range(24)]


def staggered_rows():
    """Three staggered rows of five: the EMST runs along the rows and leaves some row ends as leaves."""
    return [(0.5 * i + (0.22 if j % 2 else 0), 0.45 * j + 0.03 * ((i * 7) % 3 - 1), 0.0)
            for j in range(3) for i in range(5)]


def two_paths_and_a_bridge():
    """Paths A (0-4) and B (5-9) on one line with a gap of 0.45; a short bridge (10-12) above it."""
    return ([(0.25 * i, 0, 0) for i in range(5)] + [(1.45 + 0.25 * i, 0, 0) for i in range(5)] +
            [(1.0, 0.3, 0), (1.225, 0.3, 0), (1.45, 0.3, 0)])


def ladder():
    """Two parallel rows of five: every row edge finds its associated edge across (Figure 8)."""
    return [(0.4 * i, 0, 0) for i in range(5)] + [(0.4 * i, 0.7, 0) for i in range(5)]


def roof_fan(left, right, ridge):
    """Figure 12's ridge with more flank points: a on the ridge (-r, 0, 0) a (r, 0, 0), flank points at
    (x, 1, -1.5) for x in `left` and (x, -1, -1.5) for x in `right`."""
    return ([(0, 0, 0), (-ridge, 0, 0), (ridge, 0, 0)] + [(x, 1, -1.5) for x in left] +
            [(x, -1, -1.5) for x in right])


def two_squares():
    return [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (10, 0, 0), (11, 0, 0), (10, 1, 0), (11, 1, 0)]


def two_rings():
    """Two coplanar regular 12-gons of radius 1, centres 3 apart: rings side by side (Rule 4)."""
    return crown(12) + [(x + 3, y, z) for x, y, z in crown(12)]


# Small sets picked from a search over random 7-14 point patches (rounded to
# 0.01) in which the rule decides, then kept as they are.
PLANE_7 = [(0.29, 0.33, 0.01), (0.98, 1.83, 0.03), (2.59, 0.83, 0.03), (1.7, 1.66, -0.02), (1.64, 0.88, -0.01),
           (1.18, 0.83, -0.04), (0.43, 0.62, 0.02)]
PLANE_7B = [(1.1, 1.21, -0.03), (0.96, 0.95, 0.05), (1.31, 1.67, -0.01), (2.6, 0.33, 0.04), (1.12, 0.8, -0.04),
            (2.65, 1.17, 0.0), (0.76, 1.3, -0.04)]
PLANE_9 = [(0.37, 0.9, -0.03), (2.86, 1.26, -0.03), (0.89, 1.77, -0.03), (2.7, 0.24, 0.0), (2.29, 0.35, 0.05),
           (2.43, 0.34, -0.03), (1.1, 1.02, 0.03), (2.68, 1.51, 0.0), (2.15, 0.53, -0.02)]
BUMP_7 = [(1.29, 1.16, 0.56), (0.62, 1.63, 0.0), (2.47, 1.31, 0.0), (0.48, 1.04, 0.0), (0.98, 0.5, 0.29),
          (2.86, 1.99, 0.0), (0.13, 1.72, 0.0)]
BUMP_12 = [(2.84, 0.79, 0.0), (0.14, 1.64, 0.0), (0.28, 1.17, 0.0), (2.73, 0.43, 0.0), (0.26, 0.84, 0.0),
           (0.72, 1.1, 0.23), (0.18, 1.13, 0.0), (2.84, 1.26, 0.0), (1.75, 0.12, 0.1), (1.76, 0.1, 0.07),
           (0.66, 1.11, 0.17), (0.4, 0.84, 0.0)]
PLANE_14 = [(2.6, 1.71, 0.03), (1.36, 1.71, -0.03), (2.41, 0.95, 0.01), (0.56, 0.89, -0.04), (1.62, 1.78, 0.01),
            (1.79, 0.79, 0.0), (2.22, 1.3, 0.01), (2.5, 0.13, -0.05), (2.64, 1.2, 0.03), (0.98, 1.18, -0.03),
            (0.7, 0.59, -0.05), (0.25, 1.31, -0.01), (1.65, 1.86, -0.04), (0.76, 1.52, 0.0)]

# name, the paper's figure, what it shows, points (a list or a fixture path;
# `input` names a file shared by several figures), the decision (rule prefix
# and step, or an element "I,J": its refusal by a rule, else its addition),
# render options and labels.
FIGURES = [
    dict(name="fig02_step2_search_cone", paper="Figure 2", shows="Step 2",
         points=staggered_rows(), decision={"element": "2,3"}, render=["--new-only", "--view", "-90,90"],
         labels={}, explain=["--edge", "2", "3"]),
    dict(name="fig03a_rule01_overlaying_edges", paper="Figure 3(a)", shows="Rule 1",
         points=PLANE_7, decision={"rule": "rule01", "step": 6}, render=["--view", "-90,90"], labels={}),
    dict(name="fig03b_rule02_thin_triangle", paper="Figure 3(b)", shows="Rule 2",
         points=PLANE_7B, decision={"rule": "rule02", "step": 6}, render=["--view", "-90,90"], labels={},
         readings=["--reading", "rule02_point_range=all_beside"]),
    dict(name="fig06l_rule03_graph_clustering", paper="Figure 6 (left)", shows="Rule 3",
         points=two_squares(), decision={"rule": "rule03", "step": 4}, render=["--view", "-90,90"], labels={}),
    dict(name="fig06r_rule04_ring_clustering", paper="Figure 6 (right)", shows="Rule 4",
         points=two_rings(), decision={"rule": "rule04", "step": 4}, render=["--view", "-90,90"], labels={}),
    dict(name="fig07_rule05_path_connection", paper="Figure 7", shows="Rule 5",
         points=two_paths_and_a_bridge(), input="fig07_two_paths", decision={"rule": "rule05", "step": 5},
         render=["--view", "-90,90"],
         labels={}),
    dict(name="fig07_step5_joined", paper="Figure 7", shows="Step 5",
         points=two_paths_and_a_bridge(), input="fig07_two_paths", decision={"element": "4,5"},
         render=["--view", "-90,90"], labels={}),
    dict(name="fig08_step6_quadrilateral", paper="Figure 8", shows="Step 6",
         points=ladder(), decision={"element": "1,6"}, render=["--view", "-90,90"],
         labels={"0": "a", "1": "b", "5": "p", "6": "q"}),
    dict(name="fig08_rule07_search_space", paper="Figure 8", shows="Rule 7",
         points=two_paths_and_a_bridge(), input="fig07_two_paths", decision={"rule": "rule07", "step": 6},
         render=["--view", "-90,90"],
         labels={}),
    dict(name="fig08_rule06_quadrilateral", paper="Figure 8", shows="Rule 6",
         points=PLANE_9, decision={"rule": "rule06", "step": 6}, render=["--view", "-90,90"], labels={}),
    dict(name="fig10_rule11_overlaying_faces", paper="Figure 10", shows="Rule 11",
         points=BUMP_7, decision={"rule": "rule11", "step": 7},
         render=["--view", "-60,35", "--up", "z"], labels={}),
    dict(name="fig11_rule13_border", paper="Figure 11", shows="Rule 13",
         points="fixtures/ablation/fig11_plane_with_hole.xyz", decision={"element": "0,1,2"},
         render=["--view", "-90,60", "--up", "z"],
         labels={}),
    dict(name="fig12_rule14_smoothness", paper="Figure 12", shows="Rule 14",
         points="fixtures/ablation/fig12_ridge.xyz", decision={"element": "0,3,4"}, mesh_too=True,
         render=["--view", "20,25", "--up", "z"],
         labels={"0": "a", "1": "b", "2": "c", "3": "d", "4": "e"}),
    dict(name="fig12_rule12_face_pair", paper="Figure 12", shows="Rule 12",
         points="fixtures/ablation/fig12_ridge.xyz", decision={"rule": "rule12", "step": 7},
         render=["--view", "20,25", "--up", "z"], labels={"0": "a", "1": "b", "2": "c", "3": "d", "4": "e"}),
    dict(name="fig13a_def5_five_edges", paper="Figure 13", shows="Definition 5",
         points=roof_fan([0], [-1.2, 1.2], 2.4), decision={"point": 0}, render=["--view", "30,55", "--up", "z"],
         labels={"0": "a"}),
    dict(name="fig13b_def5_six_edges", paper="Figure 13", shows="Definition 5",
         points=roof_fan([-1.1, 1.1], [-1.1, 1.1], 2.6), decision={"point": 0},
         render=["--view", "30,55", "--up", "z"],
         labels={"0": "a"}),
    dict(name="fig13c_def5_eight_edges", paper="Figure 13", shows="Definition 5",
         points=roof_fan([-2.2, 0, 2.2], [-2.2, 0, 2.2], 3.2), decision={"point": 0},
         render=["--view", "30,55", "--up", "z"], labels={"0": "a"}),
    dict(name="fig13d_rule14_rough_plane", paper="Figure 13", shows="Rule 14",
         points=PLANE_14, decision={"rule": "rule14", "step": 7}, render=["--view", "-90,90"], labels={},
         readings=["--reading", "def5_completion=every_triangle"]),
    dict(name="rule08_object", paper="", shows="Rule 8",
         points=BUMP_12, decision={"rule": "rule08", "step": 6}, render=["--view", "-90,90"], labels={},
         readings=["--reading", "step4_spike_objects=off"]),
    dict(name="def1_ring_turns", paper="", shows="Definition 1",
         points=dented_24gon(), decision={"rule": "def1_ring", "step": 3},
         render=["--view", "-90,90", "--around", "0", "--radius", "0.6"], labels={},
         explain=["--edge", "0", "1"]),
]

# Rules and definitions that decide in one of the figures above without a
# picture of their own: (what, the figure whose input shows it, the decision).
INDEX_EXTRA = [
    ("Rule 9", "fig10_rule11_overlaying_faces", {"rule": "rule09", "step": 7}),
    ("Definition 2", "fig07_step5_joined", {"rule": "def2_path", "step": 3, "verdict": "accepted"}),
    ("Definition 3", "fig06r_rule04_ring_clustering", {"rule": "rule04", "step": 4}),
    ("Definition 4", "fig08_step6_quadrilateral", {"rule": "def4", "step": 6}),
    ("Definition 5", "fig12_rule14_smoothness", {"rule": "rule14", "step": 7}),
    ("Definition 5", "fig13d_rule14_rough_plane", {"rule": "rule14", "step": 7}),
]
ORDER = ["Step 2"] + [f"Rule {k}" for k in range(1, 15)] + ["Step 5", "Step 6"] + [f"Definition {k}" for k in range(1, 6)]


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode not in (0, 1):
        raise SystemExit(f"{' '.join(cmd)}: exit {r.returncode}\n{r.stderr}")
    return r.stdout


def write_points(path, points):
    with open(path, "w") as f:
        for p in points:
            f.write(" ".join(f"{c:.6g}" for c in p) + "\n")


def decision_of(events, decision):
    """(trace line, event) of the figure's decision."""
    if "point" in decision:
        return None, None
    if "element" in decision:
        want = sorted(int(i) for i in decision["element"].split(","))
        chosen = None
        for line, e in enumerate(events, 1):
            if sorted(e["candidate"]) != want or e["rule"] == "face_exists":
                continue
            if e["verdict"] == "rejected" and re.match(r"(rule|def)\d", e["rule"]):
                return line, e
            chosen = chosen or (line, e)
        if chosen:
            return chosen
    else:
        for line, e in enumerate(events, 1):
            if (e["step"] == decision["step"] and e["rule"].startswith(decision["rule"]) and
                    e["verdict"] == decision.get("verdict", "rejected")):
                return line, e
    raise SystemExit(f"no decision {decision} in the trace")


def explain_args(fig, event):
    if "explain" in fig:
        return fig["explain"]
    if event is None:
        return ["--point", str(fig["decision"]["point"])]
    c = event["candidate"]
    if len(c) == 2:
        return ["--edge", str(c[0]), str(c[1])]
    if len(c) == 3:
        return ["--face", *map(str, c)]
    return ["--point", str(c[0])]


def excerpt(sdg, fig, work, src):
    """The explain excerpt of one figure (and the trace line), from a fresh run."""
    name = fig["name"]
    if isinstance(fig["points"], str):
        xyz = os.path.join(src, fig["points"])
        shown = fig["points"]
    else:
        xyz = os.path.join(src, "docs", "figures", "inputs", fig.get("input", name) + ".xyz")
        shown = "docs/figures/inputs/" + fig.get("input", name) + ".xyz"
    trace = os.path.join(work, name + ".jsonl")
    run([sdg, "reconstruct", xyz, "-o", os.path.join(work, name + ".off"), "--trace", trace, "--quiet",
         *fig.get("readings", [])])
    events = [json.loads(l) for l in open(trace)]
    line, event = decision_of(events, fig["decision"])
    args = explain_args(fig, event)
    out = run([sdg, "explain", trace, *args, "--points", xyz]).splitlines()
    wanted = [out[0]] + ([l for l in out if l.strip().startswith(f"[trace line {line}]")][:1] if line else out[1:2])
    if "rule03" in fig["decision"].get("rule", "") or fig["name"].startswith("fig06l"):
        wanted += [l for l in out if l.startswith("Rule 3 ") or l.startswith("  at ")]
    command = f"$ build/sdg explain trace.jsonl {' '.join(args)} --points {shown}"
    return xyz, line, "\n".join([command] + [l.rstrip() for l in wanted]), events


def render(sdg, fig, xyz, line, out_dir, work):
    pictures = os.path.join(work, fig["name"] + "-pictures")
    cmd = [sdg, "render", xyz, "-o", pictures, "--size", "720x540", "--index-labels"]
    cmd += ["--decision", str(line)] if line else ["--stage", "mesh"]
    for index, label in fig["labels"].items():
        cmd += ["--label", f"{index}={label}"]
    cmd += fig["render"] + fig.get("readings", [])
    png = run(cmd).split()[-1]
    shutil.copy(png, os.path.join(out_dir, fig["name"] + ".png"))
    if fig.get("mesh_too") and line:  # and the final mesh, as the decision left it
        cmd[cmd.index("--decision"):cmd.index("--decision") + 2] = ["--stage", "mesh"]
        png = run(cmd).split()[-1]
        shutil.copy(png, os.path.join(out_dir, fig["name"] + "_mesh.png"))


def main():
    sdg, src, mode = sys.argv[1], sys.argv[2], sys.argv[3]
    do_render = "--render" in sys.argv[4:]
    figures_dir = os.path.join(src, "docs", "figures")
    inputs = os.path.join(figures_dir, "inputs")
    doc_path = os.path.join(figures_dir, "README.md")
    doc = open(doc_path).read()
    failures = 0
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for fig in FIGURES:
            if not isinstance(fig["points"], str):
                path = os.path.join(inputs, fig.get("input", fig["name"]) + ".xyz")
                if mode == "--write":
                    os.makedirs(inputs, exist_ok=True)
                    write_points(path, fig["points"])
                else:
                    expected = os.path.join(work, fig["name"] + ".expected.xyz")
                    write_points(expected, fig["points"])
                    if open(expected).read() != open(path).read():
                        print(f"FAIL: {path} differs from the point set in make_figures.py")
                        failures += 1
            xyz, line, text, events = excerpt(sdg, fig, work, src)
            shown = (fig["points"] if isinstance(fig["points"], str)
                     else "docs/figures/inputs/" + fig.get("input", fig["name"]) + ".xyz")
            if line:
                rows.append((fig["shows"], fig["name"], shown, line, events[line - 1]))
            for what, name, decision in INDEX_EXTRA:
                if name == fig["name"]:
                    extra_line, extra = decision_of(events, decision)
                    rows.append((what, name, shown, extra_line, extra))
            block = re.compile(r"(<!-- excerpt %s -->\n```\n)(.*?)(\n```\n<!-- /excerpt -->)" % re.escape(fig["name"]), re.S)
            m = block.search(doc)
            if not m:
                print(f"FAIL: docs/figures/README.md has no excerpt block for {fig['name']}")
                failures += 1
                continue
            if mode == "--write":
                doc = doc[:m.start(2)] + text + doc[m.end(2):]
            elif m.group(2) != text:
                print(f"FAIL: the excerpt of {fig['name']} differs from the program's output:\n--- doc\n"
                      f"{m.group(2)}\n--- sdg\n{text}")
                failures += 1
            else:
                print(f"ok: {fig['name']} (trace line {line})")
            if do_render:
                render(sdg, fig, xyz, line, figures_dir, work)
        if do_render:  # Rule 10 decides nothing in the pipeline here: its scenario fixture, drawn the same way
            pictures = os.path.join(work, "rule10")
            png = run([sdg, "render", os.path.join(src, "fixtures", "scenarios", "rule10_piercing_triangle_rejects.json"),
                       "-o", pictures, "--size", "720x540", "--index-labels"]).split()[-1]
            shutil.copy(png, os.path.join(figures_dir, "rule10_piercing_triangle.png"))
    if mode == "--write":
        open(doc_path, "w").write(doc)
    failures += index(rows, os.path.join(src, "docs", "spec", "rules.md"), mode)
    sys.exit(1 if failures else 0)


def index(rows, rules_md, mode):
    """The table rule -> example -> trace line of docs/spec/rules.md, between <!-- index --> markers."""
    def rank(row):
        what = row[0].split(",")[0]
        return ORDER.index(what) if what in ORDER else len(ORDER)
    lines = ["| rule | example | input | trace line |", "|---|---|---|---|"]
    for what, name, shown, line, e in sorted(rows, key=rank):
        decided = "accepted" if e["verdict"] == "accepted" else "deleted" if e["step"] == 4 else "refused"
        witness = f", witness {e['witness_kind']}" if e.get("witness_kind") and e["witness_kind"] != "rings" else ""
        lines.append(f"| {what} | [{name}](../figures/README.md) | `{shown}` | {line}: Step {e['step']}, "
                     f"`{e['rule']}` {decided} {' '.join(map(str, e['candidate'][:6]))}"
                     f"{' …' if len(e['candidate']) > 6 else ''}{witness} |")
    lines.append("| Rule 10 | [rule10_piercing_triangle](../figures/README.md) | "
                 "`fixtures/scenarios/rule10_piercing_triangle_rejects.json` | a scenario (no pipeline run decides by "
                 "Rule 10 here) |")
    table = "\n".join(lines)
    text = open(rules_md).read()
    m = re.search(r"(<!-- index -->\n)(.*?)(\n<!-- /index -->)", text, re.S)
    if not m:
        print("FAIL: docs/spec/rules.md has no <!-- index --> block")
        return 1
    if mode == "--write":
        open(rules_md, "w").write(text[:m.start(2)] + table + text[m.end(2):])
        return 0
    if m.group(2) != table:
        print(f"FAIL: the index in docs/spec/rules.md differs:\n--- doc\n{m.group(2)}\n--- sdg\n{table}")
        return 1
    print("ok: the index rule -> example -> trace line in docs/spec/rules.md")
    return 0


if __name__ == "__main__":
    main()
