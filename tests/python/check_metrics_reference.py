#!/usr/bin/env python3
"""CI: the independent Python implementation of the benchmark metrics
(psb_metrics_reference.py) against `randcuts compare`, computed live on
benchmark models, not pasted numbers. For each model: human segmentation 0
against two other humans, and a segmentation made by `randcuts segment`
against three humans. Every metric must agree to 1e-9. Then both against
the benchmark's own segEval program: its printed numbers for 14 pairs of
segmentations (tests/data/segeval/reference.tsv) must be matched to 1e-13 by
`randcuts compare` and by the Python implementation. Exits 77 (SKIPPED)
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


SEGEVAL_COLUMNS = {"GCE": "gce", "LCE": "lce", "GCEa": "gce_area", "LCEa": "lce_area", "HD": "hamming",
                   "HD_missing": "hamming_rm", "HD_false_alarm": "hamming_rf", "CD": "cut_discrepancy",
                   "RI": "rand_index"}


def against_segeval(psb):
    """Both implementations against segEval's own numbers; returns the failures."""
    path = os.path.join(HERE, "..", "data", "segeval", "reference.tsv")
    with open(path) as f:
        lines = [line.rstrip("\n").split("\t") for line in f if line.strip() and not line.startswith("#")]
    header, rows = lines[0], [dict(zip(lines[0], r)) for r in lines[1:]]
    failures, worst = [], {"C++": 0.0, "Python": 0.0}
    if len(rows) != 14 or set(SEGEVAL_COLUMNS) - set(header):
        return [f"{path}: expected 14 rows with columns {sorted(SEGEVAL_COLUMNS)}"]
    with tempfile.TemporaryDirectory() as tmp:
        for r in rows:
            mesh = os.path.join(psb, "data", "off", f"{r['model']}.off")
            folder = os.path.join(psb, "data", "seg", "Benchmark", r["model"])
            seg = os.path.join(folder, r["test_seg"])
            if r["test_seg"] == "one_segment":
                with open(mesh) as m:
                    m.readline()
                    faces = int(m.readline().split()[1])
                seg = os.path.join(tmp, "one_segment.seg")
                with open(seg, "w") as out:
                    out.write("0\n" * faces)
            refs = [os.path.join(folder, r["ref_seg"])]
            for name, program in (("C++", [CLI, "compare"]),
                                  ("Python", [sys.executable, os.path.join(HERE, "psb_metrics_reference.py")])):
                got = metrics(program, mesh, seg, refs)
                for column, key in SEGEVAL_COLUMNS.items():
                    what = f"segEval {r['model']} {r['test_seg']} vs {r['ref_seg']} {column}: {name}"
                    if r[column] == "NA":
                        if got[key] is not None:
                            failures.append(f"{what} {got[key]!r}, segEval none")
                        continue
                    diff = abs(got[key] - float(r[column]))
                    worst[name] = max(worst[name], diff)
                    if diff > 1e-13:
                        failures.append(f"{what} {got[key]!r}, segEval {r[column]}")
    print(f"against segEval's own numbers ({len(rows)} pairs x 9 metrics): largest difference "
          f"C++ {worst['C++']:.3g}, Python {worst['Python']:.3g}")
    return failures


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
    failures += against_segeval(psb)
    if failures:
        print("\n".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
