"""Partition functions, convergence and cuts: bit-identical to the CLI at 1 and 2 threads."""
import json

import numpy as np
import pytest

import randcuts
from conftest import read_pf_csv, run_cli


@pytest.mark.parametrize("threads", [1, 2])
def test_partition_function_equals_the_cli_csv(small_mesh_path, tmp_path, threads):
    csv = tmp_path / "pf.csv"
    run_cli("partition", small_mesh_path, "-n", 60, "--seed", 7, "--threads", 2, "-o", csv)
    edges, values = randcuts.partition_function(small_mesh_path, samples=60, seed=7, threads=threads)
    cli_edges, cli_values = read_pf_csv(csv)
    assert np.array_equal(edges, cli_edges)
    assert np.array_equal(values, cli_values)  # bit-identical doubles
    again = tmp_path / "again.csv"
    randcuts.write_partition_csv(str(again), randcuts.read_mesh(small_mesh_path), values)
    assert again.read_bytes() == csv.read_bytes()
    assert np.array_equal(randcuts.read_partition_csv(str(csv), randcuts.read_mesh(small_mesh_path)), values)


@pytest.mark.parametrize("method,sets,options", [
    ("kmeans", ["k=4"], {"k": 4}),
    ("mincut", ["s=0.1", "weight_noise=0.3"], {"s": 0.1, "weight_noise": 0.3}),
    ("concavity", [], {}),  # an edge-function method: evaluated once
])
def test_methods_and_options_equal_the_cli(small_mesh_path, tmp_path, method, sets, options):
    csv = tmp_path / "pf.csv"
    args = ["partition", small_mesh_path, "-m", method, "-n", 20, "-o", csv]
    for s in sets:
        args += ["--set", s]
    run_cli(*args)
    pf = randcuts.partition_function(small_mesh_path, method=method, samples=20, **options)
    assert np.array_equal(pf.values, read_pf_csv(csv)[1])
    assert pf.method == method and all(pf.options[k] == str(v) for k, v in options.items())


def test_score_weighting_and_accumulate(small_mesh_path, tmp_path):
    csv = tmp_path / "pf.csv"
    run_cli("partition", small_mesh_path, "-n", 30, "--weighting", "score", "-o", csv)
    pf = randcuts.partition_function(small_mesh_path, samples=30, weighting="score")
    assert np.array_equal(pf.values, read_pf_csv(csv)[1])
    assert np.array_equal(pf.accumulate(pf.sample_weights), pf.values)
    uniform = randcuts.partition_function(small_mesh_path, samples=30)
    assert np.array_equal(pf.accumulate(np.ones(30)), uniform.values)
    assert np.allclose(pf.sample_weights, 1.0 / pf.sample_scores)


def test_result_object(small_mesh):
    pf = randcuts.partition_function(small_mesh, samples=25, seed=3, threads=2)
    assert (pf.samples_requested, pf.samples_completed, pf.interrupted, pf.seed) == (25, 25, False, 3)
    assert pf.edges.shape == (len(pf), 2) and pf.values.shape == (len(pf),)
    assert np.array_equal(pf.arc_values[pf.arcs], pf.values)
    labels = pf.sample_face_labels(0)
    assert labels.shape == (small_mesh.num_faces,) and labels.max() >= 1
    assert pf.sample_segments[0] >= 2
    g = pf.graph
    boundary = g.cut_arcs(labels[g.node_face])
    assert len(boundary) > 0
    with pytest.raises(IndexError):
        pf.sample_face_labels(25)


def test_convergence_equals_the_cli(small_mesh_path, tmp_path):
    conv = tmp_path / "conv.csv"
    run_cli("partition", small_mesh_path, "-n", 40, "-o", tmp_path / "pf.csv", "--convergence", conv)
    rows = np.loadtxt(conv, delimiter=",", skiprows=1)
    c = randcuts.convergence(small_mesh_path, samples=40)
    assert np.array_equal(c.iteration, rows[:, 0].astype(int))
    assert np.array_equal(c.max_change, rows[:, 1]) and np.array_equal(c.rms_change, rows[:, 2])
    assert c.max_change[-1] < 1e-15
    pf = randcuts.partition_function(small_mesh_path, samples=40)
    other = pf.convergence(reference=np.zeros(len(pf)))
    assert np.allclose(other.max_change[-1], pf.values.max())
    with pytest.raises(randcuts.InvalidArgumentError):
        pf.convergence(reference=np.zeros(3))


def test_most_consistent_cuts_equal_the_cli(small_mesh_path, tmp_path):
    out = tmp_path / "cuts.json"
    run_cli("cuts", small_mesh_path, "-n", 50, "--top", 5, "--json", out)
    cli = json.loads(out.read_text())["cuts"]
    cuts = randcuts.most_consistent_cuts(small_mesh_path, samples=50, top=5)
    assert len(cuts) == len(cli) == 5
    for c, d in zip(cuts, cli):
        assert (c.rank, c.consistency, c.multiplicity, c.first_sample, c.segments) == \
               (d["rank"], d["consistency"], d["multiplicity"], d["first_sample"], d["segments"])
        assert np.array_equal(c.edges, np.array(sorted(map(tuple, d["edges"]))))
        assert c.face_labels.max() + 1 >= 2
    assert cuts[0].consistency >= cuts[-1].consistency


def test_bad_arguments_raise_the_library_errors(small_mesh):
    with pytest.raises(randcuts.InvalidArgumentError, match=r"^unknown method 'nope' \(known: mincut, kmeans"):
        randcuts.partition_function(small_mesh, method="nope")
    with pytest.raises(ValueError, match=r"^unknown option 'size' for method 'mincut'"):
        randcuts.partition_function(small_mesh, size=3)
    with pytest.raises(randcuts.OptionError, match="option k=ten of method 'kmeans' is not an integer"):
        randcuts.partition_function(small_mesh, method="kmeans", k="ten")
    with pytest.raises(randcuts.InvalidArgumentError, match="samples must be at least 1"):
        randcuts.partition_function(small_mesh, samples=0)
    with pytest.raises(randcuts.InvalidArgumentError, match="unknown sample weighting"):
        randcuts.partition_function(small_mesh, weighting="heavy")
    with pytest.raises(TypeError):
        randcuts.partition_function(42)
