"""Segmentation, edge-function segmentation, fields and the benchmark metrics against the CLI."""
import json
import os

import numpy as np
import pytest

import randcuts
from conftest import run_cli


@pytest.mark.parametrize("k", ["4", "auto"])
def test_segment_equals_the_cli(small_mesh_path, tmp_path, k):
    seg = tmp_path / "s.seg"
    run_cli("segment", small_mesh_path, "-k", k, "-n", 30, "--threads", 2, "-o", seg)
    labels, info = randcuts.segment(small_mesh_path, k=k if k == "auto" else int(k), samples=30, threads=1,
                                    return_info=True)
    assert np.array_equal(labels, randcuts.read_seg(str(seg)))
    assert info.num_segments == labels.max() + 1 and not info.interrupted
    if k != "auto":
        assert info.num_segments == 4
    assert len(info.splits) >= info.num_segments - 1


def test_direct_segmentation_methods_and_decimation(small_mesh_path, elephant, tmp_path):
    seg = tmp_path / "c.seg"
    run_cli("segment", small_mesh_path, "-m", "concavity", "-k", 5, "-o", seg)
    labels = randcuts.segment(small_mesh_path, k=5, method="concavity")
    assert np.array_equal(labels, randcuts.read_seg(str(seg)))
    # The concavity baseline's segmentation is the edge-function driver on its own edge function.
    f = randcuts.partition_function(small_mesh_path, method="concavity").values
    assert np.array_equal(randcuts.segment_edge_function(small_mesh_path, f, 5, cut_cost="length"), labels)
    _, info = randcuts.segment(elephant, k=3, samples=10, max_faces=2000, return_info=True)
    assert info.decimated and info.working_faces <= 2000


def test_segment_edge_function_accepts_values_with_their_edges(small_mesh):
    edges, values = randcuts.partition_function(small_mesh, samples=40)
    labels = randcuts.segment_edge_function(small_mesh, values, 4)
    assert labels.max() + 1 == 4
    perm = np.random.default_rng(0).permutation(len(values))
    swapped = edges[perm][:, ::-1]
    assert np.array_equal(randcuts.segment_edge_function(small_mesh, values[perm], 4, edges=swapped), labels)
    with pytest.raises(randcuts.InvalidArgumentError, match="values has 3 values for"):
        randcuts.segment_edge_function(small_mesh, values[:3], 4)
    with pytest.raises(randcuts.InvalidArgumentError, match="is not an interior edge"):
        randcuts.segment_edge_function(small_mesh, values[:1], 4, edges=[[0, 0]])
    with pytest.raises(randcuts.InvalidArgumentError, match="not finite"):
        randcuts.segment_edge_function(small_mesh, np.full(len(values), np.nan), 4)


def test_bad_segment_arguments(small_mesh):
    for k in (0, "many", 2.5):
        with pytest.raises(randcuts.InvalidArgumentError, match="k must be a positive integer or 'auto'"):
            randcuts.segment(small_mesh, k=k)
    with pytest.raises(randcuts.InvalidArgumentError, match="max_faces must be >= 0"):
        randcuts.segment(small_mesh, k=3, max_faces=-1)


def test_compare_equals_the_cli(small_mesh_path, tmp_path):
    mesh = randcuts.read_mesh(small_mesh_path)
    a = randcuts.segment(mesh, k=4, samples=20)
    b = randcuts.segment(mesh, k=3, samples=20, seed=2)
    c = randcuts.segment(mesh, k=5, method="concavity")
    paths = []
    for name, l in (("a", a), ("b", b), ("c", c)):
        paths.append(str(tmp_path / f"{name}.seg"))
        randcuts.write_seg(paths[-1], l)
    cli = json.loads(run_cli("compare", small_mesh_path, *paths).stdout)
    m = randcuts.compare(mesh, a, [b, c])
    assert m.as_dict() == pytest.approx(cli, abs=0, rel=0)
    assert randcuts.compare(mesh, paths[0], paths[1:]) == m
    assert abs(randcuts.compare(mesh, a, [a]).rand_index) < 1e-15
    one = randcuts.compare(mesh, np.zeros(mesh.num_faces, int), [a])
    assert np.isnan(one.cut_discrepancy)
    h = randcuts.human_consistency(mesh, [a, b, c])
    assert 0 < h.rand_index < 1
    with pytest.raises(randcuts.InvalidArgumentError, match="labels has 3 labels for"):
        randcuts.compare(mesh, a[:3], [b])


def test_face_field_equals_the_cli(small_mesh_path, tmp_path):
    out = tmp_path / "sdf.csv"
    run_cli("field", small_mesh_path, "-m", "sdf", "-o", out)
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    sdf = randcuts.face_field(small_mesh_path, "sdf")
    assert np.array_equal(sdf, rows[:, 1])
    with pytest.raises(randcuts.InvalidArgumentError, match="has no per-face field"):
        randcuts.face_field(small_mesh_path, "mincut")


def test_segment_edge_function_equals_the_command_line(small_mesh_path, tmp_path):
    pf = tmp_path / "pf.csv"
    run_cli("partition", small_mesh_path, "-n", 40, "-o", pf)
    f = randcuts.partition_function(small_mesh_path, samples=40).values
    for k in (4, "auto"):
        seg = tmp_path / f"ef_{k}.seg"
        run_cli("segment", small_mesh_path, "--edge-function", pf, "-k", k, "-o", seg)
        assert np.array_equal(randcuts.segment_edge_function(small_mesh_path, f, k), randcuts.read_seg(str(seg)))
