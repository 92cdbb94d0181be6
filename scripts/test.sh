#!/usr/bin/env bash
# Quick start 2: installs the dependencies, builds everything (Release) and runs all tests with ctest.
#
#   bash scripts/test.sh [extra ctest arguments, e.g. -R Lambda or -LE comparison]
#
# Exits non-zero if the build fails, a test fails, or a test executable is configured but no test is found.
# Succeeds with a notice when no test executable is configured yet (no test/BCC_mesh_3/test_*.cpp).
# Environment: BCC_DATA_DIR (meshes/*.off, default <repo>/build/data), BCC_BUILD_DIR, BCC_BUILD_JOBS (see
# build.sh), BCC_TEST_JOBS (ctest -j, default 2), BCC_TEST_TIMEOUT (seconds per test, default 900).
set -euo pipefail

REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BCC_BUILD_DIR:-${REPO_ROOT}/build}"
export BCC_DATA_DIR="${BCC_DATA_DIR:-${REPO_ROOT}/build/data}"

start=${SECONDS}
bash "${REPO_ROOT}/scripts/build.sh"
BCC_DATA_DIR="$(cd "${BCC_DATA_DIR}" && pwd)"

# "<target> <label>" per configured Google Test executable, written by test/BCC_mesh_3/CMakeLists.txt.
executables_file="${BUILD_DIR}/bcc_mesh_3_test_executables.txt"
executables=""
no_tests=ignore
while read -r target label || [[ -n "${target:-}" ]]; do
  [[ -n "${target:-}" ]] || continue
  executables+="${executables:+ }${target}"
  no_tests=error
  count="$(ctest --test-dir "${BUILD_DIR}" -N -L "^${label}\$" | sed -n 's/^Total Tests: *//p')"
  if [[ "${count:-0}" -eq 0 ]]; then
    echo "test.sh: ${target} is configured but ctest knows none of its tests (label ${label})." >&2
    exit 1
  fi
done < <(cat "${executables_file}" 2>/dev/null || true)
if [[ -z "${executables}" ]]; then
  echo "test.sh: NOTICE: no test executable is configured (no test/BCC_mesh_3/test_*.cpp yet)."
fi

echo "test.sh: ctest in ${BUILD_DIR} (test executables: ${executables:-none})"
ctest --test-dir "${BUILD_DIR}" --output-on-failure --no-tests="${no_tests}" \
  -j "${BCC_TEST_JOBS:-2}" --timeout "${BCC_TEST_TIMEOUT:-900}" "$@"

# Sanitized and fuzzed runs (clang, AddressSanitizer + UBSan): a subset of the tests, and each libFuzzer target for
# BCC_FUZZ_SECONDS (default 30) from its seeds. BCC_SKIP_SANITIZERS=1 skips both.
if [[ "${BCC_SKIP_SANITIZERS:-0}" != 1 ]]; then
  bash "${REPO_ROOT}/test/BCC_mesh_3/fuzz/run_sanitized_tests.sh" "${BUILD_DIR}/sanitize"
  bash "${REPO_ROOT}/test/BCC_mesh_3/fuzz/run_fuzz.sh" "${BCC_FUZZ_SECONDS:-30}" "${BUILD_DIR}/fuzz"
fi

echo "test.sh: all tests passed ($((SECONDS - start)) s including setup and build)."
