"""The results ledger: every number the README publishes comes from a recorded
result in docs/results/<name>.json, written by harness/ledger/reproduce.py.

An entry holds what was run and what came out:

    {"name": "psb-benchmark", "title": "...", "profile": "default" | "full" | "manual",
     "commands": ["$RANDCUTS eval $PSB --out $OUT/eval ..."],   # shell, run in order
     "extract": {"function": "eval_rows", "args": {...}},        # harness/ledger/extractors.py
     "depends_on": ["algorithms", "baselines/shape_diameter.cpp"], # code that produces it
     "tolerance": {"relative": 1e-9, "absolute": 1e-12, "timing_relative": 1.0},
     "render": {"tables": {"main": {...}}},                      # how README tables show it
     "result": {"revision", "date", "machine", "datasets", "seconds", "values", "seal"}}

`result` is written only by the reproduction; its `seal` (SHA-256 of the
result without the seal) tells a hand edit from a recorded value. The README
shows ledger values between markers:

    <!-- ledger psb-benchmark:main -->            a table of the entry (render.tables.main)
    ...
    <!-- /ledger -->
    <!-- ledger psb-benchmark:rows.mincut.ri|.3f -->0.102<!-- /ledger -->   one value

`render_readme` rewrites what is between the markers; `readme_problems` lists
every marker whose text differs from what the ledger gives. Standard library only.
"""
import glob
import hashlib
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "reports"))
LEDGER_DIR = os.path.join(ROOT, "docs", "results")

MARKER = re.compile(r"<!-- ledger (?P<name>[A-Za-z0-9_.-]+):(?P<key>[^ |>]+)(?:\|(?P<fmt>[^ >]*))? -->"
                    r"(?P<body>.*?)<!-- /ledger -->", re.S)


class LedgerError(Exception):
    pass


# ----------------------------------------------------------------- entries

def entry_path(name, ledger_dir=LEDGER_DIR):
    return os.path.join(ledger_dir, name + ".json")


def load_entries(ledger_dir=LEDGER_DIR):
    entries = {}
    for path in sorted(glob.glob(os.path.join(ledger_dir, "*.json"))):
        with open(path) as f:
            try:
                e = json.load(f)
            except json.JSONDecodeError as err:
                raise LedgerError(f"{path}: not JSON ({err})")
        name = os.path.splitext(os.path.basename(path))[0]
        if e.get("name") != name:
            raise LedgerError(f"{path}: 'name' is {e.get('name')!r}, expected {name!r}")
        entries[name] = e
    return entries


def save_entry(entry, ledger_dir=LEDGER_DIR):
    from rclib.atomic import write_text
    write_text(entry_path(entry["name"], ledger_dir), json.dumps(entry, indent=1, ensure_ascii=False) + "\n")


def seal_of(result):
    body = {k: v for k, v in result.items() if k != "seal"}
    return hashlib.sha256(json.dumps(body, sort_keys=True, ensure_ascii=False).encode()).hexdigest()


def seal(result):
    result["seal"] = seal_of(result)
    return result


def seal_problems(entries):
    out = []
    for name, e in entries.items():
        r = e.get("result")
        if r is None:
            out.append(f"{name}: never reproduced (no result): run scripts/reproduce.sh --only {name}")
        elif r.get("seal") != seal_of(r):
            out.append(f"{name}: the recorded result was edited by hand (its seal does not match); "
                       f"regenerate it with scripts/reproduce.sh --only {name}")
        elif r.get("commands") != e.get("commands") or (
                "extract_sha256" in r and r["extract_sha256"] != extract_sha256(e)):
            what = "commands" if r.get("commands") != e.get("commands") else "extraction"
            out.append(f"{name}: the entry's {what} changed after its result was recorded; "
                       f"regenerate it with scripts/reproduce.sh --only {name}")
    return out


def extract_sha256(entry):
    """What the entry's values are read with: a result records it, so a changed
    extraction shows like a changed command."""
    return hashlib.sha256(json.dumps(entry.get("extract"), sort_keys=True).encode()).hexdigest()


# ----------------------------------------------------------------- values

def lookup(values, dotted):
    node = values
    for part in dotted.split("."):
        if isinstance(node, dict) and part in node:
            node = node[part]
        else:
            raise KeyError(dotted)
    return node


def format_value(value, fmt):
    """`fmt`: a Python format spec ('.3f', ',.0f'), or 'pct' / 'pct1' (a
    fraction as a percentage), 'mmss' (seconds as m:ss), 'hms' (h:mm:ss),
    'int', 'str'; default '.3g'. None and NaN print as an em dash."""
    if value is None or (isinstance(value, float) and value != value):
        return "—"
    if fmt in ("", None):
        fmt = ".3g"
    if fmt == "str" or isinstance(value, str):
        return str(value)
    if fmt.startswith("pct"):
        digits = int(fmt[3:] or 0)
        return f"{100 * value:.{digits}f}%"
    if fmt == "mmss":
        s = int(round(value))
        return f"{s // 60}:{s % 60:02d}"
    if fmt == "hms":
        s = int(round(value))
        return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"
    if fmt == "minsec":
        s = int(round(value))
        return f"{s // 60} min {s % 60} s" if s >= 60 else f"{s} s"
    if fmt == "int":
        return f"{int(round(value)):,}"
    out = format(value, fmt)
    return out.replace("-", "−") if out.startswith("-") else out


def caption(names, entries):
    parts = []
    for n in names:
        e = entries[n]
        r = e.get("result") or {}
        profile = e.get("profile", "default")
        kind = "manual entry" if profile == "manual" else f"{profile} size"
        parts.append(f"`{n}` ({kind}, revision {(r.get('revision') or '?')[:10]}, "
                     f"{(r.get('date') or '?')[:10]})")
    full = any(entries[n].get("profile") == "full" for n in names)
    return (f"<sub>Ledger: {', '.join(parts)}; regenerate: "
            f"`scripts/reproduce.sh{' --full' if full else ''} --only {' '.join(names)}`.</sub>")


def render_table(name, entries, key):
    """A table of entry `name`; a row may take its values from another entry
    ("entry": other name), so one table can show several recorded results."""
    spec = (entries[name].get("render") or {}).get("tables", {}).get(key)
    if spec is None:
        raise LedgerError(f"entry {name} has no table {key!r} in render.tables")
    source = spec.get("source", "rows")
    cols = spec["columns"]
    header = [c["title"] for c in cols]
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in cols) + " |"]
    used = [name]
    for row in spec["rows"]:
        owner = row.get("entry", name)
        if owner not in entries:
            raise LedgerError(f"table {name}:{key} row {row['key']!r} names ledger entry {owner!r}, which does not exist")
        if owner not in used:
            used.append(owner)
        values = (entries[owner].get("result") or {}).get("values") or {}
        try:
            rows_data = lookup(values, row.get("source", source)) if row.get("source", source) else values
        except KeyError:
            rows_data = {}
        data = rows_data.get(row["key"], {}) if isinstance(rows_data, dict) else {}
        if row.get("optional") and not data:
            continue
        cells = []
        for c in cols:
            if c.get("key") == "label":
                text = row.get("label", row["key"])
            elif c.get("key") in row.get("omit", []):  # a value defined otherwise than the column's
                text = "—"
            else:  # "keys": {column key: this row's key} where the row names a value otherwise
                v = data.get(row.get("keys", {}).get(c["key"], c["key"])) if isinstance(data, dict) else None
                text = format_value(v, row.get("formats", {}).get(c["key"], c.get("format")))
            if c.get("key") in row.get("bold", []):
                text = f"**{text}**"
            cells.append(text)
        lines.append("| " + " | ".join(cells) + " |")
    return "\n" + "\n".join(lines) + "\n\n" + caption(used, entries) + "\n"


def render_marker(entries, name, key, fmt):
    if name not in entries:
        raise LedgerError(f"the README names ledger entry {name!r}, which docs/results/ does not hold")
    e = entries[name]
    if key in ((e.get("render") or {}).get("tables") or {}):
        return render_table(name, entries, key)
    if e.get("result") is None:
        return "—"  # never reproduced: seal_problems names it
    # "result.KEY" reads the result's own record (seconds, revision, machine...).
    values = e["result"].get("values") or {}
    if key.startswith("result."):
        values, key = e["result"], key[len("result."):]
    try:
        if "÷" in key:  # "A÷B": the ratio of two of the entry's values (a speed-up, a growth)
            a, b = (lookup(values, k) for k in key.split("÷", 1))
            return format_value(None if a is None or not b else a / b, fmt)
        return format_value(lookup(values, key), fmt)
    except KeyError:
        raise LedgerError(f"ledger entry {name} has no value {key!r}")


def render_readme(text, entries):
    def sub(m):
        body = render_marker(entries, m["name"], m["key"], m["fmt"])
        head = m.group(0)[: m.start("body") - m.start()]
        return head + body + "<!-- /ledger -->"
    return MARKER.sub(sub, text)


def readme_problems(text, entries):
    """Every marker whose text is not what the ledger gives (line numbers)."""
    out = []
    for m in MARKER.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        try:
            want = render_marker(entries, m["name"], m["key"], m["fmt"])
        except LedgerError as err:
            out.append(f"README.md:{line}: {err}")
            continue
        if m["body"] != want:
            got = m["body"].strip().splitlines()
            exp = want.strip().splitlines()
            detail = next((f"{g!r} ≠ ledger {w!r}" for g, w in zip(got, exp) if g != w),
                          f"{len(got)} lines ≠ ledger {len(exp)} lines")
            out.append(f"README.md:{line}: {m['name']}:{m['key']}: {detail} "
                       f"(regenerate the entry with scripts/reproduce.sh --only NAME, which rewrites the README)")
    return out


def markers_used(text):
    return {(m["name"], m["key"]) for m in MARKER.finditer(text)}


def entries_shown(text, entries):
    """Entries the README shows: named by a marker, or by a row of a table it shows."""
    shown = set()
    for name, key in markers_used(text):
        shown.add(name)
        table = ((entries.get(name, {}).get("render") or {}).get("tables") or {}).get(key)
        for row in (table or {}).get("rows", []):
            shown.add(row.get("entry", name))
    return shown


# ----------------------------------------------------------------- staleness

def git(*args, cwd=ROOT):
    r = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True)
    if r.returncode != 0:
        raise LedgerError(f"git {' '.join(args)}: {r.stderr.strip()}")
    return r.stdout.strip()


def last_change(paths, cwd=ROOT):
    """The last commit that touched any of `paths` (files or folders)."""
    return git("log", "-1", "--format=%H", "--", *paths, cwd=cwd)


def stale_problems(entries, cwd=ROOT):
    """Entries whose recorded revision is older than the last change of the
    code they depend on. Raises LedgerError when git history is unavailable."""
    out = []
    for name, e in sorted(entries.items()):
        r = e.get("result") or {}
        rev = r.get("revision", "")
        deps = e.get("depends_on") or []
        if not deps:
            out.append(f"{name}: lists no depends_on (the code that produces it)")
            continue
        if not rev or rev.endswith("-dirty"):
            out.append(f"{name}: measured on an uncommitted tree ({rev or 'no revision'})")
            continue
        last = last_change(deps, cwd)
        if not last:
            out.append(f"{name}: depends_on names no tracked file: {deps}")
            continue
        known = subprocess.run(["git", "cat-file", "-e", rev + "^{commit}"], cwd=cwd, capture_output=True)
        if known.returncode != 0:
            out.append(f"{name}: revision {rev[:12]} is not in this repository's history")
            continue
        ok = subprocess.run(["git", "merge-base", "--is-ancestor", last, rev], cwd=cwd, capture_output=True)
        if ok.returncode != 0:
            subject = git("log", "-1", "--format=%h %s", last, cwd=cwd)
            out.append(f"{name}: stale: measured at {rev[:12]}, but {subject!r} changed "
                       f"{', '.join(deps)} since; run scripts/reproduce.sh --only {name}")
    return out


# ----------------------------------------------------------------- comparison

def is_timing(key):
    k = key.lower()
    return any(w in k for w in ("seconds", "time", "ms_", "_ms", "fps", "wall", "per_second",
                                "rss", "memory", "bytes", "mib"))


def flatten(values, prefix=""):
    out = {}
    if isinstance(values, dict):
        for k, v in values.items():
            out.update(flatten(v, f"{prefix}.{k}" if prefix else k))
    else:
        out[prefix] = values
    return out


def differences(old_values, new_values, tolerance):
    """[(key, old, new)] for every value that moved beyond the tolerance:
    |new − old| > absolute + relative·|old| (timings: timing_relative)."""
    rel = tolerance.get("relative", 1e-9)
    ab = tolerance.get("absolute", 1e-12)
    trel = tolerance.get("timing_relative", 1.0)
    old, new = flatten(old_values or {}), flatten(new_values or {})
    out = []
    for key in sorted(set(old) | set(new)):
        a, b = old.get(key), new.get(key)
        if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
            if a != a and b != b:
                continue
            r = trel if is_timing(key) else rel
            if not abs(b - a) <= ab + r * abs(a):
                out.append((key, a, b))
        elif a != b:
            out.append((key, a, b))
    return out
