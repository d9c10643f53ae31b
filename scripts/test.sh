#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh -DPMM_BUILD_BENCHMARKS=OFF   # the benchmarks are not tests: build them by hand
ctest --test-dir build --output-on-failure -j "$(nproc)"
