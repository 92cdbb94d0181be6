#!/usr/bin/env bash
# Quick start 1: installs the dependencies, builds the command-line tool and meshes the bundled default input
# (examples/BCC_mesh_3/data/bcc_default_surface.off), writing build/bcc_default.mesh (MEDIT) and
# build/bcc_default.json (report), then prints the summary.
#
#   bash scripts/demo.sh [extra bcc_mesh_3 options, e.g. --max-depth 7 --domain both]
set -euo pipefail

REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BCC_BUILD_DIR:-${REPO_ROOT}/build}"
CLI_SOURCE="${REPO_ROOT}/examples/BCC_mesh_3/bcc_mesh_3.cpp"

if ! bash "${REPO_ROOT}/scripts/build.sh" bcc_mesh_3; then
  if [[ ! -f "${CLI_SOURCE}" ]]; then
    echo "demo.sh: ${CLI_SOURCE#"${REPO_ROOT}"/} does not exist yet, so the target bcc_mesh_3 cannot be built." >&2
  fi
  echo "demo.sh: build of bcc_mesh_3 failed." >&2
  exit 1
fi

CLI="${BUILD_DIR}/examples/BCC_mesh_3/bcc_mesh_3"
OUT="${BUILD_DIR}/bcc_default.mesh"
REPORT="${BUILD_DIR}/bcc_default.json"

echo "demo.sh: ${CLI#"${REPO_ROOT}"/} -o ${OUT#"${REPO_ROOT}"/} --report ${REPORT#"${REPO_ROOT}"/} $*"
"${CLI}" -o "${OUT}" --report "${REPORT}" "$@"

if [[ ! -s "${OUT}" ]]; then
  echo "demo.sh: ${OUT} was not written." >&2
  exit 1
fi
# Counts straight from the MEDIT file, independent of what the tool printed.
awk -v f="${OUT#"${REPO_ROOT}"/}" '
  /^[ \t]*(Vertices|Triangles|Tetrahedra)[ \t]*$/ { key = $1; getline; n[key] = $1 }
  END { printf "demo.sh: wrote %s: %d vertices, %d boundary triangles, %d tetrahedra\n", f, n["Vertices"], n["Triangles"], n["Tetrahedra"] }
' "${OUT}"
