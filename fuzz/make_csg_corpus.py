#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_csg (fuzz/corpus/csg). Deterministic; re-run to refresh.

Layout (see csg_fuzz.cpp): byte 0 = mode (mod 4: 0 raw IEEE bits, 1 structured m*2^e triples,
2/3 aimed), then the float case and the double case, each:
  u8 primitive count, u8 node count (0: leaves folded left, one operation byte per extra leaf),
  u8 flags (0x80: a root byte follows the nodes, 0x40: a chain length byte follows);
  per primitive: u8 kind (bit 0 box), values (sphere: centre xyz, radius; box: lo xyz, hi xyz);
  per node: u8 (bit 0 leaf, bits 1-3 operation 0-5 -> op mod 3, 6-7 -> a raw op byte follows),
  u8 a, u8 b (below 240: index mod bound; >= 240: own index + (byte - 240));
  [root byte], [chain length byte], ray: origin, direction, t_min, t_max (structured t_max 0 = +inf).
Aimed cases are fixed-seed random bytes (the decoder turns any bytes into an aimed case).
"""
import os
import random
import struct

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "csg")
INF = float("inf")
NAN = float("nan")
UNION, INTER, DIFF = 0, 1, 2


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


def sphere(c, r):
    return (0, [*c, r])


def box(lo, hi):
    return (1, [*lo, *hi])


def case(prims, nodes, ray, encode, flags=0, root_byte=None, chain=None, fold_ops=None):
    """One precision's bytes. nodes: ("leaf", j) | (op, a, b) | ("raw", b0, [opbyte], a, b)."""
    out = bytes([len(prims), len(nodes), flags])
    for kind, vals in prims:
        out += bytes([kind]) + encode(vals)
    if not nodes:
        out += bytes(fold_ops or [0] * max(0, len(prims) - 1))
    for n in nodes:
        if n[0] == "leaf":
            out += bytes([1, n[1], 0])
        elif n[0] == "raw":
            out += bytes(n[1:])
        else:
            op, a, b = n
            out += bytes([op << 1, a, b])
    if flags & 0x80:
        out += bytes([root_byte])
    if flags & 0x40:
        out += bytes([chain])
    return out + encode(list(ray))


def s_enc(vals):
    return b"".join(triple(v) for v in vals)


def f_enc(vals):
    return struct.pack("<%df" % len(vals), *vals)


def d_enc(vals):
    return struct.pack("<%dd" % len(vals), *vals)


def write(name, data):
    os.makedirs(root, exist_ok=True)
    with open(os.path.join(root, name), "wb") as f:
        f.write(data)


def both(name, prims, nodes, ray, **kw):
    """The structured version (t_max 0 = inf) of one case; with raw=True also the raw one."""
    with_raw = kw.pop("raw", False)
    write("s_" + name, b"\x01" + case(prims, nodes, ray, s_enc, **kw) * 2)
    if with_raw:
        rray = list(ray)
        rray[7] = INF if rray[7] == 0 else rray[7]
        write("r_" + name, b"\x00" + case(prims, nodes, rray, f_enc, **kw) + case(prims, nodes, rray, d_enc, **kw))


S0 = sphere((0, 0, 0), 1)
S1 = sphere((1, 0, 0), 1)
S2 = sphere((2, 0, 0), 1)
B = box((-1, -1, -1), (1, 1, 1))
BA = box((0, 0, 0), (2, 2, 2))
BB = box((1, 0, 0), (2, 2, 2))
BC = box((2, 0, 0), (3, 2, 2))
BE = box((2, 2, 0), (3, 3, 2))
BALL = sphere((0, 0, 0), 1.5)
X = (-3, 0, 0, 1, 0, 0, 0, 0)
Z = (0, 0, -4, 0, 0, 1, 0, 0)
two = [("leaf", 0), ("leaf", 1)]

both("bite_axis", [S0, S1], two + [(DIFF, 0, 1)], X, raw=True)
both("bite_inside", [S0, S1], two + [(DIFF, 0, 1)], (-0.5, 0, 0, 1, 0, 0, 0, 0))
both("bite_in_hole_back", [S0, S1], two + [(DIFF, 0, 1)], (0.5, 0, 0, -1, 0, 0, 0, 0))
both("bite_offaxis", [S0, S1], two + [(DIFF, 0, 1)], (-3, 0.5, 0, 1, 0, 0, 0, 0))
both("rounded_axis", [B, BALL], two + [(INTER, 0, 1)], Z)
both("rounded_diag", [B, BALL], two + [(INTER, 0, 1)], (-4, -4, -4, 1, 1, 1, 0, 0), raw=True)
both("rounded_tmax", [B, BALL], two + [(INTER, 0, 1)], (0, 0, -4, 0, 0, 1, 0, 2.9375))
both("rounded_tmin_exit", [B, BALL], two + [(INTER, 0, 1)], (0, 0, -4, 0, 0, 1, 5, 0))
both("shared_face_diff", [BA, BB], two + [(DIFF, 0, 1)], (-1, 0.5, 0.5, 1, 0, 0, 0, 0))
both("shared_face_diff_back", [BA, BB], two + [(DIFF, 0, 1)], (3, 0.5, 0.5, -1, 0, 0, 0, 0))
both("touching_union", [BA, BC], two + [(UNION, 0, 1)], (-1, 0.5, 0.5, 1, 0, 0, 0, 0))
both("touching_inter", [BA, BC], two + [(INTER, 0, 1)], (-1, 0.5, 0.5, 1, 0, 0, 0, 0))
both("in_shared_plane", [BA, BC], two + [(INTER, 0, 1)], (2, -1, 0.5, 0, 1, 0, 0, 0))
both("shared_edge", [BA, BE], two + [(INTER, 0, 1)], (2, 2, -1, 0, 0, 1, 0, 0))
both("edge_cross", [BA, BE], two + [(UNION, 0, 1)], (1, 3, 1, 1, -1, 0, 0, 0))
both("equal_spheres", [S0, S0], two + [(UNION, 0, 1)], (-3, 0.5, 0, 1, 0, 0, 0, 0))
both("equal_spheres_diff", [S0, S0], two + [(DIFF, 0, 1)], (-3, 0.5, 0, 1, 0, 0, 0, 0))
both("tangent_spheres", [S0, S2], two + [(UNION, 0, 1)], X)
both("tangent_spheres_inter", [S0, S2], two + [(INTER, 0, 1)], X)
both("tangent_line", [S0, box((-1, 0, -1), (1, 1, 1))], two + [(UNION, 0, 1)], (-3, 1, 0, 1, 0, 0, 0, 0))
both("sphere_touch_box", [B, S2], two + [(DIFF, 0, 1)], X)
both("corner_line", [B], [("leaf", 0)], (2, 2, 0, 1, 1, 1, 0, 0))
both("origin_on_face", [B, S0], two + [(UNION, 0, 1)], (1, 0.5, 0.5, -1, 0.25, 0, 0, 0))
both("fold_four", [S0, B, S2, BA], [], X, fold_ops=[0, 2, 1])
both("dag_shared", [B], [("leaf", 0), (UNION, 0, 0), (INTER, 1, 1), (DIFF, 2, 1)], Z)
# Invalid trees.
both("cycle", [S0], [("leaf", 0), ("raw", 0, 241, 0)], Z, raw=True)
both("self_child", [S0], [("leaf", 0), ("raw", 0, 240, 240)], Z)
both("leaf_out_of_range", [S0], [("raw", 1, 1, 0)], Z)
both("bad_op", [S0], [("leaf", 0), ("raw", 12, 7, 0, 0)], Z)
both("bad_root", [S0], [("leaf", 0)], Z, flags=0x80, root_byte=5)
both("no_nodes_no_prims", [], [], Z)
both("deep_64", [B], [("leaf", 0)], Z, flags=0x40, chain=63)
both("deep_65", [B], [("leaf", 0)], Z, flags=0x40, chain=64, raw=True)
both("deep_71", [B, S0], two + [(UNION, 0, 1)], Z, flags=0x40, chain=71)
# Raw specials: NaN / inf / -0 in primitives and rays.
for tag, v in (("nan", NAN), ("inf", INF), ("negzero", -0.0)):
    for k in (0, 3):
        vals = [0, 0, 0, 1]
        vals[k] = v
        prims = [(0, vals), B]
        nodes = two + [(UNION, 0, 1)]
        ray = [0, 0, -4, 0, 0, 1, 0, INF]
        write(f"r_sphere_{k}_{tag}", b"\x00" + case(prims, nodes, ray, f_enc) + case(prims, nodes, ray, d_enc))
    for k in (0, 4):
        vals = [-1, -1, -1, 1, 1, 1]
        vals[k] = v
        prims = [(1, vals), S0]
        nodes = two + [(DIFF, 0, 1)]
        ray = [0, 0, -4, 0, 0, 1, 0, INF]
        write(f"r_box_{k}_{tag}", b"\x00" + case(prims, nodes, ray, f_enc) + case(prims, nodes, ray, d_enc))
    for k in (0, 3, 6, 7):
        ray = [0.25, 0.5, -4, 0, 0, 1, 0, INF]
        ray[k] = v
        prims = [B, S0]
        nodes = two + [(INTER, 0, 1)]
        write(f"r_ray_{k}_{tag}", b"\x00" + case(prims, nodes, ray, f_enc) + case(prims, nodes, ray, d_enc))
# Axis-parallel rays with -0 direction components on a face plane (raw: structured has no -0).
write("r_face_plane_negzero", b"\x00" + case([B, S0], two + [(UNION, 0, 1)], [1, 0, -4, -0.0, 0.0, 1, 0, INF], f_enc)
      + case([B, S0], two + [(UNION, 0, 1)], [1, 0, -4, -0.0, 0.0, 1, 0, INF], d_enc))
rng = random.Random(20261214)
for i in range(12):
    body = bytes(rng.randrange(256) for _ in range(2 * 160))
    write(f"a_random_{i:02d}", bytes([2 + (i & 1)]) + body)
