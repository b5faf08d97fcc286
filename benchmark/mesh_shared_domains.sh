#!/usr/bin/env bash
# Meshes every shared polygon domain with the precision of
# test/support/domain_table.h (and the 35 CG:SHOP 2025 instances unsnapped),
# verified exactly, and prints one TSV row per domain:
# domain, precision, leaves, max depth, vertices, triangles, fallbacks,
# non-double vertices, obtuse after rounding, seconds.
#   benchmark/mesh_shared_domains.sh [--slow] [--keep-stats DIR]
#     --slow adds the million-triangle domains; --keep-stats keeps each
#     domain's --stats JSON as DIR/<domain>.json (benchmark/case_coverage.py
#     reads them).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
shared=${NONOBTUSE_SHARED:-$here/../shared}
mesh=$here/build/bin/nonobtuse-mesh
tmp=$(mktemp -d)
slow=no
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --slow) slow=yes; shift ;;
    --keep-stats) keep=$2; mkdir -p "$keep"; shift 2 ;;
    *) echo "mesh_shared_domains.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
printf 'domain\tprecision\tleaves\tmax_depth\tvertices\ttriangles\tfallbacks\tnon_double\tobtuse_after_rounding\tseconds\n'
run() {
  local file=$1 prec=$2
  local args=()
  [ "$prec" != 0 ] && args=(--precision "$prec")
  local t0=$(date +%s.%N)
  if "$mesh" "$file" "${args[@]}" --quiet --svg "" --stats "$tmp/s.json" 2>"$tmp/err"; then
    local t1=$(date +%s.%N)
    [ -n "$keep" ] && cp "$tmp/s.json" "$keep/$(basename "$file" .poly).json"
    key() { sed -n "s/^  \"$1\": \([^,]*\),*$/\1/p" "$tmp/s.json" | head -n 1; }
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(basename "$file")" "$prec" "$(key leaves)" "$(key max_depth)" \
      "$(key vertices)" "$(key triangles)" "$(key fallbacks)" "$(key non_double_vertices)" \
      "$(key obtuse_after_rounding)" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')"
  else
    printf '%s\t%s\tFAILED: %s\n' "$(basename "$file")" "$prec" "$(head -c 200 "$tmp/err")"
  fi
}
# Keep in step with test/support/domain_table.h.
table="gmsh_t1_rectangle 16 p2t_deadly_quad 16 cgal_issue781_tiny_edge 16 triangle_A 16 cgal_lettre_A_2 16
earcut_text_plate 0 burkardt_double_hex 16 burkardt_p08_pie_notch 16 burkardt_airfoil_exterior 16
trianglenet_superior 16 ne50_lake_superior 16 earcut_eberly6 16 burkardt_p13_sandia_fork 16 naca0012 16
p2t_bird 16 p2t_nazca_heron 16 earcut_hilbert 0 cgshop_ortho_250 0 cgshop_simple_polygon_250 0 ne50_greenland 16"
[ "$slow" = yes ] && table="$table ne50_afroeurasia 16 p2t_debug2 16"
set -- $table
while [ $# -gt 0 ]; do run "$shared/domains/$1.poly" "$2"; shift 2; done
for f in "$shared"/domains/cgshop2025/*.poly; do run "$f" 0; done
rm -rf "$tmp"
