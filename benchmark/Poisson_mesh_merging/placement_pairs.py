#!/usr/bin/env python3
"""The automatic placement (`--alignment auto`) on pairs of CGAL example meshes of different
sizes: does the merge depend on where the source mesh sits in space, and how does it compare with
the best of a hand sweep of angles?

Usage: placement_pairs.py PATH/TO/poisson_mesh_merge CGAL_DATA_DIR OUT_DIR [-- extra merge options...]

For each pair the source is merged as it is and moved by three similarities (scale 4 with a
rotation of 73 degrees about (1, 2, 3), scale 0.25 with -141 degrees about (-2, 1, 0.5), scale 1
with 200 degrees about (0.3, -1, 0.2), each with a translation). Printed per pair: the size ratio
of the meshes (target / source bounding box diagonal), the 3D scale and angle chosen, the largest
distance between where the feature lands moved and unmoved (the centroid of its output vertices),
in Omega1 radii (sqrt(area / pi)), the feature's mean sigma1/sigma2, and the same for the best of
eight given angles (0, 45, ..., 315 degrees at the automatic scale: `auto,auto,A,auto`), "hand".
"""
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from seam_random_pairs import bbox_diagonal, read_off  # noqa: E402

# name, source, centre, feature radius, ROI radius, target, centre, target ROI radius, all radii
# as fractions of the mesh's bounding box diagonal
PAIRS = [("ear_elephant", "bunny00", 17440, 0.075, 0.125, "elephant", 691, 0.18),
         ("horn_sphere966", "mannequin-devil", 11829, 0.1, 0.2, "sphere966", 848, 0.45),
         ("horn_head", "mannequin-devil", 11829, 0.1, 0.2, "head", 206, 0.25),
         ("nose_bear", "homer", 131, 0.05, 0.1, "bear", 6647, 0.133),
         ("nose_bunny", "lion-head", 6353, 0.05, 0.1, "bunny00", 6350, 0.19),
         ("ear_devil", "bunny00", 17440, 0.075, 0.125, "mannequin-devil", 848, 0.15),
         ("horn_elephant", "mannequin-devil", 11829, 0.1, 0.2, "elephant", 691, 0.18)]
MOVES = [(4., 73., (1., 2., 3.), (10., -5., 2.)), (0.25, -141., (-2., 1., 0.5), (-3., 7., 1.)),
         (1., 200., (0.3, -1., 0.2), (0.5, 0.5, -8.))]


def write_moved(points, faces, move, path):
    s, deg, axis, t = move
    n = math.sqrt(sum(a * a for a in axis))
    u = [a / n for a in axis]
    c, sn = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        for p in points:
            d = sum(u[i] * p[i] for i in range(3))
            cr = (u[1] * p[2] - u[2] * p[1], u[2] * p[0] - u[0] * p[2], u[0] * p[1] - u[1] * p[0])
            r = [c * p[i] + sn * cr[i] + (1 - c) * d * u[i] for i in range(3)]
            f.write("%.17g %.17g %.17g\n" % tuple(s * r[i] + t[i] for i in range(3)))
        for fc in faces:
            f.write("%d %s\n" % (len(fc), " ".join(map(str, fc))))


def area(points, faces, selected):
    a = 0.
    for fi in selected:
        p, q, r = (points[i] for i in faces[fi][:3])
        u = [q[i] - p[i] for i in range(3)]
        v = [r[i] - p[i] for i in range(3)]
        a += 0.5 * math.sqrt((u[1] * v[2] - u[2] * v[1]) ** 2 + (u[2] * v[0] - u[0] * v[2]) ** 2 +
                             (u[0] * v[1] - u[1] * v[0]) ** 2)
    return a


def merge(pmm, src, tgt, d, tag, extra):
    out, rep = os.path.join(d, tag + ".off"), os.path.join(d, tag + ".json")
    p = subprocess.run([pmm, "merge", "--source", src, "--target", tgt, "--source-roi", os.path.join(d, "roi.txt"),
                        "--feature", os.path.join(d, "feature.txt"), "--target-roi", os.path.join(d, "troi.txt"),
                        "-o", out, "--report", rep] + extra, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if p.returncode != 0:
        return None, p.stderr.strip().splitlines()[-1] if p.stderr.strip() else "failed"
    return json.load(open(rep)), read_off(out)[0]


def main():
    args = sys.argv[1:]
    extra = args[args.index("--") + 1:] if "--" in args else []
    args = args[:args.index("--")] if "--" in args else args
    pmm, data, out = args[0], os.path.join(args[1], "meshes"), args[2]
    print("%-15s %7s %7s %8s %9s %9s %9s %6s" % ("pair", "size", "scale", "angle", "moved_max", "feat", "hand",
                                                  "ratio"))
    for name, sname, sc, fr, rr, tname, tc, tr in PAIRS:
        d = os.path.join(out, name)
        os.makedirs(d, exist_ok=True)
        src, tgt = os.path.join(data, sname + ".off"), os.path.join(data, tname + ".off")
        spts, sfaces = read_off(src)
        tpts, tfaces = read_off(tgt)
        ds, dt = bbox_diagonal(spts), bbox_diagonal(tpts)
        for mesh, c, r, sel in ((src, sc, fr * ds, "feature.txt"), (src, sc, rr * ds, "roi.txt"), (tgt, tc, tr * dt, "troi.txt")):
            subprocess.run([pmm, "select", "--mesh", mesh, "--center", str(c), "--radius", repr(r), "-o",
                            os.path.join(d, sel)], stderr=subprocess.DEVNULL, check=True)
        troi = [int(x) for x in open(os.path.join(d, "troi.txt")).read().split("\n")[1].split()]
        feature = set()
        for fi in (int(x) for x in open(os.path.join(d, "feature.txt")).read().split("\n")[1].split()):
            feature.update(sfaces[fi][:3])
        radius = math.sqrt(area(tpts, tfaces, troi) / math.pi)

        def landing(rep, pts):
            o = [rep["source_to_output"][v] for v in feature]
            return [sum(pts[i][k] for i in o) / len(o) for k in range(3)]

        r0, p0 = merge(pmm, src, tgt, d, "unmoved", extra)
        if r0 is None:
            print("%-15s merge failed: %s" % (name, p0))
            continue
        land0 = landing(r0, p0)
        worst = 0.
        for k, move in enumerate(MOVES):
            moved = os.path.join(d, "moved%d_source.off" % k)
            write_moved(spts, sfaces, move, moved)
            r, p = merge(pmm, moved, tgt, d, "moved%d" % k, extra)
            if r is None:
                worst = float("inf")
                print("%-15s moved %d: merge failed: %s" % (name, k, p))
                continue
            worst = max(worst, math.dist(landing(r, p), land0) / radius)
        hand = float("inf")
        for a in range(0, 360, 45):
            r, p = merge(pmm, src, tgt, d, "angle%d" % a, extra + ["--alignment", "auto,auto,%d,auto" % a])
            if r is not None:
                hand = min(hand, r["feature_distortion"]["mean_conformal"])
        feat = r0["feature_distortion"]["mean_conformal"]
        print("%-15s %7.3g %7.3g %8.2f %9.2e %9.4f %9.4f %6.3f" % (
            name, dt / ds, r0["alignment"][3], r0["alignment"][2], worst, feat, hand, feat / hand))


if __name__ == "__main__":
    main()
