#!/usr/bin/env bash
# The whole CLI merge (reading and writing included, default options) of large scanned-like meshes,
# against one Laplace solve of the same region in the same run (bench_laplace_baseline), at two
# sizes whose faces differ 4x. Pair `bunny` (the default): CGAL's bunny00 (37.7K vertices)
# Loop-subdivided twice (603K) and three times (2.4M) as the source, refined_elephant (44K) once
# (178K) and twice (711K) as the target. Pair `elephant`, the other way round: refined_elephant
# subdivided twice (711K) and three times (2.8M) as the source (a disk on its side, 17% of its
# faces), bunny00 subdivided once (151K) and twice (603K) as the target; its selections, merged
# meshes and reports are named elephant_pair_*. Both pairs share the subdivided meshes.
# Prints one row per size: seconds, the ratio to the baseline, peak memory per input vertex.
# Usage: benchmark/Poisson_mesh_merging/scale_cli.sh BUILD_DIR WORK_DIR [levels: 2 or "2 3"] [bunny|elephant]
set -euo pipefail
build=$(cd "$1" && pwd); work=$2; levels=${3:-"2 3"}; pair=${4:-bunny}
pmm=$build/examples/Poisson_mesh_merging/poisson_mesh_merge
base=$build/benchmark/Poisson_mesh_merging/bench_laplace_baseline
data=$build/cgal_data/data/meshes
mkdir -p "$work"; cd "$work"
printf "%9s %9s %9s %9s %10s %10s %8s %9s\n" source_v target_v roi_v merge_s baseline_s ratio peak_MB B_per_vtx
# the subdivided meshes: bunny_L.off, elephant_L.off
mesh() { case $1 in bunny) echo bunny00 ;; elephant) echo refined_elephant ;; esac; }
case $pair in
  bunny) src_name=bunny; tgt_name=elephant; p= ;;
  elephant) src_name=elephant; tgt_name=bunny; p=elephant_pair_ ;;
  *) echo "scale_cli.sh: unknown pair '$pair' (bunny or elephant)" >&2; exit 2 ;;
esac
for l in $levels; do
  src=${src_name}_$l.off; tgt=${tgt_name}_$((l - 1)).off
  [ -f "$src" ] || "$base" subdivide "$data/$(mesh $src_name).off" "$src" "$l" > /dev/null
  [ -f "$tgt" ] || "$base" subdivide "$data/$(mesh $tgt_name).off" "$tgt" "$((l - 1))" > /dev/null
  if [ "$pair" = bunny ]; then
    # Ω0: a geodesic disk of radius 0.43 on the bunny's back (about 21% of its area), the feature
    # half as large; Ω1 on the elephant's back; the same disks at every level
    "$pmm" select --mesh "$src" --point 0,0,0.386 --radius 0.43 -o ${p}roi_$l.sel > /dev/null 2>&1
    "$pmm" select --mesh "$src" --point 0,0,0.386 --radius 0.2 -o ${p}feature_$l.sel > /dev/null 2>&1
    "$pmm" select --mesh "$tgt" --point 0,0,0.3 --radius 0.25 -o ${p}target_roi_$l.sel > /dev/null 2>&1
  else
    # Ω0: a disk of radius 0.2 on the elephant's side (17% of its faces), the feature half as
    # large; Ω1 of radius 0.3 on the bunny's back
    "$pmm" select --mesh "$src" --point 0.3,0,0 --radius 0.2 -o ${p}roi_$l.sel > /dev/null 2>&1
    "$pmm" select --mesh "$src" --point 0.3,0,0 --radius 0.1 -o ${p}feature_$l.sel > /dev/null 2>&1
    "$pmm" select --mesh "$tgt" --point 0,0,0.386 --radius 0.3 -o ${p}target_roi_$l.sel > /dev/null 2>&1
  fi
  b=$("$base" solve "$src" "$tgt" ${p}roi_$l.sel | awk '{print $2}')
  /usr/bin/time -f "%e %M" -o ${p}time_$l.txt "$pmm" merge --quiet --source "$src" --target "$tgt" \
    --source-roi ${p}roi_$l.sel --feature ${p}feature_$l.sel --target-roi ${p}target_roi_$l.sel -o ${p}merged_$l.off \
    --report ${p}report_$l.json 2> ${p}merge_$l.log
  read -r secs kb < ${p}time_$l.txt
  sv=$(sed -n 2p "$src" | awk '{print $1}'); tv=$(sed -n 2p "$tgt" | awk '{print $1}')
  rv=$(head -n 1 ${p}roi_$l.sel | wc -w)
  awk -v sv="$sv" -v tv="$tv" -v rv="$rv" -v s="$secs" -v b="$b" -v kb="$kb" 'BEGIN {
    printf "%9d %9d %9d %9.1f %10.2f %10.1f %8.0f %9.0f\n", sv, tv, rv, s, b, s / b, kb / 1024, kb * 1024 / (sv + tv) }'
done
