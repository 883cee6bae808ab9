"""Fixtures of the randcuts Python tests (run by ctest as python.pytest)."""
import os
import subprocess

import numpy as np
import pytest

import randcuts

SOURCE_DIR = os.environ.get("RANDCUTS_SOURCE_DIR",
                            os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
ELEPHANT = os.path.join(SOURCE_DIR, "datasets", "meshes", "elephant.off")
CORPUS = os.path.join(SOURCE_DIR, "tests", "data", "corpus")


def cli_path():
    path = os.environ.get("RANDCUTS_CLI")
    if not path:
        pytest.skip("RANDCUTS_CLI is not set (ctest sets it)")
    return path


def run_cli(*args, check=True):
    """Runs the randcuts program; returns the CompletedProcess."""
    r = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"randcuts {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
    return r


def read_pf_csv(path):
    """A partition CSV as (edges, values) with exact doubles (shortest round-trip text)."""
    rows = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return rows[:, :2].astype(np.int64), rows[:, 2]


@pytest.fixture(scope="session")
def elephant():
    return randcuts.read_mesh(ELEPHANT)


@pytest.fixture(scope="session")
def small_mesh_path(tmp_path_factory):
    """The elephant decimated to 1,000 faces, as a file the CLI reads too."""
    path = tmp_path_factory.mktemp("mesh") / "elephant1k.off"
    randcuts.write_off(str(path), randcuts.decimate(randcuts.read_mesh(ELEPHANT), 1000))
    return str(path)


@pytest.fixture(scope="session")
def small_mesh(small_mesh_path):
    return randcuts.read_mesh(small_mesh_path)


@pytest.fixture(scope="session")
def plugin_path():
    path = os.environ.get("RANDCUTS_TEST_PLUGIN")
    if not path:
        pytest.skip("RANDCUTS_TEST_PLUGIN is not set (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def geodesic_ball(plugin_path):
    """The test plugin's C++ geodesic ball and the same algorithm in Python ('py-ball')."""
    randcuts.load_plugin(plugin_path)
    if not any(m.name == "py-ball" for m in randcuts.methods()):
        randcuts.register_segmenter("py-ball", python_geodesic_ball,
                                    options={"min_fraction": (0.1, "smallest area fraction"),
                                             "max_fraction": (0.5, "largest area fraction")},
                                    description="geodesic ball in Python")
    return "geodesic-ball", "py-ball"


def python_geodesic_ball(graph, rng, min_fraction, max_fraction):
    """tests/example_segmenter.cpp in numpy: a random geodesic ball around a random face."""
    seed = rng.integers(graph.num_nodes)
    fraction = rng.uniform(min_fraction, max_fraction)
    dist = graph.shortest_paths([seed])
    order = np.argsort(dist, kind="stable")
    area, component = graph.node_area, graph.component
    component_area = np.cumsum(area[component == component[seed]])[-1]  # sequential sum, as the C++ loop
    grown = np.concatenate([[0.0], np.cumsum(area[order])[:-1]])
    keep = (grown < fraction * component_area) & np.isfinite(dist[order])
    stop = len(keep) if keep.all() else int(np.argmin(keep))
    labels = np.ones(graph.num_nodes, dtype=np.int32)
    labels[order[:stop]] = 0
    return labels
