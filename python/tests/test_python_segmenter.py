"""Python-defined segmenters: reproducible, thread-count independent, equal to the same C++ method."""
import numpy as np
import pytest

import randcuts


@pytest.mark.parametrize("threads", [1, 2])
def test_python_segmenter_equals_the_same_cpp_plugin(small_mesh, geodesic_ball, threads):
    cpp, py = geodesic_ball
    a = randcuts.partition_function(small_mesh, method=py, samples=40, seed=5, threads=threads, max_fraction=0.3)
    b = randcuts.partition_function(small_mesh, method=cpp, samples=40, seed=5, threads=1, max_fraction=0.3)
    assert a.values.max() > 0
    assert np.array_equal(a.values, b.values)
    assert np.array_equal(a.sample_scores, b.sample_scores)


def test_python_segmenter_in_cuts_segmentation_and_mixture(small_mesh, geodesic_ball):
    cpp, py = geodesic_ball
    cuts_py = randcuts.most_consistent_cuts(small_mesh, method=py, samples=30, top=3)
    cuts_cpp = randcuts.most_consistent_cuts(small_mesh, method=cpp, samples=30, top=3)
    assert [c.consistency for c in cuts_py] == [c.consistency for c in cuts_cpp]
    seg_py = randcuts.segment(small_mesh, k=3, method=py, samples=15, threads=2)
    seg_cpp = randcuts.segment(small_mesh, k=3, method=cpp, samples=15, threads=1)
    assert seg_py.max() + 1 == 3 and np.array_equal(seg_py, seg_cpp)
    mix = dict(methods=f"mincut,{py}", weights="1,2")
    m1 = randcuts.partition_function(small_mesh, method="mixture", samples=30, threads=1, **mix)
    m2 = randcuts.partition_function(small_mesh, method="mixture", samples=30, threads=2, **mix)
    mc = randcuts.partition_function(small_mesh, method="mixture", samples=30, methods=f"mincut,{cpp}", weights="1,2")
    assert np.array_equal(m1.values, m2.values) and np.array_equal(m1.values, mc.values)


def test_options_reach_the_function_with_their_types(small_mesh):
    seen = {}

    def sample(graph, rng, parts, spread, flag, tag):
        seen.update(parts=parts, spread=spread, flag=flag, tag=tag)
        labels = (graph.node_centroid[:, 0] > rng.uniform(-spread, spread)).astype(np.int64)
        return labels, 1.0  # an explicit score

    info = randcuts.register_segmenter("py-typed", sample, options={"parts": 2, "spread": 0.25, "flag": False,
                                                                    "tag": "x"})
    assert info.origin == "python" and info.defaults == {"parts": "2", "spread": "0.25", "flag": "false", "tag": "x"}
    assert "segmenter" in info.kinds
    pf = randcuts.partition_function(small_mesh, method="py-typed", samples=5, parts=3, flag=True, tag="y")
    assert seen == {"parts": 3, "spread": 0.25, "flag": True, "tag": "y"}
    assert np.all(pf.sample_scores == 1.0)
    with pytest.raises(randcuts.InvalidArgumentError, match="option parts=two of method 'py-typed' is not an integer"):
        randcuts.partition_function(small_mesh, method="py-typed", samples=5, parts="two")
    with pytest.raises(randcuts.InvalidArgumentError, match="is already registered"):
        randcuts.register_segmenter("py-typed", sample)


def test_bad_segmenter_output_and_exceptions(small_mesh):
    randcuts.register_segmenter("py-short", lambda graph, rng: np.zeros(3, int))
    with pytest.raises(randcuts.InvalidArgumentError, match=r"segmenter 'py-short' returned 3 labels for a graph of"):
        randcuts.partition_function(small_mesh, method="py-short", samples=3)
    randcuts.register_segmenter("py-float", lambda graph, rng: np.zeros(graph.num_nodes))
    with pytest.raises(randcuts.InvalidArgumentError, match="must hold integers, got dtype float64"):
        randcuts.partition_function(small_mesh, method="py-float", samples=3)

    def broken(graph, rng):
        return 1 // 0

    randcuts.register_segmenter("py-broken", broken)
    for threads in (1, 2):
        with pytest.raises(ZeroDivisionError):  # the user's own exception, not a wrapper
            randcuts.partition_function(small_mesh, method="py-broken", samples=4, threads=threads)
    with pytest.raises(randcuts.InvalidArgumentError, match="sample must be callable"):
        randcuts.register_segmenter("py-none", None)


def test_graph_given_to_python_outlives_the_call(small_mesh):
    kept = []

    def sample(graph, rng):
        kept.append(graph.node_area)
        return (np.arange(graph.num_nodes) > rng.integers(graph.num_nodes)).astype(np.int32)

    randcuts.register_segmenter("py-keeper", sample)
    randcuts.partition_function(small_mesh, method="py-keeper", samples=4, threads=2)
    assert len(kept) == 4 and all(np.array_equal(k, small_mesh.dual_graph().node_area) for k in kept)


def test_rng_is_the_library_generator():
    a, b = randcuts.Rng.for_sample(1, 3), randcuts.Rng(randcuts.derive_seed(1, 3))
    assert a.bits() == b.bits()
    assert np.array_equal(a.bits(size=5), b.bits(size=5))
    r = randcuts.Rng(9)
    x = r.integers(10, size=1000)
    assert x.min() >= 0 and x.max() <= 9 and len(np.unique(x)) == 10
    y = r.integers(5, 8, size=200)
    assert set(np.unique(y)) == {5, 6, 7}
    u = r.uniform(2.0, 3.0, size=100)
    assert np.all((u >= 2) & (u < 3))
    assert 0 <= r.random() < 1
    n = r.normal(size=20000)
    assert abs(n.mean()) < 0.05 and abs(n.std() - 1) < 0.05
    with pytest.raises(randcuts.InvalidArgumentError):
        r.integers(3, 3)
