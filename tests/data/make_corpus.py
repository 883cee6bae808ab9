#!/usr/bin/env python3
"""Writes the mesh-input test corpus (tests/data/corpus/). Standard library only.

Each file exercises one way a mesh file can be malformed or awkward; the
expected outcome of every file is listed in tests/test_mesh_io.cpp.
Run from anywhere: python3 tests/data/make_corpus.py
"""
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")

CUBE_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE_QUADS = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
CUBE_T = [t for q in CUBE_QUADS for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
TETRA_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_T = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]


def off(vertices, faces, header="OFF", counts=None):
    nv, nf = (len(vertices), len(faces)) if counts is None else counts
    lines = [header, f"{nv} {nf} 0"]
    lines += [" ".join(str(c) for c in v) for v in vertices]
    lines += [f"{len(f)} " + " ".join(str(i) for i in f) for f in faces]
    return "\n".join(lines) + "\n"


def write(name, content, mode="w"):
    with open(os.path.join(OUT, name), mode) as f:
        f.write(content)


def ply_binary(vertices, faces, endian):
    fmt = "<" if endian == "little" else ">"
    head = (f"ply\nformat binary_{endian}_endian 1.0\ncomment corpus\nelement vertex {len(vertices)}\n"
            "property float x\nproperty float y\nproperty float z\nproperty uchar red\n"
            f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack(fmt + "fffB", *v, 200) for v in vertices)
    body += b"".join(struct.pack(fmt + "B" + "i" * len(f), len(f), *f) for f in faces)
    return head + body


def stl_binary(vertices, faces):
    data = b"solid but really binary".ljust(80, b" ") + struct.pack("<I", len(faces))
    for f in faces:
        data += struct.pack("<3f", 0, 0, 0)
        for i in f:
            data += struct.pack("<3f", *vertices[i])
        data += struct.pack("<H", 0)
    return data


def main():
    os.makedirs(OUT, exist_ok=True)
    # --- malformed: each must raise a specific error ---
    write("empty.off", "")
    write("bad_header.off", off(TETRA_V, TETRA_T, header="OFX"))
    write("truncated_vertices.off", off(TETRA_V[:2], [], counts=(4, 4)))
    write("truncated_faces.off", off(TETRA_V, TETRA_T[:2], counts=(4, 4)))
    write("index_out_of_range.off", off(TETRA_V, TETRA_T[:3] + [(0, 9, 2)]))
    write("negative_index.off", off(TETRA_V, TETRA_T[:3] + [(0, -1, 2)]))
    write("nan_coordinate.off", off(TETRA_V[:2] + [("nan", 1, 0)] + TETRA_V[3:], TETRA_T))
    write("extra_faces.off", off(TETRA_V, TETRA_T + [(0, 1, 2)], counts=(4, 4)))
    write("bad_number.off", off(TETRA_V[:1] + [(1, "abc", 0)] + TETRA_V[2:], TETRA_T))
    write("face_two_vertices.off", off(TETRA_V, TETRA_T[:3] + [(0, 1)]))
    write("no_faces.off", off(TETRA_V, []))
    write("missing_counts.off", "OFF\n")
    write("inf_coordinate.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n")
    write("zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
    write("forward_reference.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n")
    write("unknown_statement.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nfoo 1 2\nf 1 2 3\n")
    write("no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n")
    write("truncated_binary.ply", ply_binary(CUBE_V, CUBE_T, "little")[:-7], "wb")
    write("no_vertex_xyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                               "element face 0\nproperty list uchar int vertex_indices\nend_header\n0 0\n")
    write("truncated_binary.stl", stl_binary(CUBE_V, CUBE_T)[:-20], "wb")
    write("truncated_ascii.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n")
    write("mesh.xyz", "0 0 0\n")
    # --- awkward but valid: each must load and print its exact summary ---
    write("tetra_comments.off", "# a comment line\nOFF 4 4 0  # counts on the header line\n" +
          "\n".join(" ".join(map(str, v)) + "  # vertex" for v in TETRA_V) + "\n\n" +
          "\n".join("3 " + " ".join(map(str, f)) + " 255 0 0" for f in TETRA_T) + "\n")
    write("tetra_crlf.off", off(TETRA_V, TETRA_T).replace("\n", "\r\n"))
    write("tetra_colors.off", "COFF\n4 4 6\n" + "".join(" ".join(map(str, v)) + " 1 0 0 1\n" for v in TETRA_V) +
          "".join("3 " + " ".join(map(str, f)) + "\n" for f in TETRA_T))
    write("cube_quads.off", off(CUBE_V, CUBE_QUADS))
    write("open_grid.off", off([(x, y, 0) for y in range(3) for x in range(3)],
                               [t for y in range(2) for x in range(2) for t in
                                ((y * 3 + x, y * 3 + x + 1, y * 3 + x + 4), (y * 3 + x, y * 3 + x + 4, y * 3 + x + 3))]))
    write("two_components.off", off(TETRA_V + [(x + 5, y, z) for x, y, z in TETRA_V],
                                    TETRA_T + [tuple(i + 4 for i in f) for f in TETRA_T]))
    # Vertex 4 at the midpoint of edge 1-2: face (0,2,1) split in two, plus the
    # zero-area sliver (2,1,4) that closes the surface.
    write("degenerate_face.off", off(TETRA_V + [(0.5, 0.5, 0)],
                                     [(0, 2, 4), (0, 4, 1), (2, 1, 4), (0, 1, 3), (1, 2, 3), (0, 3, 2)]))

    write("repeated_vertex_face.off", off(TETRA_V, TETRA_T + [(1, 1, 2)]))
    write("duplicate_face.off", off(TETRA_V, TETRA_T + [(2, 1, 0)]))
    write("non_manifold_edge.off", off(TETRA_V + [(0.3, 0.3, -1)], TETRA_T + [(0, 1, 4)]))
    write("unreferenced_vertex.off", off(TETRA_V + [(7, 7, 7)], TETRA_T))
    write("inconsistent_orientation.off", off(TETRA_V, TETRA_T[:3] + [(0, 2, 3)]))
    write("cube_ascii.ply", "ply\nformat ascii 1.0\nelement vertex 8\nproperty double x\nproperty double y\n"
                            "property double z\nelement face 6\nproperty list uchar int vertex_indices\n"
                            "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n" +
          "\n".join(" ".join(map(str, v)) for v in CUBE_V) + "\n" +
          "\n".join("4 " + " ".join(map(str, q)) for q in CUBE_QUADS) + "\n0 1\n")
    write("cube_binary_le.ply", ply_binary(CUBE_V, CUBE_T, "little"), "wb")
    write("cube_binary_be.ply", ply_binary(CUBE_V, CUBE_T, "big"), "wb")
    write("cube_binary.stl", stl_binary(CUBE_V, CUBE_T), "wb")
    write("cube_ascii.stl", "solid cube\n" + "".join(
        "  facet normal 0 0 0\n    outer loop\n" + "".join(f"      vertex {x} {y} {z}\n" for x, y, z in (CUBE_V[i] for i in f)) +
        "    endloop\n  endfacet\n" for f in CUBE_T) + "endsolid cube\n")
    write("cube.obj", "# cube with texture coordinates, normals and relative indices\nmtllib none.mtl\no cube\n" +
          "".join(f"v {x} {y} {z}\n" for x, y, z in CUBE_V) + "vt 0 0\nvn 0 0 1\ng sides\ns off\n" +
          "".join("f " + " ".join(f"{i + 1}/1/1" for i in q) + "\n" for q in CUBE_QUADS[:3]) +
          "".join("f " + " ".join(str(i - 8) for i in q) + "\n" for q in CUBE_QUADS[3:]))
    binary_off = b"OFF BINARY\n" + struct.pack(">iii", 4, 4, 0)
    binary_off += b"".join(struct.pack(">3f", *v) for v in TETRA_V)
    binary_off += b"".join(struct.pack(">4ii", 3, *f, 0) for f in TETRA_T)
    write("tetra_binary.off", binary_off, "wb")

    # Hostile headers: a few bytes that declare 2^31 - 1 (or 2^32 - 1) items.
    # Each must fail at once, without allocating for the declared count.
    big = 2147483647
    write("hostile_counts.off", f"OFF\n{big} {big} 0\n0 0 0\n")
    write("hostile_face.off", f"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n{big} 0 1 2\n")
    write("hostile_counts_binary.off", b"OFF BINARY\n" + struct.pack(">iii", big, big, 0) + b"\0" * 12, "wb")
    write("hostile_face_binary.off", b"OFF BINARY\n" + struct.pack(">iii", 3, 1, 0) +
          b"".join(struct.pack(">3f", *v) for v in TETRA_V[:3]) + struct.pack(">ii", big, 0), "wb")
    ply_head = ("ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n"
                "element face {nf}\nproperty list {lt} int vertex_indices\nend_header\n")
    write("hostile_counts_ascii.ply", ply_head.format(fmt="ascii", nv=big, nf=big, lt="uchar") + "0 0 0\n")
    write("hostile_counts_binary.ply", ply_head.format(fmt="binary_little_endian", nv=big, nf=big, lt="uchar").encode() +
          b"\0" * 12, "wb")
    write("hostile_list.ply", ply_head.format(fmt="binary_big_endian", nv=3, nf=1, lt="uint").encode() +
          b"\0" * 36 + struct.pack(">I", 0xFFFFFFF0), "wb")
    write("hostile_triangles.stl", b"\0" * 80 + struct.pack("<I", 0xFFFFFFFF), "wb")


if __name__ == "__main__":
    main()
