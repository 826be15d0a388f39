#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_torus (fuzz/corpus/torus). Deterministic; re-run to refresh.

Layout (see torus_fuzz.cpp): byte 0 = mode (0 raw IEEE bits, 1 structured m*2^e triples,
2 aimed small dyadics), then the float case and the double case, each: [aimed: u8 scale,
u8 target, u8 nudge], centre xyz, axis xyz, R, r, origin xyz, direction xyz (not in aimed mode),
t_min, t_max (t_max 0 = +inf unless raw).
"""
import os
import shutil
import struct

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "torus")
if os.path.isdir(out):
    shutil.rmtree(out)
os.makedirs(out)


def triple(x):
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


def structured(center, axis, R, r, origin, direction, t_min=0, t_max=0):
    vals = list(center) + list(axis) + [R, r] + list(origin) + list(direction) + [t_min, t_max]
    one = b"".join(triple(v) for v in vals)
    return b"\x01" + one + one


def raw(center, axis, R, r, origin, direction, t_min=0.0, t_max=float("inf")):
    vals = list(center) + list(axis) + [R, r] + list(origin) + list(direction) + [t_min, t_max]
    return b"\x00" + struct.pack("<16f", *vals) + struct.pack("<16d", *vals)


def small(v):
    if v == 0:
        return struct.pack("<bB", 0, 4)
    for e in range(8):
        m = v / 2.0 ** (e - 4)
        if m == int(m) and -128 <= m <= 127:
            return struct.pack("<bB", int(m), e)
    raise ValueError(v)


def aimed(target, center, axis, R, r, origin, nudge=0, t_min=0, t_max=0):
    one = bytes([0, target, nudge]) + b"".join(small(v) for v in list(center) + list(axis) + [R, r] + list(origin))
    one += triple(t_min) + triple(t_max)
    return b"\x02" + one + one


C, Z = (0, 0, 0), (0, 0, 1)
# target selector: k = sel % 3, j = sel/3 % 3, sign = sel/9 % 2, kind = sel/18 % 5
# (0 centre, 1 R + r, 2 R - r, 3 R, 4 R e_k + sign r e_j)
cases = {
    "head_on_x": structured(C, Z, 4, 1, (-10, 0, 0), (1, 0, 0)),
    "through_hole_z": structured(C, Z, 4, 1, (0, 0, -10), (0, 0, 1)),
    "tube_along_z": structured(C, Z, 4, 1, (4, 0, -10), (0, 0, 1)),
    "tangent_top": structured(C, Z, 4, 1, (-10, 0, 1), (1, 0, 0)),
    "tangent_inner": structured(C, Z, 4, 1, (3, -10, 0), (0, 1, 0)),
    "tangent_outer": structured(C, Z, 4, 1, (5, -10, 0), (0, 1, 0)),
    "inside_tube": structured(C, Z, 4, 1, (4, 0, 0), (0, 1, 0)),
    "spindle_axis": structured(C, Z, 1, 2, (0, 0, -10), (0, 0, 1)),
    "horn": structured(C, Z, 1, 1, (-10, 0, 0), (1, 0, 0)),
    "thin": structured(C, Z, 4, 1.0 / 256, (-10, 0, 0), (1, 0, 0)),
    "tilted_axis": structured((1, 2, 3), (1, 1, 0), 3, 0.75, (-9, 2, 3), (1, 0, 0.125)),
    "far": structured(C, Z, 1, 0.25, (-1 << 14, 0, 0), (1, 0, 0)),
    "non_unit_dir": structured(C, Z, 4, 1, (-10, 0, 0), (0.125, 0, 0)),
    "tmax_cut": structured(C, Z, 4, 1, (-10, 0, 0), (1, 0, 0), 0, 6),
    "tmin_cut": structured(C, Z, 4, 1, (-10, 0, 0), (1, 0, 0), 6, 0),
    "tmin_at_root": structured(C, Z, 4, 1, (-10, 0, 0), (1, 0, 0), 5, 0),
    "zero_axis": structured(C, (0, 0, 0), 4, 1, (-10, 0, 0), (1, 0, 0)),
    "zero_minor": structured(C, Z, 4, 0, (-10, 0, 0), (1, 0, 0)),
    "negative_major": structured(C, Z, -4, 1, (-10, 0, 0), (1, 0, 0)),
    "zero_dir": structured(C, Z, 4, 1, (-10, 0, 0), (0, 0, 0)),
    "raw_head_on": raw(C, Z, 4, 1, (-10, 0, 0), (1, 0, 0)),
    "raw_nan": raw(C, Z, 4, float("nan"), (-10, 0, 0), (1, 0, 0)),
    "raw_huge": raw(C, Z, 1e30, 1e29, (-1e31, 0, 0), (1, 0, 0)),
    "raw_tiny": raw(C, Z, 1e-30, 1e-31, (-1e-29, 0, 0), (1, 0, 0)),
    "aim_centre": aimed(0, C, Z, 4, 1, (-8, 3, 2)),
    "aim_outer_equator": aimed(18 * 1 + 0, C, Z, 4, 1, (-8, 3, 0)),
    "aim_inner_equator": aimed(18 * 2 + 1, C, Z, 4, 1, (-8, -6, 0)),
    "aim_core_circle": aimed(18 * 3 + 0, C, Z, 4, 1, (-8, 3, 5)),
    "aim_tube_top": aimed(18 * 4 + 2 * 3 + 0, C, Z, 4, 1, (-8, 0, 1)),
    "aim_tube_top_nudged": aimed(18 * 4 + 2 * 3 + 0, C, Z, 4, 1, (-8, 0, 1), nudge=1),
    "aim_tube_bottom_nudged": aimed(18 * 4 + 2 * 3 + 9, C, Z, 4, 1, (-8, 0, -1), nudge=2 | (1 << 2)),
    "aim_thin": aimed(18 * 1, C, Z, 4, 0.0625, (-8, 0.0625, 0.0625)),
}
for name, data in sorted(cases.items()):
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
print(f"{len(cases)} files in {out}")
