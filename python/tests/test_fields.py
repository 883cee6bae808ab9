"""Conversion helpers (numpy only) against the library's PLY colours and by hand."""
import numpy as np

import randcuts
from randcuts import _randcuts


def test_labels_to_colors_is_the_ply_palette():
    labels = np.arange(60) % 23
    assert np.array_equal(randcuts.labels_to_colors(labels), _randcuts._segmentation_face_colors(labels))


def test_vertex_colours_equal_the_cli_partition_ply(small_mesh):
    pf = randcuts.partition_function(small_mesh, samples=30)
    ours = randcuts.values_to_colors(randcuts.edge_to_vertex(small_mesh, pf))
    assert np.array_equal(ours, _randcuts._partition_vertex_colors(small_mesh, pf.values))


def test_edge_and_face_fields_on_a_tetrahedron():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    mesh = randcuts.Mesh(v, f)
    edges = np.array([[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]])
    values = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    assert np.allclose(randcuts.edge_to_vertex(mesh, edges, values), [0.3, 0.5, 0.6, 0.6])
    assert np.allclose(randcuts.edge_to_vertex(mesh, edges, values, reduce="mean"),
                       [0.2, (0.1 + 0.4 + 0.5) / 3, (0.2 + 0.4 + 0.6) / 3, (0.3 + 0.5 + 0.6) / 3])
    # face (0, 2, 1) has edges 02, 12, 01
    assert np.allclose(randcuts.edge_to_face(mesh, edges, values)[0], 0.4)
    assert np.allclose(randcuts.edge_to_face(mesh, edges[::-1], values[::-1], reduce="sum")[0], 0.7)
    assert np.allclose(randcuts.edge_to_face(mesh, edges[:1], values[:1])[3], 0.0)  # sides not given count 0
    assert np.allclose(randcuts.face_to_vertex(mesh, np.ones(4)), 1.0)
    assert randcuts.values_to_colors([0.0, 1.0]).tolist() == [[220, 220, 220], [0, 0, 0]]
