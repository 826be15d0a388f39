#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_sphere (fuzz/corpus/sphere). Deterministic; re-run to refresh.

Layout (see sphere_fuzz.cpp): byte 0 = mode (odd: structured m*2^e triples, even: raw IEEE bits),
then 12 values for the float case and 12 for the double case: origin xyz, direction xyz,
centre xyz, radius, t_min, t_max.
"""
import os
import random
import struct
import sys

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "sphere")
os.makedirs(out, exist_ok=True)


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


def structured(fcase, dcase=None):
    dcase = dcase or fcase
    return b"\x01" + b"".join(triple(v) for v in fcase) + b"".join(triple(v) for v in dcase)


def raw(fcase, dcase=None):
    dcase = dcase or fcase
    return b"\x00" + struct.pack("<12f", *fcase) + struct.pack("<12d", *dcase)


INF = float("inf")
cases = {
    # name: (origin, direction, centre, radius, t_min, t_max); t_max 0 means +inf when structured
    "head_on": ((0, 0, -5), (0, 0, 1), (0, 0, 0), 1, 0, 0),
    "tangent": ((1, 0, -5), (0, 0, 1), (0, 0, 0), 1, 0, 0),
    "inside": ((0, 0, 0), (0, 0, 1), (0, 0, 0), 1, 0, 0),
    "surface_out": ((0, 0, -1), (0, 0, -1), (0, 0, 0), 1, 0, 0),
    "surface_in": ((0, 0, -1), (0, 0, 1), (0, 0, 0), 1, 0, 0),
    "away": ((0, 0, -5), (0, 0, -1), (0, 0, 0), 1, 0, 0),
    "tmax_at_root": ((0, 0, -5), (0, 0, 1), (0, 0, 0), 1, 0, 4),
    "tmin_at_root": ((0, 0, -5), (0, 0, 1), (0, 0, 0), 1, 4, 0),
    "pythagorean": ((0, 3, -5), (0, 0, 1), (0, 0, 0), 5, 0, 0),
    "far_tiny": ((0.75, 0, 0), (0, 0, 1), (0, 0, 1 << 24), 1, 0, 0),
    "non_unit": ((0, 0, -5), (0, 0, 0.125), (0, 0, 0), 1, 0, 0),
    "zero_dir": ((0, 0, -5), (0, 0, 0), (0, 0, 0), 1, 0, 0),
    "zero_radius": ((0, 0, -5), (0, 0, 1), (0, 0, 0), 0, 0, 0),
    "negative_radius": ((0, 0, -5), (0, 0, 1), (0, 0, 0), -1, 0, 0),
    "empty_interval": ((0, 0, -5), (0, 0, 1), (0, 0, 0), 1, 3, 3),
}
for name, (o, d, c, r, t0, t1) in cases.items():
    vals = [*o, *d, *c, r, t0, t1]
    with open(os.path.join(out, "s_" + name), "wb") as f:
        f.write(structured(vals))
    vals_raw = [*o, *d, *c, r, t0, INF if t1 == 0 else t1]
    with open(os.path.join(out, "r_" + name), "wb") as f:
        f.write(raw(vals_raw))

# Non-finite specials in every field (raw mode).
base = [0.25, -0.5, -5, 0, 0, 1, 0, 0, 0, 1, 0, INF]
for k in range(12):
    for tag, v in (("nan", float("nan")), ("inf", INF), ("ninf", -INF), ("big", 3e38), ("tiny", 1e-45)):
        vals = list(base)
        vals[k] = v
        with open(os.path.join(out, f"r_special_{k}_{tag}"), "wb") as f:
            f.write(raw(vals))

# A few random raw cases near the unit sphere (fixed seed).
rng = random.Random(20261214)
for i in range(16):
    o = [rng.uniform(-3, 3) for _ in range(3)]
    c = [rng.uniform(-1, 1) for _ in range(3)]
    d = [ci - oi + rng.uniform(-0.5, 0.5) for ci, oi in zip(c, o)]
    vals = [*o, *d, *c, rng.uniform(0.2, 1.5), 0, INF]
    with open(os.path.join(out, f"r_random_{i:02d}"), "wb") as f:
        f.write(raw(vals))
print(f"wrote {len(os.listdir(out))} seeds to {out}", file=sys.stderr)
