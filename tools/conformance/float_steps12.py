#!/usr/bin/python3
"""A second implementation of Steps 1 and 2 of Mencl & Mueller, deliberately
unlike sdg: double precision throughout (NumPy), SciPy's Qhull Delaunay and
minimum spanning tree, SciPy kd-trees, and its own tie orders (input index
instead of sdg's lexicographic order of the coordinates). It is the worked
example of the conformance kit (docs/spec/conformance.md): on generic inputs
`sdg conform` finds it identical to sdg, and on ties and near-degenerate
inputs it names the first edge where it departs and why sdg decided otherwise.

Readings: the legacy reading set (docs/spec/step1.md, step2.md, rule01.md,
rule02.md): Step 2 visits the leaves shortest leaf edge first, searches a cone
of full opening leaf_search_cone_angle around the outward continuation of the
leaf edge within leaf_srch_len_factmax times its length, tries only the closest
cone point, and adds it when Rule 1 (no overlaying edge, planes' angle at
either edge below edge_overlay_anglemin) and Rule 2 (no point beside the edge
at an angle below thin_triangle_anglemin) hold.

Usage: float_steps12.py POINTS.xyz OUTDIR [--param NAME=VALUE]...
Writes OUTDIR/sdg1.obj, OUTDIR/sdg2.obj (docs/spec/fixtures.md) and
OUTDIR/readings.json (the reading set it implements)."""
import argparse
import json
import math
import os
import sys

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import minimum_spanning_tree
from scipy.spatial import Delaunay, QhullError, cKDTree

PARAMS = {  # sdg's defaults (sdg params)
    "leaf_search_cone_angle": 90.0,
    "leaf_srch_len_factmax": 2.0,
    "edge_overlay_anglemin": 25.0,
    "thin_triangle_anglemin": 10.0,
}


def read_points(path):
    """The first three columns of an .xyz file, as text (for the output) and as doubles."""
    rows = []
    with open(path) as f:
        for line in f:
            fields = line.split()
            if len(fields) >= 3 and not fields[0].startswith("#"):
                rows.append(fields[:3])
    return rows, np.array([[float(c) for c in r] for r in rows], dtype=float).reshape(-1, 3)


def emst(x):
    """Step 1: the minimum spanning tree of the Delaunay edges and the 8 nearest
    neighbours (Qhull needs a joggle on flat or cospherical input), by SciPy."""
    n = len(x)
    pairs = set()
    try:
        simplices = Delaunay(x).simplices
    except QhullError:
        try:
            simplices = Delaunay(x, qhull_options="QJ").simplices
        except QhullError:
            simplices = np.zeros((0, 4), dtype=int)
    for s in simplices:
        for i in range(len(s)):
            for j in range(i + 1, len(s)):
                a, b = int(s[i]), int(s[j])
                pairs.add((min(a, b), max(a, b)))
    k = min(9, n)
    _, nearest = cKDTree(x).query(x, k=k)
    for a in range(n):
        for b in nearest[a][1:]:
            pairs.add((min(a, int(b)), max(a, int(b))))
    e = np.array(sorted(pairs), dtype=int)
    w = np.linalg.norm(x[e[:, 0]] - x[e[:, 1]], axis=1)
    tree = minimum_spanning_tree(coo_matrix((w, (e[:, 0], e[:, 1])), shape=(n, n))).tocoo()
    return sorted((min(a, b), max(a, b)) for a, b in zip(tree.row.tolist(), tree.col.tolist()))


def interior_dihedral(a, b, c, d):
    """The interior dihedral angle at ab of the tetrahedron abcd, in degrees."""
    u = (b - a) / np.linalg.norm(b - a)
    vc = (c - a) - np.dot(c - a, u) * u
    vd = (d - a) - np.dot(d - a, u) * u
    cos = np.dot(vc, vd) / (np.linalg.norm(vc) * np.linalg.norm(vd))
    return math.degrees(math.acos(max(-1.0, min(1.0, cos))))


def overlay_violation(a, b, c, d, theta):
    """Rule 1 on one pair of edges without a common point."""
    u, v, w = b - a, d - c, a - c
    n = np.cross(u, v)
    if np.dot(n, n) == 0.0:  # parallel: only a collinear stretch in common overlays
        if np.dot(np.cross(w, u), np.cross(w, u)) != 0.0:
            return False
        tc, td, uu = np.dot(c - a, u), np.dot(d - a, u), np.dot(u, u)
        return max(0.0, min(tc, td)) < min(uu, max(tc, td))
    uu, uv, vv, uw, vw = np.dot(u, u), np.dot(u, v), np.dot(v, v), np.dot(u, w), np.dot(v, w)
    denom = uu * vv - uv * uv
    s, t = (uv * vw - vv * uw) / denom, (uu * vw - uv * uw) / denom
    if not (0.0 < s < 1.0 and 0.0 < t < 1.0):
        return False
    return interior_dihedral(a, b, c, d) > 180.0 - theta or interior_dihedral(c, d, a, b) > 180.0 - theta


class Rule1:
    """Overlaying edges against the current graph: SDG(1)'s edges through a kd-tree of
    their midpoints, the few edges Step 2 adds one by one."""

    def __init__(self, x, edges, theta):
        self.x, self.theta = x, theta
        self.base = np.array(edges, dtype=int).reshape(-1, 2)
        mid = (x[self.base[:, 0]] + x[self.base[:, 1]]) / 2 if len(self.base) else np.zeros((0, 3))
        self.longest = float(np.max(np.linalg.norm(x[self.base[:, 0]] - x[self.base[:, 1]], axis=1))) if len(self.base) else 0.0
        self.tree = cKDTree(mid) if len(self.base) else None
        self.added = []
        self.reach = math.tan(math.radians(theta)) / 2 if theta < 90 else math.inf

    def add(self, a, b):
        self.added.append((a, b))

    def witness(self, a, b):
        x = self.x
        length = float(np.linalg.norm(x[b] - x[a]))
        near = []
        if self.tree is not None:
            if math.isinf(self.reach):
                near = range(len(self.base))
            else:
                r = (length + self.longest) / 2 + self.reach * max(length, self.longest) + 1e-9 * (1 + length)
                near = self.tree.query_ball_point((x[a] + x[b]) / 2, r)
        candidates = [tuple(self.base[i]) for i in near] + self.added
        for c, d in sorted(candidates):
            if len({a, b, c, d}) == 4 and overlay_violation(x[a], x[b], x[c], x[d], self.theta):
                return (c, d)
        return None


def rule2_witness(x, tree, a, b, theta):
    """A point beside ab (projecting strictly inside it) at an angle below theta at a or b."""
    length = float(np.linalg.norm(x[b] - x[a]))
    r = length / 2 + length * math.tan(math.radians(min(theta, 89.0))) * (1 + 1e-9) if theta < 90 else math.inf
    near = tree.query_ball_point((x[a] + x[b]) / 2, r) if not math.isinf(r) else range(len(x))
    cos_theta = math.cos(math.radians(theta))
    for p in sorted(near):
        if p in (a, b):
            continue
        pa, pb, ab = x[p] - x[a], x[p] - x[b], x[b] - x[a]
        if np.dot(pa, ab) <= 0 or np.dot(pb, -ab) <= 0:
            continue
        cos_a = np.dot(pa, ab) / (np.linalg.norm(pa) * length)
        cos_b = np.dot(pb, -ab) / (np.linalg.norm(pb) * length)
        if cos_a > cos_theta or cos_b > cos_theta:
            return p
    return None


def leaf_extension(x, sdg1, params):
    """Step 2: the edges added at the leaves of SDG(1)."""
    n = len(x)
    neighbours = [[] for _ in range(n)]
    for a, b in sdg1:
        neighbours[a].append(b)
        neighbours[b].append(a)
    degree = [len(v) for v in neighbours]
    leaf_length = {p: float(np.linalg.norm(x[p] - x[neighbours[p][0]])) for p in range(n) if degree[p] == 1}
    tree = cKDTree(x)
    rule1 = Rule1(x, sdg1, params["edge_overlay_anglemin"])
    cos_half = math.cos(math.radians(params["leaf_search_cone_angle"] / 2))
    added = []
    for leaf in sorted(leaf_length, key=lambda p: (leaf_length[p], p)):
        if degree[leaf] != 1:
            continue
        axis = x[leaf] - x[neighbours[leaf][0]]
        bound = params["leaf_srch_len_factmax"] * leaf_length[leaf]
        best = None
        for p in tree.query_ball_point(x[leaf], bound):
            d = x[p] - x[leaf]
            dist = float(np.linalg.norm(d))
            if p == leaf or dist == 0.0 or dist > bound:
                continue
            if np.dot(axis, d) / (np.linalg.norm(axis) * dist) < cos_half:
                continue
            if best is None or (dist, p) < best:
                best = (dist, p)
        if best is None:
            continue
        p = best[1]
        if rule1.witness(leaf, p) is not None or rule2_witness(x, tree, leaf, p, params["thin_triangle_anglemin"]) is not None:
            continue
        added.append((min(leaf, p), max(leaf, p)))
        rule1.add(leaf, p)
        degree[leaf] += 1
        degree[p] += 1
    return sorted(added)


def write_stage(path, text_points, groups, index_of):
    """A stage in sdg's .obj form: every input point as 'v', edges 'l a b' (1-based) per group."""
    edges = sum(len(e) for _, e in groups)
    with open(path, "w") as f:
        f.write(f"# float_steps12 stage graph: {len(text_points)} vertices (input order), {edges} edges\n")
        for p in text_points:
            f.write("v " + " ".join(p) + "\n")
        for name, group in groups:
            f.write(f"g {name}\n")
            for a, b in sorted((min(index_of[a], index_of[b]), max(index_of[a], index_of[b])) for a, b in group):
                f.write(f"l {a + 1} {b + 1}\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("points")
    parser.add_argument("outdir")
    parser.add_argument("--param", action="append", default=[], help="NAME=VALUE (one of %s)" % ", ".join(PARAMS))
    args = parser.parse_args()
    params = dict(PARAMS)
    for a in args.param:
        name, _, value = a.partition("=")
        if name not in params:
            sys.exit(f"float_steps12: unknown parameter {name}")
        params[name] = float(value)
    text, x_all = read_points(args.points)
    # Exact duplicates (same doubles) are one point, named by the first occurrence.
    _, first, inverse = np.unique(x_all, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first)
    keep = first[order]
    x = x_all[keep]
    index_of = [int(i) for i in keep]  # point of x -> input index
    sdg1 = emst(x)
    sdg2 = leaf_extension(x, sdg1, params)
    os.makedirs(args.outdir, exist_ok=True)
    write_stage(os.path.join(args.outdir, "sdg1.obj"), text, [("step1", sdg1)], index_of)
    write_stage(os.path.join(args.outdir, "sdg2.obj"), text, [("step1", sdg1), ("step2", sdg2)], index_of)
    with open(os.path.join(args.outdir, "readings.json"), "w") as f:
        json.dump({"profile": "legacy", "readings": {}}, f)
        f.write("\n")


if __name__ == "__main__":
    main()
