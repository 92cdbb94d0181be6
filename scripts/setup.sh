#!/usr/bin/env bash
# Installs what BCC_mesh_3 needs on Debian 12 and extracts CGAL's real test meshes.
#
#   bash scripts/setup.sh
#
# - apt: installs the packages below, non-interactively, and only if one of them is missing (dpkg-query), so a
#   re-run costs about a second. Runs apt as root, through sudo otherwise. BCC_SETUP_FORCE_APT=1 runs apt anyway.
# - data: extracts data/meshes/*.off of libcgal-demo's data.tar.gz into ${BCC_DATA_DIR:-<repo>/build/data}, so that
#   <dir>/meshes/bunny00.off, armadillo.off, dino.off, ... exist. Skipped when already done for the same tarball.
set -euo pipefail

REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DATA_DIR="${BCC_DATA_DIR:-${REPO_ROOT}/build/data}"
mkdir -p "${DATA_DIR}"
DATA_DIR="$(cd "${DATA_DIR}" && pwd)"

PACKAGES=(
  build-essential cmake
  libcgal-dev libcgal-demo
  libboost-dev libgmp-dev libmpfr-dev
  libgtest-dev libtbb-dev libeigen3-dev
  tetgen libtet1.5-dev
  python3
  clang libclang-rt-14-dev
)

# ---------------------------------------------------------------------------------------------------- packages
missing=()
for pkg in "${PACKAGES[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "${pkg}" 2>/dev/null || true)"
  if [[ "${status}" != "install ok installed" ]]; then
    missing+=("${pkg}")
  fi
done

if ((${#missing[@]} == 0)) && [[ "${BCC_SETUP_FORCE_APT:-0}" != 1 ]]; then
  apt_summary="all ${#PACKAGES[@]} packages already installed"
else
  if [[ "$(id -u)" -eq 0 ]]; then
    SUDO=()
  elif command -v sudo >/dev/null 2>&1; then
    SUDO=(sudo)
  else
    echo "setup.sh: missing packages (${missing[*]}) and neither root nor sudo; install them and re-run." >&2
    exit 1
  fi
  echo "setup.sh: installing ${missing[*]:-nothing missing (BCC_SETUP_FORCE_APT=1)}"
  export DEBIAN_FRONTEND=noninteractive
  # --no-install-recommends: libcgal-demo recommends the Qt5 stack, which nothing here uses.
  "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 -q update
  "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 -q install -y \
    --no-install-recommends "${PACKAGES[@]}"
  if ((${#missing[@]} == 0)); then
    apt_summary="ran apt-get (forced), nothing was missing"
  else
    apt_summary="installed ${#missing[@]} missing package(s): ${missing[*]}"
  fi
fi

# -------------------------------------------------------------------------------------------------------- data
TARBALL="$(dpkg -L libcgal-demo 2>/dev/null | grep -m1 '/data\.tar\.gz$' || true)"
if [[ -z "${TARBALL}" || ! -f "${TARBALL}" ]]; then
  TARBALL=/usr/share/doc/libcgal-dev/data.tar.gz
fi
if [[ ! -f "${TARBALL}" ]]; then
  echo "setup.sh: cannot find libcgal-demo's data.tar.gz (dpkg -L libcgal-demo)." >&2
  exit 1
fi

STAMP="${DATA_DIR}/.bcc_mesh_3_data_stamp"
stamp_value="${TARBALL} $(stat -c '%s %Y' "${TARBALL}")"
if [[ -f "${STAMP}" && "$(cat "${STAMP}")" == "${stamp_value}" && -f "${DATA_DIR}/meshes/bunny00.off" ]]; then
  data_summary="meshes already in ${DATA_DIR}/meshes"
else
  # Extract next to the target and swap it in, so that an interrupted run leaves no half-written folder.
  tmp="$(mktemp -d "${DATA_DIR}/.extract.XXXXXX")"
  trap 'rm -rf "${tmp}"' EXIT
  tar -xzf "${TARBALL}" -C "${tmp}" --wildcards --strip-components=1 'data/meshes/*.off'
  rm -rf "${DATA_DIR}/meshes"
  mv "${tmp}/meshes" "${DATA_DIR}/meshes"
  rm -rf "${tmp}"
  trap - EXIT
  echo "${stamp_value}" >"${STAMP}"
  data_summary="extracted $(find "${DATA_DIR}/meshes" -name '*.off' | wc -l) meshes into ${DATA_DIR}/meshes"
fi

echo "setup.sh: ${apt_summary}; ${data_summary}."
