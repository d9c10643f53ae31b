#!/usr/bin/env bash
# The seam of merges of CGAL's example meshes (features such as ears, horns, noses and bumps
# onto heads, backs, spheres and planes), default options: the dihedral angles across the seam
# against the two regions' own, self-intersections, the feature's distortion.
# Usage: seam_pairs.sh path/to/poisson_mesh_merge CGAL_DATA_DIR OUT_DIR [extra merge options...]
# Prints one line per pair; the merged meshes and reports stay in OUT_DIR.
set -u
pmm="$1"; data="$2/meshes"; out="$3"; shift 3
mkdir -p "$out"
# transform_off EXPRESSION_OF_x_y_z < in.off > out.off: the vertices of an ASCII OFF file mapped by
# an awk expression that sets X, Y, Z from x, y, z (comments and faces kept)
transform_off() {
  awk "/^#/ || NF == 0 { print; next }
       state == 0 { print; if(NF > 1) { nv = \$2; state = 2 } else state = 1; next }
       state == 1 { print; nv = \$1; state = 2; next }
       state == 2 && nv > 0 { x = \$1; y = \$2; z = \$3; $1; print X, Y, Z; nv--; next }
       { print }"
}
# made meshes: a unit sphere with a bump on top, a sphere of radius 2, the elephant scaled 5x
transform_off 'x /= 10; y /= 10; z /= 10; f = 1 + 0.35 * exp(-(x * x + y * y) / 0.04) * (z > 0); X = x * f; Y = y * f; Z = z * f' \
  < "$data/sphere966.off" > "$out/bump_sphere.off"
transform_off 'X = x / 5; Y = y / 5; Z = z / 5' < "$data/sphere966.off" > "$out/sphere_r2.off"
transform_off 'X = 5 * x; Y = 5 * y; Z = 5 * z' < "$data/elephant.off" > "$out/elephant5.off"
# name source center feature_r roi_r target center target_r (radii in the meshes' units)
pairs="ear_elephant $data/bunny00.off 17440 0.12 0.2 $data/elephant.off 691 0.25
ear_sphere $data/bunny00.off 17440 0.12 0.2 $data/sphere.off 0 0.6
ear_plane $data/bunny00.off 17440 0.12 0.2 $data/plane.off 47 0.45
ear_elephant5 $data/bunny00.off 17440 0.12 0.2 $out/elephant5.off 691 1.25
bump_sphere2 $out/bump_sphere.off 848 0.35 0.7 $out/sphere_r2.off 848 1.6
horn_sphere966 $data/mannequin-devil.off 11829 5.8 11.6 $data/sphere966.off 848 15.6
horn_head $data/mannequin-devil.off 11829 5.8 11.6 $data/head.off 206 6
nose_bear $data/homer.off 131 0.06 0.12 $data/bear.off 6647 0.3"
printf "%-15s %6s %6s %6s %6s %6s %6s %5s %8s %8s\n" pair med p90 max ref_pst ref_tgt min_ang selfx feat_conf status
echo "$pairs" | while read -r name src sc fr rr tgt tc tr; do
  d="$out/$name"; mkdir -p "$d"
  "$pmm" select --mesh "$src" --center "$sc" --radius "$fr" -o "$d/feature.txt" 2> /dev/null &&
  "$pmm" select --mesh "$src" --center "$sc" --radius "$rr" -o "$d/roi.txt" 2> /dev/null &&
  "$pmm" select --mesh "$tgt" --center "$tc" --radius "$tr" -o "$d/troi.txt" 2> /dev/null || { echo "$name: select failed"; continue; }
  if "$pmm" merge --source "$src" --target "$tgt" --source-roi "$d/roi.txt" --feature "$d/feature.txt" \
       --target-roi "$d/troi.txt" -o "$d/merged.off" --report "$d/report.json" "$@" 2> "$d/merge.log"; then
    python3 - "$name" "$d/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[2])); s = r["seam"]; d = s["dihedral_degrees"]
print("%-15s %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f %5d %8.4f ok" % (sys.argv[1], d["median"], d["p90"], d["max"],
      d["pasted_region_median"], d["target_region_median"], s["smallest_angle_degrees"], s["self_intersections"],
      r["feature_distortion"]["mean_conformal"]))
PY
  else
    echo "$name: merge failed: $(tail -1 "$d/merge.log")"
  fi
done
