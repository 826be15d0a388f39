#!/usr/bin/env python3
"""Writes the binary test files of tools/meshio/tests/data (checked in; rerun to regenerate):
the tetrahedron of tetra.off as binary STL and as binary PLY in both byte orders (float and
double coordinates, with extra properties and an extra element before the vertices)."""
import struct

V = [(0.1, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def stl():
    out = b"solid tetra (a binary STL whose header starts like an ASCII one)".ljust(80, b" ")
    out += struct.pack("<I", len(F))
    for f in F:
        out += struct.pack("<3f", 0, 0, 0)
        for i in f:
            out += struct.pack("<3f", *V[i])
        out += struct.pack("<H", 0)
    return out


def ply(order, coord):
    e = "<" if order == "little" else ">"
    c = "d" if coord == "double" else "f"
    header = (
        "ply\n"
        f"format binary_{order}_endian 1.0\n"
        "comment the tetrahedron of tetra.off\n"
        "element material 1\n"
        "property uchar shininess\n"
        "element vertex 4\n"
        f"property {coord} x\n"
        f"property {coord} y\n"
        f"property {coord} z\n"
        "property float nx\n"
        "property float ny\n"
        "property float nz\n"
        "property ushort quality\n"
        "element face 4\n"
        "property list uchar uint vertex_indices\n"
        "property int texnumber\n"
        "end_header\n"
    ).encode()
    body = struct.pack(e + "B", 7)
    for v in V:
        body += struct.pack(e + "3" + c, *v) + struct.pack(e + "3f", 0, 0, 1) + struct.pack(e + "H", 3)
    for f in F:
        body += struct.pack(e + "B3I", 3, *f)
        body += struct.pack(e + "i", 0)
    return header + body


if __name__ == "__main__":
    open("tetra_binary.stl", "wb").write(stl())
    open("tetra_binary_le.ply", "wb").write(ply("little", "double"))
    open("tetra_binary_be.ply", "wb").write(ply("big", "float"))
