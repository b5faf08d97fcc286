#!/usr/bin/env bash
# nonobtuse-mesh --max-size H: every triangle lies in a quad of side <= H, so
# its bounding box is at most H wide and high (checked with exact fractions
# on the written .eoff); the mesh re-checks exactly; a size the depth limit
# cannot reach is refused with the limit named and nothing written.
#   max_size.sh BIN_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1 src=$2 out=$3/max_size
rm -rf "$out"; mkdir -p "$out"
dom="$src/examples/data/simple-polygon_20_0dda68ed.poly"
"$bin/nonobtuse-mesh" "$dom" --max-size 64 -o "$out/m.eoff" --svg "" --quiet --write-domain "$out/d.poly"
"$bin/nonobtuse-mesh" "$dom" -o "$out/base.eoff" --svg "" --quiet
"$bin/nonobtuse-check" "$out/m.eoff" "$out/d.poly" >/dev/null
python3 - "$out/m.eoff" "$out/base.eoff" <<'PY'
import sys
from fractions import Fraction as F
def read(path):
    lines = [l.split() for l in open(path) if l.strip()]
    nv, nt = int(lines[1][0]), int(lines[1][1])
    v = [(F(a), F(b)) for a, b, *_ in lines[2:2 + nv]]
    t = [tuple(int(x) for x in l[1:4]) for l in lines[2 + nv:2 + nv + nt]]
    return v, t
v, t = read(sys.argv[1])
_, base = read(sys.argv[2])
h = F(64)
for f in t:
    xs = [v[i][0] for i in f]; ys = [v[i][1] for i in f]
    assert max(xs) - min(xs) <= h and max(ys) - min(ys) <= h, f
assert len(t) > len(base), (len(t), len(base))
print("max-size ok:", len(base), "->", len(t), "triangles")
PY
if "$bin/nonobtuse-mesh" "$dom" --max-size 1e-30 -o "$out/never.eoff" --svg "" --quiet 2>"$out/err.txt"; then
  echo "--max-size 1e-30 was accepted"; exit 1
fi
grep -q "depth limit" "$out/err.txt" || { cat "$out/err.txt"; exit 1; }
test ! -e "$out/never.eoff" || { echo "a refused run wrote its output"; exit 1; }
echo "max_size: ok"
