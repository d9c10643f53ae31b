#!/usr/bin/env bash
# Hostile input for the command-line program: every case must end within seconds with exit 1 (bad
# input) or 2 (bad usage) and a message that names what is wrong and where, and must leave every
# file as it was (inputs, and outputs that existed before the failing run).
# Usage: test_cli_hostile.sh path/to/poisson_mesh_merge CGAL_DATA_DIR
set -u
pmm="$1"; data="$2/meshes"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
passed=0; failed=0
fingerprint() { find . -type f -not -name '_*' -print0 | sort -z | xargs -0 md5sum; }

# expect NAME EXIT PATTERN -- command...: the exit code, the message (stdout or stderr), no file
# of the folder changed, no temporary file left, and done within 30 s
expect() {
  local name="$1" want="$2" pattern="$3"; shift 4
  local before; before=$(fingerprint)
  timeout 30 "$@" > _out 2> _err; local got=$?
  local after; after=$(fingerprint)
  local why=""
  [ "$got" -eq "$want" ] || why="exit $got, wanted $want"
  grep -q -E -- "$pattern" _err _out || why="$why; message does not match '$pattern'"
  if [ "$want" -ne 0 ] && [ "$before" != "$after" ]; then why="$why; files changed"; fi
  if ls -A | grep -q '\.pmm-'; then why="$why; temporary file left"; rm -f .*.pmm-*; fi
  if [ -z "$why" ]; then passed=$((passed + 1)); else
    failed=$((failed + 1)); echo "FAILED: $name ($why)"; sed 's/^/  | /' _err | head -5
  fi
}

# --- inputs that work, to be spoiled one way at a time -------------------------------------------
cp "$data/elephant.off" src.off
"$pmm" select --mesh src.off --center 97 --radius 0.15 -o roi.txt 2> /dev/null
"$pmm" select --mesh src.off --center 97 --radius 0.07 -o feature.txt 2> /dev/null
"$pmm" select --mesh src.off --center 2000 --radius 0.3 -o troi.txt 2> /dev/null
"$pmm" correspondence --source src.off --source-roi roi.txt --feature feature.txt --target src.off \
  --target-roi troi.txt -o C.txt 2> /dev/null
echo "an existing output" > existing.off
merge_args=(--source src.off --target src.off --source-roi roi.txt --feature feature.txt --target-roi troi.txt)
corr_args=(--source src.off --source-roi roi.txt --feature feature.txt --target src.off --target-roi troi.txt)
bnd_args=(--mesh src.off --source-roi roi.txt --feature feature.txt)

tetra() { # a closed tetrahedron as OFF, with the four vertex lines given
  printf 'OFF\n4 4 0\n%s\n%s\n%s\n%s\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n' "$1" "$2" "$3" "$4"
}

# --- mesh files ------------------------------------------------------------------------------------
tetra "0 0 0" "nan 0 0" "0 1 0" "0 0 1" > nan.off
expect "NaN coordinate" 1 "nan.off', line 4: vertex 1: its x coordinate is not a number" -- "$pmm" select --mesh nan.off --center 0 --radius 1 -o s.txt
tetra "0 0 0" "1 0 0" "0 -inf 0" "0 0 1" > inf.off
expect "infinite coordinate" 1 "line 5: vertex 2: its y coordinate is infinite" -- "$pmm" select --mesh inf.off --center 0 --radius 1 -o s.txt
tetra "0 0 0" "1 0 0" "0 1 0" "0 0 1e300" > huge.off
expect "coordinate at 1e300" 1 "vertex 3: its z coordinate is 1e\+300, beyond the accepted magnitude" -- "$pmm" select --mesh huge.off --center 0 --radius 1 -o s.txt
tetra "0 0 0" "1 0 0" "0 1 0" "0 0 1e999" > overflow.off
expect "coordinate that overflows a double" 1 "vertex 3: its z coordinate is infinite" -- "$pmm" select --mesh overflow.off --center 0 --radius 1 -o s.txt
tetra "1 2 3" "1 2 3" "1 2 3" "1 2 3" > equal.off
expect "all vertices equal" 1 "all the vertices coincide" -- "$pmm" select --mesh equal.off --center 0 --radius 1 -o s.txt
tetra "1e12 0 0" "1e12 1e-5 0" "1e12 0 1e-5" "1e12 1e-5 1e-5" > far.off
expect "tiny mesh far from the origin" 1 "too few significant digits" -- "$pmm" select --mesh far.off --center 0 --radius 1 -o s.txt
tetra "0 0 0" "1 0 0" "0 1      " "0 0 1" > short.off
expect "vertex with 2 coordinates" 1 "line 5: vertex 2 has 2 coordinates; 3 are needed" -- "$pmm" select --mesh short.off --center 0 --radius 1 -o s.txt
tetra "0 0 0" "1 0 0" "0 abc 0" "0 0 1" > word.off
expect "coordinate that is not a number" 1 "vertex 2: 'abc' is not a number" -- "$pmm" select --mesh word.off --center 0 --radius 1 -o s.txt
printf 'OFF\n10 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > promises.off
expect "header promises more vertices" 1 "header promises 10 vertices and 1 faces, but the .* bytes after it cannot hold them" -- "$pmm" select --mesh promises.off --center 0 --radius 1 -o s.txt
printf 'OFF 1000000000 1000000000 0\n0 0 0\n' > billion.off
expect "header of a billion elements" 1 "header promises 1000000000 vertices and 1000000000 faces" -- "$pmm" select --mesh billion.off --center 0 --radius 1 -o s.txt
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3 # the two last faces are missing\n' > truncated.off
expect "truncated faces" 1 "ends after 2 of the 4 faces" -- "$pmm" select --mesh truncated.off --center 0 --radius 1 -o s.txt
head -c 20000 "$data/elephant.off" > cut.off
expect "file cut in the middle of a line" 1 "cut.off', line 2: the header promises 2775 vertices and 5558 faces, but the 19984 bytes after it cannot hold them" -- "$pmm" select --mesh cut.off --center 0 --radius 1 -o s.txt
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 7\n3 0 1 3\n' > range.off
expect "face index out of range" 1 "line 7: face 0: vertex index 7 is out of range: the file has 4 vertices \(0 to 3\)" -- "$pmm" select --mesh range.off --center 0 --radius 1 -o s.txt
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 -1 3\n' > negative.off
expect "negative face index" 1 "line 8: face 1: vertex index -1 is negative" -- "$pmm" select --mesh negative.off --center 0 --radius 1 -o s.txt
printf 'OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n4 0 1 2 3\n' > quad.off
expect "quadrangle" 1 "face 0 has 4 vertices; .*triangulate it first" -- "$pmm" select --mesh quad.off --center 0 --radius 1 -o s.txt
printf 'OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n' > nm_edge.off
expect "non-manifold edge" 1 "both run through edge 0 -> 1 .*not manifold" -- "$pmm" select --mesh nm_edge.off --center 0 --radius 1 -o s.txt
printf 'OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n' > bowtie.off
expect "non-manifold vertex" 1 "line 3: vertex 0 is not manifold: its faces form separate fans" -- "$pmm" select --mesh bowtie.off --center 0 --radius 1 -o s.txt
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n' > flipped.off
expect "inconsistent orientation" 1 "orientations disagree" -- "$pmm" select --mesh flipped.off --center 0 --radius 1 -o s.txt
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n' > repeated.off
expect "face with a repeated vertex" 1 "face 0 uses vertex 1 twice" -- "$pmm" select --mesh repeated.off --center 0 --radius 1 -o s.txt
printf 'OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n' > cloud.off
expect "no faces" 1 "no faces \(a point cloud\?\)" -- "$pmm" select --mesh cloud.off --center 0 --radius 1 -o s.txt
: > empty.off
expect "empty file" 1 "empty.off' is empty" -- "$pmm" select --mesh empty.off --center 0 --radius 1 -o s.txt
printf '# only a comment\n' > comment.off
expect "only a comment" 1 "no OFF header" -- "$pmm" select --mesh comment.off --center 0 --radius 1 -o s.txt
printf 'PLY\n' > notoff.off
expect "not an OFF file" 1 "not an OFF file: it starts with 'PLY'" -- "$pmm" select --mesh notoff.off --center 0 --radius 1 -o s.txt
mkdir -p adir.off
expect "directory" 1 "'adir.off' is a directory, not a mesh file" -- "$pmm" select --mesh adir.off --center 0 --radius 1 -o s.txt
expect "missing file" 1 "'none.off' does not exist" -- "$pmm" select --mesh none.off --center 0 --radius 1 -o s.txt
cp "$data/elephant.off" mesh.stl
expect "unknown extension" 1 "unknown format '.stl'" -- "$pmm" select --mesh mesh.stl --center 0 --radius 1 -o s.txt
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n' > zero.obj
expect "OBJ index 0" 1 "line 4: face 0: vertex reference '0' is not a non-zero integer" -- "$pmm" select --mesh zero.obj --center 0 --radius 1 -o s.txt
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' > range.obj
expect "OBJ index out of range" 1 "vertex reference 9 is out of range: the file has 3 vertices" -- "$pmm" select --mesh range.obj --center 0 --radius 1 -o s.txt
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n' > relative.obj
expect "OBJ relative index" 1 "relative vertex reference -4 goes before the first vertex" -- "$pmm" select --mesh relative.obj --center 0 --radius 1 -o s.txt
printf 'ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n' > promises.ply
expect "PLY count beyond the file" 1 "header promises 1000000000 'vertex' elements" -- "$pmm" select --mesh promises.ply --center 0 --radius 1 -o s.txt
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0123456789' > binary.ply
expect "PLY binary truncated" 1 "binary.ply'.*(cannot hold|the file ends before)" -- "$pmm" select --mesh binary.ply --center 0 --radius 1 -o s.txt
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n' > nan.ply
expect "PLY NaN" 1 "nan.ply', line 11: vertex 1: its y coordinate is not a number" -- "$pmm" select --mesh nan.ply --center 0 --radius 1 -o s.txt
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nend_header\n0 0\n1 0\n0 1\n' > noz.ply
expect "PLY without z" 1 "needs the scalar properties x, y and z" -- "$pmm" select --mesh noz.ply --center 0 --radius 1 -o s.txt
# a far vertex makes needles, on which CGAL's heat method would loop forever: select must end
awk 'NR == 4 { print "1e9 1e9 1e9"; next } { print }' "$data/elephant.off" > needle.off
expect "needles around a far vertex (select ends)" 0 "topological disk" -- "$pmm" select --mesh needle.off --center 97 --radius 0.15 -o needle_roi.txt
rm -f needle_roi.txt
# the same checks in merge: a vertex of the feature at 1e300
awk 'NR == 101 { print "1e300 0 0"; next } { print }' "$data/elephant.off" > spoiled.off
expect "merge with a vertex at 1e300" 1 "spoiled.off', line 101: vertex 97: its x coordinate is 1e\+300" -- "$pmm" merge --source spoiled.off --target src.off --source-roi roi.txt --feature feature.txt --target-roi troi.txt -o m.off

# --- selection and correspondence files --------------------------------------------------------------
printf '\n1 2 99999\n' > bad_sel.txt
expect "selection index out of range" 1 "face index 99999 is out of range: the mesh has 5558 faces" -- "$pmm" merge --source src.off --target src.off --source-roi bad_sel.txt --feature feature.txt --target-roi troi.txt -o m.off
printf '\n1 2 -3\n' > neg_sel.txt
expect "selection negative index" 1 "neg_sel.txt', line 2, token 3 \('-3'\): negative index" -- "$pmm" merge --source src.off --target src.off --source-roi neg_sel.txt --feature feature.txt --target-roi troi.txt -o m.off
awk '{ print $1, 1, 2, 3 }' C.txt > C_equal.txt
expect "corresponding points all equal" 1 "all the corresponding points of the band vertices coincide" -- "$pmm" boundary "${bnd_args[@]}" --correspondence C_equal.txt --report R.json
awk '{ print $1, $2 * 1e300, $3, $4 }' C.txt > C_huge.txt
expect "corresponding points at 1e300" 1 "beyond the accepted magnitude" -- "$pmm" boundary "${bnd_args[@]}" --correspondence C_huge.txt --report R.json
awk '{ print $1, $2 * 1e-9, $3 * 1e-9, $4 * 1e-9 }' C.txt > C_tiny.txt
expect "corresponding points a billion times smaller" 1 "span .* times the band's extent" -- "$pmm" boundary "${bnd_args[@]}" --correspondence C_tiny.txt --report R.json
awk '{ print $1, "inf", $3, $4 }' C.txt > C_inf.txt
expect "corresponding point infinite" 1 "C_inf.txt', line 1: the x coordinate of vertex [0-9]+ is infinite" -- "$pmm" boundary "${bnd_args[@]}" --correspondence C_inf.txt --report R.json

# --- options -----------------------------------------------------------------------------------------
for a in 0,0,1e308,1 0,0,0,1e308 0,0,0,1e-300 0,0,nan,1 1e308,0,0,1 0,0,0,0 0,0,0,-1 1,2,3 0,0,0,1,5; do
  expect "--alignment $a (correspondence)" 2 "alignment" -- "$pmm" correspondence "${corr_args[@]}" --alignment "$a" -o C2.txt
  expect "--alignment $a (merge)" 2 "alignment" -- "$pmm" merge "${merge_args[@]}" --alignment "$a" -o m.off
done
expect "--alignment far away" 1 "maps outside the target region" -- "$pmm" merge "${merge_args[@]}" --alignment 1e40,0,0,1 -o m.off
expect "--alignment scale 1e5" 1 "maps outside the target region" -- "$pmm" merge "${merge_args[@]}" --alignment 0,0,0,1e5 -o m.off
expect "--feature-proximity 1e6" 2 "option --feature-proximity needs a number >= 0 and <= 64, not '1e6'" -- "$pmm" merge "${merge_args[@]}" --feature-proximity 1e6 -o m.off
expect "--feature-proximity 1e6 (boundary)" 2 "option --feature-proximity needs a number" -- "$pmm" boundary "${bnd_args[@]}" --correspondence C.txt --report R.json --feature-proximity 1e6
expect "--feature-stiffness 0" 2 "option --feature-stiffness needs a number > 0 and <= 1e\+?0?6, not '0'" -- "$pmm" merge "${merge_args[@]}" --feature-stiffness 0 -o m.off
expect "--feature-stiffness nan" 2 "option --feature-stiffness" -- "$pmm" merge "${merge_args[@]}" --feature-stiffness nan -o m.off
expect "--feature-stiffness 1e7" 2 "option --feature-stiffness" -- "$pmm" merge "${merge_args[@]}" --feature-stiffness 1e7 -o m.off
expect "--max-iterations huge" 2 "option --max-iterations needs an integer from 0 to 10000" -- "$pmm" merge "${merge_args[@]}" --max-iterations 99999999999 -o m.off
for r in 0 -1 nan inf 1e308 abc; do
  expect "--radius $r" 2 "option --radius needs a number > 0" -- "$pmm" select --mesh src.off --center 0 --radius "$r" -o s.txt
done
expect "--center -1" 2 "option --center needs an integer from 0" -- "$pmm" select --mesh src.off --center -1 --radius 1 -o s.txt
expect "--center beyond the mesh" 1 "has 2775 vertices" -- "$pmm" select --mesh src.off --center 2775 --radius 1 -o s.txt
expect "-o with an empty name" 2 "option -o needs a value" -- "$pmm" merge "${merge_args[@]}" -o ""
expect "-o with an unknown mesh extension" 2 "the file name must end with .off, .obj, .ply" -- "$pmm" merge "${merge_args[@]}" -o m.xyz
expect "--distortion-ply not PLY" 2 "distortion-ply 'd.off': the file name must end with .ply" -- "$pmm" merge "${merge_args[@]}" -o m.off --distortion-ply d.off
for sub in select correspondence boundary merge demo; do
  expect "$sub --help" 0 "usage: poisson_mesh_merge $sub" -- "$pmm" $sub --help
done

# --- the user's files --------------------------------------------------------------------------------
expect "select -o = its mesh" 2 "-o 'src.off' is the same file as the input --mesh" -- "$pmm" select --mesh src.off --center 97 --radius 0.1 -o src.off
expect "correspondence -o = its source" 2 "is the same file as the input --source" -- "$pmm" correspondence "${corr_args[@]}" -o ./src.off
expect "correspondence -o = a selection" 2 "is the same file as the input --feature" -- "$pmm" correspondence "${corr_args[@]}" -o feature.txt
expect "merge -o = source (other spelling)" 2 "is the same file as the input --source" -- "$pmm" merge "${merge_args[@]}" -o adir.off/../src.off
ln -f src.off hardlink.off; ln -sf src.off symlink.off
expect "merge -o = a hard link to the source" 2 "is the same file as the input --source" -- "$pmm" merge "${merge_args[@]}" -o hardlink.off
expect "merge -o = a symbolic link to the source" 2 "is the same file as the input --source" -- "$pmm" merge "${merge_args[@]}" -o symlink.off
expect "merge --report = an input" 2 "--report 'troi.txt' is the same file as the input --target-roi" -- "$pmm" merge "${merge_args[@]}" -o m.off --report troi.txt
cp "$data/colored_tetra.ply" tgt.ply
expect "merge --distortion-ply = an input" 2 "is the same file as the input --target" -- "$pmm" merge --source src.off --target tgt.ply "${merge_args[@]:4}" -o m.off --distortion-ply tgt.ply
expect "merge -o = --report" 2 "--report 'out.off' is the same file as -o 'out.off'" -- "$pmm" merge "${merge_args[@]}" -o out.off --report out.off
expect "boundary --report = its correspondence" 2 "is the same file as the input --correspondence" -- "$pmm" boundary "${bnd_args[@]}" --correspondence C.txt --report C.txt
expect "-o is a directory" 2 "-o 'adir.off' is a directory" -- "$pmm" merge "${merge_args[@]}" -o adir.off
expect "-o in a missing folder" 1 "cannot write -o 'nofolder/m.off'" -- "$pmm" merge "${merge_args[@]}" -o nofolder/m.off
expect "failing correspondence keeps an existing -o" 1 "not in the region of interest" -- "$pmm" correspondence --source src.off --source-roi feature.txt --feature roi.txt --target src.off --target-roi troi.txt -o existing.off
expect "failing merge keeps existing outputs" 1 "maps outside the target region" -- "$pmm" merge "${merge_args[@]}" --alignment 1e40,0,0,1 -o existing.off --report C.txt.json --distortion-ply existing.ply
expect "a successful merge writes its outputs" 0 "written to existing.off" -- "$pmm" merge "${merge_args[@]}" -o existing.off --report r.json
if grep -q "an existing output" existing.off; then failed=$((failed + 1)); echo "FAILED: the successful merge did not replace existing.off"; else passed=$((passed + 1)); fi
ln -sf existing.off link_out.off
expect "a successful merge writes through a symbolic link" 0 "written to link_out.off" -- "$pmm" merge "${merge_args[@]}" -o link_out.off
if [ -L link_out.off ] && cmp -s link_out.off existing.off; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: the symbolic link output was replaced, not written through"; fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
