#!/usr/bin/env bash
# nonobtuse-adapt as a user runs it: the moving front on a bundled domain.
# Asserts the files it must write, the keys of steps.json, that each step's
# triangle counts add up, and re-checks every step's mesh exactly against the
# written domain with nonobtuse-check (an independent reader and checker).
#   adapt_front.sh BIN_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1 src=$2 out=$3/adapt_front
rm -rf "$out"
"$bin/nonobtuse-adapt" "$src/examples/data/simple-polygon_20_0dda68ed.poly" --steps 4 --levels 2 --out "$out" --quiet
for k in 000 001 002 003; do
  test -s "$out/step_$k.eoff" || { echo "missing step_$k.eoff"; exit 1; }
  grep -q "<svg" "$out/step_$k.svg" || { echo "missing or empty step_$k.svg"; exit 1; }
  "$bin/nonobtuse-check" "$out/step_$k.eoff" "$out/domain.poly" >/dev/null
done
test ! -e "$out/step_004.eoff" || { echo "a fifth step was written"; exit 1; }
python3 - "$out/steps.json" <<'PY'
import json, sys
steps = json.load(open(sys.argv[1]))
assert len(steps) == 4, len(steps)
keys = {"step", "leaves_refined", "leaves_coarsened", "triangles_removed", "triangles_added", "triangles", "microseconds"}
previous = None
for i, s in enumerate(steps):
    missing = keys - s.keys()
    assert not missing, (i, missing)
    assert s["step"] == i
    if previous is not None:  # the change sets add up to the mesh sizes
        assert previous + s["triangles_added"] - s["triangles_removed"] == s["triangles"], (i, s)
    previous = s["triangles"]
assert steps[0]["leaves_refined"] > 0 and any(s["leaves_coarsened"] > 0 for s in steps)
print("steps.json ok:", [s["triangles"] for s in steps])
PY
echo "adapt_front: ok"
