#!/usr/bin/env bash
# Builds a subset of the Google Tests with clang, AddressSanitizer and UndefinedBehaviorSanitizer, and runs it.
#
#   bash test/BCC_mesh_3/fuzz/run_sanitized_tests.sh [build dir (default build/sanitize)]
#
# The subset: test_robust_input.cpp (winding number oracle, corrupted inputs, rejection, scale invariance) on its
# quick cases, kept small because sanitized code runs several times slower. BCC_DATA_DIR as for the other tests.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "${here}/../../.." && pwd)"
build="${1:-${repo}/build/sanitize}"
mkdir -p "${build}"
data="${BCC_DATA_DIR:-${repo}/build/data}"
cxx="$(command -v clang++ || command -v clang++-14)"

"${cxx}" -std=c++17 -g -O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer \
  -frounding-math -I"${repo}/include" -DBCC_DEFAULT_DATA_DIR="\"${data}\"" \
  "${repo}/test/BCC_mesh_3/test_robust_input.cpp" -o "${build}/test_robust_input_sanitized" \
  -lgtest -lgtest_main -lpthread -lgmp -lmpfr
BCC_DATA_DIR="${data}" UBSAN_OPTIONS=print_stacktrace=1 \
  "${build}/test_robust_input_sanitized" \
  --gtest_filter='Robust_input.No_enclosed_volume_is_rejected:Robust_input.Non_manifold_edges_and_vertices:Robust_input.Local_frame:Robust_input.Scale_and_offset_invariance'
