#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_grid (fuzz/corpus/grid). Deterministic; re-run to refresh.

Layout (grid_fuzz.cpp): byte 0 = mode (mod 3: 0 raw IEEE bits, 1 structured m*2^e triples,
2 lattice), then the float case and the double case. Per case three bytes n_a - 1 (cells per
axis, mod 6), then
  raw:        per axis n_a + 1 plane values, origin, direction, t_min, t_max (IEEE bits)
  structured: per axis a start value and n_a gaps, then the 8 ray values (t_max 0 means +inf)
  lattice:    any bytes (the decoder turns them into an exact lattice ray; fixed-seed random)
"""
import os
import random
import struct

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "grid")
INF = float("inf")
NAN = float("nan")


def triple(x):
    """x exactly as (int16 m, int8 e) with x = m * 2^e (x must be representable)."""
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


def structured_case(planes, ray):
    """planes: three lists of increasing values; ray: 8 values."""
    out = bytes(len(p) - 2 for p in planes)
    for p in planes:
        out += triple(p[0]) + b"".join(triple(b - a) for a, b in zip(p, p[1:]))
    return out + b"".join(triple(v) for v in ray)


def raw_case(planes, ray, fmt):
    out = bytes(len(p) - 2 for p in planes)
    for p in planes:
        out += struct.pack("<%d%s" % (len(p), fmt), *p)
    return out + struct.pack("<8%s" % fmt, *ray)


def write(name, data):
    os.makedirs(root, exist_ok=True)
    with open(os.path.join(root, name), "wb") as f:
        f.write(data)


def main():
    cube = [[0, 1, 2]] * 3
    rays = {
        "axis": [-1, 0.5, 0.5, 1, 0, 0, 0, 0],
        "diagonal": [-1, -1, -1, 1, 1, 1, 0, 0],
        "edge": [-1, -1, 0.5, 1, 1, 0, 0, 0],
        "in_plane": [-1, 1, 0.5, 1, 0, 0, 0, 0],
        "top_face": [-1, 2, 0.5, 1, 0, 0, 0, 0],
        "on_vertex": [1, 1, 1, -1, 1, -1, 0, 0],
        "touch_corner": [3, 3, 1, -1, -1, 1, 0, 0],
        "tmax_plane": [-1, 0.5, 0.5, 1, 0, 0, 0, 2],
        "tmin_plane": [-1, 0.5, 0.5, 1, 0, 0, 2, 0],
        "tie_third": [0, 0, 0.5, 3, 6, 0, 0, 0],
    }
    for name, ray in rays.items():
        planes = [[0, 1, 2], [0, 2, 4], [0, 1]] if name == "tie_third" else cube
        write("s_" + name, b"\x01" + structured_case(planes, ray) + structured_case(planes, ray))
    # Raw: signed zeros, infinities, NaN, subnormal directions, unsorted planes (invalid geometry).
    tiny_f, tiny_d = 1.401298464324817e-45, 5e-324
    raws = {
        "neg_zero": ([[0, 1, 2]] * 3, [-0.0, 0.5, 0.5, -1, -0.0, 0.0, -INF, INF]),
        "nan_dir": ([[0, 1, 2]] * 3, [-1, 0.5, 0.5, NAN, 0, 0, 0, INF]),
        "inf_origin": ([[0, 1, 2]] * 3, [-INF, 0.5, 0.5, 1, 0, 0, 0, INF]),
        "zero_dir": ([[0, 1, 2]] * 3, [0.5, 0.5, 0.5, 0.0, -0.0, 0.0, 0, INF]),
        "unsorted": ([[0, 2, 1], [0, 1], [0, 1]], [-1, 0.5, 0.5, 1, 0, 0, 0, INF]),
        "nan_plane": ([[0, NAN, 2], [0, 1], [0, 1]], [-1, 0.5, 0.5, 1, 0, 0, 0, INF]),
        "tmin_ge_tmax": ([[0, 1, 2]] * 3, [-1, 0.5, 0.5, 1, 0, 0, 1, 1]),
    }
    for name, (planes, ray) in raws.items():
        write("r_" + name, b"\x00" + raw_case(planes, ray, "f") + raw_case(planes, ray, "d"))
    # Subnormal direction components (per precision).
    planes = [[0, 1, 2]] * 3
    write("r_subnormal", b"\x00" + raw_case(planes, [0.5, -1, 0.5, tiny_f, 1, 0, 0, INF], "f")
          + raw_case(planes, [0.5, -1, 0.5, tiny_d, 1, 0, 0, INF], "d"))
    rng = random.Random(20261215)
    for i in range(24):
        write("l_lattice_%02d" % i, b"\x02" + bytes(rng.randrange(256) for _ in range(64)))
    for i in range(8):
        write("a_random_%02d" % i, bytes(rng.randrange(256) for _ in range(160)))


if __name__ == "__main__":
    main()
