#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the seed corpus of the fuzz targets into corpus/<target>/, and the
inputs of bugs found (and fixed) while writing them into regressions/<target>/.

Seeds are small valid files and byte strings that reach deep into each
target; the fuzzer mutates them. Run from anywhere:
python3 Testing/Fuzz/make_seeds.py
"""
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data, kind="corpus"):
    folder = os.path.join(HERE, kind, target)
    os.makedirs(folder, exist_ok=True)
    if isinstance(data, str):
        data = data.encode("utf-8")
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def ply_header(fmt, elements):
    lines = ["ply", "format %s 1.0" % fmt, "comment seed"]
    for name, count, properties in elements:
        lines.append("element %s %d" % (name, count))
        lines.extend("property " + p for p in properties)
    lines.append("end_header")
    return "\n".join(lines) + "\n"


def ply_seeds():
    tetra = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    write("ply", "ascii_minimal.ply", ply_header("ascii", [("vertex", 4, ["float x", "float y", "float z"])])
          + "".join("%g %g %g\n" % p for p in tetra))
    full = ply_header("ascii", [("vertex", 4, ["float x", "float y", "float z", "float nx", "float ny", "float nz",
                                               "uchar red", "uchar green", "uchar blue", "uchar alpha",
                                               "float intensity", "int label"]),
                                ("face", 2, ["list uchar int vertex_indices"])])
    for i, p in enumerate(tetra):
        full += "%g %g %g 0 0 1 %d 20 30 255 0.5 %d\n" % (p + (10 * i, i - 2))
    full += "3 0 1 2\n3 0 2 3\n"
    write("ply", "ascii_full.ply", full)
    write("ply", "ascii_crlf_comments.ply",
          ("ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nobj_info scanner 1\r\n"
           "element vertex 3\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n"
           "end_header\r\n1e-300 -0 nan\r\ninf 2.5e10 -1\r\n\r\n0.1 0.2 0.3\r\n"))

    header = ply_header("binary_little_endian", [("vertex", 5, ["float x", "float y", "float z",
                                                                  "uchar red", "uchar green", "uchar blue"]),
                                                 ("face", 1, ["list uchar int vertex_indices"])])
    body = b"".join(struct.pack("<fffBBB", *(p + (1, 2, 3))) for p in tetra + [(0.5, 0.5, 0.5)])
    body += struct.pack("<Biii", 3, 0, 1, 2)
    write("ply", "binary_le.ply", header.encode() + body)

    header = ply_header("binary_big_endian", [("vertex", 4, ["double x", "double y", "double z",
                                                               "int label", "ushort count"])])
    body = b"".join(struct.pack(">dddiH", *(p + (i, 7 * i))) for i, p in enumerate(tetra))
    write("ply", "binary_be.ply", header.encode() + body)

    types = [("char", "b"), ("uint8", "B"), ("short", "h"), ("uint16", "H"), ("int32", "i"),
             ("uint", "I"), ("float32", "f"), ("float64", "d")]
    props = ["int8 x", "int16 y", "float64 z"] + ["%s v%d" % (t, i) for i, (t, _) in enumerate(types)]
    header = ply_header("binary_little_endian", [("camera", 1, ["float view_px", "list uchar float k"]),
                                                 ("vertex", 3, props),
                                                 ("range_grid", 2, ["list uchar int vertex_indices"])])
    body = struct.pack("<fBff", 1.0, 2, 0.5, 0.25)
    for i in range(3):
        body += struct.pack("<bhd", i, -i, i * 0.5)
        body += b"".join(struct.pack("<" + code, 1) for _, code in types)
    body += struct.pack("<Bi", 1, 0) + struct.pack("<B", 0)
    write("ply", "binary_all_types.ply", header.encode() + body)

    write("ply", "empty_vertex.ply",
          ply_header("ascii", [("vertex", 0, ["float x", "float y", "float z"]),
                               ("face", 0, ["list uchar int vertex_indices"])]))


def xyz_seeds():
    write("xyz", "plain.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.5 0.5 0.5\n")
    write("xyz", "header_normals.xyz",
          "x y z nx ny nz intensity\n0 0 0 0 0 1 0.5\n1 0 0 0 0 1 0.25\n0 1 0 0 1 0 1\n")
    write("xyz", "commas.csv", "x,y,z,label\n1.5,2.5,3.5,1\n-1,-2,-3,2\n+4,5e2,6E-3,3\n")
    write("xyz", "comments_bom_crlf.txt",
          "\ufeff# a scan\r\n\r\n1 2 3 # first\r\n\t4\t5\t6\r\n7 8 9\r\n")
    write("xyz", "special_values.xyz", "nan inf -inf\n-0 1e308 -1e-320\n+1 0x1 1e-5\n")
    write("xyz", "many_columns.xyz", "".join(" ".join(str(i * j) for j in range(9)) + "\n" for i in range(4)))


def cloud_bytes(rng, a, b, c, mode):
    """Options and point bytes for the pipeline target (see FuzzCloudInput.h)."""
    data = bytes([a, b, c])
    if mode == "sphere" or mode == "torus" or mode == "sheets":
        kind = {"sphere": 0, "torus": 1, "sheets": 2}[mode]
        data += bytes([2, kind, 240, 10])
        data += bytes(rng.randrange(256) for _ in range(3 * 248))
    elif mode == "lattice":
        data += bytes([1, 64, 0, 0, 3])
        data += bytes(rng.randrange(256) for _ in range(3 * 120))
    elif mode == "raw":
        data += bytes([0])
        for _ in range(30):
            data += struct.pack("<ddd", rng.random(), rng.random(), rng.random())
        data += struct.pack("<ddd", float("nan"), 1.0, float("inf"))
    else:  # few points and copies
        data += bytes([3, 5])
        for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]:
            data += struct.pack("<ddd", *p)
        data += bytes([6, 0, 1, 2, 3, 4, 0])
    return data


def edits(rng):
    """Shape edits: copies, NaN, Inf, far points, moves, a flattening, a rescaling, ulp steps."""
    out = b""
    for what in [0, 0, 1, 2, 3, 4, 7, 0, 3]:
        out += bytes([what]) + struct.pack("<H", rng.randrange(65536)) + bytes([rng.randrange(256)])
    return out


def cloud_seeds():
    rng = random.Random(20260101)
    options = [(0, 0, 0), (0, 0, 128), (1, 6, 0), (2 | 4, 2, 16), (8 | 16 | 32, 16 | 32, 64),
               (64 | 128, 64 | 128, 32 | 128)]
    seeds = {}
    for i, (a, b, c) in enumerate(options):
        for mode in ["sphere", "torus", "sheets", "lattice", "raw", "few"]:
            if i > 1 and mode in ("raw", "few", "lattice"):
                continue
            seeds["%s_%d" % (mode, i)] = cloud_bytes(rng, a, b, c, mode)
    seeds["sphere_edited"] = cloud_bytes(rng, 0, 0, 128, "sphere") + edits(rng)
    seeds["torus_edited"] = cloud_bytes(rng, 1, 2, 0, "torus") + edits(rng)
    # Flattened from the middle on, and everything scaled by 2^60.
    seeds["sphere_flat_scaled"] = (cloud_bytes(rng, 0, 0, 0, "sphere")
                                   + bytes([5, 100, 0, 0, 6, 0, 0, 60]))
    for name, data in sorted(seeds.items()):
        write("pipeline", name, data)
        # The filter target takes one more byte first: float/double, data set type, ports.
        write("filter", name, bytes([rng.randrange(16)]) + data)


def regression_inputs():
    """Inputs of fixed bugs (the fuzzers' finds are copied there as they are)."""
    rng = random.Random(7)
    # Coordinates near the largest double: PrepareCloud's box centre overflows.
    data = bytes([0, 0, 0, 0])
    for _ in range(40):
        data += struct.pack("<ddd", 1.0e308 + rng.random() * 7e307, rng.random() * 1e308, rng.random())
    write("pipeline", "huge_coordinates", data, "regressions")
    # Two runs (1 and 2 threads) orient the preliminary surface's triangles differently.
    write("pipeline", "triangle_orientation", cloud_bytes(rng, 0, 0, 128, "sphere"), "regressions")
    # Coplanar points and a NaN point: passed through with the NaN point on port 0.
    data = bytes([0, 0, 0, 0, 3, 4])
    for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (float("nan"), 0, 0)]:
        data += struct.pack("<ddd", *p)
    write("filter", "passthrough_nan", data + bytes([0]), "regressions")


if __name__ == "__main__":
    ply_seeds()
    xyz_seeds()
    cloud_seeds()
    regression_inputs()
