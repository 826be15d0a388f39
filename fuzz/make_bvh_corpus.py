#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_bvh (fuzz/corpus/bvh). Deterministic; re-run to refresh.

Layout (see bvh_fuzz.cpp): byte 0 = value decoding (mod 3: raw IEEE bits, structured m*2^e,
small dyadics at a common scale), byte 1 = build options (bit 0 sweep, bits 1-4 bins - 2, bits 5-6
leaf size - 1, bit 7 two threads), then the float scene and rays, then the double ones. Every
byte sequence is a valid input, so seeds are seeded random bytes per mode and option byte, plus
a few scenes of small dyadics whose scale byte is 0 (lattice values: shared faces, exact ties).
"""
import os
import random

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "bvh")
os.makedirs(out, exist_ok=True)
rng = random.Random(20261215)


def write(name, data):
    with open(os.path.join(out, name), "wb") as f:
        f.write(bytes(data))


for mode in range(3):
    for k, options in enumerate((0x00, 0x01, 0x9F, 0x7E)):
        data = [mode, options] + [rng.randrange(256) for _ in range(1400)]
        write(f"{['raw', 'structured', 'small'][mode]}_{k:02d}", data)

# Small dyadics on a coarse lattice: scale byte 0, mantissas in -4..4, exponent byte 4 (e = 0),
# so coordinates are small integers; flags bytes aim rays at vertices and force zero components.
for k in range(4):
    data = [2, rng.choice((0x00, 0x01, 0x80, 0x81))]
    for _case in range(2):  # float, then double
        data += [0, 8, 8]  # scale, sphere count, triangle count
        body = []
        for _ in range(600):
            body += [rng.randrange(-4, 5) & 0xFF, 4]
        data += body
    write(f"lattice_{k:02d}", data)
