#!/usr/bin/env python3
"""Writes the seed corpora of fuzz_triangle, fuzz_polygon and fuzz_slab (fuzz/corpus/{triangle,
polygon,slab}). Deterministic; re-run to refresh.

Layouts (see triangle_fuzz.cpp, polygon_fuzz.cpp, slab_fuzz.cpp): byte 0 = mode (mod 4: 0 raw IEEE
bits, 1 structured m*2^e triples, 2/3 aimed), then the float case and the double case.
  triangle: v0, v1, v2, origin, direction, t_min, t_max (17 values)
  polygon:  flags (bit 0 Faces::front, bit 1 explicit plane), n - 3, [normal xyz, d], n vertices,
            origin, direction, t_min, t_max
  slab:     lo, hi, origin, direction, t_min, t_max (14 values)
Structured t_max 0 means +inf. Aimed cases are fixed-seed random bytes (the decoders turn any bytes
into an exactly aimed ray).
"""
import os
import random
import struct
import sys

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
INF = float("inf")
NAN = float("nan")


def triple(x):
    """Encode x exactly as (int16 m, int8 e) with x = m * 2^e (x must be representable)."""
    if x == 0:
        return struct.pack("<hb", 0, 0)
    m, e = x, 0
    while m != int(m) and e > -128:
        m *= 2
        e -= 1
    m = int(m)
    while abs(m) > 32767:
        assert m % 2 == 0, x
        m //= 2
        e += 1
    assert -128 <= e <= 127, x
    return struct.pack("<hb", m, e)


def s_values(vals):
    return b"".join(triple(v) for v in vals)


def r_values(vals, fmt):
    return struct.pack("<%d%s" % (len(vals), fmt), *vals)


def structured(fcase, dcase=None):
    return b"\x01" + s_values(fcase) + s_values(dcase or fcase)


def raw(fcase, dcase=None):
    return b"\x00" + r_values(fcase, "f") + r_values(dcase or fcase, "d")


def write(target, name, data):
    d = os.path.join(root, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def specials(target, base, fields, encode):
    """Raw cases with one field replaced by a non-finite or extreme value."""
    for k in fields:
        for tag, v in (("nan", NAN), ("inf", INF), ("big", 3e38)):
            vals = list(base)
            vals[k] = v
            write(target, f"r_special_{k:02d}_{tag}", encode(vals))


def aimed(target, rng, count, length):
    for i in range(count):
        body = bytes(rng.randrange(256) for _ in range(length))
        write(target, f"a_random_{i:02d}", bytes([2 + (i & 1)]) + body)


# ---- triangle -----------------------------------------------------------------------------------
T0 = ((0, 0, 0), (4, 0, 0), (0, 4, 0))  # in z = 0, normal +z
triangle_cases = {
    # name: (v0, v1, v2, origin, direction, t_min, t_max); t_max 0 means +inf when structured
    "interior": (*T0, (1, 1, -2), (0, 0, 1), 0, 0),
    "backface": (*T0, (1, 1, 2), (0, 0, -1), 0, 0),
    "vertex_v0": (*T0, (0, 0, -2), (0, 0, 1), 0, 0),
    "vertex_v1_oblique": (*T0, (3, -1, -1), (1, 1, 1), 0, 0),
    "edge_midpoint": (*T0, (2, 2, -2), (0, 0, 1), 0, 0),
    "edge_on_axis": (*T0, (1, 0, -2), (0, 0, 1), 0, 0),
    "outside_by_edge": (*T0, (2.5, 2, -2), (0, 0, 1), 0, 0),
    "edge_on_in_plane": (*T0, (-1, 1, 0), (1, 0, 0), 0, 0),
    "parallel_above": (*T0, (-1, 1, 1), (1, 0, 0), 0, 0),
    "degenerate_collinear": ((0, 0, 0), (1, 1, 1), (2, 2, 2), (1, 1, -2), (0, 0, 1), 0, 0),
    "degenerate_coincident": ((1, 1, 0), (1, 1, 0), (0, 4, 0), (1, 1, -2), (0, 0, 1), 0, 0),
    "tmax_at_hit": (*T0, (1, 1, -2), (0, 0, 1), 0, 2),
    "tmin_at_hit": (*T0, (1, 1, -2), (0, 0, 1), 2, 0),
    "origin_on_triangle": (*T0, (1, 1, 0), (0, 0, 1), 0, 0),
    "origin_on_triangle_tmin_neg": (*T0, (1, 1, 0), (0, 0, 1), -1, 0),
    "behind_origin": (*T0, (1, 1, 2), (0, 0, 1), 0, 0),
    "non_unit": (*T0, (1, 1, -2), (0, 0, 0.125), 0, 0),
    "zero_dir": (*T0, (1, 1, -2), (0, 0, 0), 0, 0),
    "empty_interval": (*T0, (1, 1, -2), (0, 0, 1), 3, 3),
    "tilted_vertex": ((1, 2, 3), (5, -1, 2), (-2, 0, 7), (0, 0, 0), (1, 2, 3), 0, 0),
    "far_small": ((1 << 20, 0, 0), (1 << 20, 1, 0), (1 << 20, 0, 1), (0, 0.5, 0.25), (1, 0, 0), 0, 0),
    "grazing": (*T0, (-1000, 1, -0.0009765625), (1, 0, 2.0 ** -20), 0, 0),
}
for name, (a, b, c, o, d, t0, t1) in triangle_cases.items():
    vals = [*a, *b, *c, *o, *d, t0, t1]
    write("triangle", "s_" + name, structured(vals))
    vals_raw = [*a, *b, *c, *o, *d, t0, INF if t1 == 0 else t1]
    write("triangle", "r_" + name, raw(vals_raw))
# Signed zeros in the direction (structured cannot encode -0: raw).
write("triangle", "r_negzero_dir", raw([*T0[0], *T0[1], *T0[2], 1, 1, 2, -0.0, -0.0, -1, 0, INF]))
tri_base = [0, 0, 0, 4, 0, 0, 0, 4, 0, 1, 1, -2, 0, 0, 1, 0, INF]
specials("triangle", tri_base, [0, 4, 8, 9, 12, 14, 15, 16], raw)
rng = random.Random(20261214)
for i in range(6):
    v = [rng.uniform(-2, 2) for _ in range(9)]
    o = [rng.uniform(-4, 4) for _ in range(3)]
    c = [(v[k] + v[k + 3] + v[k + 6]) / 3 for k in range(3)]
    d = [ci - oi + rng.uniform(-0.5, 0.5) for ci, oi in zip(c, o)]
    write("triangle", f"r_random_{i:02d}", raw([*v, *o, *d, 0, INF]))
aimed("triangle", rng, 16, 2 * 32)

# ---- polygon ------------------------------------------------------------------------------------


def polygon_case(flags, verts, ray, plane=None):
    """One case's values (after the flags and count bytes)."""
    vals = []
    if flags & 2:
        vals += list(plane)
    for v in verts:
        vals += list(v)
    return vals + list(ray)


def polygon_bytes(mode, flags, verts, ray, plane=None, enc=None):
    vals = polygon_case(flags, verts, ray, plane)
    head = bytes([flags, len(verts) - 3])
    if mode == 1:
        one = head + s_values(vals)
        return b"\x01" + one + one
    return b"\x00" + head + r_values(vals, "f") + head + r_values(vals, "d")


SQ = [(0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0)]  # z = 0
L = [(0, 0, 0), (4, 0, 0), (4, 2, 0), (2, 2, 0), (2, 4, 0), (0, 4, 0)]  # concave L
STAR = [(0, 4, 1), (1, 1, 1), (4, 0, 1), (1, -1, 1), (0, -4, 1), (-1, -1, 1), (-4, 0, 1), (-1, 1, 1)]
polygon_cases = {
    # name: (flags, vertices, ray (origin, direction, t_min, t_max), plane or None)
    "square_interior": (0, SQ, (1, 1, -2, 0, 0, 1, 0, 0), None),
    "square_front_only_back": (1, SQ, (1, 1, 2, 0, 0, -1, 0, 0), None),
    "square_front_only_front": (1, SQ, (1, 1, -2, 0, 0, 1, 0, 0), None),
    "square_vertex0": (0, SQ, (0, 0, -2, 0, 0, 1, 0, 0), None),
    "square_vertex2": (0, SQ, (4, 4, -2, 0, 0, 1, 0, 0), None),
    "square_edge_bottom": (0, SQ, (2, 0, -2, 0, 0, 1, 0, 0), None),
    "square_edge_top": (0, SQ, (2, 4, -2, 0, 0, 1, 0, 0), None),
    "square_edge_left": (0, SQ, (0, 2, -2, 0, 0, 1, 0, 0), None),
    "square_edge_right": (0, SQ, (4, 2, -2, 0, 0, 1, 0, 0), None),
    "square_in_plane": (0, SQ, (-1, 2, 0, 1, 0, 0, 0, 0), None),
    "square_tmax_at_hit": (0, SQ, (1, 1, -2, 0, 0, 1, 0, 2), None),
    "square_tmin_at_hit": (0, SQ, (1, 1, -2, 0, 0, 1, 2, 0), None),
    "square_oblique_vertex": (0, SQ, (3, 5, -1, 1, -1, 1, 0, 0), None),
    "concave_notch": (0, L, (3, 3, -2, 0, 0, 1, 0, 0), None),
    "concave_reflex_vertex": (0, L, (2, 2, -2, 0, 0, 1, 0, 0), None),
    "star_tip": (0, STAR, (4, 0, 0, 0, 0, 1, 0, 0), None),
    "star_inner_vertex": (0, STAR, (1, 1, -3, 0, 0, 1, 0, 0), None),
    "collinear": (0, [(0, 0, 0), (1, 1, 0), (2, 2, 0)], (1, 1, -2, 0, 0, 1, 0, 0), None),
    "explicit_tilted": (2, [(0, 0, 0), (4, 0, 1), (4, 4, 2), (0, 4, 1)], (1, 1, -5, 0, 0, 1, 0, 0),
                        (1, 1, -4, 0)),
    "explicit_zero_normal": (2, SQ, (1, 1, -2, 0, 0, 1, 0, 0), (0, 0, 0, 0)),
    "explicit_off_plane_vertices": (2, SQ, (1, 1, -2, 0, 0, 1, 0, 0), (0, 0, 1, -1)),
    "vertical_yz": (0, [(1, 0, 0), (1, 4, 0), (1, 4, 4), (1, 0, 4)], (-1, 2, 2, 1, 0, 0, 0, 0), None),
    "vertical_xz_edge": (0, [(0, 1, 0), (4, 1, 0), (4, 1, 4), (0, 1, 4)], (2, -1, 0, 0, 1, 0, 0, 0), None),
    "zero_dir": (0, SQ, (1, 1, -2, 0, 0, 0, 0, 0), None),
    "sixteen_gon": (0, [(8 * ((k % 2) + 1) * [1, 1, 0, -1, -1, -1, 0, 1][k % 8],
                         8 * ((k % 2) + 1) * [0, 1, 1, 1, 0, -1, -1, -1][k % 8], 0) for k in range(16)],
                    (0, 0, -2, 0, 0, 1, 0, 0), None),
}
for name, (flags, verts, ray, plane) in polygon_cases.items():
    write("polygon", "s_" + name, polygon_bytes(1, flags, verts, ray, plane))
    rray = list(ray)
    rray[7] = INF if rray[7] == 0 else rray[7]
    write("polygon", "r_" + name, polygon_bytes(0, flags, verts, rray, plane))
for k, (tag, v) in enumerate((("nan", NAN), ("inf", INF), ("big", 3e38))):
    for field in range(8):
        ray = [1, 1, -2, 0, 0, 1, 0, INF]
        ray[field] = v
        write("polygon", f"r_special_ray{field}_{tag}", polygon_bytes(0, 0, SQ, ray))
    verts = [list(p) for p in SQ]
    verts[1][0] = v
    write("polygon", f"r_special_vertex_{tag}", polygon_bytes(0, 0, verts, [1, 1, -2, 0, 0, 1, 0, INF]))
    write("polygon", f"r_special_plane_{tag}",
          polygon_bytes(0, 2, SQ, [1, 1, -2, 0, 0, 1, 0, INF], (0, 0, 1, v)))
aimed("polygon", rng, 16, 2 * (16 * 6 + 32))

# ---- slab ---------------------------------------------------------------------------------------
B0 = ((0, 0, 0), (4, 4, 4))
slab_cases = {
    # name: (lo, hi, origin, direction, t_min, t_max); t_max 0 means +inf when structured
    "through_centre": (*B0, (2, 2, -2), (0, 0, 1), 0, 0),
    "corner_diagonal": (*B0, (-1, -1, -1), (1, 1, 1), 0, 0),
    "corner_far_diagonal": (*B0, (5, 5, 5), (-1, -1, -1), 0, 0),
    "corner_grazing": (*B0, (-1, 5, 2), (1, -1, 0), 0, 0),
    "edge_midpoint": (*B0, (2, -1, -1), (0, 1, 1), 0, 0),
    "edge_axis_parallel": (*B0, (4, 4, -2), (0, 0, 1), 0, 0),
    "face_plane_lo": (*B0, (0, 2, -2), (0, 0, 1), 0, 0),
    "face_plane_hi": (*B0, (4, 2, -2), (0, 0, 1), 0, 0),
    "outside_parallel": (*B0, (5, 2, -2), (0, 0, 1), 0, 0),
    "inside_origin": (*B0, (2, 2, 2), (1, 0, 0), 0, 0),
    "inside_segment": (*B0, (2, 2, 2), (1, 0, 0), 0, 1),
    "away": (*B0, (2, 2, -2), (0, 0, -1), 0, 0),
    "tmax_at_entry": (*B0, (2, 2, -2), (0, 0, 1), 0, 2),
    "tmax_before_entry": (*B0, (2, 2, -2), (0, 0, 1), 0, 1),
    "tmin_at_exit": (*B0, (2, 2, -2), (0, 0, 1), 6, 0),
    "tmin_negative": (*B0, (2, 2, 2), (0, 0, 1), -8, 0),
    "flat_box": ((0, 0, 1), (4, 4, 1), (2, 2, -2), (0, 0, 1), 0, 0),
    "point_box": ((1, 1, 1), (1, 1, 1), (-1, -1, -1), (1, 1, 1), 0, 0),
    "empty_box": ((4, 0, 0), (0, 4, 4), (2, 2, -2), (0, 0, 1), 0, 0),
    "non_unit": (*B0, (2, 2, -2), (0, 0, 0.125), 0, 0),
    "zero_dir": (*B0, (2, 2, -2), (0, 0, 0), 0, 0),
    "empty_interval": (*B0, (2, 2, -2), (0, 0, 1), 3, 3),
    "far_tiny_box": ((1 << 24, 0, 0), (1 << 24, 0.5, 0.5), (0, 0.25, 0.25), (1, 0, 0), 0, 0),
}
for name, (lo, hi, o, d, t0, t1) in slab_cases.items():
    write("slab", "s_" + name, structured([*lo, *hi, *o, *d, t0, t1]))
    write("slab", "r_" + name, raw([*lo, *hi, *o, *d, t0, INF if t1 == 0 else t1]))
# Signed zeros (0·inf on slab planes) and infinite bounds (raw only).
write("slab", "r_negzero_on_hi", raw([0, 0, 0, 4, 4, 4, 4, 2, -2, -0.0, 0, 1, 0, INF]))
write("slab", "r_negzero_on_lo", raw([0, 0, 0, 4, 4, 4, 0, 2, -2, -0.0, 0, 1, 0, INF]))
write("slab", "r_poszero_on_hi", raw([0, 0, 0, 4, 4, 4, 4, 2, -2, 0.0, 0, 1, 0, INF]))
write("slab", "r_inf_slab", raw([-INF, 0, 0, INF, 4, 4, 7, 2, -2, 0, 0, 1, 0, INF]))
write("slab", "r_inf_bounds_all", raw([-INF, -INF, -INF, INF, INF, INF, 7, 2, -2, 1, 2, 3, 0, INF]))
write("slab", "r_lo_inf_box", raw([INF, 0, 0, INF, 4, 4, 7, 2, -2, 1, 0, 1, 0, INF]))
specials("slab", [0, 0, 0, 4, 4, 4, 2, 2, -2, 0, 0, 1, 0, INF], [0, 3, 6, 9, 11, 12, 13], raw)
for i in range(6):
    lo = [rng.uniform(-2, 1) for _ in range(3)]
    hi = [x + rng.uniform(0, 2) for x in lo]
    o = [rng.uniform(-4, 4) for _ in range(3)]
    d = [rng.uniform(-1, 1) for _ in range(3)]
    write("slab", f"r_random_{i:02d}", raw([*lo, *hi, *o, *d, 0, INF]))
aimed("slab", rng, 16, 2 * 32)

for t in ("triangle", "polygon", "slab"):
    print(f"{t}: {len(os.listdir(os.path.join(root, t)))} seeds", file=sys.stderr)
