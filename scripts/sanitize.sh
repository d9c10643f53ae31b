#!/usr/bin/env bash
# Builds the tests and the command-line program with AddressSanitizer (and LeakSanitizer) and
# UndefinedBehaviorSanitizer, the first finding fatal (-fno-sanitize-recover), in ./build-sanitize,
# and runs the whole test suite under them (the CLI tests included). .ci/run runs it after the
# normal suite.
#
# Compiled at -O0 with line tables only (-g1): with CGAL's templates under both sanitizers, -O1 -g
# took 4x the time of the Release build and 9 GB for one file (test_stitch.cpp: 708 s, -O0: 215 s,
# Release: 172 s), which pushed CI past its time limit. The example programs other than the CLI
# are not built (PMM_BUILD_EXAMPLES=OFF): no test runs them. Nor is test_install
# (PMM_TEST_INSTALL=OFF): it builds and installs the package unsanitized in a build of its own, which
# the normal suite already does.
#
# -fno-sanitize=bool: CGAL 5.5's Eigen_sparse_matrix has a default constructor that leaves its
# bool members uninitialised, and the heat method (select_geodesic_disk()) swaps such a matrix
# (Heat_method_3/Surface_mesh_geodesic_distances_3.h:522, Eigen_sparse_matrix.h:107): a load of an
# invalid bool that is harmless (the values are overwritten) and not ours to fix. Every other check
# stays on. A finding aborts (abort_on_error=1 for both), so that no test taking exit 1 for an
# expected error can mistake a sanitizer's exit for it.
#
# Built without SuiteSparse (PMM_WITH_SUITESPARSE=OFF): the sanitized run covers the package's
# Eigen fallbacks (SimplicialLDLT, SparseLU), the normal run CHOLMOD and UMFPACK, and OpenBLAS's
# own threads and buffers are not instrumented.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
flags="-O0 -g1 -DNDEBUG -fsanitize=address,undefined -fno-sanitize=bool"
flags+=" -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Sanitize -DPMM_BUILD_BENCHMARKS=OFF \
  -DPMM_BUILD_EXAMPLES=OFF -DPMM_TEST_INSTALL=OFF -DPMM_WITH_SUITESPARSE=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  > build-sanitize.log 2>&1 || { cat build-sanitize.log; exit 1; }
cmake --build build-sanitize -j "$(nproc)" >> build-sanitize.log 2>&1 || { tail -n 80 build-sanitize.log; exit 1; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:abort_on_error=1
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)"
