#!/usr/bin/env bash
# Side by side with ne0-wu/OptimalPoissonBoundary, the other public implementation of the paper
# (an OpenMesh GUI program; PEER_DRIVER is a headless build of it taking CGAL selection files:
# `peer_driver SRC.off ROI.sel FEATURE.sel TGT.off TGT_ROI.sel OUT.off REPORT.json`).
# On the pairs of seam_pairs.sh, both programs get the same meshes (OFF without comment lines,
# which OpenMesh's reader rejects) and the same selections; each whole merge (reading and writing
# included, default options) is timed REPEAT times (default 3) and the minimum wall time printed,
# with the ratio peer / ours.
# Usage: peer_compare.sh path/to/poisson_mesh_merge PEER_DRIVER CGAL_DATA_DIR OUT_DIR [REPEAT]
set -u
pmm="$1"; peer="$2"; data="$3/meshes"; out="$4"; repeat="${5:-3}"
mkdir -p "$out"
here=$(cd "$(dirname "$0")" && pwd)
# the selections and made meshes of seam_pairs.sh (its merges run once there, untimed)
bash "$here/seam_pairs.sh" "$pmm" "$3" "$out" > "$out/seam_pairs.txt"
strip() { grep -v '^#' "$1" > "$2"; }
# wall seconds of the fastest of `repeat` runs of a command (its output discarded)
fastest() {
  local best=""
  for _ in $(seq "$repeat"); do
    local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null 2>&1 || { echo fail; return; }; t1=$(date +%s.%N)
    best=$(python3 -c "import sys; a=float(sys.argv[1]); b=sys.argv[2]; print('%.3f' % (a if b == '' else min(a, float(b))))" \
           "$(python3 -c "print($t1 - $t0)")" "$best")
  done
  echo "$best"
}
printf "%-15s %8s %8s %8s %8s %7s\n" pair roi_f troi_f ours_s peer_s peer/ours
awk 'NR > 0' "$here/seam_pairs.sh" | sed -n '/^pairs="/,/"$/p' | sed 's/^pairs="//; s/"$//' |
while read -r name src _ _ _ tgt _ _; do
  d="$out/$name"; [ -f "$d/roi.txt" ] || { echo "$name: no selection"; continue; }
  src=$(eval echo "$src"); tgt=$(eval echo "$tgt")
  strip "$src" "$d/src.off"; strip "$tgt" "$d/tgt.off"
  ours=$(fastest "$pmm" merge --source "$d/src.off" --target "$d/tgt.off" --source-roi "$d/roi.txt" \
           --feature "$d/feature.txt" --target-roi "$d/troi.txt" -o "$d/ours.off" --quiet)
  theirs=$(fastest "$peer" "$d/src.off" "$d/roi.txt" "$d/feature.txt" "$d/tgt.off" "$d/troi.txt" \
             "$d/peer.off" "$d/peer.json")
  nroi=$(sed -n 2p "$d/roi.txt" | wc -w); ntroi=$(sed -n 2p "$d/troi.txt" | wc -w)
  ratio=$(python3 -c "import sys; a, b = sys.argv[1:]; print('%.2f' % (float(b) / float(a)) if 'fail' not in (a, b) else '-')" "$ours" "$theirs")
  printf "%-15s %8s %8s %8s %8s %7s\n" "$name" "$nroi" "$ntroi" "$ours" "$theirs" "$ratio"
done
