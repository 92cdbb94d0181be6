#!/usr/bin/env bash
# Tests of the command-line tool bcc_mesh_3 (examples/BCC_mesh_3/bcc_mesh_3.cpp), as users script against it:
# - a run on the default input writes the .mesh and the JSON report with the documented keys, and .vtu works;
# - .msh and .node/.ele hold the counts of the report, which carries the quality and Hausdorff figures; --no-smooth
#   turns the smoothing off, --histogram writes the SVG;
# - every rejected input or option exits non-zero (1 input, 2 usage) with one error line naming the file (plus the
#   usage line for usage errors), and leaves no output file and no temporary behind.
#
#   bash test_cli.sh <path to bcc_mesh_3> <scratch dir>
#
# Works in a fresh folder under the scratch dir, removed when every check passes (kept for inspection otherwise).
# Uses python3 to parse the report when it is installed, and greps the keys otherwise.
set -uo pipefail

if (($# != 2)); then
  echo "usage: test_cli.sh <path to bcc_mesh_3> <scratch dir>" >&2
  exit 2
fi
cli="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
mkdir -p "$2"
work="$(mktemp -d "$2/run.XXXXXX")"
cd "${work}" || exit 1

failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# ------------------------------------------------------------------------------------------------ success

report_keys=(vertices tets min_dihedral_deg max_dihedral_deg timings_s certified_min_dihedral_deg input lambda inside_test
             max_depth min_depth flatness face_size_rule max_cell_size uniform_surface grading angle_bound_deg octree_leaves
             angle_bound_snapped_nodes max_angle_bound_snap_distance domain lattice_nodes lattice_tets cut_edges snapped_nodes steiner_points)

check_report() {
  local json=$1 mesh=$2
  if command -v python3 >/dev/null 2>&1; then
    python3 -m json.tool "${json}" >/dev/null || { fail "${json} is not valid JSON"; return; }
    python3 - "${json}" "${mesh}" "${report_keys[@]}" <<'EOF' || fail "${json}: content check failed"
import json, re, sys
report, mesh, keys = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3:]
missing = [k for k in keys if k not in report]
assert not missing, "missing keys: %s" % missing
assert isinstance(report["timings_s"], dict) and report["timings_s"], "timings_s is not a non-empty object"
assert report["max_depth"] == 4 and report["domain"] == "inside", "settings not reported as given"
assert report["tets"] > 0 and report["vertices"] > 0, "empty result"
assert 0 < report["min_dihedral_deg"] <= report["max_dihedral_deg"] < 180, "dihedral angles out of range"
# The .mesh file holds exactly the tetrahedra and vertices the report counts.
text = open(mesh).read()
count = int(re.search(r"^Tetrahedra\s+(\d+)", text, re.M).group(1))
assert count == report["tets"], "report says %d tets, %s has %d" % (report["tets"], mesh, count)
count = int(re.search(r"^Vertices\s+(\d+)", text, re.M).group(1))
assert count == report["vertices"], "report says %d vertices, %s has %d" % (report["vertices"], mesh, count)
EOF
  else
    echo "NOTE: python3 not found; only grepping the report keys"
    local key
    for key in "${report_keys[@]}"; do
      grep -q "\"${key}\":" "${json}" || fail "${json} lacks the key ${key}"
    done
  fi
}

# no leftover temporaries (.<name>.<random>.tmp) in the current folder
check_no_temporaries() {
  local left
  left="$(find . -maxdepth 2 -name '*.tmp' | head -1)"
  [[ -z "${left}" ]] || fail "$1: temporary ${left} left behind"
}

"${cli}" --max-depth 4 -o x.mesh --report r.json >stdout.txt 2>stderr.txt
rc=$?
[[ ${rc} -eq 0 ]] || fail "default input at depth 4: exit ${rc}: $(cat stderr.txt)"
[[ -s x.mesh ]] || fail "default input: x.mesh missing or empty"
[[ -s r.json ]] || fail "default input: r.json missing or empty"
[[ ! -s stderr.txt ]] || fail "default input: unexpected stderr: $(cat stderr.txt)"
grep -q "bcc_default_surface.off" stdout.txt || fail "default input: summary does not name the input"
grep -q "dihedral angles" stdout.txt || fail "default input: summary lacks the dihedral angles"
[[ -s r.json && -s x.mesh ]] && check_report r.json x.mesh
check_no_temporaries "default input"

"${cli}" --max-depth 4 -o x.vtu --quiet >stdout.txt 2>stderr.txt
rc=$?
[[ ${rc} -eq 0 ]] || fail ".vtu output: exit ${rc}: $(cat stderr.txt)"
head -c 200 x.vtu 2>/dev/null | grep -q "<VTKFile" || fail ".vtu output: x.vtu missing or not a VTK file"
[[ ! -s stdout.txt ]] || fail "--quiet: stdout not empty"
check_no_temporaries ".vtu output"

# --------------------------------------------------------------------------- smoothing, quality report, exports
# .msh and .node/.ele hold what the report counts; the report carries the quality figures; --no-smooth turns the
# smoothing off (and the surface is then farther from the input); the SVG is written.
"${cli}" --max-depth 4 -o s.msh --report s.json --histogram s.svg --quiet >stdout.txt 2>stderr.txt
rc=$?
[[ ${rc} -eq 0 ]] || fail ".msh + histogram: exit ${rc}: $(cat stderr.txt)"
[[ ! -s stderr.txt ]] || fail ".msh + histogram: stderr is not a terminal, yet: $(cat stderr.txt)"
grep -q "</svg>" s.svg 2>/dev/null || fail "--histogram: s.svg missing or unfinished"
"${cli}" --max-depth 4 -o n.node --report n.json --no-smooth --quiet >stdout.txt 2>stderr.txt
rc=$?
[[ ${rc} -eq 0 ]] || fail ".node + --no-smooth: exit ${rc}: $(cat stderr.txt)"
[[ -s n.node && -s n.ele ]] || fail ".node output: n.node or n.ele missing"
"${cli}" --max-depth 4 --smooth-iterations 1 --quiet >stdout.txt 2>stderr.txt || fail "--smooth-iterations 1: exit $?"
# --threads: the same bytes for one and two threads, and the count in the report
"${cli}" --max-depth 4 -o t1.mesh --threads 1 --report t1.json --quiet >stdout.txt 2>stderr.txt || fail "--threads 1: exit $?"
"${cli}" --max-depth 4 -o t2.mesh --threads 2 --quiet >stdout.txt 2>stderr.txt || fail "--threads 2: exit $?"
cmp -s t1.mesh t2.mesh || fail "--threads 1 and --threads 2 wrote different meshes"
grep -q '"threads": 1,' t1.json || fail "--threads 1: the report has no \"threads\": 1"
grep -q '"face_size_rule": "none",' t1.json || fail "the report does not name the default face-size rule"
grep -q '"max_cell_size": null,' t1.json || fail "the report has a max_cell_size without --max-cell-size"
# --max-cell-size and --face-size-rule reach the octree: more tets, reported as given
"${cli}" --max-depth 5 --max-cell-size 0.05 --face-size-rule split-long-faces --report sized.json --quiet \
  >stdout.txt 2>stderr.txt || fail "--max-cell-size: exit $?"
"${cli}" --max-depth 5 --report unsized.json --quiet >stdout.txt 2>stderr.txt || fail "--max-depth 5: exit $?"
if command -v python3 >/dev/null 2>&1; then
  python3 - sized.json unsized.json <<'EOF2' || fail "--max-cell-size / --face-size-rule report check failed"
import json, sys
sized, unsized = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert sized["max_cell_size"] == 0.05 and sized["face_size_rule"] == "split-long-faces", "options not reported"
assert sized["tets"] > unsized["tets"] and sized["octree_leaves"] > unsized["octree_leaves"], "no refinement"
assert sized["min_dihedral_deg"] > sized["certified_min_dihedral_deg"], "bound not kept"
EOF2
fi
if command -v python3 >/dev/null 2>&1 && [[ -s s.json && -s n.json ]]; then
  python3 - s.json n.json s.msh n.node n.ele <<'EOF' || fail "smoothing/quality report or .msh/.node content check failed"
import json, sys
smooth, rough = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
for key in ["hausdorff_mean", "hausdorff_max", "hausdorff_mesh_to_input_mean", "hausdorff_input_to_mesh_max",
            "boundary_dihedral_min_deg", "boundary_triangle_angle_min_deg", "radius_ratio_min", "relative_volume_error",
            "smoothing_moves", "dihedral_histogram"]:
    assert key in smooth, "missing key " + key
for name in ["dihedral", "boundary_dihedral", "boundary_triangle_angle"]:
    h, per = smooth[name + "_histogram"], (3 if name == "boundary_triangle_angle" else 6)
    assert len(h) == 180 and sum(h) == per * smooth[name + "_count"] > 0, name + " histogram does not add up"
assert smooth["smoothing"] is True and smooth["smoothing_moves"] > 0 and "smooth" in smooth["timings_s"]
assert rough["smoothing"] is False and rough["smoothing_moves"] == 0 and "smooth" not in rough["timings_s"]
assert smooth["hausdorff_mean"] < rough["hausdorff_mean"], "smoothing did not bring the surface closer"
assert smooth["min_dihedral_deg"] >= smooth["certified_min_dihedral_deg"], "smoothing broke the angle bound"
assert smooth["tets"] == rough["tets"] and smooth["vertices"] == rough["vertices"], "smoothing changed the mesh"
msh = open(sys.argv[3]).read().split("\n")
assert msh[0] == "$MeshFormat" and msh[1] == "2.2 0 8", "not a Gmsh 2.2 ASCII file"
assert int(msh[msh.index("$Nodes") + 1]) == smooth["vertices"], ".msh node count differs from the report"
elements = msh[msh.index("$Elements") + 2:msh.index("$EndElements")]
assert sum(1 for line in elements if line.split()[1] == "4") == smooth["tets"], ".msh tetrahedron count differs"
assert int(open(sys.argv[4]).readline().split()[0]) == rough["vertices"], ".node count differs from the report"
assert int(open(sys.argv[5]).readline().split()[0]) == rough["tets"], ".ele count differs from the report"
EOF
fi
check_no_temporaries "smoothing and exports"

# ------------------------------------------------------------------------------------------------ failures

# expect_failure <description> <exit code> <name the message must contain> <arguments...>
# Runs the tool with -o out/o.mesh --report out/r.json followed by the arguments (so that later flags override),
# and checks the exit code, the error line(s) and that out/ stays empty.
expect_failure() {
  local what=$1 code=$2 name=$3 before=${failures}
  shift 3
  rm -rf out && mkdir out
  "${cli}" -o out/o.mesh --report out/r.json "$@" >stdout.txt 2>stderr.txt
  local rc=$? lines
  lines="$(wc -l <stderr.txt)"
  [[ ${rc} -eq ${code} ]] || fail "${what}: exit ${rc}, expected ${code}"
  head -1 stderr.txt | grep -q "^bcc_mesh_3: error: .*${name}" ||
    fail "${what}: first stderr line does not name ${name}: $(head -1 stderr.txt)"
  if ((code == 2)); then
    [[ ${lines} -eq 2 ]] && sed -n 2p stderr.txt | grep -q "^usage: bcc_mesh_3" ||
      fail "${what}: expected the error line and the usage line, got ${lines} lines"
  else
    [[ ${lines} -eq 1 ]] || fail "${what}: expected one stderr line, got ${lines}"
  fi
  [[ -z "$(ls -A out)" ]] || fail "${what}: left in out/: $(ls -A out | tr '\n' ' ')"
  ((failures > before)) || echo "ok (exit ${rc}): ${what}: $(head -1 stderr.txt)"
}

tet_vertices='0 0 0\n1 0 0\n0 1 0\n0 0 1\n'
printf "OFF\n4 0 0\n${tet_vertices}" >no_polygons.off
printf "OFF\n4 3 0\n${tet_vertices}3 0 2 1\n3 0 1 3\n3 0 3 2\n" >open.off
printf 'OFF\n4 4 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >flat.off
printf 'this is not an OFF file\n' >garbage.off
printf 'solid\n' >garbage.stl
mkdir -p a_directory.off
: >unknown.xyz
# CGAL's OFF and OBJ readers reject out-of-range indices and "nan"/"inf" text themselves; its PLY reader passes such
# indices through and binary formats carry any float, so these inputs reach the tool's own checks.
printf "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n\
element face 4\nproperty list uchar int vertex_indices\nend_header\n${tet_vertices}3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 77\n" \
  >bad_index.ply
# binary STL: 80-byte header, 4 triangles (normal, 3 vertices as float32, 2-byte attribute); the first vertex of
# each triangle has z = NaN (0x7fc00000).
{
  head -c 80 /dev/zero
  printf '\x04\x00\x00\x00'
  for _ in 1 2 3 4; do
    head -c 12 /dev/zero
    printf '\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\xc0\x7f'
    printf '\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00'
    printf '\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00'
    printf '\x00\x00'
  done
} >nan.stl
# binary PLY of the tetrahedron with z = +infinity (0x7f800000) at its last vertex
{
  printf 'ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n'
  printf 'property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n'
  printf '\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00'
  printf '\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00'
  printf '\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00'
  printf '\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x7f'
  printf '\x03\x00\x00\x00\x00\x02\x00\x00\x00\x01\x00\x00\x00'
  printf '\x03\x00\x00\x00\x00\x01\x00\x00\x00\x03\x00\x00\x00'
  printf '\x03\x00\x00\x00\x00\x03\x00\x00\x00\x02\x00\x00\x00'
  printf '\x03\x01\x00\x00\x00\x02\x00\x00\x00\x03\x00\x00\x00'
} >infinite.ply

expect_failure "missing file" 1 missing.off missing.off
expect_failure "directory" 1 a_directory.off a_directory.off
expect_failure "unknown input extension" 1 unknown.xyz unknown.xyz
expect_failure "unparsable OFF" 1 garbage.off garbage.off
expect_failure "unparsable STL" 1 garbage.stl garbage.stl
expect_failure "no polygons" 1 no_polygons.off no_polygons.off
expect_failure "NaN coordinate" 1 nan.stl nan.stl
expect_failure "infinite coordinate" 1 infinite.ply infinite.ply
expect_failure "index out of range" 1 bad_index.ply bad_index.ply
expect_failure "open surface, exact inside test forced" 1 open.off open.off --inside-test exact
expect_failure "unknown inside test" 2 open.off open.off --inside-test maybe
expect_failure "no valid faces" 1 flat.off flat.off
expect_failure "non-numeric lambda" 2 open.off open.off --lambda abc
expect_failure "lambda 0.5" 2 open.off open.off --lambda 0.5
expect_failure "lambda 0" 2 bcc_default_surface.off --lambda 0
expect_failure "non-numeric depth" 2 open.off --max-depth four open.off
expect_failure "depth 11" 2 open.off open.off --max-depth 11
expect_failure "depth 1" 2 open.off open.off --max-depth 1
expect_failure "fractional depth" 2 open.off open.off --max-depth 4.5
expect_failure "unknown domain" 2 open.off open.off --domain sideways
expect_failure "unknown flag" 2 open.off open.off --frobnicate
expect_failure "missing flag value" 2 open.off open.off --lambda
expect_failure "two inputs" 2 open.off open.off flat.off
expect_failure "unknown output extension" 2 out/o.xyz --max-depth 2 -o out/o.xyz
expect_failure "negative smoothing iterations" 2 bcc_default_surface.off --smooth-iterations -1
expect_failure "non-numeric smoothing iterations" 2 bcc_default_surface.off --smooth-iterations many
expect_failure "negative thread count" 2 bcc_default_surface.off --threads -1
expect_failure "non-numeric thread count" 2 bcc_default_surface.off --threads all
expect_failure "unknown face-size rule" 2 bcc_default_surface.off --face-size-rule bigger
expect_failure "zero cell size" 2 bcc_default_surface.off --max-cell-size 0
expect_failure "non-numeric cell size" 2 bcc_default_surface.off --max-cell-size nan
expect_failure "histogram not .svg" 2 bcc_default_surface.off --histogram out/h.png
expect_failure "output folder missing" 1 nowhere/o.mesh --max-depth 2 -o nowhere/o.mesh
expect_failure "report folder missing" 1 nowhere/r.json --max-depth 2 --report nowhere/r.json
mkdir -p out_is_a_directory.mesh
expect_failure "output is a directory" 1 out_is_a_directory.mesh --max-depth 2 -o out_is_a_directory.mesh

# ------------------------------------------------------------------------------------------------ readers
# The strict readers (BCC_mesh_3/IO/read_polygon_soup.h): malformed files of every format fail with one line.
tet_faces='3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'
: >empty.off
printf "OFF\n4 4 0\n0 0 0\n1 0 0\n" >truncated.off
printf "OFX\n4 4 0\n${tet_vertices}${tet_faces}" >wrong_header.off
printf "OFF\n999999999999 4 0\n${tet_vertices}${tet_faces}" >absurd_count.off
printf "OFF\n4 4 0\n${tet_vertices}3 0 2 1\n3 0 1 3\n3 0 -3 2\n3 1 2 3\n" >negative_index.off
printf "OFF\n4 4 0\n0 0 0\n1e999 0 0\n0 1 0\n0 0 1\n${tet_faces}" >overflow.off
printf "OFF\n4 4 0\n0 0 0\n1 zero 0\n0 1 0\n0 0 1\n${tet_faces}" >non_numeric.off
printf "OFF\n4 4 0\n${tet_vertices}${tet_faces}\x00\x01\x02\xff\xfe" >binary_garbage.off
printf "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 9\n" >bad_index.obj
printf "solid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n" >truncated.stl
head -c 200 /dev/zero >size_mismatch.stl
printf "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\n\
element face 4\nproperty list uchar int vertex_indices\nend_header\n${tet_vertices}${tet_faces}" >absurd_count.ply
printf "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n\
element face 4\nproperty list uchar int vertex_indices\nend_header\n${tet_vertices}3 0 2 1\n3 0 1\n" >truncated.ply
# a flat disk (a square of two triangles) encloses no volume
printf "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n" >disk.off
expect_failure "empty file" 1 empty.off empty.off
expect_failure "truncated OFF" 1 truncated.off truncated.off
expect_failure "wrong OFF header" 1 wrong_header.off wrong_header.off
expect_failure "absurd OFF vertex count" 1 absurd_count.off absurd_count.off
expect_failure "negative OFF index" 1 negative_index.off negative_index.off
expect_failure "overflowing coordinate" 1 overflow.off overflow.off
expect_failure "non-numeric coordinate" 1 non_numeric.off non_numeric.off
expect_failure "binary garbage in OFF" 1 binary_garbage.off binary_garbage.off
expect_failure "OBJ index out of range" 1 bad_index.obj bad_index.obj
expect_failure "truncated ASCII STL" 1 truncated.stl truncated.stl
expect_failure "binary STL of the wrong size" 1 size_mismatch.stl size_mismatch.stl
expect_failure "absurd PLY vertex count" 1 absurd_count.ply absurd_count.ply
expect_failure "truncated PLY" 1 truncated.ply truncated.ply
expect_failure "flat disk (no enclosed volume)" 1 disk.off disk.off

# expect_success <description> <input> <text the summary must contain>: the tetrahedron in another format meshes.
expect_success() {
  "${cli}" "$2" --max-depth 3 >stdout.txt 2>stderr.txt
  local rc=$?
  if [[ ${rc} -ne 0 ]]; then
    fail "$1: exit ${rc}: $(cat stderr.txt)"
  elif ! grep -q "$3" stdout.txt; then
    fail "$1: the summary lacks '$3'"
  else
    echo "ok: $1"
  fi
}
printf "COFF\r\n# a comment line\r\n4 4 0 # counts\r\n0 0 0 255 0 0\r\n1 0 0 0 255 0\r\n0 1 0 0 0 255\r\n\
0 0 1 9 9 9\r\n3 0 2 1\r\n3 0 1 3\r\n3 0 3 2\r\n3 1 2 3\r\n" >coff_crlf.off
printf "# tet\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\ng all\n\
f 1/1/1 3/1/1 2/1/1\nf 1//1 2//1 4//1\nf 1/1 4/1 3/1\nf -3 -2 -1\n" >faces.obj
printf "solid t\n" >ascii.stl
for f in "0 0 0|0 1 0|1 0 0" "0 0 0|1 0 0|0 0 1" "0 0 0|0 0 1|0 1 0" "1 0 0|0 1 0|0 0 1"; do
  IFS='|' read -r a b c <<<"${f}"
  printf "facet normal 0 0 0\n outer loop\n  vertex %s\n  vertex %s\n  vertex %s\n endloop\nendfacet\n" \
    "${a}" "${b}" "${c}" >>ascii.stl
done
printf "endsolid t\n" >>ascii.stl
{
  printf 'ply\nformat binary_big_endian 1.0\ncomment big endian\nelement vertex 4\nproperty double x\n'
  printf 'property double y\nproperty double z\nelement face 4\nproperty list uchar uint vertex_indices\nend_header\n'
  zero='\x00\x00\x00\x00\x00\x00\x00\x00' one='\x3f\xf0\x00\x00\x00\x00\x00\x00'
  printf "${zero}${zero}${zero}${one}${zero}${zero}${zero}${one}${zero}${zero}${zero}${one}"
  printf '\x03\x00\x00\x00\x00\x00\x00\x00\x02\x00\x00\x00\x01'
  printf '\x03\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x03'
  printf '\x03\x00\x00\x00\x00\x00\x00\x00\x03\x00\x00\x00\x02'
  printf '\x03\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00\x03'
} >big_endian.ply
expect_success "COFF with comments and CRLF" coff_crlf.off "inside test exact"
expect_success "OBJ with v/vt/vn and relative indices" faces.obj "inside test exact"
expect_success "ASCII STL" ascii.stl "inside test exact"
expect_success "binary big-endian PLY" big_endian.ply "inside test exact"
expect_success "open surface (winding number)" open.off "inside test winding number"

# A failed run leaves an older file at the output path as it was.
echo old >old.mesh
"${cli}" disk.off -o old.mesh >/dev/null 2>&1
[[ "$(cat old.mesh)" == old ]] || fail "a failed run changed an existing output file"
check_no_temporaries "failures"

if ((failures > 0)); then
  echo "test_cli.sh: ${failures} check(s) failed; files kept in ${work}"
  exit 1
fi
cd / && rm -rf "${work}"
echo "test_cli.sh: all checks passed"
