"""The results ledger (harness/ledger/ledger.py): the README's numbers against
docs/results/ and the seals on the real files, and every kind of disagreement
(a README number, a ledger value, a stale entry) on small made-up ones, shown
to fail. Staleness of the real ledger: ctest ledger.fresh
(harness/ledger/reproduce.py --check-stale)."""
import copy
import json
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "harness", "ledger"))
import ledger  # noqa: E402


def entry(values, revision="abc"):
    e = {"name": "demo", "title": "made up", "profile": "default", "commands": ["true"],
         "depends_on": ["algorithms"], "tolerance": {"relative": 1e-9},
         "render": {"tables": {"main": {"source": "rows", "columns": [
             {"title": "Method", "key": "label"}, {"title": "RI", "key": "ri", "format": ".3f"}],
             "rows": [{"key": "a", "label": "method a", "bold": ["ri"]}, {"key": "b", "label": "method b"}]}}}}
    e["result"] = ledger.seal({"revision": revision, "date": "2026-12-17T00:00:00Z", "commands": ["true"], "values": values})
    return e


class Markers(unittest.TestCase):
    def setUp(self):
        self.entries = {"demo": entry({"rows": {"a": {"ri": 0.10249}, "b": {"ri": 0.2}}, "seconds": 218.4})}
        self.readme = ("# x\n<!-- ledger demo:main -->\n<!-- /ledger -->\nIt took <!-- ledger demo:seconds|mmss -->"
                       "<!-- /ledger --> and RI <!-- ledger demo:rows.a.ri|.3f --><!-- /ledger -->.\n")
        self.rendered = ledger.render_readme(self.readme, self.entries)

    def test_render_fills_tables_and_values(self):
        self.assertIn("| method a | **0.102** |", self.rendered)
        self.assertIn("| method b | 0.200 |", self.rendered)
        self.assertIn("took <!-- ledger demo:seconds|mmss -->3:38<!-- /ledger -->", self.rendered)
        self.assertIn("Ledger: `demo` (default size, revision abc", self.rendered)
        self.assertEqual(ledger.readme_problems(self.rendered, self.entries), [])
        self.assertEqual(ledger.render_readme(self.rendered, self.entries), self.rendered)

    def test_a_command_or_extraction_changed_after_the_result_is_named(self):
        e = entry({"x": 1})
        e["result"] = ledger.seal({**e["result"], "extract_sha256": ledger.extract_sha256(e)})
        self.assertEqual(ledger.seal_problems({"demo": e}), [])
        changed = copy.deepcopy(e)
        changed["commands"] = ["true --more"]
        self.assertIn("commands changed", ledger.seal_problems({"demo": changed})[0])
        changed = copy.deepcopy(e)
        changed["extract"] = {"function": "experiment_summary", "args": {"tables": {}}}
        self.assertIn("extraction changed", ledger.seal_problems({"demo": changed})[0])

    def test_a_ratio_of_two_values_is_rendered_and_checked(self):
        text = "b/a <!-- ledger demo:rows.b.ri÷rows.a.ri|.2f --><!-- /ledger -->x"
        rendered = ledger.render_readme(text, self.entries)
        self.assertIn("-->1.95<!--", rendered)
        self.assertEqual(ledger.readme_problems(rendered, self.entries), [])
        self.assertEqual(len(ledger.readme_problems(rendered.replace("1.95", "2.00"), self.entries)), 1)
        with self.assertRaises(ledger.LedgerError):
            ledger.render_readme("<!-- ledger demo:rows.b.ri÷rows.c.ri --><!-- /ledger -->", self.entries)

    def test_a_row_can_name_its_value_otherwise_or_omit_it(self):
        e = copy.deepcopy(self.entries["demo"])
        e["render"]["tables"]["main"]["rows"] = [{"key": "a", "label": "a", "keys": {"ri": "other"}},
                                                 {"key": "b", "label": "b", "omit": ["ri"]}]
        e["result"] = ledger.seal({"revision": "abc", "date": "2026-12-17T00:00:00Z",
                                   "values": {"rows": {"a": {"ri": 0.5, "other": 0.25}, "b": {"ri": 0.2}}}})
        rendered = ledger.render_readme("<!-- ledger demo:main -->\n<!-- /ledger -->\n", {"demo": e})
        self.assertIn("| a | 0.250 |", rendered)
        self.assertIn("| b | — |", rendered)

    def test_a_number_edited_in_the_readme_fails(self):
        edited = self.rendered.replace("3:38", "3:30")
        problems = ledger.readme_problems(edited, self.entries)
        self.assertEqual(len(problems), 1)
        self.assertIn("demo:seconds", problems[0])
        edited = self.rendered.replace("| method b | 0.200 |", "| method b | 0.199 |")
        self.assertIn("demo:main", ledger.readme_problems(edited, self.entries)[0])

    def test_a_value_edited_in_the_ledger_fails(self):
        hand = copy.deepcopy(self.entries)
        hand["demo"]["result"]["values"]["rows"]["b"]["ri"] = 0.15
        self.assertIn("edited by hand", ledger.seal_problems(hand)[0])
        self.assertTrue(ledger.readme_problems(self.rendered, hand))

    def test_unknown_entries_and_values_are_named(self):
        bad = self.readme.replace("demo:rows.a.ri", "demo:rows.z.ri").replace("demo:main", "other:main")
        problems = ledger.readme_problems(bad, self.entries)
        self.assertTrue(any("'other'" in p for p in problems), problems)
        self.assertTrue(any("rows.z.ri" in p for p in problems), problems)

    def test_tolerance(self):
        tol = {"relative": 1e-6, "timing_relative": 0.5}
        self.assertEqual(ledger.differences({"ri": 0.1, "seconds": 10}, {"ri": 0.1 + 1e-8, "seconds": 14}, tol), [])
        self.assertEqual([d[0] for d in ledger.differences({"ri": 0.1}, {"ri": 0.1001}, tol)], ["ri"])
        self.assertEqual([d[0] for d in ledger.differences({"seconds": 10}, {"seconds": 16}, tol)], ["seconds"])


class Staleness(unittest.TestCase):
    def test_an_entry_older_than_its_code_is_stale(self):
        with tempfile.TemporaryDirectory() as d:
            def git(*a):
                return subprocess.run(["git", *a], cwd=d, check=True, capture_output=True, text=True).stdout.strip()
            git("init", "-q")
            git("config", "user.email", "t@example.org")
            git("config", "user.name", "t")
            os.makedirs(os.path.join(d, "algorithms"))
            for name, text in (("algorithms/a.cpp", "1"), ("README.md", "x")):
                with open(os.path.join(d, name), "w") as f:
                    f.write(text)
            git("add", "-A")
            git("commit", "-qm", "one")
            measured = git("rev-parse", "HEAD")
            with open(os.path.join(d, "README.md"), "w") as f:
                f.write("y")
            git("commit", "-qam", "readme only")
            fresh = {"demo": entry({}, revision=measured)}
            self.assertEqual(ledger.stale_problems(fresh, cwd=d), [])
            with open(os.path.join(d, "algorithms/a.cpp"), "w") as f:
                f.write("2")
            git("commit", "-qam", "code changed")
            problems = ledger.stale_problems(fresh, cwd=d)
            self.assertEqual(len(problems), 1)
            self.assertIn("stale", problems[0])
            self.assertIn("code changed", problems[0])
            dirty = {"demo": entry({}, revision=measured + "-dirty")}
            self.assertIn("uncommitted", ledger.stale_problems(dirty, cwd=d)[0])


class Extractors(unittest.TestCase):
    def test_eval_rows_reads_rows_of_a_second_folder(self):
        import extractors
        with tempfile.TemporaryDirectory() as d:
            for sub, ri in (("a", "0.25"), ("b", "0.5")):
                os.makedirs(os.path.join(d, sub))
                with open(os.path.join(d, sub, "summary.csv"), "w") as f:
                    f.write("method,category,models,rand_index,mean_segments\n")
                    f.write(f"mincut,all,3,{ri},4\nmincut,chairs,3,0.9,4\n")
            out = extractors.eval_rows(d, {"OUT": d}, "$OUT/a",
                                       {"here": "mincut", "there": {"dir": "$OUT/b", "method": "mincut"}})
            self.assertEqual(out["rows"]["here"]["ri"], 0.25)
            self.assertEqual(out["rows"]["there"]["ri"], 0.5)
            self.assertEqual(out["rows"]["there"]["segments"], 4)
            with self.assertRaises(KeyError):
                extractors.eval_rows(d, {"OUT": d}, "$OUT/a", {"x": {"dir": "$OUT/b", "method": "sdf"}})

    def test_auto_k_transfer_rows(self):
        import extractors
        cell = lambda ce, ri: {"count_error": ce, "rand_index": ri, "k": 5.0, "params": "p"}
        j = {"collections": {"psb": 190, "aliens": 158},
             "rules": {"shipped": {"psb": cell(1.7, 0.115), "aliens": cell(5.1, 0.069)},
                       "threshold log_delta <=": {"psb -> psb": cell(1.6, 0.11), "psb -> aliens": cell(5.0, 0.07),
                                                  "aliens -> psb": cell(3.0, 0.2), "aliens -> aliens": cell(1.0, 0.06)}}}
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "t.json"), "w") as f:
                json.dump(j, f)
            rows = extractors.auto_k_transfer(d, {"OUT": d}, "$OUT/t.json")["rows"]
        self.assertEqual(rows["shipped"]["aliens_ce"], 5.1)
        self.assertEqual(rows["split-cost:aliens"]["psb_ri"], 0.2)
        self.assertEqual(rows["split-cost:psb"]["aliens_ri"], 0.07)

    def test_auto_k_cv_rows(self):
        import extractors
        cv = {"count_error": 1.7, "k": 6.7, "cut_discrepancy": 0.257, "rand_index": 0.115, "gce": 0.079}
        fits = {"threshold log_delta <=": {"params_all": "tau=4.34", "cv": cv}}
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "f.json"), "w") as f:
                json.dump(fits, f)
            rows = extractors.auto_k_cv(d, {"OUT": d}, "$OUT/f.json", {"split-cost": "threshold log_delta <="})["rows"]
            self.assertEqual(rows["split-cost"]["ri"], 0.115)
            self.assertEqual(rows["split-cost"]["cd"], 0.257)
            self.assertEqual(rows["split-cost"]["k"], 6.7)
            self.assertEqual(rows["split-cost"]["params"], "tau=4.34")
            self.assertNotIn("hd", rows["split-cost"])  # not in the file: not invented
            with self.assertRaises(KeyError):
                extractors.auto_k_cv(d, {"OUT": d}, "$OUT/f.json", {"x": "constant K"})

    def test_json_lines_first_object_without_dropped_fields(self):
        import extractors
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "a.jsonl"), "w") as f:
                f.write(json.dumps({"correlation": 0.95, "exact_ratio": 3.1}) + "\n" + json.dumps({"x": 1}) + "\n")
            rows = extractors.json_lines(d, {"OUT": d}, {"a": "$OUT/a.jsonl"}, drop=["exact_ratio"])["rows"]
        self.assertEqual(rows, {"a": {"correlation": 0.95}})


    def test_experiment_summary_keeps_aggregates_out_of_means_and_tabulates_per_mesh(self):
        # Registration's layout: trial rows per animal, a summary per animal and one over all.
        import extractors
        head = "experiment,mesh,method,setting,condition,x,seed,metric,value\n"
        rows = []
        for mesh, wins in (("cat", {"pf": [1, 0, 0], "uniform": [1, 1, 0]}), ("horse", {"pf": [1, 1, 1], "uniform": [0, 1, 0]})):
            for s, w in wins.items():
                for t, ok in enumerate(w):
                    rows.append(f"registration,{mesh},{s},{s},{mesh}|{t},0,1,success,{ok}")
                    rows.append(f"registration,{mesh},{s},{s},{mesh}|{t},0,1,error,{0.1 * (t + 1) + (mesh == 'cat')}")
                rows.append(f"registration,{mesh},{s},{s},summary,,0,trials,3")
                rows.append(f"registration,{mesh},{s},{s},summary,,0,success_rate,{sum(w) / 3}")
        for s in ("pf", "uniform"):
            rows.append(f"registration,all,{s},{s},summary,,0,trials,6")
        tables = {"by_mesh": {"group_by": "mesh", "pooled": "all", "columns": {
            "trials": {"metric": "trials", "where": {"setting": "pf", "condition": "summary"}, "reduce": "first"},
            "median_error": {"metric": "error", "where": {"setting": "pf"}, "reduce": "median"},
            "only_pf": {"metric": "success", "pair": {"on": ["condition"], "a": {"setting": "pf"},
                                                       "b": {"setting": "uniform"}, "test": "gt"}},
            "not_cat": {"metric": "success", "where": {"!mesh": "cat", "setting": "pf"}, "reduce": "count"}}}}
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "r.csv"), "w") as f:
                f.write(head + "\n".join(rows) + "\n")
            out = extractors.experiment_summary(d, {"OUT": d}, "$OUT/r.csv", tables=tables)
        self.assertEqual(out["means"]["trials"]["pf"]["summary"], 3)  # (3 + 3) / 2, not (3 + 3 + 6) / 3
        t = out["by_mesh"]
        self.assertEqual((t["cat"]["trials"], t["horse"]["trials"], t["all"]["trials"]), (3, 3, 6))
        self.assertAlmostEqual(t["cat"]["median_error"], 1.2)
        self.assertAlmostEqual(t["all"]["median_error"], (0.3 + 1.1) / 2)  # pooled over both animals' trials
        self.assertEqual((t["cat"]["only_pf"], t["horse"]["only_pf"], t["all"]["only_pf"]), (0, 2, 2))
        self.assertEqual(t["horse"]["not_cat"], 3)
        self.assertNotIn("cat", {g for g, cols in t.items() if "not_cat" in cols})

class TheRealLedger(unittest.TestCase):
    """README.md against docs/results/: every marker's text, every seal, every
    entry's staleness (needs the git history: SKIPPED in a tree without it)."""

    def test_readme_agrees_with_the_ledger(self):
        entries = ledger.load_entries()
        self.assertTrue(entries, "docs/results/ holds no ledger entry")
        with open(os.path.join(ROOT, "README.md")) as f:
            text = f.read()
        problems = ledger.seal_problems(entries) + ledger.readme_problems(text, entries)
        self.assertEqual(problems, [], "\n" + "\n".join(problems))

    def test_every_entry_is_shown(self):
        entries = ledger.load_entries()
        with open(os.path.join(ROOT, "README.md")) as f:
            shown = ledger.entries_shown(f.read(), entries)
        hidden = [n for n, e in entries.items() if n not in shown and not e.get("unpublished")]
        self.assertEqual(hidden, [], "entries no README marker shows")


if __name__ == "__main__":
    unittest.main()
