"""Ctrl-C: a SIGINT while samples are under way stops the run; the finished prefix is kept."""
import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import randcuts
from conftest import ELEPHANT

CHILD = textwrap.dedent("""
    import sys, numpy as np, randcuts
    mesh = randcuts.read_mesh(sys.argv[1])
    def progress(done, total):
        print("progress", done, flush=True)
    try:
        randcuts.partition_function(mesh, samples=10**7, threads=2, progress=progress)
        print("finished", flush=True)
    except randcuts.InterruptedError as e:
        r = e.result
        again = randcuts.partition_function(mesh, samples=r.samples_completed, threads=1)
        print("interrupted", r.interrupted, r.samples_completed, np.array_equal(again.values, r.values),
              type(e.__cause__).__name__, flush=True)
""")


def test_sigint_stops_a_sampling_run_and_keeps_the_finished_samples():
    p = subprocess.Popen([sys.executable, "-c", CHILD, ELEPHANT], stdout=subprocess.PIPE, text=True,
                         env=dict(os.environ))
    try:
        for line in p.stdout:  # signal once samples are under way, seen from the progress reports
            if line.startswith("progress") and int(line.split()[1]) >= 20:
                p.send_signal(signal.SIGINT)
                break
        # Bounded even if the signal were ignored; after it the child writes one line only.
        assert p.wait(timeout=120) == 0
        rest = p.stdout.read()
    finally:
        p.kill()
    last = [l for l in rest.splitlines() if not l.startswith("progress")]
    assert len(last) == 1, rest
    word, flag, done, prefix_equal, cause = last[0].split()
    assert (word, flag, prefix_equal, cause) == ("interrupted", "True", "True", "KeyboardInterrupt")
    assert 20 <= int(done) < 10**7


def test_an_exception_in_the_progress_callback_stops_the_run(small_mesh):
    class Stop(Exception):
        pass

    def progress(done, total):
        if done >= 5:
            raise Stop()

    with pytest.raises(Stop) as e:
        randcuts.partition_function(small_mesh, samples=10**6, threads=1, progress=progress)
    r = e.value.result
    assert r.interrupted and 5 <= r.samples_completed < 10**6
    assert np.array_equal(randcuts.partition_function(small_mesh, samples=r.samples_completed).values, r.values)


def test_segment_progress_and_stop(small_mesh):
    seen = []

    def progress(done, total):
        seen.append(done)
        if done > 200:
            raise KeyboardInterrupt

    with pytest.raises(randcuts.InterruptedError) as e:
        randcuts.segment(small_mesh, k=20, samples=400, progress=progress)
    labels, info = e.value.result
    assert info.interrupted and labels.shape == (small_mesh.num_faces,)
    assert seen[0] is not None and all(a <= b for a, b in zip(seen, seen[1:]))
