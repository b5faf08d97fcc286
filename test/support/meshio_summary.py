#!/usr/bin/env python3
"""Reads mesh files with meshio (an independent VTK / gmsh reader) and prints
what it read, for test/test_fem_formats.cpp to compare with the mesh written.

    meshio_summary.py FILE...

For each file, between the lines "BEGIN <file>" and "END <file>":
    points <n>
    p <x> <y> <z>                     n lines, repr() of each double (reads back to that double)
    block <cell type> <count>         per cell block, in meshio's order, then
    c <i> <j> ...                     count lines: 0-based indices into the points above
    cell_data <name> <block> <count> sum <s> min <a> max <b>
    v <value> ...                     the values of that block, one line
    point_data <name> <count> sum <s> min <a> max <b>
    v <value> ...
    tags <cell type> <physical tag> <count>   (gmsh) cells of that type per gmsh:physical tag
    field_data <name> <value> ...     (gmsh) physical names: tag, dimension
Integer arrays are printed as integers, floating-point ones with repr().
A file meshio cannot read: "error <file>: <message>" and exit status 1.
A cell index that names no point also counts as unreadable: meshio does not
check it (a vtu index past the end, or a missing gmsh node tag read as -1).
The readers are called directly (meshio.vtu.read, meshio.gmsh.read):
meshio.read() prints a ReadError and calls sys.exit(1) instead of raising it.
"""
import sys

import meshio
import numpy as np


def values(a):
    a = np.asarray(a).ravel()
    if np.issubdtype(a.dtype, np.integer):
        return [str(int(x)) for x in a]
    return [repr(float(x)) for x in a]


def stats(a):
    a = np.asarray(a).ravel()
    if a.size == 0:
        return "sum 0 min 0 max 0"
    s, lo, hi = a.sum(), a.min(), a.max()
    if np.issubdtype(a.dtype, np.integer):
        return f"sum {int(s)} min {int(lo)} max {int(hi)}"
    return f"sum {float(s)!r} min {float(lo)!r} max {float(hi)!r}"


def read(path):
    if path.endswith(".vtu"):
        return meshio.vtu.read(path)
    if path.endswith(".msh"):
        return meshio.gmsh.read(path)
    return meshio.read(path)


def summarize(path):
    m = read(path)
    for block in m.cells:
        d = np.asarray(block.data)
        if d.size and (d.min() < 0 or d.max() >= len(m.points)):
            raise ValueError(f"a {block.type} cell names point {int(d.min() if d.min() < 0 else d.max())}"
                             f" of {len(m.points)}")
    out = [f"BEGIN {path}", f"points {len(m.points)}"]
    for p in m.points:
        out.append("p " + " ".join(repr(float(x)) for x in p))
    for block in m.cells:
        out.append(f"block {block.type} {len(block.data)}")
        for cell in block.data:
            out.append("c " + " ".join(str(int(i)) for i in cell))
    for name in sorted(m.cell_data):
        for k, a in enumerate(m.cell_data[name]):
            out.append(f"cell_data {name} {k} {np.asarray(a).size} {stats(a)}")
            out.append("v " + " ".join(values(a)))
    for name in sorted(m.point_data):
        a = m.point_data[name]
        if name == "gmsh:dim_tags":  # two entries per point: not a scalar field
            continue
        out.append(f"point_data {name} {np.asarray(a).size} {stats(a)}")
        out.append("v " + " ".join(values(a)))
    if "gmsh:physical" in m.cell_data:
        count = {}
        for block, tags in zip(m.cells, m.cell_data["gmsh:physical"]):
            for t in np.asarray(tags).ravel():
                key = (block.type, int(t))
                count[key] = count.get(key, 0) + 1
        for (tpe, t), n in sorted(count.items()):
            out.append(f"tags {tpe} {t} {n}")
    for name in sorted(m.field_data):
        out.append(f"field_data {name} " + " ".join(values(m.field_data[name])))
    out.append(f"END {path}")
    return out


def main():
    status = 0
    for path in sys.argv[1:]:
        try:
            lines = summarize(path)
        except Exception as e:  # meshio raises ReadError, XML parsers their own errors
            print(f"error {path}: {type(e).__name__}: {e}")
            status = 1
            continue
        sys.stdout.write("\n".join(lines) + "\n")
    return status


if __name__ == "__main__":
    sys.exit(main())
