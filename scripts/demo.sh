#!/usr/bin/env bash
# Sets up, builds the command-line program and runs the main job: the demo merge on CGAL's
# meshes, optimal against unoptimized boundary (outputs in ./pmm_demo, table on stdout).
set -euo pipefail
cd "$(dirname "$0")/.."
PMM_WITH_RENDERER=1 bash scripts/setup.sh
PMM_TARGET=poisson_mesh_merge bash scripts/build.sh
./build/examples/Poisson_mesh_merging/poisson_mesh_merge demo -o pmm_demo "$@"
