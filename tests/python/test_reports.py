#!/usr/bin/env python3
"""Every figure and table script of reports/ on a tiny synthetic result set:
each must produce a non-empty, valid PNG/PDF or Markdown/LaTeX file.

Run: /usr/bin/python3 -m unittest tests/python/test_reports.py (ctest does).
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REPORTS = os.path.join(ROOT, "reports")
PY = sys.executable


OLD_LONG = ["experiment", "mesh", "method", "setting", "x", "seed", "metric", "value"]
LONG = ["experiment", "mesh", "method", "setting", "condition", "x", "seed", "metric", "value"]


def write_csv(path, header, rows):
    if header == OLD_LONG:  # rows written as (experiment, mesh, method, condition, ...): label = method
        header = LONG
        rows = [tuple(r[:3]) + (r[2],) + tuple(r[3:]) for r in rows]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def grid_mesh(path, n=6):
    """An n x n x 1 open box-like bumpy grid (OFF) and its interior edges."""
    verts = [(x, y, 0.3 * ((x * y) % 3)) for y in range(n + 1) for x in range(n + 1)]
    faces = []
    vid = lambda x, y: y * (n + 1) + x  # noqa: E731
    for y in range(n):
        for x in range(n):
            faces.append((vid(x, y), vid(x + 1, y), vid(x + 1, y + 1)))
            faces.append((vid(x, y), vid(x + 1, y + 1), vid(x, y + 1)))
    with open(path, "w") as f:
        f.write(f"OFF\n{len(verts)} {len(faces)} 0\n")
        f.writelines(f"{x} {y} {z}\n" for x, y, z in verts)
        f.writelines(f"3 {a} {b} {c}\n" for a, b, c in faces)
    edges = {}
    for a, b, c in faces:
        for u, v in ((a, b), (b, c), (c, a)):
            k = (min(u, v), max(u, v))
            edges[k] = edges.get(k, 0) + 1
    return faces, sorted(k for k, c in edges.items() if c == 2)


class ReportScripts(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        d = cls.d = cls.tmp.name
        cls.mesh = os.path.join(d, "grid.off")
        faces, edges = grid_mesh(cls.mesh)
        cls.pf = os.path.join(d, "pf.csv")
        write_csv(cls.pf, ["v0", "v1", "value"], [(a, b, ((a + b) % 7) / 7) for a, b in edges])
        cls.seg = os.path.join(d, "a.seg")
        with open(cls.seg, "w") as f:
            f.writelines(f"{i % 3}\n" for i in range(len(faces)))
        cls.cuts = os.path.join(d, "cuts.json")
        with open(cls.cuts, "w") as f:
            json.dump({"git_revision": "test", "sampling": {"seed": 1},
                       "cuts": [{"rank": i + 1, "consistency": 0.5 - 0.1 * i, "multiplicity": 3,
                                 "edges": [list(e) for e in edges[i * 5:i * 5 + 5]]} for i in range(3)]}, f)
        h = ["experiment", "mesh", "method", "setting", "x", "seed", "metric", "value"]
        rows = [("convergence", "m", "mincut", "", i, 1, metric, 1.0 / i) for i in range(1, 50)
                for metric in ("max_error", "rms_error")]
        rows += [("convergence", "m", "mincut", "", "", 1, "iterations_to_5pct", 20),
                 ("convergence", "m", "mincut", "", "", 1, "iterations_to_1pct", ""),
                 ("convergence", "m", "mincut", "", "", 1, "seconds_per_sample", 0.001)]
        write_csv(os.path.join(d, "convergence.csv"), h, rows)
        write_csv(os.path.join(d, "noise.csv"), h, [("noise", "m", "mincut", f"{v}sigma={s}", s, 1, metric, 1 - s)
                                                  for s in (0, 0.1, 0.2) for metric in ("pf_correlation", "rand_index")
                                                  for v in ("", "same-seed ")] +
                  [("noise", "m", "mincut", "rerun", "", 1, metric, 0.8) for metric in ("pf_correlation", "rand_index")])
        write_csv(os.path.join(d, "tessellation.csv"), h, [("tessellation", "m", "mincut", f"faces={f}", f, 1, metric, f / 1e4)
                                                         for f in (250, 1000, 4000) for metric in ("pf_correlation", "rand_index")])
        write_csv(os.path.join(d, "timing.csv"), h,
                  [("timing", f"e@{f}", "mincut", "", f, 1, "seconds_per_sample", f * 1e-7) for f in (1000, 2000, 4000)] +
                  [("timing", "fit", "mincut", "", "", 0, "growth_exponent_seconds_per_sample", 1.0)])
        write_csv(os.path.join(d, "pose.csv"), h, [("pose", "horse", "mincut", "a|b", 1, 1, "pf_correlation", 0.8),
                                                 ("pose", "horse", "mincut", "rerun a", "", 1, "pf_correlation", 0.64),
                                                 ("pose", "horse", "mincut", "a|b", 1, 1, "top_cut_agreement", 0.7),
                                                 ("pose", "1", "mincut", "Human", 1, 1, "ri_vs_humans", 0.1)])
        write_csv(os.path.join(d, "intra-class.csv"), h, [("intra-class", "class", "mincut", "Ant", "", 0, "ri_vs_humans_mean", 0.1),
                                                        ("intra-class", "class", "mincut", "Ant", "", 0, "ri_vs_humans_std", 0.02),
                                                        ("intra-class", "summary", "mincut", "varied/stable", "", 0,
                                                         "ri_vs_humans_std_ratio", 2.0)])
        write_csv(os.path.join(d, "randomization.csv"), h, [("randomization", "e", "mincut", "noise sigma=0.1", 0.1, 1, "pf_correlation", 0.6),
                                                          ("randomization", "e", "mincut", "rerun", "", 1, "pf_correlation", 0.75),
                                                          ("randomization", "horse", "mincut", "poses 0|1", 1, 1, "pf_correlation", 0.7),
                                                          ("randomization", "1", "mincut", "Human", 1, 1, "ri_vs_humans", 0.12)])
        with open(os.path.join(d, "convergence.json"), "w") as f:
            json.dump({"git_revision": "test", "options": {"seed": 1, "full": False},
                       "inputs": {"meshes": [{"path": "m.off"}]}}, f)
        summary_header = ["method", "category", "models", "cd_models", "cut_discrepancy", "hamming", "hamming_rm",
                          "hamming_rf", "rand_index", "gce", "lce", "gce_area", "lce_area",
                          "mean_segments", "mean_target_segments", "mean_human_segments"]
        write_csv(os.path.join(d, "summary.csv"), summary_header,
                  [(m, c, 2, 2, 0.2, 0.1, 0.1, 0.1, ri, 0.1, 0.05, 0.1, 0.05, 6, 6, 7)
                   for m, ri in (("mincut", 0.1), ("Human", 0.09), ("None", 0.6)) for c in ("all", "Ant")])
        write_csv(os.path.join(d, "timings.csv"), ["method", "id", "category", "seconds"],
                  [("mincut", 1, "Ant", 1.25), ("mincut", 2, "Ant", 1.75)])

        # Applications (registration, deformation) and the Open3D check.
        reg = []
        for animal in ("horse", "cat"):
            for i, sampling in enumerate(("pf", "uniform")):
                for t in range(3):
                    setting = f"a|b|{t}"
                    reg += [("registration", animal, sampling, setting, t, 1, "success", int(t > i)),
                            ("registration", animal, sampling, setting, t, 1, "success_absolute", int(t > i)),
                            ("registration", animal, sampling, setting, t, 1, "flipped", int(t <= i)),
                            ("registration", animal, sampling, setting, t, 1, "error", 0.1 * (t + 1)),
                            ("registration", animal, sampling, setting, t, 1, "oracle_error", 0.05)]
                reg += [("registration", animal, sampling, "summary", "", 0, "success_rate", 0.5),
                        ("registration", animal, sampling, "summary", "", 0, "flip_rate", 0.25),
                        ("registration", animal, sampling, "summary", "", 0, "trials", 3)]
        write_csv(os.path.join(d, "registration.csv"), h, reg)
        dfm = []
        for model in ("381", "1"):
            for k, method in enumerate(("uniform", "pf", "arap")):
                for angle in (30, 60):
                    for metric in ("mean_non_rigidity", "limb_non_rigidity", "max_non_rigidity", "bend_share_high_pf",
                                   "high_pf_edge_share"):
                        dfm.append(("deformation", model, method, "Fourleg", angle, 1, metric, 0.01 * angle / (k + 1)))
        write_csv(os.path.join(d, "deformation.csv"), h, dfm)
        write_csv(os.path.join(d, "open3d.csv"), ["source", "target", "variant", "restarts", "points", "max_transform_difference",
                                                  "max_relative_rmsd_difference", "restarts_agreeing_1e-6", "winner_ours",
                                                  "winner_open3d", "open3d_version"],
                  [("a.off", "b.off", "rigid", 8, 1000, 1e-15, 2e-15, 8, 1, 1, "0.16.1")])
        cls.register_json = os.path.join(d, "register.json")
        with open(cls.register_json, "w") as f:
            json.dump({"git_revision": "test", "ground_truth": {"relative_error": 0.3, "flipped": True}}, f)
        cls.handles = os.path.join(d, "handles.json")
        with open(cls.handles, "w") as f:
            json.dump({"region_of_influence": {"faces": list(range(20))}, "handles": [{"vertices": [0, 1, 2, 7, 8]}]}, f)
        cls.deform_json = os.path.join(d, "deform.json")
        with open(cls.deform_json, "w") as f:
            json.dump({"git_revision": "test", "segments": {"non_rigidity": [{"segment": 0, "non_rigidity": 0.02},
                                                                              {"segment": 1, "non_rigidity": 0.05}]}}, f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def run_script(self, *args):
        r = subprocess.run([PY, *args], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)

    def check_figure(self, base):
        with open(base + ".png", "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(base + ".pdf", "rb") as f:
            self.assertEqual(f.read(4), b"%PDF")
        self.assertGreater(os.path.getsize(base + ".png"), 2000)

    def check_table(self, path, needle="|"):
        with open(path) as f:
            text = f.read()
        self.assertIn(needle, text)
        self.assertGreater(len(text), 50)

    def test_render_mesh(self):
        out = os.path.join(self.d, "render.png")
        self.run_script(os.path.join(REPORTS, "render_mesh.py"), self.mesh, "--partition", self.pf, "-o", out)
        self.run_script(os.path.join(REPORTS, "render_mesh.py"), self.mesh, "--seg", self.seg, "-o", out)
        with open(out, "rb") as f:
            self.assertEqual(f.read(4), b"\x89PNG")

    def test_samples(self):
        base = os.path.join(self.d, "samples")
        self.run_script(os.path.join(REPORTS, "fig_samples.py"), self.mesh, "--group", "mincut", self.pf, self.seg,
                        self.seg, "--group", "kmeans", self.pf, self.seg, "-o", base)
        self.check_figure(base)

    def test_s_values_concavity_alternatives(self):
        for name, args in (("fig_s_values.py", [self.mesh, "--pf", "0.05", self.pf, "--pf", "0.1", self.pf]),
                           ("fig_concavity.py", [self.mesh, self.pf, self.pf]),
                           ("fig_alternatives.py", ["--panel", "a", self.mesh, self.pf, "--panel", "b", self.mesh, self.pf])):
            base = os.path.join(self.d, name.replace(".py", ""))
            self.run_script(os.path.join(REPORTS, name), *args, "-o", base)
            self.check_figure(base)

    def test_consistent_cuts_and_segmentations(self):
        base = os.path.join(self.d, "cuts")
        self.run_script(os.path.join(REPORTS, "fig_consistent_cuts.py"), self.mesh, self.cuts, "-o", base)
        self.check_figure(base)
        base = os.path.join(self.d, "segs")
        self.run_script(os.path.join(REPORTS, "fig_segmentations.py"), "--row", self.mesh, f"ours={self.seg}",
                        f"human={self.seg}", "-o", base)
        self.check_figure(base)

    def test_dataset_figure_colours_follow_the_ground_truth(self):
        sys.path.insert(0, REPORTS)
        import fig_datasets
        truth = np.array([0, 0, 1, 1, 2, 2, 2])
        # 7 covers truth 2 (and one face of 1), 5 covers truth 0, 9 one face of 1.
        labels = np.array([5, 5, 9, 7, 7, 7, 7])
        self.assertEqual(fig_datasets.matched_to(truth, labels).tolist(), [0, 0, 1, 2, 2, 2, 2])
        # Two segments inside one part: the larger keeps its colour, the other gets a new one.
        self.assertEqual(fig_datasets.matched_to(np.zeros(4, int), np.array([1, 1, 1, 2])).tolist(), [0, 0, 0, 1])
        self.assertEqual(fig_datasets.short("abc"), "abc")
        self.assertEqual(fig_datasets.short("x" * 30, 10), "…" + "x" * 9)

    def test_boundaries_close_up_follows_the_largest_change(self):
        sys.path.insert(0, REPORTS)
        import fig_boundaries
        from rclib import meshio, render
        verts, faces = meshio.read_mesh(self.mesh)
        labels = np.array([i % 3 for i in range(len(faces))])
        moved = labels.copy()
        big = [i for i in range(len(faces)) if verts[faces[i]].mean(axis=0)[0] > 4.5]  # the strip x > 4.5
        moved[big] = (moved[big] + 1) % 3
        moved[0] = (moved[0] + 1) % 3  # one face far from it
        view = render.View(verts, faces, up=[0, 1, 0])
        (cx, cy), half = fig_boundaries.close_up_window(verts, faces, view, labels != moved)
        centre = view.to_view(verts[faces[big]].mean(axis=1)).mean(axis=0)
        self.assertLess(np.hypot(cx - centre[0], cy - centre[1]), 0.5)
        self.assertGreater(half, 0)
        self.assertIsNone(fig_boundaries.close_up_window(verts, faces, view, labels != labels))
        other = os.path.join(self.d, "moved.seg")
        with open(other, "w") as f:
            f.writelines(f"{x}\n" for x in moved)
        base = os.path.join(self.d, "boundaries")
        self.run_script(os.path.join(REPORTS, "fig_boundaries.py"), "--model", self.mesh, f"human={self.seg}",
                        f"before={self.seg}", f"after={other}", "-o", base)
        self.check_figure(base)

    def test_experiment_figures(self):
        base = os.path.join(self.d, "conv")
        self.run_script(os.path.join(REPORTS, "fig_convergence.py"), os.path.join(self.d, "convergence.csv"), "-o", base,
                        "--meta", os.path.join(self.d, "convergence.json"))
        self.check_figure(base)
        for name, x in (("noise", "sigma"), ("tessellation", "faces")):
            base = os.path.join(self.d, "ladder_" + name)
            self.run_script(os.path.join(REPORTS, "fig_ladder.py"), "--panel", "one", self.mesh, self.pf, "--panel", "two",
                            self.mesh, self.pf, "--csv", os.path.join(self.d, name + ".csv"), "--xlabel", x, "-o", base)
            self.check_figure(base)
        base = os.path.join(self.d, "pose")
        self.run_script(os.path.join(REPORTS, "fig_pose.py"), "--pose", self.mesh, self.pf, "--pose", self.mesh, self.pf,
                        "--instance", self.mesh, self.pf, "--csv", os.path.join(self.d, "pose.csv"), "-o", base)
        self.check_figure(base)

    def test_strategies_figure(self):
        base = os.path.join(self.d, "strategies")
        self.run_script(os.path.join(REPORTS, "fig_strategies.py"), "--noise", os.path.join(self.d, "noise.csv"),
                        "--pose", os.path.join(self.d, "pose.csv"), "-o", base)
        self.check_figure(base)
        r = subprocess.run([PY, os.path.join(REPORTS, "fig_strategies.py"), "--pose", os.path.join(self.d, "timing.csv"),
                            "-o", base + "-bad"], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no pose-pair rows", r.stderr)

    def test_application_figures(self):
        base = os.path.join(self.d, "registration")
        self.run_script(os.path.join(REPORTS, "fig_registration.py"), self.mesh, self.pf, "--row", "pf", self.mesh, self.mesh,
                        self.register_json, "--row", "uniform", self.mesh, self.mesh, self.register_json, "--csv",
                        os.path.join(self.d, "registration.csv"), "-o", base)
        self.check_figure(base)
        base = os.path.join(self.d, "deformation")
        self.run_script(os.path.join(REPORTS, "fig_deformation.py"), "--model", "grid", self.mesh, self.seg, self.handles,
                        "--deformed", "grid", "uniform", self.mesh, self.deform_json, "--deformed", "grid", "pf", self.mesh,
                        self.deform_json, "-o", base)
        self.check_figure(base)

    def test_application_tables(self):
        md, tex = os.path.join(self.d, "app.md"), os.path.join(self.d, "app.tex")
        self.run_script(os.path.join(REPORTS, "tables", "applications.py"), self.d, "-o", md, "--latex", tex, "--open3d",
                        os.path.join(self.d, "open3d.csv"))
        for needle in ("Registration", "| horse", "| 67%", "Deformation", "partition function (paper)", "2/2", "Open3D 0.16.1"):
            self.check_table(md, needle)
        self.check_table(tex, r"\begin{tabular}")

    def test_tables(self):
        md, tex = os.path.join(self.d, "t.md"), os.path.join(self.d, "t.tex")
        self.run_script(os.path.join(REPORTS, "tables", "eval_summary.py"), os.path.join(self.d, "summary.csv"), "-o", md,
                        "--latex", tex)
        self.check_table(md, "| mincut")
        self.check_table(tex, r"\begin{tabular}")
        with open(md) as f:
            self.assertNotIn("s / mesh", f.read())  # eval's own table: no wall-clock column
        self.run_script(os.path.join(REPORTS, "tables", "eval_summary.py"), os.path.join(self.d, "summary.csv"), "-o", md,
                        "--timings", os.path.join(self.d, "timings.csv"))
        self.check_table(md, "s / mesh")
        self.check_table(md, "1.50")  # mean of the mincut rows
        self.run_script(os.path.join(REPORTS, "tables", "timing.py"), os.path.join(self.d, "timing.csv"), "-o", md, "--latex", tex)
        self.check_table(md, "1.00")
        self.check_table(tex, r"\hline")
        self.run_script(os.path.join(REPORTS, "tables", "stability.py"), self.d, "-o", md, "--latex", tex)
        for section in ("Convergence", "Noise", "Tessellation", "Pose", "Intra-class", "Randomization"):
            self.check_table(md, section)
        # Stability as a fraction of the re-run baseline: noise 0.9 / 0.8, pose 0.8 / 0.64, randomization 0.6 / 0.75.
        for fraction in ("1.125", "1.250", "0.800"):
            self.check_table(md, fraction)

    def test_sdf_cross_validation(self):
        # Three one-model categories, two configurations: X is best on A and B,
        # Y on C. Leaving A (or B) out, Y wins on the other two (0.25 vs 0.3);
        # leaving C out, X wins: CV 1 - RI = (0.3 + 0.3 + 0.5) / 3; in-sample X.
        sweep = os.path.join(self.d, "sdf_sweep.csv")
        ri = {("2", "A"): 0.1, ("2", "B"): 0.1, ("2", "C"): 0.5, ("4", "A"): 0.3, ("4", "B"): 0.3, ("4", "C"): 0.2}
        rows = [(i, cat, 5, "merge", c, "0.26", 5, ri[(c, cat)]) for i, cat in enumerate("ABC", 1) for c in ("2", "4")]
        write_csv(sweep, ["id", "category", "k_human", "variant", "clusters", "lambda", "segments", "ri"], rows)
        md, fit = os.path.join(self.d, "sdf_cv.md"), os.path.join(self.d, "sdf_cv.json")
        self.run_script(os.path.join(REPORTS, "sdf_cv.py"), sweep, "-o", md, "--json", fit)
        self.check_table(md, "0.367")
        with open(fit) as f:
            j = json.load(f)["merge"]
        self.assertEqual(j["in_sample"]["clusters"], "2")
        self.assertEqual(j["chosen_per_category"]["C"]["clusters"], "2")
        self.assertEqual(j["chosen_per_category"]["A"]["clusters"], "4")
        self.assertAlmostEqual(j["cv_ri"], (0.3 + 0.3 + 0.5) / 3)

    def test_scripts_only_read_results(self):
        # The figure and table scripts never import the C++ side or run programs.
        for name in os.listdir(REPORTS):
            if name.endswith(".py") and name != "make_all.py":
                with open(os.path.join(REPORTS, name)) as f:
                    text = f.read()
                self.assertNotIn("subprocess", text, name)


if __name__ == "__main__":
    unittest.main()
