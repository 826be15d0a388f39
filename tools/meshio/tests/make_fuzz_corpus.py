#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_mesh_reader (fuzz/corpus/mesh). Deterministic; re-run to refresh.

Layout (see fuzz/mesh_reader_fuzz.cpp): byte 0 = format (0 OFF, 1 OBJ, 2 PLY, 3 STL), then the
file. Seeds: every file of tools/meshio/tests/data, a few truncations of each, small malformed
files of each format (one per kind of defect the validators report), and variants that reach
the less common paths (polygons, colours, comments, relative indices, big-endian PLY).
Only files written for rayproof: CGAL's data meshes are read from the installed package, never
copied here.
"""
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, "data")
out = os.path.join(here, "..", "..", "..", "fuzz", "corpus", "mesh")
os.makedirs(out, exist_ok=True)
for f in os.listdir(out):
    os.remove(os.path.join(out, f))

FORMAT = {"off": 0, "obj": 1, "ply": 2, "stl": 3}


def seed(name, fmt, content):
    if isinstance(content, str):
        content = content.encode()
    with open(os.path.join(out, name), "wb") as f:
        f.write(bytes([FORMAT[fmt]]) + content)


# Valid files and truncations of them.
for f in sorted(os.listdir(data)):
    ext = f.rsplit(".", 1)[-1]
    if ext not in FORMAT:
        continue
    content = open(os.path.join(data, f), "rb").read()
    base = f.replace(".", "_")
    seed(base, ext, content)
    for frac in (3, 2):
        seed(f"{base}_cut{frac}", ext, content[: len(content) * (frac - 1) // frac])

tri = "0 0 0\n1 0 0\n0 1 0\n"
ply_ascii = ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n")
facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
text = {
    # OFF
    "off_polygons": ("off", "OFF\n5 1 0\n0 0 0\n2 0 0\n2 2 0\n1 1 0\n0 2 0\n5 0 1 2 3 4\n"),
    "off_face_colour": ("off", "OFF\n3 1 0\n" + tri + "3 0 1 2 0.5 0.5 0.5 1\n"),
    "off_comments": ("off", "# a\n\nOFF # b\n3 1 0 # c\n" + tri + "3 0 1 2 # d\n# e\n"),
    "off_stcnoff": ("off", "STCNOFF\n3 1 0\n0 0 0 0 0 1 1 1 1 0 0\n1 0 0 0 0 1 1 1 1 1 0\n0 1 0 0 0 1 1 1 1 0 1\n3 0 1 2\n"),
    "off_bad_index": ("off", "OFF\n3 1 0\n" + tri + "3 0 1 9\n"),
    "off_bad_count": ("off", "OFF\n3 1\n" + tri),
    "off_nan": ("off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
    "off_repeated_index": ("off", "OFF\n3 2 0\n" + tri + "3 0 1 1\n4 0 1 1 2\n"),
    # OBJ
    "obj_forms": ("obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\nf -1//1 -2//1 -3//1\nf 1/1 2/1 4/1\n"),
    "obj_groups": ("obj", "mtllib x.mtl\no a\ng b c\ns 1\nusemtl m\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1 2\np 3\n"),
    "obj_quad": ("obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 2 2 3\n"),
    "obj_bad_ref": ("obj", "v 0 0 0\nf 1/2/3/4 1 1\n"),
    "obj_unknown": ("obj", "v 0 0 0\nfoo bar\n"),
    # PLY
    "ply_ascii_triangle": ("ply", ply_ascii + tri + "3 0 1 2\n"),
    "ply_ascii_extra_element": ("ply", "ply\nformat ascii 1.0\ncomment c\nelement vertex 3\nproperty double x\nproperty double y\n"
                                "property double z\nproperty uchar red\nelement face 1\nproperty list uint8 uint vertex_index\n"
                                "property int texnumber\nelement edge 0\nproperty int a\nend_header\n0 0 0 1\n1 0 0 2\n0 1 0 3\n3 0 1 2 0\n"),
    "ply_bad_header": ("ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
    "ply_bad_count": ("ply", ply_ascii + tri + "300 0 1 2\n"),
    # STL
    "stl_ascii_two_solids": ("stl", "solid a\n" + facet + "endsolid a\nsolid b\n" + facet + "endsolid b\n"),
    "stl_ascii_upper": ("stl", "SOLID A\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID A\n"),
    "stl_ascii_bad": ("stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n\nvertex 1 0 0\n"),
}
# Large polygons for the triangulation: a comb (ear clipping), a self-intersecting zigzag
# (fallback), a convex fan with straight vertices.
teeth = 150
comb = [(i, (i % 2), 0) for i in range(teeth + 1)] + [(teeth, 3, 0), (0, 3, 0)]
text["off_comb_polygon"] = ("off", "OFF\n%d 1 0\n" % len(comb) + "".join("%d %d %d\n" % v for v in comb)
                            + "%d " % len(comb) + " ".join(str(i) for i in reversed(range(len(comb)))) + "\n")
zig = [(i, (i * 7919) % 13, (i * 104729) % 5) for i in range(60)]
text["obj_zigzag_polygon"] = ("obj", "".join("v %d %d %d\n" % v for v in zig) + "f " + " ".join(str(i + 1) for i in range(60)) + "\n")
square = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (2, 1, 0), (2, 2, 0), (1, 2, 0), (0, 2, 0), (0, 1, 0)]
text["off_square_midpoints"] = ("off", "OFF\n8 1 0\n" + "".join("%d %d %d\n" % v for v in square) + "8 1 2 3 4 5 6 7 0\n")

for name, (fmt, content) in text.items():
    seed(name, fmt, content)


def ply_binary(order, count_type, index_type, nfaces_vertices):
    e = "<" if order == "little" else ">"
    tc = {"uchar": "B", "uint8": "B", "uint16": "H", "int": "i", "uint": "I", "short": "h", "char": "b"}
    h = (f"ply\nformat binary_{order}_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         f"element face {len(nfaces_vertices)}\nproperty list {count_type} {index_type} vertex_indices\nend_header\n").encode()
    b = b"".join(struct.pack(e + "3f", *v) for v in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)])
    for f in nfaces_vertices:
        b += struct.pack(e + tc[count_type], len(f)) + struct.pack(e + tc[index_type] * len(f), *f)
    return h + b


seed("ply_binary_le_quad", "ply", ply_binary("little", "uchar", "int", [(0, 1, 2, 3), (0, 2, 1)]))
seed("ply_binary_be_uint16", "ply", ply_binary("big", "uint16", "uint16", [(0, 1, 2)]))
seed("ply_binary_int_count", "ply", ply_binary("little", "int", "uint", [(0, 1, 3)]))


def stl_binary(tris, declared=None, header=b" " * 80):
    b = header[:80].ljust(80, b" ") + struct.pack("<I", len(tris) if declared is None else declared)
    for t in tris:
        b += struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *v) for v in t) + b"\0\0"
    return b


T = [((0, 0, 0), (1, 0, 0), (0, 1, 0)), ((0, 0, 0), (0, 1, 0), (0, 0, 1)), ((0, 0, 0), (1e-40, 0, 0), (0, 0, 0))]
seed("stl_binary_three", "stl", stl_binary(T))
seed("stl_binary_wrong_count", "stl", stl_binary(T, declared=7))
seed("stl_binary_solid_header", "stl", stl_binary(T[:1], header=b"solid binary"))
print(f"{len(os.listdir(out))} seeds in {os.path.normpath(out)}")
