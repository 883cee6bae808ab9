#!/usr/bin/env python3
"""An independent implementation of the Princeton Segmentation Benchmark
metrics (segEval, Chen et al. 2009), standard library only, written from the
benchmark's definitions to check the C++ metrics (harness/metrics.cpp).

  psb_metrics_reference.py MESH.off SEG.seg REF.seg [REF.seg ...]

Prints one JSON object with the metrics of SEG averaged over the references,
as `randcuts compare` does. Deliberately different in structure from the C++
code: dictionaries instead of contingency arrays, Rand Index from pair counts.
"""
import heapq
import json
import math
import sys
from collections import Counter, defaultdict


def read_off(path):
    tokens = []
    with open(path) as f:
        for line in f:
            tokens.extend(line.split("#", 1)[0].split())
    nv, nf = int(tokens[1]), int(tokens[2])
    pos = 4
    verts = [tuple(float(t) for t in tokens[pos + 3 * i:pos + 3 * i + 3]) for i in range(nv)]
    pos += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(tokens[pos])
        idx = [int(t) for t in tokens[pos + 1:pos + 1 + n]]
        pos += 1 + n
        faces.extend((idx[0], idx[i], idx[i + 1]) for i in range(1, n - 1))
    return verts, faces


def read_seg(path):
    with open(path) as f:
        return [int(l) for l in f if l.strip()]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def norm(v):
    return math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


class Mesh:
    def __init__(self, verts, faces):
        self.verts, self.faces = verts, faces
        self.area = [0.5 * norm(cross(sub(verts[b], verts[a]), sub(verts[c], verts[a]))) for a, b, c in faces]
        self.centroid = [tuple(sum(verts[i][k] for i in f) / 3 for k in range(3)) for f in faces]
        total = sum(self.area)
        c = tuple(sum(a * ce[k] for a, ce in zip(self.area, self.centroid)) / total for k in range(3))
        self.average_radius = sum(a * norm(sub(ce, c)) for a, ce in zip(self.area, self.centroid)) / total
        self.total_area = total
        edge_faces = defaultdict(list)
        for fi, (a, b, cc) in enumerate(faces):
            for u, v in ((a, b), (b, cc), (cc, a)):
                edge_faces[(min(u, v), max(u, v))].append(fi)
        self.edge_faces = edge_faces
        self.adj = defaultdict(list)
        for (u, v) in edge_faces:
            d = norm(sub(verts[u], verts[v]))
            self.adj[u].append((v, d))
            self.adj[v].append((u, d))

    def cut_vertices(self, labels):
        out = set()
        for (u, v), fs in self.edge_faces.items():
            if len(fs) == 2 and labels[fs[0]] != labels[fs[1]]:
                out.update((u, v))
        return out

    def distances(self, sources):
        dist = {s: 0.0 for s in sources}
        heap = [(0.0, s) for s in sources]
        heapq.heapify(heap)
        while heap:
            d, u = heapq.heappop(heap)
            if d > dist.get(u, math.inf):
                continue
            for v, w in self.adj[u]:
                nd = d + w
                if nd < dist.get(v, math.inf):
                    dist[v] = nd
                    heapq.heappush(heap, (nd, v))
        return dist


def metrics(mesh, s1, s2):
    n = len(s1)
    joint = Counter(zip(s1, s2))
    joint_area = defaultdict(float)
    for a, b, ar in zip(s1, s2, mesh.area):
        joint_area[(a, b)] += ar
    c1, c2 = Counter(s1), Counter(s2)
    a1, a2 = defaultdict(float), defaultdict(float)
    for l, ar in zip(s1, mesh.area):
        a1[l] += ar
    for l, ar in zip(s2, mesh.area):
        a2[l] += ar
    out = {}
    # Rand Index: pairs split in one segmentation and joined in the other, over
    # segEval's normaliser nFaces * floor((nFaces - 1) / 2) / 2 ... i.e. the sum of
    # the three pair counts (each divided by nFaces) divided by floor((n - 1) / 2).
    pairs = lambda c: c * (c - 1) / 2
    if len(c1) == n or len(c2) == n:
        other = c2 if len(c1) == n else c1
        disagree = sum(pairs(c) for c in other.values())
    else:
        disagree = sum(pairs(c) for c in c1.values()) + sum(pairs(c) for c in c2.values()) - \
            2 * sum(pairs(c) for c in joint.values())
    out["rand_index"] = disagree / n / ((n - 1) // 2)
    # Hamming: each segment's best-overlapping partner.
    best2 = defaultdict(float)
    best1 = defaultdict(float)
    for (a, b), ar in joint_area.items():
        best1[a] = max(best1[a], ar)
        best2[b] = max(best2[b], ar)
    dh12 = max(mesh.total_area - sum(best2.values()), 0.0)
    dh21 = max(mesh.total_area - sum(best1.values()), 0.0)
    out["hamming"] = (dh12 + dh21) / (2 * mesh.total_area)
    out["hamming_rm"] = dh12 / mesh.total_area
    out["hamming_rf"] = dh21 / mesh.total_area
    # Consistency errors, face-local refinement errors weighted by face counts.
    if 1 in (len(c1), len(c2)) or n in (len(c1), len(c2)):
        out.update(gce=0.0, lce=0.0, gce_area=0.0, lce_area=0.0)
    else:
        e12 = e21 = emin = ea12 = ea21 = eamin = 0.0
        for f in range(n):
            a, b = s1[f], s2[f]
            r12 = (c1[a] - joint[(a, b)]) / c1[a]
            r21 = (c2[b] - joint[(a, b)]) / c2[b]
            q12 = (a1[a] - joint_area[(a, b)]) / a1[a]
            q21 = (a2[b] - joint_area[(a, b)]) / a2[b]
            e12 += r12
            e21 += r21
            emin += min(r12, r21)
            ea12 += q12
            ea21 += q21
            eamin += min(q12, q21)
        out["gce"] = min(e12, e21) / n
        out["lce"] = emin / n
        out["gce_area"] = min(ea12, ea21) / n
        out["lce_area"] = eamin / n
    # Cut discrepancy.
    cut1, cut2 = mesh.cut_vertices(s1), mesh.cut_vertices(s2)
    if cut1 and cut2:
        d1, d2 = mesh.distances(cut1), mesh.distances(cut2)
        values = [d2[v] for v in cut1 if v in d2] + [d1[v] for v in cut2 if v in d1]
        out["cut_discrepancy"] = sum(values) / len(values) / mesh.average_radius
    else:
        out["cut_discrepancy"] = None
    return out


def main():
    mesh = Mesh(*read_off(sys.argv[1]))
    s = read_seg(sys.argv[2])
    refs = [read_seg(p) for p in sys.argv[3:]]
    results = [metrics(mesh, s, r) for r in refs]
    avg = {}
    for key in results[0]:
        vals = [r[key] for r in results if r[key] is not None]
        avg[key] = sum(vals) / len(vals) if vals else None
    print(json.dumps(avg, indent=2, sort_keys=True))


if __name__ == "__main__":
    main()
