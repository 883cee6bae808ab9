"""Values of ledger entries, read from the files their commands wrote.

Each function takes the entry's work folder (`$OUT`), the environment its
commands ran in, and the entry's `extract.args`; it returns the entry's
`values` (a JSON-able dict). Paths in arguments may use $OUT, $ROOT, $BUILD,
$PSB and the other variables of harness/ledger/reproduce.py. Standard library only.
"""
import csv
import json
import math
import os
import statistics

EVAL_METRICS = {"cd": "cut_discrepancy", "hd": "hamming", "rm": "hamming_rm", "rf": "hamming_rf",
                "ri": "rand_index", "gce": "gce", "lce": "lce", "gce_area": "gce_area", "lce_area": "lce_area"}


def _path(env, p):
    for k in sorted(env, key=len, reverse=True):
        if k.isupper() and "$" + k in p:
            p = p.replace("$" + k, env[k])
    return p


def _num(x):
    if x in ("", None):
        return None
    try:
        v = float(x)
    except ValueError:
        return x
    return None if math.isnan(v) else v


def _reduce(values, how):
    vals = [v for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]
    if how == "count":
        return len(vals)
    if not vals:
        return None
    return {"mean": statistics.fmean, "min": min, "max": max, "median": statistics.median,
            "sum": sum, "first": lambda v: v[0]}[how](vals)


# ----------------------------------------------------------------- eval

def _eval_folder(d, category, timings):
    with open(os.path.join(d, "summary.csv")) as f:
        summary = {r["method"]: r for r in csv.DictReader(f) if r["category"] == category}
    # Count error per row: mean |segments - the ground truth's mean segment count| over its models.
    errors = {}
    per_mesh = os.path.join(d, "per_mesh.csv")
    if os.path.exists(per_mesh):
        with open(per_mesh) as f:
            for r in csv.DictReader(f):
                if category not in ("all", r.get("category")) or not r.get("human_mean_segments"):
                    continue
                errors.setdefault(r["method"], []).append(abs(float(r["segments"]) - float(r["human_mean_segments"])))
    for method, row in summary.items():
        if errors.get(method):
            row["count_error"] = statistics.fmean(errors[method])
    secs = {}
    tpath = os.path.join(d, "timings.csv")
    if timings and os.path.exists(tpath):
        with open(tpath) as f:
            for r in csv.DictReader(f):
                secs.setdefault(r["method"], []).append(float(r["seconds"]))
    return summary, secs


def eval_rows(work, env, dir, rows, category="all", timings=True, extra=None):
    """rows: {key: method label in DIR/summary.csv}, or {key: {"dir": OTHER,
    "method": label}} for a row of another eval folder (e.g. another protocol).
    Per row the overall metrics, the mean segment counts, models scored and
    (timings) mean seconds per model."""
    d = _path(env, dir)
    folders = {}
    out = {}
    for key, spec in rows.items():
        rd, method = (_path(env, spec["dir"]), spec["method"]) if isinstance(spec, dict) else (d, spec)
        if rd not in folders:
            folders[rd] = _eval_folder(rd, category, timings)
        by_method, secs = folders[rd]
        r = by_method.get(method)
        if r is None:
            raise KeyError(f"{rd}/summary.csv has no row {method!r} (has {sorted(by_method)})")
        v = {k: _num(r.get(col)) for k, col in EVAL_METRICS.items()}
        v["models"] = _num(r.get("models"))
        v["segments"] = _num(r.get("mean_segments"))
        v["target_segments"] = _num(r.get("mean_target_segments"))
        v["human_segments"] = _num(r.get("mean_human_segments"))
        if "count_error" in r:
            v["count_error"] = r["count_error"]
        for col in (extra or []):
            v[col] = _num(r.get(col))
        if method in secs:
            v["seconds_per_model"] = statistics.fmean(secs[method])
        out[key] = v
    meta = os.path.join(d, "eval.json")
    result = {"rows": out}
    if os.path.exists(meta):
        with open(meta) as f:
            j = json.load(f)
        for k in ("wall_seconds", "seconds"):
            if isinstance(j.get(k), (int, float)):
                result["wall_seconds"] = j[k]
    return result


# ----------------------------------------------------------------- experiments

def _matches(row, where):
    """Every column as wanted: a value, a list of values, or, for a key written
    "!column", anything but that value."""
    for col, want in (where or {}).items():
        if col.startswith("!"):
            if _matches(row, {col[1:]: want}):
                return False
            continue
        got = row.get(col, "")
        if isinstance(want, list):
            if got not in [str(w) for w in want]:
                return False
        elif col == "x":
            if _num(got) is None or abs(float(got) - float(want)) > 1e-12 * max(1.0, abs(float(want))):
                return False
        elif got != str(want):
            return False
    return True


def experiment_values(work, env, csv_path, values):
    """values: {name: {"where": {column: value | [values]}, "metric": M,
    "reduce": mean|min|max|median|count|sum|first, "group_by": [columns]}}.
    With group_by the value is a nested dict keyed by those columns' values."""
    with open(_path(env, csv_path)) as f:
        return _experiment_values(list(csv.DictReader(f)), values)


def _experiment_values(rows, values):
    out = {}
    for name, spec in values.items():
        sel = [r for r in rows if r["metric"] == spec["metric"] and _matches(r, spec.get("where"))]
        how = spec.get("reduce", "mean")
        groups = spec.get("group_by") or []
        if not groups:
            out[name] = _reduce([_num(r["value"]) for r in sel], how)
            continue
        node = {}
        buckets = {}
        for r in sel:
            buckets.setdefault(tuple(r[g] for g in groups), []).append(_num(r["value"]))
        for keys, vals in sorted(buckets.items()):
            d = node
            for k in keys[:-1]:
                d = d.setdefault(k, {})
            d[keys[-1]] = _reduce(vals, how)
        out[name] = node
    return out


def _paired_count(a_rows, partners, pair):
    """How many rows of `a_rows` pass `test` (a > b, a < b, or a != b) against
    their partner in `partners` ({`on` columns: value}) — e.g. the trials that
    only one sampling wins, or the models where a weighting is below uniform weights."""
    test = {"gt": lambda x, y: x > y, "lt": lambda x, y: x < y, "ne": lambda x, y: x != y}[pair["test"]]
    n = 0
    for r in a_rows:
        k, v = tuple(r[c] for c in pair["on"]), _num(r["value"])
        b = partners.get(k)
        n += v is not None and b is not None and test(v, b)
    return n


def _experiment_tables(rows, tables):
    """tables: {name: {"group_by": column, "pooled": GROUP (optional),
    "columns": {column: {"metric": M, "where": {...}, "reduce": ...}
    | {"metric": M, "where": {...}, "pair": {"on": [columns], "a": {...}, "b": {...}, "test": gt|lt|ne}}}}}.
    Gives name.GROUP.column per value of the group_by column (a row per mesh
    or per setting). A paired column counts, per group, the rows matching "a"
    that pass the test against their partner matching "b" (which may lie in
    another group). With "pooled", a column whose rows hold no group GROUP
    gets one over all its rows (an overall median beside the experiment's own
    'all' summaries)."""
    out = {}
    for name, spec in tables.items():
        by, pooled = spec["group_by"], spec.get("pooled")
        node = {}
        for col, cs in spec["columns"].items():
            sel = [r for r in rows if r["metric"] == cs["metric"] and _matches(r, cs.get("where"))]
            pair = cs.get("pair")
            mine = [r for r in sel if _matches(r, pair["a"])] if pair else sel
            groups = {}
            for r in mine:
                groups.setdefault(r[by], []).append(r)
            if pooled and pooled not in groups and mine:
                groups[pooled] = mine
            # The partners' values once per column, keyed by the columns a pair shares.
            partners = ({tuple(r[c] for c in pair["on"]): _num(r["value"]) for r in sel if _matches(r, pair["b"])}
                        if pair else None)
            for g, rs in groups.items():
                node.setdefault(g, {})[col] = (_paired_count(rs, partners, pair) if pair
                                               else _reduce([_num(r["value"]) for r in rs], cs.get("reduce", "mean")))
        out[name] = {g: node[g] for g in sorted(node)}
    return out


def ratio(a, b):
    return None if a is None or b in (None, 0) else a / b


# ----------------------------------------------------------------- files

def json_values(work, env, file, paths):
    """paths: {name: "dotted.path"} into a JSON file."""
    with open(_path(env, file)) as f:
        j = json.load(f)
    out = {}
    for name, dotted in paths.items():
        node = j
        for part in dotted.split("."):
            node = node[int(part)] if isinstance(node, list) else node[part]
        out[name] = node
    return out


def gbench(work, env, file, benchmarks, statistic="median", unit="ms", field="real_time"):
    """Google Benchmark JSON (--benchmark_format=json with repetitions):
    benchmarks: {name: benchmark run name}; each value in `unit`."""
    with open(_path(env, file)) as f:
        j = json.load(f)
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
    to = {"ns": 1e6, "us": 1e3, "ms": 1.0, "s": 1e-3}[unit]
    by = {}
    for b in j["benchmarks"]:
        by.setdefault(b.get("run_name", b["name"]), []).append(b)
    out = {}
    for name, run in benchmarks.items():
        runs = by.get(run)
        if not runs:
            raise KeyError(f"benchmark {run!r} not in {file}")
        agg = [b for b in runs if b.get("aggregate_name") == statistic]
        pick = agg[0] if agg else runs[0]
        out[name] = pick[field] * scale[pick.get("time_unit", "ns")] * to
    return out


def combine(work, env, parts):
    """Several extractors into one entry: parts = {name: {"function", "args"}}."""
    out = {}
    for name, spec in parts.items():
        out[name] = globals()[spec["function"]](work, env, **spec.get("args", {}))
    return out


# ----------------------------------------------------------------- quick start

def _sha256(path):
    import hashlib
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def quickstart_pictures(work, env, run_dir, pictures):
    """The demo's run: partition-function statistics, segments, the run's
    timings, and the SHA-256 of the pictures (deterministic renders only)."""
    d = _path(env, run_dir)
    with open(os.path.join(d, "partition.csv")) as f:
        values = [float(r["value"]) for r in csv.DictReader(f)]
    with open(os.path.join(d, "run.json")) as f:
        run = json.load(f)
    with open(os.path.join(d, "segmentation.seg")) as f:
        labels = [int(l) for l in f if l.strip()]
    out = {"edges": len(values), "nonzero_edges": sum(v > 0 for v in values), "max_value": max(values),
           "segments": len(set(labels)), "faces": len(labels),
           "samples": run.get("sampling", {}).get("samples_completed", run.get("sampling", {}).get("samples")),
           "run_seconds": run.get("timings_seconds", {}).get("total")}
    out["pictures_sha256"] = {os.path.basename(p): _sha256(_path(env, p)) for p in pictures}
    return out


def quickstart_timing(work, env, file):
    """scripts/measure_quickstart.sh's result: seconds per revision, in order
    (before, after), and their ratio."""
    with open(_path(env, file)) as f:
        runs = json.load(f)["runs"]
    out = {"runs": {str(i): r for i, r in enumerate(runs)}}
    if len(runs) >= 2:
        out["before_seconds"], out["after_seconds"] = runs[0]["seconds"], runs[-1]["seconds"]
        out["after_over_before"] = runs[-1]["seconds"] / runs[0]["seconds"]
        out["before_revision"], out["after_revision"] = runs[0]["revision"][:10], runs[-1]["revision"][:10]
    return out


# ----------------------------------------------------------------- experiments, whole

def _is_time_metric(metric):
    return "seconds" in metric


def experiment_rows_digest(csv_path):
    """SHA-256 and count of an experiment CSV's rows without its wall-clock
    metrics (`*seconds*`), in file order: every other row is bit-identical for
    a seed at any thread count, so two runs of one revision give one digest."""
    with open(csv_path, newline="") as f:
        return _rows_digest(list(csv.reader(f)))


def _rows_digest(table):
    """table: the CSV's rows as lists, header first."""
    import hashlib
    h = hashlib.sha256()
    n = 0
    for row in table:
        if n and len(row) > 7 and _is_time_metric(row[7]):
            continue
        h.update(("\x1f".join(row) + "\n").encode())
        n += 1
    return h.hexdigest(), n - 1


def experiment_summary(work, env, csv_path, values=None, tables=None):
    """The digest of the experiment's non-timing rows (rows_sha256, rows), the
    mean of every non-timing metric per setting and condition
    (means.METRIC.SETTING.CONDITION, with '.', ' ', '|' and '>' as '_', '_', '~'
    and '_'), any named values as in experiment_values and any tables as in
    experiment_tables. A mean is over meshes: where a metric, setting and
    condition has rows of several meshes and also an aggregate row of mesh
    'all' (registration's per-animal and overall summaries), the aggregate is
    left out of the mean; read it through a table or a named value."""
    with open(_path(env, csv_path), newline="") as f:
        table = list(csv.reader(f))  # read once: the digest, the means and the named values
    digest, n = _rows_digest(table)
    out = {"rows_sha256": digest, "rows": n}
    header = table[0] if table else []
    all_rows = [dict(zip(header, r)) for r in table[1:]]
    rows = [r for r in all_rows if not _is_time_metric(r["metric"])]
    meshes = {}
    for r in rows:
        meshes.setdefault((r["metric"], r["setting"], r["condition"]), set()).add(r.get("mesh", ""))
    rows = [r for r in rows
            if not (r.get("mesh") == "all" and len(meshes[(r["metric"], r["setting"], r["condition"])]) > 1)]
    # Every condition's mean over its x values; where a condition holds
    # several (angles, model ids) and the metric at most 20 in all, also one
    # mean per x (a long axis such as convergence's iterations is not split).
    xs, cond_xs = {}, {}
    for r in rows:
        xs.setdefault(r["metric"], set()).add(r["x"])
        cond_xs.setdefault((r["metric"], r["setting"], r["condition"]), set()).add(r["x"])
    buckets = {}
    for r in rows:
        condition = r["condition"] or "-"
        buckets.setdefault((r["metric"], r["setting"], condition), []).append(_num(r["value"]))
        if len(cond_xs[(r["metric"], r["setting"], r["condition"])]) > 1 and len(xs[r["metric"]]) <= 20:
            buckets.setdefault((r["metric"], r["setting"], condition + "@" + r["x"]), []).append(_num(r["value"]))
    def key(text):  # usable in a README marker's dotted key: no '.', ' ', '|' or '>'
        return text.replace(".", "_").replace(" ", "_").replace("|", "~").replace(">", "_")
    means = {}
    for (metric, setting, condition), vals in sorted(buckets.items()):
        means.setdefault(metric, {}).setdefault(key(setting), {})[key(condition)] = _reduce(vals, "mean")
    out["means"] = means
    if values:
        out.update(_experiment_values(all_rows, values))
    if tables:
        out.update(_experiment_tables(all_rows, tables))
    return out


def auto_k_transfer(work, env, file):
    """reports/auto_k.py's transfer JSON as rows: the shipped split-cost rule
    and each rule fitted on each collection, with every target collection's
    count error (TARGET_ce), 1 - RI (TARGET_ri) and mean K (TARGET_k)."""
    with open(_path(env, file)) as f:
        j = json.load(f)
    names = list(j["collections"])
    slug = {"constant K": "constant", "cost-growth (current)": "cost-growth", "threshold log_delta <=": "split-cost"}

    def cells(by_target):
        row = {}
        for t, s in by_target.items():
            row[f"{t}_ce"], row[f"{t}_ri"], row[f"{t}_k"] = s["count_error"], s["rand_index"], s["k"]
        return row

    rows = {"shipped": cells(j["rules"]["shipped"])}
    for rule, pairs in j["rules"].items():
        if rule == "shipped":
            continue
        for source in names:
            by_target = {t: pairs[f"{source} -> {t}"] for t in names}
            row = cells(by_target)
            row["params"] = pairs[f"{source} -> {names[0]}"]["params"]
            rows[f"{slug.get(rule, rule)}:{source}"] = row
    return {"rows": rows, "models": j["collections"]}


def pictures(work, env, pictures):
    """The SHA-256 of each picture (deterministic renders only), in full and,
    under its name without extension, its first 12 digits (for the README)."""
    digests = {os.path.basename(p): _sha256(_path(env, p)) for p in pictures}
    return {"pictures_sha256": digests, "pictures": {os.path.splitext(n)[0]: d[:12] for n, d in digests.items()}}


def auto_k_cv(work, env, file, rules):
    """reports/auto_k.py's JSON (one collection): per rule {key: rule name},
    the cross-validated metrics (keys as eval_rows), count error, mean K and
    the parameters fitted on every model."""
    with open(_path(env, file)) as f:
        fits = json.load(f)
    rows = {}
    for key, name in rules.items():
        if name not in fits:
            raise KeyError(f"{file} has no rule {name!r} (has {sorted(fits)})")
        cv = fits[name]["cv"]
        row = {k: cv[col] for k, col in EVAL_METRICS.items() if col in cv}
        row.update(count_error=cv["count_error"], k=cv["k"], params=fits[name]["params_all"])
        rows[key] = row
    return {"rows": rows}


def json_lines(work, env, files, drop=()):
    """files: {key: path} of files whose first line is one JSON object (e.g.
    randcuts_multires_agreement's output): {"rows": {key: that object}},
    without the fields in `drop` (e.g. wall-clock ratios that no tolerance
    key marks as timings)."""
    rows = {}
    for key, path in files.items():
        with open(_path(env, path)) as f:
            rows[key] = {k: v for k, v in json.loads(f.readline()).items() if k not in drop}
    return {"rows": rows}
