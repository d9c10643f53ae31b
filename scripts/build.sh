#!/usr/bin/env bash
# Configures and builds (Release) in ./build. Extra arguments go to the configuration, e.g.
# -DPMM_BUILD_BENCHMARKS=OFF; PMM_TARGET=name builds one target only.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j "$(nproc)" ${PMM_TARGET:+--target "$PMM_TARGET"} >> build.log 2>&1 \
  || { tail -n 80 build.log; exit 1; }
