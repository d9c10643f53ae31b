#!/usr/bin/env bash
# The whole CLI merge (reading and writing included, default options) of large scanned-like meshes,
# against one Laplace solve of the same region in the same run (bench_laplace_baseline), at two
# sizes whose faces differ 4x: CGAL's bunny00 (37.7K vertices) Loop-subdivided twice (603K) and
# three times (2.4M) as the source, refined_elephant (44K) once (178K) and twice (711K) as the
# target. Prints one row per size: seconds, the ratio to the baseline, peak memory per input vertex.
# Usage: benchmark/Poisson_mesh_merging/scale_cli.sh BUILD_DIR WORK_DIR [levels: 2 or "2 3"]
set -euo pipefail
build=$(cd "$1" && pwd); work=$2; levels=${3:-"2 3"}
pmm=$build/examples/Poisson_mesh_merging/poisson_mesh_merge
base=$build/benchmark/Poisson_mesh_merging/bench_laplace_baseline
data=$build/cgal_data/data/meshes
mkdir -p "$work"; cd "$work"
printf "%9s %9s %9s %9s %10s %10s %8s %9s\n" source_v target_v roi_v merge_s baseline_s ratio peak_MB B_per_vtx
for l in $levels; do
  src=bunny_$l.off; tgt=elephant_$((l - 1)).off
  [ -f "$src" ] || "$base" subdivide "$data/bunny00.off" "$src" "$l" > /dev/null
  [ -f "$tgt" ] || "$base" subdivide "$data/refined_elephant.off" "$tgt" "$((l - 1))" > /dev/null
  # Ω0: a geodesic disk of radius 0.43 on the bunny's back (about 21% of its area), the feature
  # half as large; Ω1 on the elephant's back; the same disks at every level
  "$pmm" select --mesh "$src" --point 0,0,0.386 --radius 0.43 -o roi_$l.sel > /dev/null 2>&1
  "$pmm" select --mesh "$src" --point 0,0,0.386 --radius 0.2 -o feature_$l.sel > /dev/null 2>&1
  "$pmm" select --mesh "$tgt" --point 0,0,0.3 --radius 0.25 -o target_roi_$l.sel > /dev/null 2>&1
  b=$("$base" solve "$src" "$tgt" roi_$l.sel | awk '{print $2}')
  /usr/bin/time -f "%e %M" -o time_$l.txt "$pmm" merge --quiet --source "$src" --target "$tgt" \
    --source-roi roi_$l.sel --feature feature_$l.sel --target-roi target_roi_$l.sel -o merged_$l.off \
    --report report_$l.json 2> merge_$l.log
  read -r secs kb < time_$l.txt
  sv=$(sed -n 2p "$src" | awk '{print $1}'); tv=$(sed -n 2p "$tgt" | awk '{print $1}')
  rv=$(head -n 1 roi_$l.sel | wc -w)
  awk -v sv="$sv" -v tv="$tv" -v rv="$rv" -v s="$secs" -v b="$b" -v kb="$kb" 'BEGIN {
    printf "%9d %9d %9d %9.1f %10.2f %10.1f %8.0f %9.0f\n", sv, tv, rv, s, b, s / b, kb / 1024, kb * 1024 / (sv + tv) }'
done
