#!/usr/bin/env python3
"""Tables of the applications (paper §7.3 and §7.4) from the experiment
folder: registration success and flip rates per animal for partition-function
and uniform sampling, deformation non-rigidity per method and angle (and per
class at 60 degrees), and, when given, the ICP check against Open3D. Reads the
experiments' CSV and JSON files only.

  applications.py EXPERIMENT_DIR -o applications.md [--latex applications.tex] [--open3d CHECK.csv]
"""
import argparse
import csv
import os
import statistics
import sys
from collections import defaultdict

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from rclib import meshio  # noqa: E402
from rclib.atomic import write_text  # noqa: E402
from rclib.tables import latex_table, markdown_table, provenance_line  # noqa: E402

METHODS = ("uniform", "pf", "pf-normalized", "pf-strong", "arap")
METHOD_NAMES = {"uniform": "uniform weights", "pf": "partition function (paper)", "pf-normalized": "PF, normalized",
                "pf-strong": "PF, normalized, alpha 0.05", "arap": "CGAL ARAP"}


def value(r):
    return float(r["value"]) if r["value"] not in ("", None) else None


def pct(x):
    return "" if x is None else f"{100 * x:.0f}%"


def fmt(x, d=4):
    return "" if x is None else f"{x:.{d}f}"


def mean(v):
    v = [x for x in v if x is not None]
    return statistics.mean(v) if v else None


def registration_tables(rows):
    trials = defaultdict(lambda: defaultdict(list))  # (animal, sampling) -> metric -> values
    for r in rows:
        if r["condition"] == "summary":
            continue
        for key in ((r["mesh"], r["setting"]), ("all", r["setting"])):
            trials[key][r["metric"]].append(value(r))
    animals = [a for a in ("horse", "cat", "lion", "all") if (a, "pf") in trials]
    header = ["Animal", "Trials", "Success PF", "Success uniform", "Flips PF", "Flips uniform",
              "Error < 0.1 PF", "Error < 0.1 uniform", "Median error PF", "Median error uniform", "Oracle error"]
    body = []
    for a in animals:
        pf, un = trials[(a, "pf")], trials[(a, "uniform")]
        body.append([a, len(pf["success"]), pct(mean(pf["success"])), pct(mean(un["success"])), pct(mean(pf["flipped"])),
                     pct(mean(un["flipped"])), pct(mean(pf["success_absolute"])), pct(mean(un["success_absolute"])),
                     fmt(statistics.median(pf["error"]), 3), fmt(statistics.median(un["error"]), 3),
                     fmt(statistics.median(pf["oracle_error"]), 3)])
    # Paired outcomes: where exactly one of the two samplings succeeds.
    by_trial = defaultdict(dict)
    for r in rows:
        if r["metric"] == "success" and r["condition"] != "summary":
            by_trial[(r["mesh"], r["condition"])][r["setting"]] = value(r)
    paired = defaultdict(lambda: [0, 0])
    for (animal, _), d in by_trial.items():
        if "pf" in d and "uniform" in d and d["pf"] != d["uniform"]:
            for key in (animal, "all"):
                paired[key][0 if d["pf"] else 1] += 1
    header2 = ["Animal", "Only PF succeeds", "Only uniform succeeds"]
    body2 = [[a, paired[a][0], paired[a][1]] for a in animals]
    return header, body, header2, body2


def deformation_tables(rows):
    by = defaultdict(list)   # (method, angle, metric) -> values over models
    by_class = defaultdict(list)
    models = set()
    for r in rows:
        if r["mesh"] == "all" or not r["x"]:
            continue
        models.add(r["mesh"])
        by[(r["setting"], float(r["x"]), r["metric"])].append(value(r))
        if float(r["x"]) == 60 and r["metric"] == "mean_non_rigidity":
            by_class[(r["condition"], r["setting"])].append(value(r))
    angles = sorted({k[1] for k in by})
    methods = [m for m in METHODS if any(k[0] == m for k in by)]
    header = ["Method", "Angle", "Mean non-rigidity", "Limb non-rigidity", "Max non-rigidity",
              "Bending near high-PF edges", "High-PF edge share"]
    body = []
    for angle in angles:
        for m in methods:
            body.append([METHOD_NAMES.get(m, m), f"{angle:g}", fmt(mean(by[(m, angle, "mean_non_rigidity")])),
                         fmt(mean(by[(m, angle, "limb_non_rigidity")])), fmt(mean(by[(m, angle, "max_non_rigidity")])),
                         pct(mean(by[(m, angle, "bend_share_high_pf")])), pct(mean(by[(m, angle, "high_pf_edge_share")]))])
    # How often partition-function weights beat uniform ones, model by model.
    wins = []
    for angle in angles:
        pf, un = by[("pf", angle, "mean_non_rigidity")], by[("uniform", angle, "mean_non_rigidity")]
        if pf and len(pf) == len(un):
            wins.append([f"{angle:g}", f"{sum(p < u for p, u in zip(pf, un))}/{len(pf)}",
                         f"{100 * mean([(u - p) / u for p, u in zip(pf, un) if u]):.1f}%"])
    classes = sorted({k[0] for k in by_class})
    header3 = ["Class"] + [METHOD_NAMES.get(m, m) for m in methods]
    body3 = [[c] + [fmt(mean(by_class[(c, m)])) for m in methods] for c in classes]
    return len(models), (header, body), (["Angle", "Models where PF < uniform", "Mean reduction"], wins), (header3, body3)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("dir")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--latex")
    p.add_argument("--open3d", help="CSV of reports/open3d_icp_check.py")
    a = p.parse_args(argv)
    out, tex = ["# Applications (paper sections 7.3 and 7.4)", ""], []
    reg = os.path.join(a.dir, "registration.csv")
    if os.path.exists(reg):
        h, b, h2, b2 = registration_tables(meshio.read_csv_rows(reg))
        out += ["## Registration (section 7.3)", "", provenance_line(os.path.join(a.dir, "registration.json")), "",
                "Every ordered pose pair x random initial orientations; success = mean vertex error within 0.1 of the "
                "bounding-box diagonal of the best similarity alignment given the true correspondences (oracle); "
                "flip = head and tail swapped.", "", markdown_table(h, b), "", markdown_table(h2, b2), ""]
        tex.append(latex_table(h, b, caption="Registration"))
    dfm = os.path.join(a.dir, "deformation.csv")
    if os.path.exists(dfm):
        n, (h, b), (h2, b2), (h3, b3) = deformation_tables(meshio.read_csv_rows(dfm))
        out += ["## Deformation (section 7.4)", "", provenance_line(os.path.join(a.dir, "deformation.json")), "",
                f"{n} models; means over models of the segments in the region of influence (lower = more rigid).", "",
                markdown_table(h, b), "", markdown_table(h2, b2), "", "Mean non-rigidity per class at 60 degrees:", "",
                markdown_table(h3, b3), ""]
        tex.append(latex_table(h, b, caption="Deformation"))
    if a.open3d and os.path.exists(a.open3d):
        with open(a.open3d) as f:
            rows = list(csv.DictReader(f))
        h = ["Source", "Target", "ICP", "Restarts", "Max transform difference", "Max RMSD difference", "Same winner"]
        b = [[r["source"], r["target"], r["variant"], r["restarts"], f"{float(r['max_transform_difference']):.1e}",
              f"{float(r['max_relative_rmsd_difference']):.1e}", "yes" if r["winner_ours"] == r["winner_open3d"] else "no"]
             for r in rows]
        out += [f"## ICP check against Open3D {rows[0]['open3d_version'] if rows else ''}", "",
                "Same point sets and initial transforms, one-sided point-to-point ICP, fixed iterations.", "",
                markdown_table(h, b), ""]
    if len(out) == 2:
        out.append("No registration or deformation results in " + a.dir)
    write_text(a.output, "\n".join(out) + "\n")
    print(f"table: {a.output}")
    if a.latex:
        write_text(a.latex, "\n\n".join(tex) + "\n")
        print(f"table: {a.latex}")


if __name__ == "__main__":
    main()
