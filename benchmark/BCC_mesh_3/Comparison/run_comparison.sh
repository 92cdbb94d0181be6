#!/usr/bin/env bash
# Compares BCC_mesh_3 with TetGen and CGAL Mesh_3 and writes benchmark/RESULTS.md, benchmark/results/comparison.csv,
# benchmark/results/comparison_runs.jsonl and benchmark/results/histograms/<mesh>.svg.
#
#   bash benchmark/BCC_mesh_3/Comparison/run_comparison.sh [--runs N] [--depth D] [--only] [MESH.off ...]
#
# Meshes: bunny00, armadillo, dino, elephant, fandisk, ChineseDragon-10kv and cow of libcgal-demo (extracted by
# scripts/setup.sh), then any given (--only: just those). --runs: rounds for the medians (default 3); --depth:
# BCC max_depth for every mesh (default: chosen per mesh, see compare.py). Takes about half an hour on 2 cores.
#
# Environment: BCC_COMPARISON_BUILD_DIR (default <repo>/build-comparison: its own build folder, configured with
# -DBCC_BUILD_COMPARISON=ON; mesh_3_runner needs ~66 s and 3.8 GB to compile), BCC_DATA_DIR (default
# <repo>/build/data), BCC_BUILD_JOBS (default 1).
set -euo pipefail

REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
BUILD_DIR="${BCC_COMPARISON_BUILD_DIR:-${REPO_ROOT}/build-comparison}"
export BCC_DATA_DIR="${BCC_DATA_DIR:-${REPO_ROOT}/build/data}"

bash "${REPO_ROOT}/scripts/setup.sh"
mkdir -p "${BUILD_DIR}"
cmake -S "${REPO_ROOT}" -B "${BUILD_DIR}" -DCMAKE_BUILD_TYPE=Release -DBCC_DATA_DIR="${BCC_DATA_DIR}" \
  -DBCC_BUILD_COMPARISON=ON >"${BUILD_DIR}/configure.log" 2>&1 || { cat "${BUILD_DIR}/configure.log" >&2; exit 1; }
cmake --build "${BUILD_DIR}" -j "${BCC_BUILD_JOBS:-1}" --target bcc_runner tetgen_runner mesh_3_runner histogram_svg

python3 "${REPO_ROOT}/benchmark/BCC_mesh_3/Comparison/compare.py" \
  --bin "${BUILD_DIR}/benchmark/BCC_mesh_3/Comparison" --data "${BCC_DATA_DIR}" --out "${REPO_ROOT}/benchmark" "$@"
