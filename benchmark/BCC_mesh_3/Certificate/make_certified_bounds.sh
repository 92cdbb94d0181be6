#!/usr/bin/env bash
# Regenerates the stored runs in doc/BCC_mesh_3/certificate/ from bcc_angle_bound --certify:
#  - the mesher's rules (extra snap to the default angle bound) on each lattice mode at lambda = 0.2,
#  - the stencils alone (--angle-bound 0) on the uniform lattice for lambda = 0.1 ... 0.45, whose proved
#    bounds are the table of include/CGAL/BCC_mesh_3/internal/certified_bounds.h.
# Usage: make_certified_bounds.sh BCC_ANGLE_BOUND [MAX_BOXES_AT_0.2] [MAX_BOXES_ELSEWHERE]
# With BCC_CERT_REUSE=1, stored runs that already exist are kept (the lambda = 0.2 run takes long).
set -euo pipefail
program=$1
boxes_default=${2:-1500000}
boxes_other=${3:-100000}
repo=$(cd "$(dirname "$0")/../../.." && pwd)
header=$repo/include/CGAL/BCC_mesh_3/internal/certified_bounds.h
out=$repo/doc/BCC_mesh_3/certificate
mkdir -p "$out"

value() { sed -n "s/^  \"$1\": \([0-9.]*\),\$/\1/p" "$2"; }

rows=""
for lambda in 0.1 0.15 0.2 0.25 0.3 0.35 0.4 0.45; do
  boxes=$boxes_other
  [ "$lambda" = 0.2 ] && boxes=$boxes_default
  json=$out/bcc_angle_bound_lambda_$lambda.json
  if [ "${BCC_CERT_REUSE:-0}" != 1 ] || [ ! -s "$json" ]; then
    "$program" --lattice uniform --angle-bound 0 --lambda "$lambda" --samples 25 --certify --max-boxes "$boxes" \
      --json > "$json.tmp"
    mv "$json.tmp" "$json"
  fi
  rows+="    {$lambda, $(value certified_min_dihedral_deg "$json"), $(value certified_min_dihedral_deg_both "$json"), "
  rows+="$(value min_dihedral_deg "$json"), $(value min_dihedral_deg_both "$json")},"$'\n'
  echo "lambda $lambda done" >&2
done
"$program" --lattice uniform --angle-bound 0 --lambda 0.2 --samples 25 --svg "$out/cases_lambda_0.2.svg" > /dev/null
for mode in graded uniform-surface uniform; do
  "$program" --lattice "$mode" --lambda 0.2 --samples 25 --certify --json \
    --svg "$out/cases_${mode}_lambda_0.2.svg" > "$out/bcc_angle_bound_${mode}_lambda_0.2.json"
  echo "$mode done" >&2
done
"$program" --lambda 0.2 --samples 25 --paper --svg "$out/cases_paper_lambda_0.2.svg" > /dev/null
"$program" --lambda 0.2 --samples 200 --paper --json > "$out/bcc_angle_bound_paper_lambda_0.2.json"

awk -v rows="$rows" '
  /BEGIN GENERATED TABLE/ { print; print "inline const Certified_bound* certified_bound_table(std::size_t& size)";
                            print "{"; print "  static const Certified_bound table[] = {"; printf "%s", rows;
                            print "  };"; print "  size = sizeof(table) / sizeof(table[0]);"; print "  return table;";
                            print "}"; skip = 1; next }
  /END GENERATED TABLE/ { skip = 0 }
  !skip { print }' "$header" > "$header.tmp"
mv "$header.tmp" "$header"
