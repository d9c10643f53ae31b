#!/usr/bin/env bash
# The manual's two pictures of one seam, side by side: the demo's case (the devil's horn onto
# sphere966.off, the demo's regions and camera) merged as the paper does (the positions only
# across the seam, every face weighted alike, no fairing) and with the defaults (the target's
# tangent plane, a stiff feature, the seam faired). Writes
# doc/Poisson_mesh_merging/fig/seam_{paper,default}.png and prints the seam's figures of both
# runs. Needs f3d and xvfb (PMM_WITH_RENDERER=1 bash scripts/setup.sh installs them).
# Usage: scripts/seam_figures.sh [WORK_DIR]   (default: pmm_seam_figures)
set -euo pipefail
cd "$(dirname "$0")/.."
work="${1:-pmm_seam_figures}"
PMM_WITH_RENDERER=1 bash scripts/setup.sh
PMM_TARGET=poisson_mesh_merge bash scripts/build.sh
pmm=./build/examples/Poisson_mesh_merging/poisson_mesh_merge
data=./build/cgal_data/data/meshes
"$pmm" demo -o "$work" > /dev/null 2>&1   # the demo's regions, as selection files
for run in paper default; do
  options=()
  [ "$run" = paper ] && options=(--seam-continuity position --feature-stiffness 1 --seam-fairing none)
  "$pmm" merge --source "$data/mannequin-devil.off" --target "$data/sphere966.off" \
    --source-roi "$work/source_roi.selection.txt" --feature "$work/feature.selection.txt" \
    --target-roi "$work/target_roi.selection.txt" "${options[@]}" \
    -o "$work/seam_$run.off" --report "$work/seam_$run.json" 2> /dev/null
  python3 - "$run" "$work/seam_$run.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[2])); s = r["seam"]; d = s["dihedral_degrees"]
print("%-8s seam dihedral median %.1f p90 %.1f max %.1f (pasted region %.1f, target region %.1f), "
      "self-intersections %d, feature mean sigma1/sigma2 %.4f" % (sys.argv[1], d["median"], d["p90"], d["max"],
      d["pasted_region_median"], d["target_region_median"], s["self_intersections"],
      r["feature_distortion"]["mean_conformal"]))
PY
  xvfb-run -a f3d "$work/seam_$run.off" --output "doc/Poisson_mesh_merging/fig/seam_$run.png" \
    --resolution 900,700 -q --camera-focal-point 0,0,10.5 --camera-position 32,6,20 --camera-view-up 0,0,1 \
    > /dev/null 2>&1
done
echo "pictures: doc/Poisson_mesh_merging/fig/seam_{paper,default}.png"
