#!/usr/bin/env python3
"""The Python side of the overhead measurement (C++ side: BM_ElephantPartition400
in bench_python_overhead.cpp): process CPU time and wall time per call of
randcuts.partition_function(elephant, samples=400, seed=1, threads=T), and the
cost of a Python-defined segmenter against the same algorithm in C++ (the
geodesic ball of tests/example_segmenter.cpp, loaded as the test plugin).

    PYTHONPATH=build/python /usr/bin/python3 harness/benchmarks/python_overhead.py \
        --plugin build/python/tests/librandcuts_test_plugin.so

Instruction counts (repeatable on a loaded machine): the Python call costs
I(--calls 2) - I(--calls 1); the library call inside it is what callgrind
collects with --toggle-collect='randcuts::partition_function_of*':

    for n in 1 2; do valgrind --tool=callgrind --callgrind-out-file=cg.$n \
        /usr/bin/python3 harness/benchmarks/python_overhead.py --calls $n; done
    valgrind --tool=callgrind --toggle-collect='randcuts::partition_function_of*' \
        --callgrind-out-file=cg.inner /usr/bin/python3 harness/benchmarks/python_overhead.py --calls 1

and the Python segmenter against the C++ one: I(--calls 2) - I(--calls 1) with
`--plugin build/python/tests/librandcuts_test_plugin.so --method py-ball` and
`--method geodesic-ball`.
"""
import argparse
import os
import statistics
import sys
import time

import numpy as np

import randcuts

HERE = os.path.dirname(os.path.abspath(__file__))
ELEPHANT = os.path.join(HERE, "..", "..", "datasets", "meshes", "elephant.off")


def measure(fn, repetitions):
    cpu, wall = [], []
    fn()  # warm-up (builds the dual graph, faults pages in)
    for _ in range(repetitions):
        c0, w0 = time.process_time(), time.perf_counter()
        fn()
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    return cpu, wall


def report(name, cpu, wall):
    print(f"{name:44s} cpu mean {1e3 * statistics.mean(cpu):8.2f} ms  median {1e3 * statistics.median(cpu):8.2f} ms"
          f"  min {1e3 * min(cpu):8.2f} ms  | wall median {1e3 * statistics.median(wall):8.2f} ms"
          f"  (n={len(cpu)})")


def register_python_methods(mesh, plugin):
    """py-plane (the fixed cost of the Python path per sample: GIL, generator,
    label conversion, score) and, with the test plugin, py-ball (its C++
    geodesic ball written in numpy, python/tests/conftest.py)."""
    x = mesh.dual_graph().node_centroid[:, 0]
    lo, hi = float(x.min()), float(x.max())
    randcuts.register_segmenter(
        "py-plane", lambda g, rng: (g.node_centroid[:, 0] > rng.uniform(lo, hi)).astype(np.int32))
    if plugin:
        randcuts.load_plugin(plugin)
        sys.path.insert(0, os.path.join(HERE, "..", "..", "python", "tests"))
        from conftest import python_geodesic_ball as ball
        randcuts.register_segmenter("py-ball", ball, options={"min_fraction": 0.1, "max_fraction": 0.5})


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repetitions", type=int, default=20)
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--plugin", help="librandcuts_test_plugin.so: also time the Python-defined segmenter")
    ap.add_argument("--calls", type=int,
                    help="only make this many calls (threads=1) and exit: for instruction counts under callgrind")
    ap.add_argument("--method", default="mincut", help="method of the --calls mode")
    a = ap.parse_args()
    mesh = randcuts.read_mesh(ELEPHANT)
    register_python_methods(mesh, a.plugin)
    if a.calls is not None:
        for _ in range(a.calls):
            randcuts.partition_function(mesh, a.method, samples=400, seed=1, threads=1)
        return
    methods = ["mincut", "py-plane"]
    if a.plugin:
        same = np.array_equal(randcuts.partition_function(mesh, "py-ball", samples=400).values,
                              randcuts.partition_function(mesh, "geodesic-ball", samples=400).values)
        print(f"Python geodesic ball == C++ geodesic ball: {same}")
        methods += ["geodesic-ball", "py-ball"]
    for t in a.threads:
        for method in methods:
            cpu, wall = measure(lambda: randcuts.partition_function(mesh, method, samples=400, seed=1, threads=t),
                                a.repetitions)
            report(f"{method} 400 samples, threads={t}", cpu, wall)


if __name__ == "__main__":
    main()
