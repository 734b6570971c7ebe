"""Topology of a triangle mesh for the calibration tools: pieces, boundary
loops, bow-tie vertices, unused points, genus and orientability per piece,
counted after splitting every bow-tie vertex into one vertex per fan (the
definition of docs/spec/mesh_counts.md; the checker `sdg verify` is the
authority, this is a fast reimplementation for corpus tables)."""
import collections


def read_mesh(path):
    """Vertices (floats, display only) and faces (vertex index triples) of a .ply (ascii), .off or .obj file."""
    vertices, faces = [], []
    with open(path) as f:
        if path.endswith(".ply"):
            nv = nf = 0
            while True:
                words = f.readline().split()
                if not words:
                    continue
                if words[:2] == ["element", "vertex"]:
                    nv = int(words[2])
                if words[:2] == ["element", "face"]:
                    nf = int(words[2])
                if words[0] == "end_header":
                    break
            for _ in range(nv):
                vertices.append(tuple(map(float, f.readline().split()[:3])))
            for _ in range(nf):
                t = list(map(int, f.readline().split()))
                faces.append(tuple(t[1:4]))
        elif path.endswith(".off"):
            words = f.read().split()
            nv, nf, i = int(words[1]), int(words[2]), 4
            for _ in range(nv):
                vertices.append(tuple(map(float, words[i:i + 3])))
                i += 3
            for _ in range(nf):
                faces.append(tuple(map(int, words[i + 1:i + 4])))
                i += int(words[i]) + 1
        elif path.endswith(".obj"):
            for line in f:
                w = line.split()
                if w and w[0] == "v":
                    vertices.append(tuple(map(float, w[1:4])))
                elif w and w[0] == "f":
                    faces.append(tuple(int(x.split("/")[0]) - 1 for x in w[1:4]))
        else:
            raise ValueError("unknown mesh format: " + path)
    return vertices, faces


def edge(a, b):
    return (a, b) if a < b else (b, a)


class DisjointSets:
    def __init__(self):
        self.parent = {}

    def find(self, x):
        self.parent.setdefault(x, x)
        while self.parent[x] != x:
            self.parent[x] = self.parent[self.parent[x]]
            x = self.parent[x]
        return x

    def union(self, x, y):
        self.parent[self.find(x)] = self.find(y)


def vertex_fans(faces):
    """{v: [[face ids of one fan], ...]}: the faces at v joined through the edges at v."""
    at = collections.defaultdict(list)
    for i, f in enumerate(faces):
        for v in f:
            at[v].append(i)
    fans = {}
    for v, ids in at.items():
        ds = DisjointSets()
        by_edge = collections.defaultdict(list)
        for i in ids:
            ds.find(i)
            for w in faces[i]:
                if w != v:
                    by_edge[w].append(i)
        for same in by_edge.values():
            for i in same[1:]:
                ds.union(i, same[0])
        groups = collections.defaultdict(list)
        for i in ids:
            groups[ds.find(i)].append(i)
        fans[v] = sorted(groups.values())
    return fans


def topology(point_count, faces):
    """Counts of the mesh (dict): pieces, per-piece genus/orientability/loops, bow-ties, unused points."""
    fans = vertex_fans(faces)
    bowties = sorted(v for v, f in fans.items() if len(f) > 1)
    corner = {}  # (face, v) -> split vertex id
    for v, fs in fans.items():
        for k, fan in enumerate(fs):
            for i in fan:
                corner[(i, v)] = (v, k)
    split = [tuple(corner[(i, v)] for v in f) for i, f in enumerate(faces)]
    edge_faces = collections.defaultdict(list)
    for i, f in enumerate(split):
        for a, b in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
            edge_faces[edge(a, b)].append((i, a, b))
    nonmanifold_edges = sum(1 for l in edge_faces.values() if len(l) > 2)
    ds = DisjointSets()
    for i in range(len(split)):
        ds.find(i)
    for l in edge_faces.values():
        for (i, _, _) in l[1:]:
            ds.union(i, l[0][0])
    pieces = collections.defaultdict(list)
    for i in range(len(split)):
        pieces[ds.find(i)].append(i)
    # orientation by breadth-first propagation
    orient = {}
    orientable_root = {}
    for root, ids in pieces.items():
        ok = True
        start = ids[0]
        orient[start] = 1
        queue = [start]
        while queue:
            i = queue.pop()
            f = split[i]
            for a, b in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
                for (j, x, y) in edge_faces[edge(a, b)]:
                    if j == i or len(edge_faces[edge(a, b)]) != 2:
                        continue
                    # consistent when the neighbour traverses the edge the other way
                    want = -orient[i] if (x, y) == (a, b) else orient[i]
                    if j not in orient:
                        orient[j] = want
                        queue.append(j)
                    elif orient[j] != want:
                        ok = False
        orientable_root[root] = ok
    per_piece = []
    for root, ids in sorted(pieces.items(), key=lambda kv: min(kv[1])):
        verts = set(v for i in ids for v in split[i])
        edges = set(edge(a, b) for i in ids for (a, b) in ((split[i][0], split[i][1]), (split[i][1], split[i][2]), (split[i][2], split[i][0])))
        boundary = [e for e in edges if len(edge_faces[e]) == 1]
        bd = DisjointSets()
        for a, b in boundary:
            bd.union(a, b)
        loops = len(set(bd.find(a) for a, _ in boundary))
        chi = len(verts) - len(edges) + len(ids)
        orientable = orientable_root[root]
        genus = (2 - chi - loops) // 2 if orientable else None
        per_piece.append({"faces": len(ids), "chi": chi, "loops": loops, "orientable": orientable, "genus": genus})
    used = set(v for f in faces for v in f)
    return {
        "faces": len(faces),
        "pieces": len(per_piece),
        "loops": sum(p["loops"] for p in per_piece),
        "bowties": len(bowties),
        "bowtie_vertices": bowties,
        "nonmanifold_edges": nonmanifold_edges,
        "unused": point_count - len(used),
        "per_piece": per_piece,
    }


def matches_truth(topo, truth):
    """truth: {"components": n, "boundary_loops": n, "genus": [g, ...] sorted (None: non-orientable)}.
    True topology: the same pieces, loops, genus/orientability, no bow-tie, no unused point."""
    if topo["bowties"] or topo["unused"] or topo["nonmanifold_edges"]:
        return False
    if topo["pieces"] != truth["components"] or topo["loops"] != truth["boundary_loops"]:
        return False
    found = sorted((p["genus"] if p["orientable"] else -1) for p in topo["per_piece"])
    want = sorted((g if g is not None else -1) for g in truth["genus"])
    return found == want
