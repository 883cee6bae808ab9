#!/usr/bin/env python3
"""CI: the independent Python implementation of the benchmark metrics
(psb_metrics_reference.py) against `randcuts compare`, computed live on
benchmark models, not pasted numbers. For each model: human segmentation 0
against two other humans, and a segmentation made by `randcuts segment`
against three humans. Every metric must agree to 1e-9. Exits 77 (SKIPPED)
without the benchmark data.
"""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.environ["RANDCUTS_CLI"]
MODELS = (125, 342, 47, 386)  # small models of four classes (2.7K-4.8K faces)


def psb_dir():
    d = os.environ.get("RANDCUTS_PSB_DIR") or os.path.join(os.environ.get("RANDCUTS_DATA_DIR", ""),
                                                           "MeshsegBenchmark-1.0")
    return d if os.path.isdir(os.path.join(d, "data", "off")) else ""


def metrics(program, mesh, seg, refs):
    r = subprocess.run(program + [mesh, seg] + refs, capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


def main():
    psb = psb_dir()
    if not psb:
        print("SKIPPED: benchmark data not found (set RANDCUTS_DATA_DIR)")
        return 77
    worst = 0.0
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for model in MODELS:
            mesh = os.path.join(psb, "data", "off", f"{model}.off")
            humans = os.path.join(psb, "data", "seg", "Benchmark", str(model))
            h = [os.path.join(humans, f"{model}_{j}.seg") for j in range(4)]
            ours = os.path.join(tmp, f"{model}.seg")
            subprocess.run([CLI, "segment", mesh, "-k", "5", "-n", "40", "-o", ours], capture_output=True, check=True)
            for seg, refs in ((h[0], h[1:3]), (ours, h[1:4])):
                a = metrics([CLI, "compare"], mesh, seg, refs)
                b = metrics([sys.executable, os.path.join(HERE, "psb_metrics_reference.py")], mesh, seg, refs)
                for key in sorted(set(a) | set(b)):
                    x, y = a.get(key), b.get(key)
                    if x is None or y is None:
                        if x is not y:
                            failures.append(f"{model} {os.path.basename(seg)} {key}: {x} vs {y}")
                        continue
                    diff = abs(x - y)
                    worst = max(worst, diff)
                    if diff > 1e-9:
                        failures.append(f"{model} {os.path.basename(seg)} {key}: C++ {x!r} Python {y!r}")
                print(f"model {model} {os.path.basename(seg)}: 1 - RI {a['rand_index']:.6f}, CD {a['cut_discrepancy']}")
    print(f"largest difference over {len(MODELS) * 2} comparisons x 9 metrics: {worst:.3g}")
    if failures:
        print("\n".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
