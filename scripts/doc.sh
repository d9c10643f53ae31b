#!/usr/bin/env bash
# Builds the HTML manual with Doxygen (doc/Poisson_mesh_merging/Doxyfile) from the repository
# root into OUTPUT_DIR/html (default build/doc), and fails if Doxygen warns or if the pages are
# not what a reader should see: a CGAL command left as raw text, a figure of the main page
# missing, an example not included. Exit 77 when doxygen is not installed (the test suite then
# reports test_doc as skipped; scripts/setup.sh installs it).
# Usage: scripts/doc.sh [OUTPUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/build/doc}"
mkdir -p "$out"; out="$(cd "$out" && pwd)"
command -v doxygen > /dev/null || { echo "doc: doxygen is not installed (Debian: doxygen)" >&2; exit 77; }
cd "$root"
rm -rf "$out/html"
log="$out/doxygen_warnings.log"
{ cat doc/Poisson_mesh_merging/Doxyfile
  echo "OUTPUT_DIRECTORY = \"$out\""
  echo "WARN_LOGFILE = \"$log\""; } | doxygen - > "$out/doxygen.log" 2>&1 \
  || { cat "$out/doxygen.log" "$log" 2>/dev/null; echo "doc: doxygen failed" >&2; exit 1; }
html="$out/html"
status=0
if [ -s "$log" ]; then
  cat "$log"; echo "doc: doxygen warned $(grep -c . "$log") times (above)" >&2; status=1
fi
# CGAL's commands are aliases in the Doxyfile: one that is not would show as text
if grep -l '\\cgal' "$html"/*.html > /dev/null 2>&1; then
  echo "doc: raw CGAL commands in $(grep -l '\\cgal' "$html"/*.html | tr '\n' ' ')" >&2; status=1
fi
# the demo's pictures on the main page, copied beside it
for fig in merged_unoptimized merged_optimal distortion_unoptimized distortion_optimal; do
  if ! grep -q "<img src=\"$fig.png\"" "$html/index.html" || [ ! -s "$html/$fig.png" ]; then
    echo "doc: the main page does not show $fig.png" >&2; status=1
  fi
done
# the examples: a page each, and the quick start's example included in the main page
for ex in merge_meshes_example optimal_boundary_example select_geodesic_disk poisson_mesh_merge; do
  [ -s "$html/Poisson_mesh_merging_2${ex}_8cpp-example.html" ] || { echo "doc: no page for the example $ex.cpp" >&2; status=1; }
done
grep -q "merge_meshes" "$html/index.html" && grep -q "Mesh_merger\|PMM::merge_meshes" "$html/index.html" \
  || { echo "doc: the main page does not include merge_meshes_example.cpp" >&2; status=1; }
[ $status -eq 0 ] && echo "doc: $html/index.html ($(ls "$html"/*.html | wc -l) pages, no warning)"
exit $status
