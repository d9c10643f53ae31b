#!/usr/bin/env bash
# Builds the tests and the command-line program with AddressSanitizer (and LeakSanitizer) and
# UndefinedBehaviorSanitizer, the first finding fatal (-fno-sanitize-recover), in ./build-sanitize,
# and runs the whole test suite under them (the CLI tests included). .ci/run runs it after the
# normal suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DPMM_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  > build-sanitize.log 2>&1 || { cat build-sanitize.log; exit 1; }
cmake --build build-sanitize -j "$(nproc)" >> build-sanitize.log 2>&1 || { tail -n 80 build-sanitize.log; exit 1; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)"
