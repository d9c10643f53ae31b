#!/usr/bin/env python3
"""The seam of merges on many pairs of CGAL example meshes chosen at random (deterministic for a
given seed), to check that what seam_pairs.sh shows on hand-picked pairs holds in general.

Usage: seam_random_pairs.py PATH/TO/poisson_mesh_merge CGAL_DATA_DIR OUT_DIR
                            [--pairs N] [--seed S] [--jobs J] [-- extra merge options...]

Each pair: a random source vertex as the centre of the feature (geodesic radius 0.05 d_s) and of
the source ROI (0.09 d_s), a random target vertex as the centre of the target ROI
(min(0.35 d_t, max(0.15 d_t, 2.2 x the source ROI radius))), d the bounding box diagonal of a mesh.
The three selects and the merge run with a timeout of 60 s each. One line per pair, then a
summary; the merged meshes and reports stay in OUT_DIR/<pair directory>/.

Verdict of a merge: PASS if self_intersections == 0, seam median <= 2 max(pasted region median,
target region median) + 5 and seam max <= 120 (degrees), else FAIL. A merge that exits nonzero
counts as refused (its last stderr line is printed).
"""
import concurrent.futures
import json
import math
import os
import random
import statistics
import subprocess
import sys

SOURCES = ["bunny00", "mannequin-devil", "homer", "elephant", "cow", "camel", "head", "bear", "man",
           "lion-head", "dino", "hand"]
TARGETS = ["sphere966", "sphere", "plane", "head", "elephant", "bear", "cow", "mannequin-devil",
           "bunny00", "camel"]
TIMEOUT = 60
MAX_SEAM_DIHEDRAL = 120.


def read_off(path):
    """(vertex positions, faces) of an ASCII OFF file: '#' comments and blank lines skipped, any
    header of the OFF family (OFF, COFF, NOFF, CNOFF, STOFF, ...), counts on the header line or
    the next, and vertex lines whose extra numbers (colours, normals) are ignored."""
    lines = []
    with open(path, "r", errors="replace") as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                lines.append(line)
    if not lines or not lines[0][0].upper().endswith("OFF"):
        raise ValueError("%s: not an ASCII OFF file" % path)
    counts = lines[0][1:]
    k = 1
    if not counts:
        counts = lines[1]
        k = 2
    nv, nf = int(counts[0]), int(counts[1])
    points = [tuple(float(x) for x in lines[k + i][:3]) for i in range(nv)]
    faces = []
    for i in range(nf):
        row = lines[k + nv + i]
        n = int(row[0])
        faces.append([int(x) for x in row[1:1 + n]])
    return points, faces


def bbox_diagonal(points):
    lo = [min(p[i] for p in points) for i in range(3)]
    hi = [max(p[i] for p in points) for i in range(3)]
    return math.sqrt(sum((hi[i] - lo[i]) ** 2 for i in range(3)))


def run(cmd, log):
    """(return code or None on timeout, last stderr line) of cmd; stdout and stderr go to log"""
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=TIMEOUT,
                           universal_newlines=True)
    except subprocess.TimeoutExpired as e:
        with open(log, "a") as f:
            f.write("$ %s\n[timeout after %d s]\n" % (" ".join(cmd), TIMEOUT))
        return None, "timeout after %d s" % TIMEOUT
    with open(log, "a") as f:
        f.write("$ %s\n%s%s" % (" ".join(cmd), p.stdout, p.stderr))
    err = [l for l in p.stderr.splitlines() if l.strip()]
    return p.returncode, (err[-1] if err else "")


def probe(pmm, name, path, fraction, info, out):
    """None if `select` accepts the mesh (a disk of radius fraction x d around vertex 0: the
    smallest radius the mesh's role uses), else why not"""
    if not os.path.exists(path):
        return "no such file"
    if name not in info:
        try:
            pts, _ = read_off(path)
        except (ValueError, IndexError, OSError) as e:
            return "cannot parse: %s" % e
        if not pts:
            return "no vertex"
        info[name] = (path, len(pts), bbox_diagonal(pts))
    rc, last = run([pmm, "select", "--mesh", path, "--center", "0", "--radius",
                    repr(fraction * info[name][2]), "-o", os.path.join(out, "probe_%s.txt" % name)],
                   os.path.join(out, "probe.log"))
    if rc != 0:
        return "select refused: %s" % last
    return None


def worst_seam_edge(report, merged):
    """where the worst seam edge is: the output edge whose dihedral angle equals the report's
    seam maximum (the nearest one within 0.05 degrees); its output vertices, what they are (s: a vertex of the chosen
    loop of source vertices, f: another source vertex, t: a target vertex, n: a new vertex), and
    the distance of its midpoint to the centroid of the loop relative to the loop's mean distance
    to that centroid (1: on the seam's 'circle'); None if no such edge is found"""
    try:
        pts, faces = read_off(merged)
        s2o, t2o = report["source_to_output"], report["target_to_output"]
        worst = report["seam"]["dihedral_degrees"]["max"]
        loop = [s2o[v] for v in report["boundary"] if s2o[v] >= 0]
        kind = {}
        for o in t2o:
            if o >= 0:
                kind[o] = "t"
        for o in s2o:
            if o >= 0:
                kind[o] = "f"
        for o in loop:
            kind[o] = "s"
        opp = {}
        for fi, f in enumerate(faces):
            for j in range(len(f)):
                a, b = f[j], f[(j + 1) % len(f)]
                opp.setdefault((min(a, b), max(a, b)), []).append(fi)

        def normal(fi):
            a, b, c = (pts[i] for i in faces[fi][:3])
            u = [b[i] - a[i] for i in range(3)]
            v = [c[i] - a[i] for i in range(3)]
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            l = math.sqrt(sum(x * x for x in n)) or 1.
            return [x / l for x in n]

        found, gap = None, 0.05
        for (a, b), fs in opp.items():
            if len(fs) != 2:
                continue
            n1, n2 = normal(fs[0]), normal(fs[1])
            ang = math.degrees(math.acos(max(-1., min(1., sum(n1[k] * n2[k] for k in range(3))))))
            if abs(ang - worst) < gap:
                found, gap = (a, b), abs(ang - worst)
        if found is None or not loop:
            return None
        a, b = found
        c = [sum(pts[o][i] for o in loop) / len(loop) for i in range(3)]
        mean = sum(math.dist(pts[o], c) for o in loop) / len(loop)
        mid = [(pts[a][k] + pts[b][k]) / 2 for k in range(3)]
        return (worst, a, kind.get(a, "n"), b, kind.get(b, "n"), math.dist(mid, c) / mean if mean else 0.)
    except (OSError, ValueError, KeyError, IndexError, TypeError):
        return None


def do_pair(job):
    i, pmm, extra, out, (src, sc, fr, rr), (tgt, tc, tr), info = job
    name = "%s:%d\u2192%s:%d" % (src, sc, tgt, tc)
    d = os.path.join(out, "%02d_%s_%d-%s_%d" % (i, src, sc, tgt, tc))
    os.makedirs(d, exist_ok=True)
    log = os.path.join(d, "select.log")
    for mesh, centre, radius, sel in ((src, sc, fr, "feature.txt"), (src, sc, rr, "roi.txt"),
                                      (tgt, tc, tr, "troi.txt")):
        rc, last = run([pmm, "select", "--mesh", info[mesh][0], "--center", str(centre), "--radius",
                        repr(radius), "-o", os.path.join(d, sel)], log)
        if rc != 0:
            return {"name": name, "dir": d, "status": "timeout" if rc is None else "select_failed",
                    "msg": "select %s: %s" % (sel, last)}
    report = os.path.join(d, "report.json")
    merged = os.path.join(d, "merged.off")
    cmd = [pmm, "merge", "--source", info[src][0], "--target", info[tgt][0],
           "--source-roi", os.path.join(d, "roi.txt"), "--feature", os.path.join(d, "feature.txt"),
           "--target-roi", os.path.join(d, "troi.txt"), "-o", merged, "--report", report] + extra
    rc, last = run(cmd, os.path.join(d, "merge.log"))
    if rc != 0:
        return {"name": name, "dir": d, "status": "timeout" if rc is None else "refused", "msg": last}
    try:
        r = json.load(open(report))
        s = r["seam"]
        dd = s["dihedral_degrees"]
        res = {"name": name, "dir": d, "status": "ok", "med": dd["median"], "p90": dd["p90"],
               "max": dd["max"], "pst": dd["pasted_region_median"], "tgt": dd["target_region_median"],
               "min_ang": s["smallest_angle_degrees"], "selfx": s["self_intersections"],
               "inh": s.get("inherited_self_intersections", 0),
               "conf": r["feature_distortion"]["mean_conformal"]}
    except (OSError, ValueError, KeyError, TypeError) as e:
        return {"name": name, "dir": d, "status": "refused", "msg": "unreadable report: %s" % e}
    fails = []
    if res["selfx"] != 0:
        fails.append("selfx")
    if not res["med"] <= 2 * max(res["pst"], res["tgt"]) + 5:
        fails.append("median")
    if not res["max"] <= MAX_SEAM_DIHEDRAL:
        fails.append("max")
    res["fails"] = fails
    if fails:
        res["worst"] = worst_seam_edge(r, merged)
        res["chosen"] = r.get("chosen_candidate")
        cands = r.get("boundary_candidates") or []
        if isinstance(res["chosen"], int) and 0 <= res["chosen"] < len(cands):
            c = cands[res["chosen"]]
            res["chosen_desc"] = "%s A=%s" % (c.get("boundary"), c.get("feature_proximity"))
        res["fairing"] = s.get("fairing")
    return res


def main(argv):
    extra = []
    if "--" in argv:
        k = argv.index("--")
        argv, extra = argv[:k], argv[k + 1:]
    pos, opts = [], {"--pairs": 40, "--seed": 1, "--jobs": 2}
    it = iter(argv)
    for a in it:
        if a in opts:
            try:
                opts[a] = int(next(it))
            except (StopIteration, ValueError):
                sys.exit("%s needs an integer" % a)
        elif a.startswith("-"):
            sys.exit(__doc__)
        else:
            pos.append(a)
    if len(pos) != 3:
        sys.exit(__doc__)
    pmm, data, out = os.path.abspath(pos[0]), os.path.join(pos[1], "meshes"), os.path.abspath(pos[2])
    os.makedirs(out, exist_ok=True)

    info, skipped, sources, targets = {}, [], [], []
    for role, names, fraction, keep in (("source", SOURCES, 0.05, sources), ("target", TARGETS, 0.15, targets)):
        for name in names:
            why = probe(pmm, name, os.path.join(data, name + ".off"), fraction, info, out)
            if why:
                skipped.append("%s as %s (%s)" % (name, role, why))
            else:
                keep.append(name)
    print("seed %d, %d pairs, %d jobs, extra merge options: %s" %
          (opts["--seed"], opts["--pairs"], opts["--jobs"], " ".join(extra) or "(none)"))
    if skipped:
        print("skipped meshes: " + ", ".join(skipped))
    if not sources or not targets:
        sys.exit("no usable source or target mesh")

    rng = random.Random(opts["--seed"])
    jobs = []
    for i in range(opts["--pairs"]):
        src, tgt = rng.choice(sources), rng.choice(targets)
        _, nvs, ds = info[src]
        _, nvt, dt = info[tgt]
        sc, tc = rng.randrange(nvs), rng.randrange(nvt)
        rr = 0.09 * ds
        tr = min(0.35 * dt, max(0.15 * dt, 2.2 * rr))
        jobs.append((i, pmm, extra, out, (src, sc, 0.05 * ds, rr), (tgt, tc, tr), info))

    print("%-38s %6s %6s %6s %6s %6s %6s %5s %5s %8s %s" % (
        "pair", "med", "p90", "max", "ref_pst", "ref_tgt", "min_ang", "selfx", "inh", "feat_conf", "verdict"))
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, opts["--jobs"])) as ex:
        for r in ex.map(do_pair, jobs):
            results.append(r)
            if r["status"] == "ok":
                line = "%-38s %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f %5d %5d %8.4f %s" % (
                    r["name"], r["med"], r["p90"], r["max"], r["pst"], r["tgt"], r["min_ang"], r["selfx"],
                    r["inh"], r["conf"], "PASS" if not r["fails"] else "FAIL (" + ",".join(r["fails"]) + ")")
                print(line)
                if r["fails"]:
                    w = r.get("worst")
                    print("    chosen candidate %s (%s); fairing %s; worst seam edge: %s" % (
                        r.get("chosen"), r.get("chosen_desc", "?"), json.dumps(r.get("fairing")),
                        "%.1f deg, output vertices %d(%s)-%d(%s), at %.2f x the loop's mean radius "
                        "from its centroid" % w if w else "not located"))
            else:
                print("%-38s %s: %s" % (r["name"], r["status"].upper(), r["msg"]))
            sys.stdout.flush()

    ok = [r for r in results if r["status"] == "ok"]
    failed = [r for r in ok if r["fails"]]
    by = {c: sum(1 for r in failed if c in r["fails"]) for c in ("selfx", "median", "max")}
    print()
    print("pairs run %d: merged %d, passed %d, failed %d (self_intersections %d, median %d, max %d), "
          "refused %d, select failed %d, timeouts %d" % (
              len(results), len(ok), len(ok) - len(failed), len(failed), by["selfx"], by["median"], by["max"],
              sum(1 for r in results if r["status"] == "refused"),
              sum(1 for r in results if r["status"] == "select_failed"),
              sum(1 for r in results if r["status"] == "timeout")))
    confs = [r["conf"] for r in ok if isinstance(r["conf"], (int, float))]
    print("median feature mean conformal distortion: %s" %
          ("%.4f" % statistics.median(confs) if confs else "n/a"))
    for r in results:
        if r["status"] == "refused":
            print("refused: %s: %s" % (r["name"], r["msg"]))


if __name__ == "__main__":
    main(sys.argv[1:])
