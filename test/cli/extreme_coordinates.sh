#!/usr/bin/env bash
# Extreme coordinates as a user of nonobtuse-mesh sees them (issue 10):
# 1e300 and 1e-300, integers of 2^70, precision 61. Each is meshed (and the
# written mesh re-checked exactly by nonobtuse-check) or refused with a
# message that says why and what to change, exit status 1 and nothing written.
#   extreme_coordinates.sh BIN_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1 out=$3/extreme_coordinates
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
square() { printf '4 2 0 0\n1 0 0\n2 %s 0\n3 %s %s\n4 0 %s\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n' "$2" "$2" "$2" "$2" >"$out/$1"; }
triangle() { printf '3 2 0 0\n1 0 0\n2 %s 0\n3 0 %s\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n' "$2" "$3" >"$out/$1"; }
square big.in.poly 1e300
square tiny.in.poly 1e-300
square int70.in.poly 1180591620717411303424            # 2^70
triangle big_triangle.in.poly 1e300 3e299
triangle int70_triangle.in.poly 1180591620717411303424 1180591620717411303423  # 2^70, 2^70 - 1

refused() {  # refused NAME TEXT -- ARGS
  local name=$1 text=$2; shift 3
  local status=0
  "$bin/nonobtuse-mesh" "$@" -o "$out/$name.eoff" --write-domain "$out/$name.poly" --quiet 2>"$out/$name.err" || status=$?
  [ "$status" = 1 ] || { cat "$out/$name.err"; fail "$name: exit status $status, expected 1"; }
  grep -qF -- "$text" "$out/$name.err" || { cat "$out/$name.err"; fail "$name: no '$text'"; }
  test ! -e "$out/$name.eoff" && test ! -e "$out/$name.poly" || fail "$name: a refused run wrote its outputs"
  echo "refused as expected: $name: $(cut -c1-150 "$out/$name.err")"
}
meshed() {  # meshed NAME TEXT -- ARGS: meshed, TEXT in the statistics, the written mesh re-checked exactly
  local name=$1 text=$2; shift 3
  "$bin/nonobtuse-mesh" "$@" -o "$out/$name.eoff" --write-domain "$out/$name.poly" >"$out/$name.out" 2>&1 ||
    { cat "$out/$name.out"; fail "$name: not meshed"; }
  grep -qF -- "$text" "$out/$name.out" || { cat "$out/$name.out"; fail "$name: no '$text'"; }
  grep -qF "checked exactly: no angle above 90" "$out/$name.out" || fail "$name: not checked"
  "$bin/nonobtuse-check" "$out/$name.eoff" "$out/$name.poly" >"$out/$name.check" ||
    { cat "$out/$name.check"; fail "$name: nonobtuse-check failed"; }
  echo "meshed as expected: $name: $(grep '^mesh' "$out/$name.out")"
}

refused big "vertex 2 (line 3) at (1e300, 0) needs quadtree depth 697 to sit on a quad corner, above the depth limit 48" \
  -- "$out/big.in.poly"
# The reported smallest angle against one computed here from the exact mesh
# (each triangle scaled to unit size first): doubles of 1e300 (1e-300)
# overflow (underflow) in the products of an angle; before the mesher scaled
# them it reported 45 degrees for the snapped 1e300 square, whose smallest angle is 1.79.
min_angle_agrees() {  # min_angle_agrees NAME
  python3 - "$out/$1.eoff" "$out/$1.out" <<'PY'
import math, re, sys
from fractions import Fraction as F
lines = [l.split() for l in open(sys.argv[1]) if l.strip() and not l.startswith('#')]
nv, nt = int(lines[1][0]), int(lines[1][1])
v = [(F(a), F(b)) for a, b, *_ in lines[2:2 + nv]]
best = 180.0
for l in lines[2 + nv:2 + nv + nt]:
    t = [v[int(x)] for x in l[1:4]]
    for i in range(3):
        o, a, b = t[i], t[(i + 1) % 3], t[(i + 2) % 3]
        u = (a[0] - o[0], a[1] - o[1]); w = (b[0] - o[0], b[1] - o[1])
        s = max(abs(c) for c in u + w)
        u = [float(c / s) for c in u]; w = [float(c / s) for c in w]
        best = min(best, math.degrees(math.atan2(abs(u[0] * w[1] - u[1] * w[0]), u[0] * w[0] + u[1] * w[1])))
said = float(re.search(r"angles (\S+) \.\. 90 degrees", open(sys.argv[2]).read()).group(1))
assert abs(said - best) <= 1e-4 * best, (sys.argv[1], said, best)
print("smallest angle", said, "degrees, as computed from the exact mesh")
PY
}
meshed big_snapped "angles 1.78991 .. 90 degrees" -- "$out/big.in.poly" --precision 16
min_angle_agrees big_snapped
refused tiny "vertex 2 (line 3) at (1e-300, 0) is not dyadic relative to the root square (corner (0, 0), side 2^-996)" \
  -- "$out/tiny.in.poly"
meshed tiny_snapped " .. 90 degrees" -- "$out/tiny.in.poly" --precision 16
min_angle_agrees tiny_snapped
meshed int70 "mesh          4 vertices, 2 triangles (2 right), angles 45 .. 90 degrees" -- "$out/int70.in.poly"
grep -qF "root square   corner (0, 0), side 2^70" "$out/int70.out" || fail "int70: root square"
refused int70_triangle "needs quadtree depth 70 to sit on a quad corner, above the depth limit 48" \
  -- "$out/int70_triangle.in.poly"
refused precision_61 "precision 61 is outside 1..max depth (48): --precision B needs --max-depth B or more (at most 61)" \
  -- "$out/int70_triangle.in.poly" --precision 61
meshed int70_precision_61 "vertex depth  61" -- "$out/int70_triangle.in.poly" --precision 61 --max-depth 61
meshed big_precision_61 "vertex depth  61" -- "$out/big_triangle.in.poly" --precision 61 --max-depth 61
min_angle_agrees big_precision_61  # vertices closer than doubles resolve: 0 degrees reported before
refused precision_62 "precision 62 is outside 1..max depth (61)" -- "$out/big_triangle.in.poly" --precision 62 --max-depth 61
refused depth_62 "max depth 62 is outside 1..61" -- "$out/big_triangle.in.poly" --max-depth 62
echo "extreme_coordinates: ok"
