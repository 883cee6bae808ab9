#!/usr/bin/env python3
"""Strategies side by side: one line per setting (the CSV `setting` column,
e.g. the labels of an `experiment --settings FILE` run).

Left: the noise experiment's partition-function correlation with the clean
mesh against the noise level σ (independent seeds; mean over meshes and noise
seeds), each setting's re-run baseline (the same mesh, another seed) dashed.
Right: the pose experiment's mean pairwise partition-function correlation and
top-cut agreement per animal. Either CSV may be left out.

  fig_strategies.py [--noise noise.csv] [--pose pose.csv] -o OUT [--meta *.json]
"""
import argparse
import os
import statistics
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures, meshio  # noqa: E402


def noise_series(path):
    curves, rerun = defaultdict(lambda: defaultdict(list)), defaultdict(list)
    for r in meshio.read_csv_rows(path):
        if r["metric"] != "pf_correlation" or not r["value"]:
            continue
        if r["condition"] == "rerun":
            rerun[r["setting"]].append(float(r["value"]))
        elif r["x"] and not r["condition"].startswith("same-seed"):
            curves[r["setting"]][float(r["x"])].append(float(r["value"]))
    return curves, rerun


def pose_bars(path):
    by = defaultdict(list)
    for r in meshio.read_csv_rows(path):
        if r["metric"] in ("pf_correlation", "top_cut_agreement") and r["value"] and r["x"] \
                and not r["condition"].startswith(("rerun", "same-seed")):
            by[(r["setting"], r["mesh"], r["metric"])].append(float(r["value"]))
    return by


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--noise")
    p.add_argument("--pose")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--meta", nargs="*", default=[])
    a = p.parse_args(argv)
    if not a.noise and not a.pose:
        raise SystemExit("give --noise CSV, --pose CSV or both")
    plt = figures.mpl()
    panels = [x for x in (a.noise, a.pose) if x]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 3.4), squeeze=False)
    axes = list(axes[0])
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    if a.noise:
        ax = axes.pop(0)
        curves, rerun = noise_series(a.noise)
        if not curves:
            raise SystemExit(f"{a.noise}: no pf_correlation rows of the noise experiment")
        for i, setting in enumerate(sorted(curves)):
            xs = sorted(curves[setting])
            c = colours[i % len(colours)]
            ax.plot(xs, [statistics.mean(curves[setting][x]) for x in xs], "o-", ms=3, lw=1.2, color=c, label=setting)
            if rerun.get(setting):
                ax.axhline(statistics.mean(rerun[setting]), color=c, ls="--", lw=0.8)
        ax.set_xlabel("noise σ (mean edge lengths)")
        ax.set_ylabel("PF correlation with the clean mesh")
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        ax.set_title("noise (dashed: re-run baseline)", fontsize=9)
    if a.pose:
        ax = axes.pop(0)
        by = pose_bars(a.pose)
        if not by:
            raise SystemExit(f"{a.pose}: no pose-pair rows of the pose experiment")
        settings = sorted({k[0] for k in by})
        groups = sorted({(k[1], k[2]) for k in by})
        width = 0.8 / len(settings)
        for i, setting in enumerate(settings):
            vals = [statistics.mean(by[(setting, m, metric)]) if by.get((setting, m, metric)) else 0
                    for m, metric in groups]
            ax.bar([g + i * width for g in range(len(groups))], vals, width, color=colours[i % len(colours)],
                   label=setting)
        ax.set_xticks([g + 0.4 - width / 2 for g in range(len(groups))])
        ax.set_xticklabels([f"{m}\n{'PF corr.' if metric == 'pf_correlation' else 'top cuts'}" for m, metric in groups],
                           fontsize=7)
        ax.set_ylim(0, 1.02)
        ax.set_ylabel("mean over pose pairs")
        ax.grid(alpha=0.3, axis="y")
        ax.legend(fontsize=7)
        ax.set_title("pose", fontsize=9)
    figures.finish(fig, a.output, figures.provenance(*a.meta), bottom=0.05)


if __name__ == "__main__":
    main()
