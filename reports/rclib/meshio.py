"""Readers for the files the C++ side writes: meshes (OFF, OBJ, our PLY),
partition-function CSV (v0,v1,value), segmentations (.seg) and JSON."""
import csv
import json
import struct

import numpy as np


def read_off(path):
    with open(path) as f:
        tokens = []
        for line in f:
            line = line.split("#", 1)[0]
            tokens.extend(line.split())
    if not tokens or not tokens[0].endswith("OFF"):
        raise ValueError(f"{path}: not an OFF file")
    pos = 1
    if len(tokens[0]) > 3 and tokens[0][:-3].strip() == "":
        pass
    nv, nf = int(tokens[pos]), int(tokens[pos + 1])
    pos += 3
    verts = np.array(tokens[pos:pos + 3 * nv], dtype=float).reshape(nv, 3)
    pos += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(tokens[pos])
        idx = [int(t) for t in tokens[pos + 1:pos + 1 + n]]
        pos += 1 + n
        for i in range(1, n - 1):  # fan, as the C++ reader does
            faces.append((idx[0], idx[i], idx[i + 1]))
    return verts, np.array(faces, dtype=np.int64)


def read_obj(path):
    verts, faces = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                verts.append([float(x) for x in parts[1:4]])
            elif parts[0] == "f":
                idx = []
                for p in parts[1:]:
                    i = int(p.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(verts) + i)
                for i in range(1, len(idx) - 1):
                    faces.append((idx[0], idx[i], idx[i + 1]))
    return np.array(verts, dtype=float), np.array(faces, dtype=np.int64)


def read_ply(path):
    """Binary little-endian PLY as written by randcuts (float xyz, optional
    uchar rgb per vertex and per face), or ASCII PLY with x y z and vertex_indices."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    fmt = next(l.split()[1] for l in header if l.startswith("format"))
    elements, current = [], None
    for line in header:
        parts = line.split()
        if parts[:1] == ["element"]:
            current = [parts[1], int(parts[2]), []]
            elements.append(current)
        elif parts[:1] == ["property"]:
            current[2].append(parts[1:])
    if fmt == "ascii":
        rows = data[end:].decode("ascii").split("\n")
        r = 0
        verts = faces = None
        for name, count, props in elements:
            if name == "vertex":
                verts = np.array([[float(x) for x in rows[r + i].split()[:3]] for i in range(count)])
            elif name == "face":
                faces = []
                for i in range(count):
                    vals = [int(x) for x in rows[r + i].split()]
                    idx = vals[1:1 + vals[0]]
                    faces.extend((idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1))
                faces = np.array(faces, dtype=np.int64)
            r += count
        return verts, faces
    if fmt != "binary_little_endian":
        raise ValueError(f"{path}: only ascii and binary_little_endian PLY are supported here")
    pos = end
    verts = faces = None
    for name, count, props in elements:
        if name == "vertex":
            ncol = len(props) - 3
            dt = np.dtype([("p", "<f4", 3)] + ([("c", "u1", ncol)] if ncol else []))
            arr = np.frombuffer(data, dtype=dt, count=count, offset=pos)
            verts = arr["p"].astype(float)
            pos += dt.itemsize * count
        elif name == "face":
            ncol = len(props) - 1
            dt = np.dtype([("n", "u1"), ("i", "<i4", 3)] + ([("c", "u1", ncol)] if ncol else []))
            arr = np.frombuffer(data, dtype=dt, count=count, offset=pos)
            faces = arr["i"].astype(np.int64)
            pos += dt.itemsize * count
    return verts, faces


def read_mesh(path):
    lower = path.lower()
    if lower.endswith(".off"):
        return read_off(path)
    if lower.endswith(".obj"):
        return read_obj(path)
    if lower.endswith(".ply"):
        return read_ply(path)
    raise ValueError(f"{path}: unsupported mesh format")


def read_partition_csv(path):
    """Returns (edges (m,2) int, values (m,) float)."""
    with open(path) as f:
        reader = csv.reader(f)
        header = next(reader)
        if header != ["v0", "v1", "value"]:
            raise ValueError(f"{path}: expected header v0,v1,value")
        rows = [(int(a), int(b), float(v)) for a, b, v in reader]
    if not rows:
        return np.zeros((0, 2), dtype=np.int64), np.zeros(0)
    arr = np.array(rows)
    return arr[:, :2].astype(np.int64), arr[:, 2]


def read_seg(path):
    with open(path) as f:
        return np.array([int(l) for l in f if l.strip()], dtype=np.int64)


def read_json(path):
    with open(path) as f:
        return json.load(f)


def read_csv_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))
