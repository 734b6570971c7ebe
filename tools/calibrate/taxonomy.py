#!/usr/bin/env python3
"""Failure taxonomy: for every hole, bow-tie vertex and unused point of a mesh,
the candidate triangles that would have repaired it and the rule that refused
each (with its witness and the trace's values), tallied per rule; over a corpus,
the tallies summed (docs/spec/readings.md, "Failure taxonomy").

  tools/calibrate/taxonomy.py MESH TRACE [--json OUT] [--list N]
  tools/calibrate/taxonomy.py --corpus EVAL_DIR [--config NAME ...] [--json OUT]

EVAL_DIR is an output folder of evaluate.py run with --trace (EVAL_DIR/CONFIG/INPUT/
{mesh.ply,trace.jsonl}). Candidate triangles, per defect:
  hole         every Step 7 edge pair (p; a, b) of the trace whose three points lie on
               the loop (or are points in no face with an edge to it) and whose triangle
               is not in the mesh: the triangles that would have closed it;
  bow-tie      every edge pair (v; x, y) with x and y on different fans of v: the
               triangles that would have joined the fans;
  unused point every edge pair with the point among its three.
A candidate never taken from the queue (no pair of its edges existed) is counted as
never_considered. The loops are those of docs/spec/mesh_counts.md (traced within a fan).
"""
import argparse, collections, json, os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_topology  # noqa: E402


def read_step7(trace_path):
    """{(p, a, b) with a < b: decision} for Step 7's edge pairs; the first decision wins."""
    out = {}
    with open(trace_path) as f:
        for line in f:
            d = json.loads(line)
            if d.get("step") != 7 or len(d.get("candidate", [])) != 3:
                continue
            p, a, b = d["candidate"]
            key = (p,) + ((a, b) if a < b else (b, a))
            out.setdefault(key, d)
    return out


def boundary_loops(faces, fans):
    """Loops of edges with one face, traced within fans: lists of points."""
    edge_faces = collections.defaultdict(list)
    for i, f in enumerate(faces):
        for a, b in ((f[0], f[1]), (f[1], f[2]), (f[0], f[2])):
            edge_faces[mesh_topology.edge(a, b)].append(i)
    boundary = {e for e, l in edge_faces.items() if len(l) == 1}
    fan_of = {}
    for v, fs in fans.items():
        for k, fan in enumerate(fs):
            for i in fan:
                fan_of[(v, i)] = k
    loops, unvisited = [], set(boundary)
    while unvisited:
        start = min(unvisited)
        x, y = start
        loop = []
        while True:
            e = mesh_topology.edge(x, y)
            if e not in unvisited:
                break
            unvisited.discard(e)
            loop.append(x)
            face = edge_faces[e][0]
            k = fan_of[(y, face)]
            nxt = None
            for i in fans[y][k]:
                for z in faces[i]:
                    if z not in (x, y) and mesh_topology.edge(y, z) in unvisited:
                        nxt = z
            if nxt is None:
                loop.append(y)
                break
            x, y = y, nxt
        loops.append(loop)
    return loops


def analyse(mesh_path, trace_path, point_count=None):
    _, faces = mesh_topology.read_mesh(mesh_path)
    vertices, _ = mesh_topology.read_mesh(mesh_path)
    n = point_count or len(vertices)
    step7 = read_step7(trace_path)
    present = {tuple(sorted(f)) for f in faces}
    fans = mesh_topology.vertex_fans(faces)
    used = {v for f in faces for v in f}
    unused = [v for v in range(n) if v not in used]
    by_point = collections.defaultdict(list)
    for key in step7:
        for v in key:
            by_point[v].append(key)
    neighbours = collections.defaultdict(set)
    for (p, a, b) in step7:
        neighbours[p].update((a, b))
        neighbours[a].add(p)
        neighbours[b].add(p)
    defects = []

    def candidate(key):
        d = step7[key]
        return {"pair": list(key), "rule": d["rule"], "witness": d.get("witness"), "witness_kind": d.get("witness_kind"),
                "values": d.get("values", {})}

    for loop in boundary_loops(faces, fans):
        members = set(loop) | {u for v in loop for u in neighbours[v] if u not in used}
        cands = []
        for v in members:
            for key in by_point[v]:
                if set(key) <= members and tuple(sorted(key)) not in present and key[0] == v:
                    cands.append(candidate(key))
        defects.append({"kind": "hole", "points": loop, "candidates": cands})
    for v, fs in fans.items():
        if len(fs) < 2:
            continue
        side = {}
        for k, fan in enumerate(fs):
            for i in fan:
                for w in faces[i]:
                    if w != v:
                        side.setdefault(w, k)
        cands = []
        for key in by_point[v]:
            p, a, b = key
            if p == v and a in side and b in side and side[a] != side[b] and tuple(sorted(key)) not in present:
                cands.append(candidate(key))
        closed = []
        for fan in fs:
            count = collections.Counter(w for i in fan for w in faces[i] if w != v)
            closed.append(all(c == 2 for c in count.values()))
        defects.append({"kind": "bow-tie", "points": [v], "fans": [len(f) for f in fs], "closed_fans": closed,
                        "candidates": cands})
    for u in unused:
        cands = [candidate(key) for key in by_point[u]]
        defects.append({"kind": "unused point", "points": [u], "candidates": cands})
    return defects


def tally(defects):
    """{kind: {"defects": n, "candidates": Counter(rule), "dominant": Counter(rule)}}"""
    out = {}
    for d in defects:
        t = out.setdefault(d["kind"], {"defects": 0, "candidates": collections.Counter(), "dominant": collections.Counter()})
        t["defects"] += 1
        rules = collections.Counter(c["rule"] for c in d["candidates"])
        t["candidates"].update(rules)
        t["dominant"][rules.most_common(1)[0][0] if rules else "never_considered"] += 1
    return out


def merge(into, more):
    for kind, t in more.items():
        u = into.setdefault(kind, {"defects": 0, "candidates": collections.Counter(), "dominant": collections.Counter()})
        u["defects"] += t["defects"]
        u["candidates"].update(t["candidates"])
        u["dominant"].update(t["dominant"])


def print_tally(title, t):
    print(f"### {title}\n")
    print("| defect | count | refusals of its candidate triangles, by rule | defects by the rule refusing most of their candidates |")
    print("|---|---|---|---|")
    for kind in ("hole", "bow-tie", "unused point"):
        if kind not in t:
            continue
        x = t[kind]
        cand = ", ".join(f"{r} {c}" for r, c in x["candidates"].most_common())
        dom = ", ".join(f"{r} {c}" for r, c in x["dominant"].most_common())
        print(f"| {kind} | {x['defects']} | {cand or '-'} | {dom} |")
    print()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mesh", nargs="?")
    ap.add_argument("trace", nargs="?")
    ap.add_argument("--corpus", help="an evaluate.py output folder (run with --trace)")
    ap.add_argument("--config", action="append", default=[], help="configurations of the corpus to tally (default: all)")
    ap.add_argument("--json", help="write the defects and tallies as JSON")
    ap.add_argument("--list", type=int, default=0, help="print the first N candidates of every defect")
    args = ap.parse_args()
    report = {}
    if args.corpus:
        results = json.load(open(os.path.join(args.corpus, "results.json")))
        configs = args.config or sorted({r["config"] for r in results if r["config"] != "afsr"})
        for config in configs:
            total = {}
            for r in results:
                d = os.path.join(args.corpus, config, r["input"])
                if r["config"] != config or not os.path.exists(os.path.join(d, "trace.jsonl")):
                    continue
                defects = analyse(os.path.join(d, "mesh.ply"), os.path.join(d, "trace.jsonl"))
                merge(total, tally(defects))
            print_tally(f"{config} ({sum(1 for r in results if r['config'] == config)} inputs)", total)
            report[config] = {k: {"defects": v["defects"], "candidates": dict(v["candidates"]), "dominant": dict(v["dominant"])}
                              for k, v in total.items()}
    elif args.mesh and args.trace:
        defects = analyse(args.mesh, args.trace)
        t = tally(defects)
        print_tally(os.path.basename(args.mesh), t)
        for d in defects:
            if args.list:
                print(f"{d['kind']} at {d['points'][:12]}{' ...' if len(d['points']) > 12 else ''}:")
                for c in d["candidates"][:args.list]:
                    w = f" witness {c['witness_kind']} {c['witness']}" if c.get("witness") else ""
                    vals = ", ".join(f"{k} {v:.4g}" for k, v in c["values"].items() if isinstance(v, (int, float)))
                    print(f"  pair {c['pair']}: {c['rule']}{w} ({vals})")
        report = {"defects": defects}
    else:
        ap.error("give MESH TRACE or --corpus DIR")
    if args.json:
        json.dump(report, open(args.json, "w"), indent=1, default=dict)


if __name__ == "__main__":
    main()
