#!/usr/bin/env bash
# Installs the dependencies (setup.sh), configures build/ in Release and builds.
#
#   bash scripts/build.sh                      # everything (examples, tests, benchmarks)
#   bash scripts/build.sh bcc_mesh_3 ...       # only these targets
#
# Environment:
#   BCC_DATA_DIR     where setup.sh puts meshes/*.off (default <repo>/build/data); passed to CMake
#   BCC_BUILD_DIR    build folder (default <repo>/build)
#   BCC_BUILD_JOBS   parallel compile jobs (default 2). A CGAL translation unit takes ~2.5 GB (3.8 GB with
#                    make_mesh_3), so the default drops to 1 when less than 8 GB of memory is available.
set -euo pipefail

REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BCC_BUILD_DIR:-${REPO_ROOT}/build}"
export BCC_DATA_DIR="${BCC_DATA_DIR:-${REPO_ROOT}/build/data}"

bash "${REPO_ROOT}/scripts/setup.sh"
mkdir -p "${BCC_DATA_DIR}"
BCC_DATA_DIR="$(cd "${BCC_DATA_DIR}" && pwd)"

if [[ -n "${BCC_BUILD_JOBS:-}" ]]; then
  jobs="${BCC_BUILD_JOBS}"
else
  jobs=2
  avail_kb="$(awk '/^MemAvailable:/ {print $2}' /proc/meminfo 2>/dev/null || echo 0)"
  if [[ -n "${avail_kb}" && "${avail_kb}" -gt 0 && "${avail_kb}" -lt $((8 * 1024 * 1024)) ]]; then
    jobs=1
  fi
fi

mkdir -p "${BUILD_DIR}"
configure_log="${BUILD_DIR}/bcc_mesh_3_configure.log"
if ! cmake -S "${REPO_ROOT}" -B "${BUILD_DIR}" -DCMAKE_BUILD_TYPE=Release -DBCC_DATA_DIR="${BCC_DATA_DIR}" \
     >"${configure_log}" 2>&1; then
  cat "${configure_log}" >&2
  echo "build.sh: CMake configuration failed (log: ${configure_log})." >&2
  exit 1
fi
grep -E 'NOTICE|Warning|WARNING' "${configure_log}" || true

targets=()
if (($# > 0)); then
  targets=(--target "$@")
fi
echo "build.sh: building ${*:-all} in ${BUILD_DIR} (Release, -j${jobs})"
cmake --build "${BUILD_DIR}" -j "${jobs}" "${targets[@]}"
