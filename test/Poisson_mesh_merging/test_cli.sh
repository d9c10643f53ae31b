#!/usr/bin/env bash
# Tests of the command-line program: exit codes and messages on bad input, and the
# select -> correspondence -> boundary -> merge chain on CGAL's meshes.
# Usage: test_cli.sh path/to/poisson_mesh_merge CGAL_DATA_DIR
set -u
pmm="$1"; data="$2/meshes"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
passed=0; failed=0
check() { # check NAME EXPECTED_EXIT EXPECTED_STDERR_PATTERN -- command...
  local name="$1" want="$2" pattern="$3"; shift 4
  "$@" > "$tmp/out" 2> "$tmp/err"; local got=$?
  if [ "$got" -eq "$want" ] && grep -q -E -- "$pattern" "$tmp/err" "$tmp/out"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1)); echo "FAILED: $name (exit $got, wanted $want; pattern '$pattern')"; sed 's/^/  | /' "$tmp/err" | head -5
  fi
}
src="$data/elephant.off"; tgt="$data/elephant.off"  # the feature pasted elsewhere on the same model
check "no subcommand" 2 "usage" -- "$pmm"
check "unknown subcommand" 2 "unknown subcommand" -- "$pmm" frobnicate
check "missing option" 2 "missing required option --radius" -- "$pmm" select --mesh "$src" --center 97 -o "$tmp/a.txt"
check "bad number" 2 "needs a number" -- "$pmm" select --mesh "$src" --center 97 --radius abc -o "$tmp/a.txt"
check "integer overflow" 2 "needs an integer" -- "$pmm" boundary --mesh "$src" --source-roi a --feature b --correspondence c --report d --max-iterations 99999999999999999999999
check "unknown option" 2 "unknown option --colour" -- "$pmm" select --mesh "$src" --center 97 --radius 1 --colour red -o "$tmp/a.txt"
check "missing mesh" 1 "does not exist" -- "$pmm" select --mesh "$tmp/none.off" --center 0 --radius 1 -o "$tmp/a.txt"
check "center out of range" 1 "has 2775 vertices" -- "$pmm" select --mesh "$src" --center 99999 --radius 0.1 -o "$tmp/a.txt"
check "select roi" 0 "topological disk" -- "$pmm" select --mesh "$src" --center 97 --radius 0.15 -o "$tmp/roi.txt"
check "select feature" 0 "topological disk" -- "$pmm" select --mesh "$src" --center 97 --radius 0.07 -o "$tmp/feature.txt"
check "select target" 0 "topological disk" -- "$pmm" select --mesh "$tgt" --center 2000 --radius 0.3 -o "$tmp/troi.txt"
check "bad alignment" 2 "alignment needs" -- "$pmm" correspondence --source "$src" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target "$tgt" --target-roi "$tmp/troi.txt" --alignment 1,2 -o "$tmp/C.txt"
check "feature outside roi" 1 "not in the region of interest" -- "$pmm" correspondence --source "$src" --source-roi "$tmp/feature.txt" --feature "$tmp/roi.txt" --target "$tgt" --target-roi "$tmp/troi.txt" -o "$tmp/C.txt"
check "correspondence" 0 "" -- "$pmm" correspondence --source "$src" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target "$tgt" --target-roi "$tmp/troi.txt" -o "$tmp/C.txt"
check "boundary" 0 "fixed point|cycle detected|iteration limit" -- "$pmm" boundary --mesh "$src" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --correspondence "$tmp/C.txt" --report "$tmp/R.json"
for field in boundary energy transform fitted_on iterations converged energy_history loop_search timings_ms; do
  check "report field $field" 0 "\"$field\":" -- cat "$tmp/R.json"
done
check "boundary paper" 0 "iteration 1" -- "$pmm" boundary --mesh "$src" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --correspondence "$tmp/C.txt" --report "$tmp/R2.json" --loop-search paper
head -n 3 "$tmp/C.txt" > "$tmp/C_short.txt"
check "missing correspondence" 1 "has no line in" -- "$pmm" boundary --mesh "$src" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --correspondence "$tmp/C_short.txt" --report "$tmp/R3.json"
echo "12 1 2" > "$tmp/C_bad.txt"
check "malformed correspondence" 1 "line 1: expected" -- "$pmm" boundary --mesh "$src" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --correspondence "$tmp/C_bad.txt" --report "$tmp/R3.json"
check "merge" 0 "written to" -- "$pmm" merge --source "$src" --target "$tgt" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target-roi "$tmp/troi.txt" -o "$tmp/out.off" --report "$tmp/M.json" --distortion-ply "$tmp/D.ply"
for field in source_to_output target_to_output distortion feature_distortion timings_ms parameterization boundary_candidates chosen_candidate seam; do
  check "merge report field $field" 0 "\"$field\":" -- cat "$tmp/M.json"
done
check "merge bad deformation" 2 "dual-laplacian" -- "$pmm" merge --source "$src" --target "$tgt" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target-roi "$tmp/troi.txt" -o "$tmp/out.off" --deformation foo
check "merge bad seam" 2 "seam needs 'remeshed' or 'embedded'" -- "$pmm" merge --source "$src" --target "$tgt" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target-roi "$tmp/troi.txt" -o "$tmp/out2.off" --seam exact
check "merge embedded seam" 0 "written to" -- "$pmm" merge --source "$src" --target "$tgt" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target-roi "$tmp/troi.txt" -o "$tmp/out3.off" --report "$tmp/M3.json" --seam embedded --feature-proximity 0
check "merge embedded seam report" 0 "\"triangulation\": \"embedded\"" -- cat "$tmp/M3.json"
check "merge remeshed seam report" 0 "\"triangulation\": \"remeshed\"" -- cat "$tmp/M.json"
check "merge seam relaxation report" 0 "\"relaxed_strip_vertices\": [0-9]*, \"relaxed_region_vertices\": [0-9]*, \"region_flips\": [0-9]*," -- cat "$tmp/M.json"
check "merge seam figures report" 0 "\"dihedral_degrees\": \{\"median\": [0-9.e+-]+, \"p90\": [0-9.e+-]+, \"max\": [0-9.e+-]+, \"pasted_region_median\": [0-9.e+-]+, \"target_region_median\": [0-9.e+-]+\}, \"smallest_angle_degrees\": [0-9.e+-]+, \"self_intersections\": [0-9]+" -- cat "$tmp/M.json"
check "merge candidates' self-intersections" 0 "\"self_intersections\": (null|[0-9]+), \"max_seam_dihedral\": (null|[0-9.e+-]+)\}" -- cat "$tmp/M.json"
check "merge fairing report" 0 "\"inherited_self_intersections\": [0-9]+, .*\"fairing\": \{\"mode\": \"across\", \"faired\": true, \"vertices\": [0-9]+, \"target_vertices\": [0-9]+, \"weights\": \"(source|output|uniform)\", \"max_seam_displacement\": [0-9.e+-]+\}" -- cat "$tmp/M.json"
check "merge position continuity" 0 "seam dihedral median" -- "$pmm" merge --source "$src" --target "$tgt" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target-roi "$tmp/troi.txt" -o "$tmp/out4.off" --seam-continuity position
check "merge the paper's way" 0 "\"fairing\": \{\"mode\": \"none\", \"faired\": false" -- sh -c "\"$pmm\" merge --source \"$src\" --target \"$tgt\" --source-roi \"$tmp/roi.txt\" --feature \"$tmp/feature.txt\" --target-roi \"$tmp/troi.txt\" -o \"$tmp/out4.off\" --report \"$tmp/M4.json\" --seam-continuity position --feature-stiffness 1 --seam-fairing none 2> /dev/null && cat \"$tmp/M4.json\""
check "merge fairing on the region's side" 0 "\"mode\": \"region\", \"faired\": true, \"vertices\": [0-9]+, \"target_vertices\": [0-9]+, \"weights\": \"(source|output|uniform)\", \"max_seam_displacement\": 0\}" -- sh -c "\"$pmm\" merge --source \"$src\" --target \"$tgt\" --source-roi \"$tmp/roi.txt\" --feature \"$tmp/feature.txt\" --target-roi \"$tmp/troi.txt\" -o \"$tmp/out4.off\" --report \"$tmp/M4.json\" --seam-fairing region 2> /dev/null && cat \"$tmp/M4.json\""
check "merge bad fairing" 2 "seam-fairing needs 'across', 'region' or 'none'" -- "$pmm" merge --source "$src" --target "$tgt" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target-roi "$tmp/troi.txt" -o "$tmp/out4.off" --seam-fairing g1
check "merge bad continuity" 2 "seam-continuity needs 'tangent' or 'position'" -- "$pmm" merge --source "$src" --target "$tgt" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target-roi "$tmp/troi.txt" -o "$tmp/out4.off" --seam-continuity g2
check "merge bad proximity" 2 "feature-proximity needs a number >= 0" -- "$pmm" merge --source "$src" --target "$tgt" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target-roi "$tmp/troi.txt" -o "$tmp/out2.off" --feature-proximity -1
check "boundary proximity" 0 "fixed point|cycle detected|iteration limit" -- "$pmm" boundary --mesh "$src" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --correspondence "$tmp/C.txt" --report "$tmp/R4.json" --feature-proximity 2
# placement: keep, partly given alignments, the report of the search, the error of a band too large
m_args=(--source "$src" --target "$tgt" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target-roi "$tmp/troi.txt")
check "merge alignment report" 0 "\"alignment_search\": \{\"automatic\": \{\"translation\": true, \"angle\": true, \"scale\": true\}, \"chart_scale\": [0-9.e+-]+, \"feature_scale\": [0-9.e+-]+, \"trials\": \[\{\"angle\": [0-9.e+-]+, \"scale\": [0-9.e+-]+, \"energy\": [0-9.e+-]+\}" -- cat "$tmp/M.json"
check "merge success line alignment" 0 "alignment translation 0,0 \(auto\), angle [0-9.e+-]+ \(auto\) degrees, 3D scale [0-9.e+-]+ \(auto\), feature scale" -- "$pmm" merge "${m_args[@]}" -o "$tmp/out5.off" --boundary unoptimized
check "select on the sphere" 0 "topological disk" -- "$pmm" select --mesh "$data/sphere.off" --center 0 --radius 0.8 -o "$tmp/troi_sphere.txt"
check "merge keep" 0 "3D scale 1, feature scale 1;" -- "$pmm" merge --source "$src" --target "$data/sphere.off" --source-roi "$tmp/roi.txt" --feature "$tmp/feature.txt" --target-roi "$tmp/troi_sphere.txt" -o "$tmp/out5.off" --report "$tmp/M5.json" --alignment keep --boundary unoptimized
check "merge keep report" 0 "\"automatic\": \{\"translation\": true, \"angle\": true, \"scale\": false\}" -- cat "$tmp/M5.json"
check "merge given angle" 0 "angle 90 degrees, 3D scale [0-9.e+-]+ \(auto\)" -- "$pmm" merge "${m_args[@]}" -o "$tmp/out5.off" --report "$tmp/M6.json" --alignment auto,auto,90,auto --boundary unoptimized
check "merge given angle report" 0 "\"automatic\": \{\"translation\": true, \"angle\": false, \"scale\": true\}, \"chart_scale\": [0-9.e+-]+, \"feature_scale\": [0-9.e+-]+, \"trials\": \[\]" -- cat "$tmp/M6.json"
check "merge given scale" 0 "3D scale 0.5, feature scale 0.5;" -- "$pmm" merge "${m_args[@]}" -o "$tmp/out5.off" --alignment auto,auto,auto,0.5 --boundary unoptimized
check "merge TX without TY" 2 "TX and TY are both given or both 'auto'" -- "$pmm" merge "${m_args[@]}" -o "$tmp/out5.off" --alignment 0,auto,0,1
check "merge band too large" 1 "would need a radius about [0-9.]+x larger" -- "$pmm" merge "${m_args[@]}" -o "$tmp/out5.off" --alignment auto,auto,auto,20
# select --point: the vertex nearest a point, here vertex 97's own coordinates
p97=$(awk 'NF > 0 && ++n == 100 { printf "%s,%s,%s", $1, $2, $3 }' "$src")
check "select point" 0 "vertex 97 is the nearest" -- "$pmm" select --mesh "$src" --point "$p97" --radius 0.15 -o "$tmp/roi_p.txt"
check "select point same selection" 0 "same" -- sh -c "cmp \"$tmp/roi.txt\" \"$tmp/roi_p.txt\" && echo same"
check "select point and center" 2 "--center VERTEX or with --point X,Y,Z \(one of them\)" -- "$pmm" select --mesh "$src" --point "$p97" --center 97 --radius 0.15 -o "$tmp/a.txt"
check "select bad point" 2 "--point needs X,Y,Z" -- "$pmm" select --mesh "$src" --point 1,2 --radius 0.15 -o "$tmp/a.txt"
check "select non-finite point" 2 "--point's Y" -- "$pmm" select --mesh "$src" --point 1,nan,2 --radius 0.15 -o "$tmp/a.txt"
# the manual's quick start on meshes of different sizes (the devil is 36 times the bunny), no alignment option
check "quick start ear" 0 "topological disk" -- "$pmm" select --mesh "$data/bunny00.off" --center 17440 --radius 0.12 -o "$tmp/ear.txt"
check "quick start ear roi" 0 "topological disk" -- "$pmm" select --mesh "$data/bunny00.off" --center 17440 --radius 0.2 -o "$tmp/ear_roi.txt"
check "quick start cheek" 0 "vertex 848 is the nearest" -- "$pmm" select --mesh "$data/mannequin-devil.off" --point -5,-11.3,4.4 --radius 9 -o "$tmp/cheek.txt"
check "quick start merge" 0 "3D scale 3[0-9.]+ \(auto\).*written to" -- "$pmm" merge --source "$data/bunny00.off" --target "$data/mannequin-devil.off" --source-roi "$tmp/ear_roi.txt" --feature "$tmp/ear.txt" --target-roi "$tmp/cheek.txt" -o "$tmp/ear_on_devil.off"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
