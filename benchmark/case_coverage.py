#!/usr/bin/env python3
"""Per-sub-case coverage of the leaf cases over meshed domains.

  benchmark/mesh_shared_domains.sh --keep-stats /tmp/stats > /tmp/domains.tsv
  benchmark/case_coverage.py /tmp/stats doc/cases/index.md

Reads every nonobtuse-mesh --stats JSON in the folder and the list of cases
of the case atlas (doc/cases/index.md, drawn from the dispatcher by
case-atlas), and prints Markdown: for every case, the leaves that used it over
all domains, in how many domains, and where most; the cases no domain reached;
and, per domain with two-edge leaves, the most side points on one and its
triangles. A leaf of section 5.4 (two edges, separate sides, e.g.
"BL'-0+BR'-0") counts for each of its two cases.
"""
import json
import os
import re
import sys


def atlas_cases(index_md):
    names = []
    with open(index_md) as f:
        for line in f:
            if line.startswith("## "):
                break  # the failure atlas and the maps follow the case list
            m = re.match(r"- \[(.+)\]\(", line)
            if m:
                names.append(m.group(1))
    return names


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: case_coverage.py STATS_DIR doc/cases/index.md")
    folder, index_md = sys.argv[1], sys.argv[2]
    cases = atlas_cases(index_md)
    leaves = {c: 0 for c in cases}
    domains = {c: 0 for c in cases}
    most = {c: ("", 0) for c in cases}
    two_edge = []
    files = sorted(f for f in os.listdir(folder) if f.endswith(".json"))
    for f in files:
        with open(os.path.join(folder, f)) as h:
            s = json.load(h)
        name = f[:-5]
        seen = {}
        for combined, count in s.get("cases", {}).items():
            for c in combined.split("+"):
                seen[c] = seen.get(c, 0) + count
        for c, count in seen.items():
            if c not in leaves:  # a case the atlas does not list: report it, it is news
                leaves[c], domains[c], most[c] = 0, 0, ("", 0)
            leaves[c] += count
            domains[c] += 1
            if count > most[c][1]:
                most[c] = (name, count)
        t = s.get("two_edge_leaves")
        if s.get("two_edge", 0) and t:
            two_edge.append((name, s["two_edge"], t["max_side_points"], t["triangles_at_max_side_points"],
                             t["max_triangles"]))
    print(f"Coverage over {len(files)} domains.\n")
    print("| case | leaves | domains | most in |")
    print("|---|---:|---:|---|")
    for c in sorted(leaves):
        d, n = most[c]
        print(f"| {c}{'' if c in cases else ' (not in the atlas)'} | {leaves[c]} | {domains[c]} | "
              f"{d + ' (' + str(n) + ')' if n else '-'} |")
    unreached = [c for c in cases if leaves[c] == 0]
    print(f"\n{len(cases) - len(unreached)} of the atlas's {len(cases)} cases reached; not reached: "
          f"{', '.join(unreached) if unreached else 'none'}.\n")
    print("| domain | two-edge leaves | most side points on one | its triangles | most triangles |")
    print("|---|---:|---:|---:|---:|")
    for row in sorted(two_edge, key=lambda r: -r[2]):
        print("| " + " | ".join(str(x) for x in row) + " |")


if __name__ == "__main__":
    main()
