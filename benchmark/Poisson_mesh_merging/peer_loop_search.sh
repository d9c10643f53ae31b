#!/usr/bin/env bash
# The loop search per iteration of the optimal boundary's alternation, side by side with
# ne0-wu/OptimalPoissonBoundary (PEER_DRIVER: its headless build, see peer_compare.sh), on a band of
# about 50K vertices: CGAL's bunny00 Loop-subdivided twice (603K vertices, as scale_cli.sh), Ω0 a
# geodesic disk of radius 0.31 on its back, the feature one of 0.145 (49.7K band vertices), Ω1 on
# the twice subdivided refined_elephant. Each program runs its own correspondence (ours: LSCM
# charts; the peer's: ARAP), then its alternation (the paper's energy, no feature proximity); the
# peer stops before its merge (`--no-merge`). Prints each program's iteration times (a similarity
# fit and a loop search; our first one also sets the band's searcher up) and the ratio of their
# medians over the iterations after the first, peer / ours.
# Usage: peer_loop_search.sh BUILD_DIR PEER_DRIVER WORK_DIR
set -euo pipefail
build=$(cd "$1" && pwd); peer=$2; work=$3
pmm=$build/examples/Poisson_mesh_merging/poisson_mesh_merge
base=$build/benchmark/Poisson_mesh_merging/bench_laplace_baseline
data=$build/cgal_data/data/meshes
mkdir -p "$work"; cd "$work"
[ -f bunny_2.off ] || "$base" subdivide "$data/bunny00.off" bunny_2.off 2 > /dev/null
[ -f elephant_1.off ] || "$base" subdivide "$data/refined_elephant.off" elephant_1.off 1 > /dev/null
# OpenMesh's reader rejects comment lines
grep -v '^#' bunny_2.off > src.off; grep -v '^#' elephant_1.off > tgt.off
"$pmm" select --mesh src.off --point 0,0,0.386 --radius 0.31 -o roi.sel > /dev/null 2>&1
"$pmm" select --mesh src.off --point 0,0,0.386 --radius 0.145 -o feature.sel > /dev/null 2>&1
"$pmm" select --mesh tgt.off --point 0,0,0.3 --radius 0.25 -o troi.sel > /dev/null 2>&1
"$pmm" correspondence --quiet --source src.off --source-roi roi.sel --feature feature.sel --target tgt.off \
  --target-roi troi.sel -o corr.txt 2> correspondence.log
"$pmm" boundary --quiet --mesh src.off --source-roi roi.sel --feature feature.sel --correspondence corr.txt \
  --report ours.json 2> boundary.log
"$peer" src.off roi.sel feature.sel tgt.off troi.sel peer.off peer.json --no-merge > peer.log 2>&1
python3 - <<'PY'
import json, statistics
ours = json.load(open("ours.json"))["timings_ms"]["iterations"]
peer = [1000 * t for t in json.load(open("peer.json"))["iteration_s"]]
band = json.load(open("peer.json"))["band_vertices"]
print("band vertices: %d" % band)
print("ours ms per iteration: " + " ".join("%.1f" % t for t in ours))
print("peer ms per iteration: " + " ".join("%.1f" % t for t in peer))
o, p = statistics.median(ours[1:] or ours), statistics.median(peer[1:] or peer)
print("median after the first: ours %.1f ms, peer %.1f ms, peer / ours %.1f" % (o, p, p / o))
PY
