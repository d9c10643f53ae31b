#!/usr/bin/env bash
# Fuzzes the readers of user input with libFuzzer (Debian's clang), AddressSanitizer and
# UndefinedBehaviorSanitizer: the mesh files, the selection files, the correspondence files and
# the command-line options (targets in test/Poisson_mesh_merging/fuzz/fuzz_targets.h).
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET (default 60)] [TARGET...]
# Each target starts from the corpus in the repository (its seeds and past findings), works in
# build-fuzz/corpus/TARGET, and writes what fails (crash, leak, timeout, out of memory) to
# build-fuzz/findings/TARGET/. Copy a finding into test/Poisson_mesh_merging/fuzz/corpus/TARGET/
# once it is fixed: the test suite runs every corpus file (test_fuzz_corpus).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"; shift || true
targets=("$@"); [ ${#targets[@]} -gt 0 ] || targets=(mesh_file selection_file correspondence_file options)
bash scripts/setup.sh
command -v clang++ >/dev/null || { echo "fuzz: clang++ is needed (Debian: clang, libclang-rt-dev)" >&2; exit 1; }
out=build-fuzz; mkdir -p "$out"
data="$PWD/build-fuzz/cgal_data"
flags=(-std=c++17 -O1 -g -DNDEBUG -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
       -I include -I /usr/include/eigen3 -DCGAL_DATA_DIR="\"$data\"")
status=0
for t in "${targets[@]}"; do
  if [ ! -x "$out/fuzz_$t" ] || [ -n "$(find include examples test/Poisson_mesh_merging -newer "$out/fuzz_$t" -name '*.h' -print -quit)" ]; then
    echo "fuzz: building fuzz_$t" >&2
    clang++ "${flags[@]}" -DPMM_FUZZ_TARGET="fuzz_$t" test/Poisson_mesh_merging/fuzz/fuzz_target.cpp \
      -o "$out/fuzz_$t" -lgmp -lmpfr
  fi
  mkdir -p "$out/corpus/$t" "$out/findings/$t"
  cp -n test/Poisson_mesh_merging/fuzz/corpus/$t/* "$out/corpus/$t/" 2>/dev/null || true
  echo "fuzz: running fuzz_$t for $seconds s" >&2
  if ! "$out/fuzz_$t" "$out/corpus/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=4096 -print_final_stats=1 -artifact_prefix="$out/findings/$t/" \
       > "$out/fuzz_$t.log" 2>&1; then
    status=1; echo "fuzz: fuzz_$t found a failure: see $out/fuzz_$t.log and $out/findings/$t/" >&2
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$out/fuzz_$t.log" | sed "s/^/fuzz_$t: /"
  echo "fuzz_$t: corpus $(ls "$out/corpus/$t" | wc -l) inputs, findings $(ls "$out/findings/$t" | wc -l)"
done
exit $status
