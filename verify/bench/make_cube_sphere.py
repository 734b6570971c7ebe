#!/usr/bin/env python3
"""Writes a triangulated unit sphere as OFF: the cube [0,n]^3's surface with
every face split into n x n quads (two triangles each), every vertex pushed
onto the unit sphere and written with 12 decimals (exact decimal text, which
the checker reads as rationals). 12 n^2 faces: n = 289 gives 1,002,252.

usage: make_cube_sphere.py N OUT.off [POINTS.xyz]
"""
import math
import sys


def main():
    n = int(sys.argv[1])
    index, vertices, faces = {}, [], []

    def vertex(c):
        key = tuple(c)
        if key not in index:
            index[key] = len(vertices)
            p = [x - n / 2 for x in c]
            r = math.sqrt(sum(x * x for x in p))
            vertices.append("%.12f %.12f %.12f" % tuple(x / r for x in p))
        return index[key]

    for axis in range(3):
        for level in (0, n):
            def at(i, j):
                c = [0, 0, 0]
                c[axis], c[(axis + 1) % 3], c[(axis + 2) % 3] = level, i, j
                return vertex(c)
            for i in range(n):
                for j in range(n):
                    q = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]
                    if level == 0:
                        q = [q[0], q[3], q[2], q[1]]
                    faces.append("3 %d %d %d" % (q[0], q[1], q[2]))
                    faces.append("3 %d %d %d" % (q[0], q[2], q[3]))
    with open(sys.argv[2], "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(vertices), len(faces)))
        out.write("\n".join(vertices) + "\n")
        out.write("\n".join(faces) + "\n")
    if len(sys.argv) > 3:
        with open(sys.argv[3], "w") as out:
            out.write("\n".join(vertices) + "\n")


if __name__ == "__main__":
    main()
