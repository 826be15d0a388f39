#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_quadric (fuzz/corpus/quadric). Deterministic; re-run to refresh.

Layout (see quadric_fuzz.cpp): byte 0 = mode (0 raw IEEE bits, 1 structured m*2^e triples,
2 aimed small dyadics), then the float case and the double case, each: u8 kind (0 quadric,
1 infinite cylinder, 2 finite cylinder, 3 cone, 4 ellipsoid), [aimed: u8 scale, u8 target],
10 shape values, origin xyz, direction xyz (not in aimed mode), t_min, t_max (t_max 0 = +inf
unless raw).
"""
import os
import shutil
import struct

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "quadric")
if os.path.isdir(out):
    shutil.rmtree(out)
os.makedirs(out)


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
    return struct.pack("<hb", m, e)


def pad(vals):
    return list(vals) + [0] * (10 - len(vals))


def structured(kind, shape, origin, direction, t_min=0, t_max=0):
    one = bytes([kind]) + b"".join(triple(v) for v in pad(shape) + list(origin) + list(direction) + [t_min, t_max])
    return b"\x01" + one + one


def raw(kind, shape, origin, direction, t_min=0.0, t_max=float("inf")):
    vals = pad(shape) + list(origin) + list(direction)
    f = bytes([kind]) + struct.pack("<16f", *vals) + struct.pack("<2f", t_min, t_max)
    d = bytes([kind]) + struct.pack("<16d", *vals) + struct.pack("<2d", t_min, t_max)
    return b"\x00" + f + d


def small(v):
    """(int8 m, u8 e-selector) with v = m * 2^(e-4) at scale 0, e in 0..7."""
    if v == 0:
        return struct.pack("<bB", 0, 4)
    for e in range(8):
        m = v / 2.0 ** (e - 4)
        if m == int(m) and -128 <= m <= 127:
            return struct.pack("<bB", int(m), e)
    raise ValueError(v)


def aimed(kind, target, shape, origin, t_min=0, t_max=0, nudge=0):
    sel = target | (nudge << 4)
    one = bytes([kind, 0, sel]) + b"".join(small(v) for v in pad(shape) + list(origin))
    one += triple(t_min) + triple(t_max)
    return b"\x02" + one + one


sphere_q = [1, 1, 1, 0, 0, 0, 0, 0, 0, -4]          # x²+y²+z²-4
hyper1 = [1, 1, -1, 0, 0, 0, 0, 0, 0, -16]           # one sheet
hyper2 = [-1, -1, 1, 0, 0, 0, 0, 0, 0, -1]           # two sheets
paraboloid = [1, 1, 0, 0, 0, 0, 0, 0, -0.5, 0]       # x²+y² - z
plane = [0, 0, 0, 0, 0, 0, 0, 0, 0.5, -1]            # z - 1
cone_q = [1, 1, -1, 0, 0, 0, 0, 0, 0, 0]             # double cone
tilted = [2, 1, 1, 0.5, 0.25, 0, 0.5, 0, 0, -3]
cyl = [0, 0, 0, 0, 0, 1, 1]                          # base, axis z, radius 1
cyl_x = [0, 0, 0, 2, 0, 0, 0.5]
cone = [0, 0, 0, 1, 0, 0, 2, 0]                      # base r 1 at z 0, apex r 0 at z 2
cone_frustum = [0, 0, 0, 2, 0, 0, 1, 1]
ell = [0, 0, 0, 4, 2, 1]
ell_off = [1, -2, 0.5, 0.5, 3, 2]

cases = {
    "q_sphere_head_on": structured(0, sphere_q, (-10, 0, 0), (1, 0, 0)),
    "q_sphere_tangent": structured(0, sphere_q, (-10, 2, 0), (1, 0, 0)),
    "q_sphere_inside": structured(0, sphere_q, (0, 0, 0), (0, 0, 1)),
    "q_hyper1_axis": structured(0, hyper1, (0, 0, -10), (0, 0, 1)),
    "q_hyper1_outside": structured(0, hyper1, (5, 0, -10), (0, 0, 1)),
    "q_hyper2_axis": structured(0, hyper2, (0, 0, -10), (0, 0, 1)),
    "q_paraboloid_axis": structured(0, paraboloid, (0, 0, -10), (0, 0, 1)),
    "q_paraboloid_across": structured(0, paraboloid, (-10, 0, 1), (1, 0, 0)),
    "q_plane": structured(0, plane, (0, 0, -10), (0, 0, 1)),
    "q_plane_parallel": structured(0, plane, (0, 0, -10), (1, 0, 0)),
    "q_cone_generator": structured(0, cone_q, (0, 0, 0), (1, 0, 1)),
    "q_cone_apex": structured(0, cone_q, (0, 0, -5), (0, 0, 1)),
    "q_tilted": structured(0, tilted, (-7, 1, 0.5), (1, 0, 0)),
    "q_degenerate": structured(0, [0] * 9 + [1], (0, 0, -10), (0, 0, 1)),
    "cyl_across": structured(1, cyl, (-10, 0, 0), (1, 0, 0)),
    "cyl_along_axis": structured(1, cyl, (0.5, 0, -10), (0, 0, 1)),
    "cyl_along_surface": structured(1, cyl, (1, 0, -10), (0, 0, 1)),
    "cyl_tangent": structured(1, cyl, (-10, 1, 0), (1, 0, 0)),
    "cyl_zero_radius": structured(1, [0, 0, 0, 0, 0, 1, 0], (-10, 0, 0), (1, 0, 0)),
    "cyl_zero_axis": structured(1, [0, 0, 0, 0, 0, 0, 1], (-10, 0, 0), (1, 0, 0)),
    "fcyl_across": structured(2, cyl, (-10, 0, 0.5), (1, 0, 0)),
    "fcyl_rim": structured(2, cyl, (-10, 0, 1), (1, 0, 0)),
    "fcyl_through_end": structured(2, cyl_x, (-1, 0, 0), (1, 0.125, 0)),
    "fcyl_inside_wall": structured(2, cyl, (0, 0, -1), (0.25, 0, 1)),
    "cone_across": structured(3, cone, (-10, 0, 1), (1, 0, 0)),
    "cone_axis_tip": structured(3, cone, (0, 0, 10), (0, 0, -1)),
    "cone_generator": structured(3, cone, (1, 0, 0), (-1, 0, 2)),
    "cone_frustum": structured(3, cone_frustum, (-10, 0, 0.5), (1, 0, 0)),
    "cone_both_zero": structured(3, [0, 0, 0, 0, 0, 0, 1, 0], (-10, 0, 0.5), (1, 0, 0)),
    "ell_head_on": structured(4, ell, (-10, 0, 0), (1, 0, 0)),
    "ell_pole_tangent": structured(4, ell, (-10, 0, 1), (1, 0, 0)),
    "ell_off": structured(4, ell_off, (1, -2, -10), (0, 0, 1)),
    "ell_zero_radius": structured(4, [0, 0, 0, 1, 0, 1], (-10, 0, 0), (1, 0, 0)),
    "ell_tmax_at_root": structured(4, ell, (-10, 0, 0), (1, 0, 0), 0, 6),
    "ell_tmin_at_root": structured(4, ell, (-10, 0, 0), (1, 0, 0), 6, 0),
    "ell_far_tiny": structured(4, [0, 0, 1 << 20, 0.5, 0.5, 0.5], (0.25, 0, 0), (0, 0, 1)),
    "raw_sphere": raw(0, sphere_q, (-10, 0, 0), (1, 0, 0)),
    "raw_cyl_nan": raw(1, cyl, (float("nan"), 0, 0), (1, 0, 0)),
    "raw_cyl_inf": raw(1, [0, 0, 0, 0, 0, float("inf"), 1], (-10, 0, 0), (1, 0, 0)),
    "raw_cone_huge": raw(3, [0, 0, 0, 1e30, 0, 0, 1e30, 0], (-1e30, 0, 1e29), (1, 0, 0)),
    "raw_ell_subnormal": raw(4, [0, 0, 0, 1e-40, 1e-40, 1e-40], (-1e-39, 0, 0), (1, 0, 0)),
    "raw_empty_interval": raw(4, ell, (-10, 0, 0), (1, 0, 0), 3.0, 3.0),
    "aim_ell_pole": aimed(4, 0, ell, (-8, 1, 0.5)),
    "aim_ell_pole_nudged": aimed(4, 1, ell, (-8, 1, 0.5), nudge=1),
    "aim_cyl_rim": aimed(2, 2, cyl, (-8, 0.5, 4)),
    "aim_cyl_rim_nudged": aimed(2, 5, cyl, (-8, 0.5, 4), nudge=2),
    "aim_cone_apex": aimed(3, 1, cone, (-3, 1, 5)),
    "aim_cone_base": aimed(3, 0, cone_frustum, (-3, 1, -5)),
    "aim_quadric_origin": aimed(0, 1, hyper1, (-8, 3, 2)),
    "aim_quadric_b": aimed(0, 0, paraboloid, (6, -2, 7), nudge=1),
}
for name, data in sorted(cases.items()):
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
print(f"{len(cases)} files in {out}")
