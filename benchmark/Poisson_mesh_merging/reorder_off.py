#!/usr/bin/env python3
# A copy of a triangle OFF mesh with the same geometry in another element order: the vertices
# sorted along a Morton (Z-order) curve of their positions (1024 cells per axis of the bounding
# box's largest side), the faces by their smallest new vertex index. For measuring how much the
# merge depends on the order of the input's elements: a mesh refined by subdivision lists the new
# vertices and faces after all the old ones, so that neighbours are far apart in memory. The
# selections must be made again on the copy (`poisson_mesh_merge select --point ...`).
# Usage: benchmark/Poisson_mesh_merging/reorder_off.py IN.off OUT.off
import sys


def spread(x):
    """the 10 bits of x at every third bit"""
    r = 0
    for b in range(10):
        if x >> b & 1:
            r |= 1 << (3 * b)
    return r


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: reorder_off.py IN.off OUT.off")
    with open(argv[1]) as f:
        if f.readline().strip() != "OFF":
            sys.exit(f"{argv[1]}: not an OFF file")
        tokens = f.read().split()
    nv, nf = int(tokens[0]), int(tokens[1])
    p = 3
    points = [tuple(float(t) for t in tokens[p + 3 * i:p + 3 * i + 3]) for i in range(nv)]
    p += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[p])
        faces.append([int(t) for t in tokens[p + 1:p + 1 + k]])
        p += k + 1
    lo = [min(q[i] for q in points) for i in range(3)]
    side = max(max(q[i] for q in points) - lo[i] for i in range(3)) or 1.
    table = [spread(x) for x in range(1024)]

    def code(q):
        c = [min(1023, int((q[i] - lo[i]) / side * 1023)) for i in range(3)]
        return table[c[0]] | table[c[1]] << 1 | table[c[2]] << 2

    order = sorted(range(nv), key=lambda i: code(points[i]))
    new_index = [0] * nv
    for k, i in enumerate(order):
        new_index[i] = k
    faces = sorted(([new_index[v] for v in face] for face in faces), key=min)
    with open(argv[2], "w") as out:
        out.write(f"OFF\n{nv} {nf} 0\n")
        out.write("".join("%r %r %r\n" % points[i] for i in order))
        out.write("".join(f"{len(face)} " + " ".join(map(str, face)) + "\n" for face in faces))


if __name__ == "__main__":
    main(sys.argv)
