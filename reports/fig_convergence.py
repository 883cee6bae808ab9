#!/usr/bin/env python3
"""Fig. 6 analogue: maximum (and RMS) error of the partition function against
a long reference run, per iteration, from the convergence experiment.

  fig_convergence.py convergence.csv -o OUT [--meta convergence.json]
"""
import argparse
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures, meshio  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--meta", nargs="*", default=[])
    a = p.parse_args(argv)
    series = defaultdict(list)
    for r in meshio.read_csv_rows(a.csv):
        if r["metric"] in ("max_error", "rms_error") and r["x"] and r["value"]:
            series[(r["metric"], r["setting"], r["mesh"])].append((float(r["x"]), float(r["value"])))
    if not series:
        raise SystemExit(f"{a.csv}: no max_error/rms_error rows")
    plt = figures.mpl()
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4))
    for ax, metric in zip(axes, ("max_error", "rms_error")):
        for (m, method, mesh), pts in sorted(series.items()):
            if m != metric:
                continue
            pts.sort()
            ax.plot([x for x, _ in pts], [y for _, y in pts], lw=1, label=f"{mesh} ({method})")
        if metric == "max_error":
            ax.axhline(0.05, color="k", ls="--", lw=0.8)
            ax.text(ax.get_xlim()[1] * 0.98, 0.052, "5%", ha="right", va="bottom", fontsize=7)
            ax.set_ylim(0, 0.3)
        ax.set_xlabel("iterations")
        ax.set_ylabel("maximum error" if metric == "max_error" else "RMS error")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=6)
    figures.finish(fig, a.output, figures.provenance(*a.meta), bottom=0.03)


if __name__ == "__main__":
    main()
