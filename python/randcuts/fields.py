"""Conversions users of mesh libraries expect, in numpy only: per-edge values
to per-vertex or per-face fields, labels and values to colours.

`mesh` may be a randcuts.Mesh or anything with `vertices` (n, 3) and `faces`
(m, 3) arrays (a trimesh.Trimesh, for example). Edge values come as
`(edges, values)` or as a PartitionFunction."""
import numpy as np

_REDUCE = ("max", "mean", "sum", "min")


def _edges_values(edges, values):
    if values is None:  # a PartitionFunction (or any (edges, values) pair)
        edges, values = edges
    edges = np.asarray(edges)
    values = np.asarray(values, dtype=np.float64)
    if edges.ndim != 2 or edges.shape[1] != 2:
        raise ValueError(f"edges must have shape (E, 2), got {edges.shape}")
    if values.shape != (len(edges),):
        raise ValueError(f"values must have shape ({len(edges)},), got {values.shape}")
    return edges.astype(np.int64, copy=False), values


def _check_reduce(reduce):
    if reduce not in _REDUCE:
        raise ValueError(f"reduce must be one of {', '.join(_REDUCE)}, got {reduce!r}")


def edge_to_vertex(mesh, edges, values=None, reduce="max"):
    """(n,) per-vertex field from per-edge values: each vertex takes the
    max / mean / sum / min of its edges' values (0 for a vertex without any).
    `max` is what the CLI's coloured PLY shows."""
    _check_reduce(reduce)
    edges, values = _edges_values(edges, values)
    n = len(np.asarray(mesh.vertices))
    if len(edges) and (edges.min() < 0 or edges.max() >= n):
        raise ValueError("edges refer to vertices outside the mesh")
    ends = edges.ravel()
    vals = np.repeat(values, 2)
    if reduce in ("max", "min"):
        fill = -np.inf if reduce == "max" else np.inf
        out = np.full(n, fill)
        (np.maximum if reduce == "max" else np.minimum).at(out, ends, vals)
        out[~np.isfinite(out)] = 0.0
        return out
    total = np.bincount(ends, weights=vals, minlength=n)
    if reduce == "sum":
        return total
    count = np.bincount(ends, minlength=n)
    return np.divide(total, count, out=np.zeros(n), where=count > 0)


def edge_to_face(mesh, edges, values=None, reduce="max"):
    """(m,) per-face field from per-edge values over each face's three sides;
    sides that are not among `edges` (boundary or non-manifold) count as 0."""
    _check_reduce(reduce)
    edges, values = _edges_values(edges, values)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    n = int(max(faces.max(initial=0), edges.max(initial=0))) + 1
    lo, hi = np.minimum(edges[:, 0], edges[:, 1]), np.maximum(edges[:, 0], edges[:, 1])
    keys = lo * n + hi
    order = np.argsort(keys, kind="stable")
    keys, sorted_values = keys[order], values[order]
    side_values = np.zeros((len(faces), 3))
    for k, (a, b) in enumerate(((0, 1), (1, 2), (2, 0))):
        u, v = faces[:, a], faces[:, b]
        side = np.minimum(u, v) * n + np.maximum(u, v)
        pos = np.clip(np.searchsorted(keys, side), 0, max(len(keys) - 1, 0))
        found = (keys[pos] == side) if len(keys) else np.zeros(len(side), bool)
        side_values[found, k] = sorted_values[pos[found]]
    return {"max": np.max, "mean": np.mean, "sum": np.sum, "min": np.min}[reduce](side_values, axis=1)


def face_to_vertex(mesh, values):
    """(n,) area-weighted mean of per-face values around each vertex."""
    v = np.asarray(mesh.vertices, dtype=np.float64)
    f = np.asarray(mesh.faces, dtype=np.int64)
    values = np.asarray(values, dtype=np.float64)
    if values.shape != (len(f),):
        raise ValueError(f"values must have shape ({len(f)},), got {values.shape}")
    tri = v[f]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    num = np.bincount(f.ravel(), weights=np.repeat(values * area, 3), minlength=len(v))
    den = np.bincount(f.ravel(), weights=np.repeat(area, 3), minlength=len(v))
    return np.divide(num, den, out=np.zeros(len(v)), where=den > 0)


def labels_to_colors(labels):
    """(m, 3) uint8 distinct colours per label: the palette of the CLI's
    segmentation PLY (golden-ratio hue steps), identical bytes."""
    l = np.maximum(np.asarray(labels, dtype=np.int64), 0)
    h = np.fmod(0.13 + 0.618033988749895 * l, 1.0) * 6.0
    s = 0.55 + 0.25 * ((l // 7) % 2)
    val = 0.92 - 0.2 * ((l // 3) % 2)
    i = h.astype(np.int64)
    fr = h - i
    p, q, t = val * (1 - s), val * (1 - s * fr), val * (1 - s * (1 - fr))
    sector = i % 6
    r = np.choose(sector, [val, q, p, p, t, val])
    g = np.choose(sector, [t, val, val, q, p, p])
    b = np.choose(sector, [p, p, t, val, val, q])
    rgb = np.stack([r, g, b], axis=1)
    return np.floor(255.0 * rgb + 0.5).astype(np.uint8)  # std::lround for positive values


def values_to_colors(values, vmax=None):
    """(k, 3) uint8 grey levels for values in [0, 1]: 0 -> light grey (220),
    1 -> black, the CLI's partition-function PLY colours. `vmax` rescales first."""
    v = np.asarray(values, dtype=np.float64)
    if vmax is not None:
        v = v / max(float(vmax), 1e-300)
    g = np.floor(220.0 * (1.0 - np.clip(v, 0.0, 1.0)) + 0.5).astype(np.uint8)
    return np.stack([g, g, g], axis=-1)
