#!/usr/bin/env bash
# Builds the libFuzzer targets of this folder with clang (AddressSanitizer + UndefinedBehaviorSanitizer) and runs
# each for a bounded time from a seed corpus written here.
#
#   bash test/BCC_mesh_3/fuzz/run_fuzz.sh [seconds per target (default 30)] [build dir (default build/fuzz)]
#
# The random seed is fixed (BCC_FUZZ_SEED, default 1) so that a CI failure can be replayed; set another seed to
# explore further. Inputs that once crashed a target live in regressions/<seeds>/ and join its seed corpus, so
# libFuzzer replays every one of them before it mutates anything.
# Needs clang and libclang-rt-14-dev (scripts/setup.sh installs them). A crash leaves its input as
# <build dir>/crash-* (libFuzzer's artifact) and makes the script fail; rerun a target on that file to reproduce.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "${here}/../../.." && pwd)"
seconds="${1:-30}"
build="${2:-${repo}/build/fuzz}"
mkdir -p "${build}"
build="$(cd "${build}" && pwd)"
cxx="$(command -v clang++ || command -v clang++-14)"
flags=(-std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I"${repo}/include"
       -DCGAL_DISABLE_ROUNDING_MATH_CHECK)

"${cxx}" "${flags[@]}" "${here}/fuzz_read_polygon_soup.cpp" -o "${build}/fuzz_read_polygon_soup"
"${cxx}" "${flags[@]}" -frounding-math "${here}/fuzz_pipeline.cpp" -o "${build}/fuzz_pipeline" -lgmp -lmpfr

# seeds: the tetrahedron in every format (first byte = format for the reader target), a few defects
corpus="${build}/corpus"
rm -rf "${corpus}" && mkdir -p "${corpus}/readers" "${corpus}/pipeline"
tet_off='OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'
printf "${tet_off}" >"${corpus}/pipeline/tet.off"
printf 'OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n' >"${corpus}/pipeline/open.off"
printf 'COFF\n# c\n4 4 0\n0 0 0 1 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n0 0 1 1 1 1\n4 0 2 1 3\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' \
  >"${corpus}/pipeline/coff.off"
printf "\x00${tet_off}" >"${corpus}/readers/off"
printf '\x01v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1/1/1 3//1 2\nf 1 2 4\nf -4 -1 -2\nf 2 3 4\n' >"${corpus}/readers/obj"
printf '\x02solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' \
  >"${corpus}/readers/stl"
printf '\x03ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' \
  >"${corpus}/readers/ply"

for seeds in readers pipeline; do
  if [ -d "${here}/regressions/${seeds}" ]; then cp "${here}/regressions/${seeds}"/* "${corpus}/${seeds}/"; fi
done

for seeds in readers pipeline; do
  if [ -d "${here}/regressions/${seeds}" ]; then cp "${here}/regressions/${seeds}"/* "${corpus}/${seeds}/"; fi
done

cd "${build}"
for target in fuzz_read_polygon_soup:readers fuzz_pipeline:pipeline; do
  name="${target%%:*}" seeds="${target##*:}"
  echo "run_fuzz.sh: ${name} for ${seconds} s"
  "./${name}" -seed="${BCC_FUZZ_SEED:-1}" -max_total_time="${seconds}" -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    "${corpus}/${seeds}" 2>"${name}.log" || { tail -40 "${name}.log"; echo "run_fuzz.sh: ${name} failed" >&2; exit 1; }
  grep -E "^stat::number_of_executed_units|Done" "${name}.log" | tail -2
done
echo "run_fuzz.sh: no crash"
