#!/usr/bin/env python3
"""Timing ladder table: seconds per sample and per 400-sample partition
function by face count, with the fitted growth exponents (timing experiment).

  timing.py timing.csv -o timing.md [--latex timing.tex] [--meta timing.json]
"""
import argparse
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from rclib import meshio  # noqa: E402
from rclib.atomic import write_text  # noqa: E402
from rclib.tables import latex_table, markdown_table, provenance_line  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("csv")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--latex")
    p.add_argument("--meta")
    a = p.parse_args(argv)
    rows = meshio.read_csv_rows(a.csv)
    cell = defaultdict(dict)
    faces = set()
    fits = {}
    for r in rows:
        if r["mesh"] == "fit":
            fits[(r["setting"], r["metric"].replace("growth_exponent_", ""))] = float(r["value"])
        elif r["x"] and r["value"]:
            cell[(r["setting"], r["metric"])][int(float(r["x"]))] = float(r["value"])
            faces.add(int(float(r["x"])))
    faces = sorted(faces)
    header = ["Method", "Quantity"] + [f"{f // 1000}K" if f >= 1000 else str(f) for f in faces] + ["Exponent"]
    body = []
    names = {"seconds_per_sample": "ms / sample (1 thread)", "seconds_partition_400": "s / 400 samples (all cores)"}
    for (method, metric), vals in sorted(cell.items()):
        scale = 1000.0 if metric == "seconds_per_sample" else 1.0
        body.append([method, names.get(metric, metric)] +
                    [f"{vals[f] * scale:.3g}" if f in vals else "" for f in faces] +
                    [f"{fits[(method, metric)]:.2f}" if (method, metric) in fits else ""])
    prov = provenance_line(a.meta)
    text = "# Timing ladder\n\n" + (prov + "\n\n" if prov else "") + \
        "Exponent: least-squares slope of log(time) against log(faces).\n\n" + markdown_table(header, body) + "\n"
    write_text(a.output, text)
    if a.latex:
        write_text(a.latex, latex_table(header, body, caption="Compute time by face count. " + prov))
    print(f"table: {a.output}")


if __name__ == "__main__":
    main()
