#!/usr/bin/env python3
"""Writes the four domains of the paper's section 8 (its figures are lost, so
these are designed to match the text; doc/experiments.md says how):

  wrench.poly          unsymmetric open-end wrench, 40 input vertices, no two-edge case
  hammer_sickle.poly   hammer and sickle, 35 input vertices, exactly one two-edge
                       case, at the hammer's upper tip
  almost_square.poly   almost-unit square, 4 vertices with 24-bit binary expansions
  arch.poly            an arch whose vertices have 5 binary digits (base level at depth 5)

Every coordinate is a dyadic rational k / 2^24 in [0, 1] (the root square is
the unit square), written as its exact decimal expansion, so the files are read
exactly and b = 24 digits is the domain as designed. Run from anywhere:
python3 examples/data/section8_domains.py  (stdlib only, deterministic).
"""
from fractions import Fraction as F
import math
import os

BITS = 24
HERE = os.path.dirname(os.path.abspath(__file__))


def dyadic(x, bits=BITS):
    """Nearest k / 2^bits, forced odd k so the expansion really has `bits` digits."""
    k = round(x * (1 << bits))
    if k % 2 == 0:
        k += 1
    return F(k, 1 << bits)


def exact_decimal(q):
    # q = k / 2^m: k * 5^m / 10^m, an exact decimal
    m = q.denominator.bit_length() - 1
    assert q.denominator == 1 << m
    n = q.numerator * 5 ** m
    s = str(n).rjust(m + 1, "0")
    out = (s[:-m] + "." + s[-m:]).rstrip("0").rstrip(".") if m else s
    return out


def write_poly(name, rings, comment, holes=()):
    """rings: list of lists of Fraction pairs; each ring a closed chain."""
    pts = [p for r in rings for p in r]
    lines = ["# " + l if l else "#" for l in comment.strip().splitlines()]
    lines.append(f"{len(pts)} 2 0 0")
    for i, (x, y) in enumerate(pts):
        lines.append(f"{i + 1} {exact_decimal(x)} {exact_decimal(y)}")
    lines.append(f"{len(pts)} 0")
    k, base = 1, 1
    for r in rings:
        n = len(r)
        for i in range(n):
            lines.append(f"{k} {base + i} {base + (i + 1) % n}")
            k += 1
        base += n
    lines.append(f"{len(holes)}")
    for i, (x, y) in enumerate(holes):
        lines.append(f"{i + 1} {exact_decimal(x)} {exact_decimal(y)}")
    with open(os.path.join(HERE, name), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(name, len(pts), "vertices")


def place(local_rings, angle_deg, margin=0.02, local_holes=()):
    """Rotate by angle, scale and translate into [margin, 1 - margin]^2, round to BITS digits."""
    c, s = math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))
    rot = lambda p: (c * p[0] - s * p[1], s * p[0] + c * p[1])
    rr = [[rot(p) for p in r] for r in local_rings]
    xs = [p[0] for r in rr for p in r]
    ys = [p[1] for r in rr for p in r]
    ext = max(max(xs) - min(xs), max(ys) - min(ys))
    k = (1 - 2 * margin) / ext
    tx = lambda p: (dyadic(margin + (p[0] - min(xs)) * k), dyadic(margin + (p[1] - min(ys)) * k))
    holes = [tx(rot(h)) for h in local_holes]
    return [[tx(p) for p in r] for r in rr], holes


def octagon_head(cx, radius, slot_half, slot_to, opening_left, handle_half):
    """Octagonal open-end head centred at (cx, 0), slot along the axis. Points
    counter-clockwise, from the handle's junction. Every corner is 90, 135 or
    reflex: no acute angle, so no two-edge case."""
    a = radius * math.cos(math.radians(22.5))
    b = radius * math.sin(math.radians(22.5))
    if opening_left:  # handle on the right side x = cx + a
        return [(cx + a, handle_half), (cx + a, b), (cx + b, a), (cx - b, a), (cx - a, b),
                (cx - a, slot_half), (cx + slot_to, slot_half), (cx + slot_to, -slot_half),
                (cx - a, -slot_half), (cx - a, -b), (cx - b, -a), (cx + b, -a), (cx + a, -b),
                (cx + a, -handle_half)]
    return [(cx - a, -handle_half), (cx - a, -b), (cx - b, -a), (cx + b, -a), (cx + a, -b),
            (cx + a, -slot_half), (cx + slot_to, -slot_half), (cx + slot_to, slot_half),
            (cx + a, slot_half), (cx + a, b), (cx + b, a), (cx - b, a), (cx - a, b),
            (cx - a, handle_half)]


def wrench():
    h = 0.3  # handle half width
    head_a = octagon_head(0.0, 1.1, 0.30, 0.0, True, h)    # big jaw, opens to the left
    head_b = octagon_head(7.0, 0.9, 0.20, 0.0, False, h)   # small jaw, opens to the right
    # Grip bumps with 45-degree flanks (135 / 225 degree corners), longer on the
    # bottom than on the top: the wrench is not symmetric about its axis either.
    bottom = [(2.0, -h), (2.1, -h - 0.1), (5.2, -h - 0.1), (5.3, -h)]
    top = [(4.6, h), (4.5, h + 0.07), (2.9, h + 0.07), (2.8, h)]
    outer = head_a[:] + bottom + head_b + top
    # outer is: head A from its top junction round to its bottom junction, the
    # bottom edge left to right, head B, the top edge right to left: counter-clockwise.
    hole = [(6.0, -0.1), (6.0, 0.1), (5.7, 0.1), (5.7, -0.1)]  # hanging hole, clockwise
    rings, holes = place([outer, hole], 17.0, local_holes=[(5.85, 0.0)])
    return rings, holes


def seg_intersect(p, q, r, s):
    """Proper crossing of segments pq and rs: (point, parameter on pq) or None."""
    d = (q[0] - p[0]) * (s[1] - r[1]) - (q[1] - p[1]) * (s[0] - r[0])
    if d == 0:
        return None
    t = ((r[0] - p[0]) * (s[1] - r[1]) - (r[1] - p[1]) * (s[0] - r[0])) / d
    u = ((r[0] - p[0]) * (q[1] - p[1]) - (r[1] - p[1]) * (q[0] - p[0])) / d
    if 0 < t < 1 and 0 < u < 1:
        return (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])), t
    return None


def arc(c, rad, a0, a1, n):
    return [(c[0] + rad * math.cos(math.radians(a0 + (a1 - a0) * i / (n - 1))),
             c[1] + rad * math.sin(math.radians(a0 + (a1 - a0) * i / (n - 1)))) for i in range(n)]


def hammer_sickle():
    """One ring: the union of a sickle (crescent) and a hammer whose handle
    crosses the blade's lower part.

    Sickle: outer circle radius 1 from 40 to 320 degrees (10 points), inner
    circle radius 0.78 centred (0.12, 0) from 310 back to 25 degrees (9 points),
    a handle bar at the lower end, and a blade tip T pointing along +x: its
    acute cone holds the -x direction from T (it straddles the x-axis,
    Definition 9), so it is never a two-edge case.
    Hammer: handle from a foot below the blade up into the sickle's hollow,
    head across its top; the head's upper end is a point of about 50 degrees
    whose cone lies inside one quadrant: the domain's one two-edge case."""
    outer = arc((0, 0), 1.0, 40, 300, 11)
    inner = arc((0.12, 0), 0.78, 290, 25, 9)
    T = (1.16, 0.47)
    # The sickle's handle continues the blade along the outer circle's tangent
    # at its end, with a square end (90-degree corners, straddling an axis).
    e, f = outer[-1], inner[0]
    t = (-math.sin(math.radians(300)), math.cos(math.radians(300)))
    L = 0.30
    L2 = L - ((f[0] - e[0]) * t[0] + (f[1] - e[1]) * t[1])
    handle = [(e[0] + L * t[0], e[1] + L * t[1]), (f[0] + L2 * t[0], f[1] + L2 * t[1])]
    sickle = outer + handle + inner + [T]  # counter-clockwise
    # Hammer, along axis u from the foot s0 to the head centre s1; n = u turned clockwise (up-right).
    s0, s1 = (0.02, -1.20), (-0.30, 0.25)
    ux, uy = s1[0] - s0[0], s1[1] - s0[1]
    L = math.hypot(ux, uy)
    u = (ux / L, uy / L)
    n = (u[1], -u[0])
    P = lambda a, b, c=s1: (c[0] + a * u[0] + b * n[0], c[1] + a * u[1] + b * n[1])
    w, hw = 0.075, 0.12
    right_side = (P(0, w, s0), P(-hw, w))   # foot to head, the side toward n
    left_side = (P(-hw, -w), P(0, -w, s0))  # head to foot
    def cross(a, b):
        hits = []
        for i in range(len(sickle)):
            h = seg_intersect(a, b, sickle[i], sickle[(i + 1) % len(sickle)])
            if h:
                hits.append((h[1], i, h[0]))
        return sorted(hits)
    rc, lc = cross(*right_side), cross(*left_side)
    assert len(rc) == 2 and len(lc) == 2, (rc, lc)
    # right side (going up): first the outer arc, then the inner; left side (going down): inner, then outer.
    (_, ro, Ro), (_, ri, Ri) = rc
    (_, li, Li), (_, lo, Lo) = lc
    # Walking the outer arc counter-clockwise (along +x at the bottom) meets the
    # left side first; walking the inner arc clockwise meets the right side first.
    assert lo <= ro < ri <= li
    head = [P(-hw, w), P(-hw, 0.26), P(0.2 * hw, 0.50), P(hw, 0.26), P(hw, -0.17), P(-hw, -0.17), P(-hw, -w)]
    # head[2] is the upper tip; head[0] and head[-1] are where the handle meets the head.
    ring = []
    for i, p in enumerate(sickle):
        if lo < i <= ro or ri < i <= li:
            continue  # covered by the hammer's handle
        ring.append(p)
        if i == lo:  # out along the left side, round the foot, back along the right side
            ring += [Lo, P(0, -w, s0), P(0, w, s0), Ro]
        if i == ri:  # up the right side, round the head, down the left side
            ring += [Ri] + head + [Li]
    return ring


def report_angles(ring):
    """Interior angles; the acute ones that straddle no axis (Definition 9) are
    two-edge candidates. Doubles here only to design; the mesher decides."""
    n = len(ring)
    area = sum(ring[i][0] * ring[(i + 1) % n][1] - ring[(i + 1) % n][0] * ring[i][1] for i in range(n))
    out = []
    for i in range(n):
        a, v, b = ring[i - 1], ring[i], ring[(i + 1) % n]
        d1 = math.atan2(b[1] - v[1], b[0] - v[0])  # to next
        d0 = math.atan2(a[1] - v[1], a[0] - v[0])  # to previous
        # counter-clockwise ring: the interior is swept from d1 counter-clockwise to d0
        if area < 0:
            d0, d1 = d1, d0
        sweep = (d0 - d1) % (2 * math.pi)
        deg = math.degrees(sweep)
        lo = math.degrees(d1) % 360
        straddles = any(((k * 90 - lo) % 360) < deg for k in range(4))
        out.append((i, deg, straddles))
    return out

def almost_square():
    """An exact square (right angles exactly) of side about 0.99, turned by
    about 0.18 degrees: corners p, p + u, p + u + v, p + v with v = u turned by
    90 degrees, and p, u with 24-bit coordinates. Each right-angled corner
    holds an axis direction (straddles, Definition 9): no two-edge case."""
    a, c, s, t = dyadic(0.0047), dyadic(0.0029), dyadic(0.9901), dyadic(0.0031)
    return [[(a, c), (a + s, c + t), (a + s - t, c + t + s), (a - t, c + s)]]


def arch():
    """A Roman arch on the 1/32 grid (5 binary digits): two piers on a base
    line, a polygonal semicircular intrados of radius about 4/32 and an
    extrados of radius about 12/32. No acute angle, no two edges closer than a
    level-5 quad: the quadtree's base level is reached at depth 5."""
    g = [(4, 2), (12, 2), (12, 12), (13, 15), (16, 16), (19, 15), (20, 12), (20, 2), (28, 2), (28, 16),
         (26, 22), (22, 26), (16, 28), (10, 26), (6, 22), (4, 16)]
    return [[(F(x, 32), F(y, 32)) for x, y in g]]


if __name__ == "__main__":
    rings, holes = wrench()
    write_poly("wrench.poly", rings, """
wrench.poly -- section 8's unsymmetric wrench, designed for this project (paper's figure 28 is lost)
Open-end wrench: a big octagonal head (jaw opening left) and a small one (jaw opening right) on a
straight handle with grip bumps of different length on the two sides and a hanging hole; the whole
rotated by 17 degrees and fitted into the unit square. Corners are 90, 135 or reflex, and every
90-degree corner, rotated, straddles an axis (Definition 9): no two-edge case.
40 input vertices (36 outer + 4 hole), coordinates k/2^24 with k odd: 24 binary digits each.
Generated by examples/data/section8_domains.py.""", holes)
    # Turned by 16 degrees: in 10..23 the hammer's tip lies in one quadrant
    # (a two-edge case) while the sickle's blade tip still straddles the x-axis.
    rings, _ = place([hammer_sickle()], 16.0)
    write_poly("hammer_sickle.poly", rings, """
hammer_sickle.poly -- section 8's hammer and sickle, designed for this project (figure 29 is lost)
One ring, the union of a sickle (a crescent between two circles with a handle and an acute blade
tip) and a hammer whose handle crosses the blade; turned by 16 degrees, fitted into the unit square.
Acute corners: the blade tip (46 degrees, but its cone holds an axis direction: it straddles,
Definition 9) and the hammer's upper tip (53 degrees inside one quadrant): exactly one two-edge case.
35 input vertices, coordinates k/2^24 with k odd: 24 binary digits each.
Generated by examples/data/section8_domains.py.""")
    write_poly("almost_square.poly", almost_square(), """
almost_square.poly -- section 8's almost-unit square (figure 30 is lost), designed for this project
An exact square of side about 0.99, turned by about 0.18 degrees (right angles exactly, each holding an
axis direction: no two-edge case); 4 vertices, coordinates k/2^24 with k odd: 24 binary digits each.
Generated by examples/data/section8_domains.py.""")
    write_poly("arch.poly", arch(), """
arch.poly -- section 8's arch (figure 34 is lost), designed for this project
A Roman arch: piers, a polygonal semicircular opening, a polygonal round top; 16 vertices on the
1/32 grid of the unit square (5 binary digits), so the quadtree's base level is at depth 5.
Generated by examples/data/section8_domains.py.""")
