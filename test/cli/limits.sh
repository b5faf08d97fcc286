#!/usr/bin/env bash
# Limits of big inputs, as a user of nonobtuse-mesh sees them: an input whose
# quadtree would not fit is refused before building (the estimate, the limit,
# the options that raise it) or stopped during the build (the leaves reached,
# the quad and its level); exit status 1 and nothing written either way. And
# the inputs of issue 10 each meshed within the limits or refused, never killed.
#   limits.sh BIN_DIR SOURCE_DIR WORK_DIR [SHARED_DIR]   (SHARED_DIR: p2t_debug2 at --precision 30)
set -euo pipefail
bin=$1 src=$2 out=$3/limits shared=${4:-}
rm -rf "$out"; mkdir -p "$out"
data="$src/test/data/domains"
fail() { echo "FAIL: $*"; exit 1; }

# refused NAME EXPECTED-TEXT... -- ARGS: exit status 1, every text in stderr, no output file.
refused() {
  local name=$1; shift
  local texts=()
  while [ "$1" != "--" ]; do texts+=("$1"); shift; done
  shift
  local status=0
  "$bin/nonobtuse-mesh" "$@" -o "$out/$name.eoff" --stats "$out/$name.json" --write-domain "$out/$name.poly" \
    --svg "$out/$name.svg" --quiet 2>"$out/$name.err" || status=$?
  [ "$status" = 1 ] || { cat "$out/$name.err"; fail "$name: exit status $status, expected 1"; }
  for t in "${texts[@]}"; do grep -qF -- "$t" "$out/$name.err" || { cat "$out/$name.err"; fail "$name: no '$t'"; }; done
  for ext in eoff json poly svg; do test ! -e "$out/$name.$ext" || fail "$name: a refused run wrote $name.$ext"; done
  echo "refused as expected: $name: $(cut -c1-160 "$out/$name.err")"
}

# The letter A with --max-size 0.05: 5.7e7 leaves (bad_alloc or the OOM killer before the limits).
# (An 8 GB budget, not the default half of physical memory, so that no machine tries to build it.)
refused letter_A_max_size "the quadtree would have about 5.76e+07 leaves" "from the size bound" \
  "(every in-domain quad down to level 16)" "(memory budget 8000 MB, at 320 bytes a leaf)" \
  "raise it with --max-leaves N or --memory-budget MB" -- \
  "$data/cgal_lettre_A_2.poly" --precision 16 --max-size 0.05 --memory-budget 8000

# Estimated (about 3200 leaves) above the limit: refused before building.
refused estimate_above "the quadtree would have about 3189 leaves" "above the leaf limit 3000 (--max-leaves)" -- \
  "$data/triangle_A.poly" --precision 16 --max-leaves 3000
# The memory budget as the limit: 1 MB is 3276 leaves at 320 bytes a leaf (estimated 3189 leaves,
# built 4018: stopped during the build).
refused memory_budget "would pass the leaf limit 3276 (memory budget 1 MB, at 320 bytes a leaf)" -- \
  "$data/triangle_A.poly" --precision 16 --memory-budget 1
# Estimated below, built above (4018 leaves): stopped during the build, naming the quad and its level.
refused build_guard "leaf limit reached: the quadtree has 3499 leaves" "(level " \
  "would pass the leaf limit 3500 (--max-leaves)" -- "$data/triangle_A.poly" --precision 16 --max-leaves 3500
"$bin/nonobtuse-mesh" "$data/triangle_A.poly" --precision 16 --max-leaves 4018 -o "$out/A.eoff" --quiet \
  --write-domain "$out/A.poly"
"$bin/nonobtuse-check" "$out/A.eoff" "$out/A.poly" >/dev/null

# A 9.3e-10 radian angle (2^-30) that straddles no axis, at a vertex of depth 30: Lemma 5's cone.
printf '3 2 0 0\n1 1/1073741824 1/1073741824\n2 1 1\n3 1 536870913/536870912\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n' \
  >"$out/needle.in.poly"
refused needle "from acute angles" "mostly the acute angle of 9.31e-10 radians at vertex 1 (line 2)" \
  "raise it with --max-leaves N" -- "$out/needle.in.poly"

# Two vertices 2^-50 apart: depth 50, refused by the depth limit (48) with the option named; meshed with 52.
printf '5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 1/1125899906842624 1\n5 0 1\n5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 5\n5 5 1\n0\n' \
  >"$out/close.in.poly"
refused close_default "needs quadtree depth 50 to sit on a quad corner, above the depth limit 48" "raise --max-depth" -- \
  "$out/close.in.poly"
"$bin/nonobtuse-mesh" "$out/close.in.poly" --max-depth 52 -o "$out/close.eoff" --write-domain "$out/close.poly" \
  >"$out/close.out"
grep -q "checked exactly: no angle above 90" "$out/close.out" || { cat "$out/close.out"; fail "close: not meshed"; }
"$bin/nonobtuse-check" "$out/close.eoff" "$out/close.poly" >/dev/null

# Bad values are refused before any work.
refused zero_leaves "--max-leaves expects a positive integer, got '0'" -- "$data/triangle_A.poly" --max-leaves 0
refused bad_budget "--memory-budget expects a positive integer, got '-5'" -- "$data/triangle_A.poly" --memory-budget -5

# A run within the limits says what the estimate was.
"$bin/nonobtuse-mesh" "$data/triangle_A.poly" --precision 16 --quadtree-only >"$out/estimate.out"
grep -qF "quadtree      4018 leaves, max depth 16 (estimated before building: 3189; limit " "$out/estimate.out" ||
  { cat "$out/estimate.out"; fail "no estimate in the statistics"; }

# And writes it, with the limit, into --stats.
"$bin/nonobtuse-mesh" "$data/triangle_A.poly" --precision 16 --quadtree-only --max-leaves 5000 --stats "$out/e.json" --quiet
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert (s['leaves'], s['estimated_leaves'], s['leaf_limit']) == (4018, 3189, 5000), s" "$out/e.json"

# p2t_debug2 at --precision 30 (the optional large domain): refused before building, in well under a second.
if [ -n "$shared" ]; then
  test -e "$shared/domains/p2t_debug2.poly" ||
    fail "$shared/domains/p2t_debug2.poly is missing (set -DNONOBTUSE_SHARED_DIR=<folder holding domains/>)"
  refused debug2_precision_30 "the quadtree would have about 1.64e+07 leaves" "from acute angles" \
    "raise it with --max-leaves N or --memory-budget MB" -- "$shared/domains/p2t_debug2.poly" --precision 30 \
    --memory-budget 4000
fi
echo "limits: ok"
