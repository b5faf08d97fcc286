#!/bin/sh
# Scaling series (issue 9): one domain meshed by `nonobtuse-mesh --max-size H`
# for a list of H (each a quarter of the area of the last: about four times
# the triangles), every run with the default exact checks; prints a table of
# triangles, wall seconds, peak resident MB, microseconds and bytes per
# triangle, and writes an SVG plot of time and memory per triangle against
# the triangle count (log scale).
#
#   benchmark/scaling.sh [-b BUILD] [-t THREADS] [-o PLOT.svg] DOMAIN PRECISION H...
#   benchmark/scaling.sh ../shared/domains/triangle_A.poly 16 1 1/256 1/512 1/1024 1/2048 1/4096 1/8192
#
# Each run is its own process (peak resident size from /usr/bin/time -f %M,
# glibc's VmHWM); wall time is /usr/bin/time's %e and includes reading and
# the --stats writer.
set -eu
build=build
threads=0
plot=doc/speed/scaling.svg
while [ $# -gt 0 ]; do
  case "$1" in
    -b) build=$2; shift 2 ;;
    -t) threads=$2; shift 2 ;;
    -o) plot=$2; shift 2 ;;
    *) break ;;
  esac
done
[ $# -ge 3 ] || { sed -n 2,14p "$0"; exit 2; }
domain=$1
precision=$2
shift 2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rows=$tmp/rows.tsv
: >"$rows"
printf '%-10s %12s %9s %9s %9s %8s\n' max_size triangles wall_s peak_MB us/tri B/tri
for h in "$@"; do
  if ! /usr/bin/time -f '%e %M' -o "$tmp/time" "$build/bin/nonobtuse-mesh" "$domain" --precision "$precision" \
    --max-size "$h" --threads "$threads" --stats "$tmp/s.json" --quiet; then
    echo "$h: failed (out of memory or time?); the plot shows the points before it"
    break
  fi
  python3 - "$h" "$tmp/s.json" "$tmp/time" >>"$rows" <<'PY'
import json, sys
h, stats, timing = sys.argv[1:4]
s = json.load(open(stats))
wall, kb = open(timing).read().split()[-2:]
print("\t".join([h, str(s["triangles"]), wall, "%.1f" % (int(kb) / 1024)]))
PY
  tail -1 "$rows" | awk -F'\t' '{ printf "%-10s %12d %9.2f %9.1f %9.2f %8.0f\n", $1, $2, $3, $4, $3 * 1e6 / $2, $4 * 1048576 / $2 }'
done
python3 - "$rows" "$plot" "$domain" "$precision" "$threads" <<'PY'
import math, sys
rows, out, domain, precision, threads = sys.argv[1:6]
pts = [l.rstrip("\n").split("\t") for l in open(rows) if l.strip()]
n = [float(p[1]) for p in pts]
us = [float(p[2]) * 1e6 / float(p[1]) for p in pts]
bt = [float(p[3]) * 1048576 / float(p[1]) for p in pts]
W, H, L, R, T, B = 640, 400, 70, 70, 40, 50
x0, x1 = math.floor(math.log10(min(n))), math.ceil(math.log10(max(n)))
if x1 == x0: x1 += 1
def X(v): return L + (math.log10(v) - x0) / (x1 - x0) * (W - L - R)
def top(v): return max(v) * 1.15 if v else 1
ut, bt_top = top(us), top(bt)
def Y(v, t): return H - B - v / t * (H - T - B)
o = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="12">' % (W, H),
     '<rect width="100%" height="100%" fill="white"/>',
     '<text x="%d" y="20" text-anchor="middle">%s --precision %s, --max-size series, threads %s</text>' % (W / 2, domain.split("/")[-1], precision, threads)]
o.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (L, H - B, W - R, H - B))
o.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (L, T, L, H - B))
o.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (W - R, T, W - R, H - B))
for e in range(x0, x1 + 1):
    o.append('<text x="%.1f" y="%d" text-anchor="middle">1e%d</text>' % (X(10 ** e), H - B + 16, e))
    o.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>' % (X(10 ** e), T, X(10 ** e), H - B))
o.append('<text x="%d" y="%d" text-anchor="middle">triangles</text>' % (W / 2, H - 12))
for k in range(5):
    o.append('<text x="%d" y="%.1f" text-anchor="end" fill="#1f77b4">%.1f</text>' % (L - 6, Y(ut * k / 4, ut) + 4, ut * k / 4))
    o.append('<text x="%d" y="%.1f" fill="#d62728">%.0f</text>' % (W - R + 6, Y(bt_top * k / 4, bt_top) + 4, bt_top * k / 4))
o.append('<text x="16" y="%d" fill="#1f77b4" transform="rotate(-90 16 %d)" text-anchor="middle">wall microseconds per triangle</text>' % (H / 2, H / 2))
o.append('<text x="%d" y="%d" fill="#d62728" transform="rotate(90 %d %d)" text-anchor="middle">peak bytes per triangle</text>' % (W - 14, H / 2, W - 14, H / 2))
for v, t, c in ((us, ut, "#1f77b4"), (bt, bt_top, "#d62728")):
    o.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' % (c, " ".join("%.1f,%.1f" % (X(a), Y(b, t)) for a, b in zip(n, v))))
    for a, b in zip(n, v):
        o.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (X(a), Y(b, t), c))
o.append("</svg>")
open(out, "w").write("\n".join(o) + "\n")
print("wrote", out)
PY
