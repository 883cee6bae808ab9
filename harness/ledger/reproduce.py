#!/usr/bin/env python3
"""Regenerates the results ledger (docs/results/*.json) and the README numbers.

  harness/ledger/reproduce.py [--only NAME ...] [--full] [--slurm [--shards N]] [--keep-going]
  harness/ledger/reproduce.py --list | --check | --render

Runs every ledger entry's commands at the current revision (the default
profile; --full adds the paper-size entries; 'manual' entries, which need a
fresh machine, run only when named with --only), extracts the values
(harness/ledger/extractors.py), prints what moved beyond each entry's
tolerance, writes the entry's result with a seal, and rewrites the README's
ledger markers. Work folders are build/reproduce/<name>/: an interrupted run
resumes (eval and experiment keep their finished models and units while the
code the entry depends on is unchanged — otherwise its work folder starts
afresh — and an
entry whose commands all finished at this revision is not run again).
--slurm sends `eval` and `experiment` commands through `randcuts submit`
(array jobs plus a merge job) and waits for them.

--check verifies without running anything: README against the ledger, the
seals, and staleness (an entry older than the last change of the code it
depends on). --render rewrites the README from the ledger.
The tree must be clean (committed): the revision is what an entry records.
"""
import argparse
import hashlib
import json
import os
import platform
import shutil
import shlex
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "reports"))
import ledger  # noqa: E402
import extractors  # noqa: E402
from rclib.atomic import write_text  # noqa: E402

ROOT = ledger.ROOT
README = os.path.join(ROOT, "README.md")
ARCHIVES = {"psb-dev": "psb-dev.tar.xz", "poses": "poses.tar.xz", "meshcnn-seg-dev": "meshcnn-seg-dev.tar.xz"}


def log(msg):
    print(f"[reproduce] {msg}", flush=True)


def environment(args):
    build = os.environ.get("RANDCUTS_BUILD", os.path.join(ROOT, "build"))
    data = os.environ.get("RANDCUTS_DATA_DIR", os.path.join(build, "data"))
    env = dict(os.environ)
    env.update({
        "ROOT": ROOT,
        "BUILD": build,
        "RANDCUTS": os.path.join(build, "bin", "randcuts"),
        "PYTHON": "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable,
        "DATA": data,
        "PSB": os.path.join(data, "MeshsegBenchmark-1.0"),
        "POSES": os.path.join(data, "poses"),
        "MESHCNN": os.path.join(data, "meshcnn-seg"),
        "RANDCUTS_DATA_DIR": data,
        "RANDCUTS_PROGRESS_INTERVAL": env.get("RANDCUTS_PROGRESS_INTERVAL", "30"),
    })
    return env


def machine():
    model = ""
    try:
        with open("/proc/cpuinfo") as f:
            model = next((l.split(":", 1)[1].strip() for l in f if l.startswith("model name")), "")
    except OSError:
        pass
    mem = 0
    try:
        with open("/proc/meminfo") as f:
            mem = int(next(l.split()[1] for l in f if l.startswith("MemTotal"))) // 1024
    except (OSError, StopIteration):
        pass
    return {"cores": os.cpu_count(), "cpu": model, "memory_mib": mem, "os": platform.platform(),
            "hostname": platform.node()}


_archive_hashes = {}


def archive_sha256(name):
    if name not in _archive_hashes:
        src = os.environ.get("RANDCUTS_DATASETS", os.path.join(ROOT, "..", "shared", "datasets"))
        path = os.path.join(src, ARCHIVES.get(name, name))
        if not os.path.exists(path):
            _archive_hashes[name] = None
        else:
            h = hashlib.sha256()
            with open(path, "rb") as f:
                for chunk in iter(lambda: f.read(1 << 20), b""):
                    h.update(chunk)
            _archive_hashes[name] = h.hexdigest()
    return _archive_hashes[name]


def commands_hash(entry):
    return hashlib.sha256(json.dumps([entry.get("commands"), entry.get("extract")]).encode()).hexdigest()[:16]


def slurm_command(cmd, shards):
    """`$RANDCUTS eval …` / `$RANDCUTS experiment …` → the same through `submit`."""
    words = shlex.split(cmd)
    if len(words) >= 2 and words[0] == "$RANDCUTS" and words[1] in ("eval", "experiment"):
        return f"$RANDCUTS submit {cmd.split(None, 1)[1]} --shards {shards}"
    return None


def wait_for_slurm(output):
    jobs = [l.split(":", 1)[1].strip() for l in output.splitlines() if l.startswith("merge job:")]
    for job in jobs:
        while True:
            r = subprocess.run(["squeue", "-h", "-j", job], capture_output=True, text=True)
            if r.returncode != 0 or not r.stdout.strip():
                break
            time.sleep(10)
        state = subprocess.run(["sacct", "-n", "-X", "-j", job, "-o", "State"], capture_output=True, text=True)
        if state.returncode == 0 and state.stdout.strip() and "COMPLETED" not in state.stdout:
            raise RuntimeError(f"Slurm merge job {job} ended {state.stdout.split()[0]}")


def code_changed(old_revision, paths):
    """Whether any of `paths` differs between `old_revision` and HEAD (or the
    old revision is unknown to git)."""
    r = subprocess.run(["git", "diff", "--quiet", old_revision.replace("-dirty", ""), "HEAD", "--", *paths],
                       cwd=ROOT, capture_output=True)
    return r.returncode != 0


def run_entry(name, entry, env, args, revision):
    work = os.path.join(env["BUILD"], "reproduce", name)
    # Resume only work the current code would redo identically: eval and
    # experiment reuse finished models and units whatever revision computed
    # them, so a folder left by a revision whose code differs from this one's
    # in any of the entry's depends_on (or without a record of its revision)
    # starts afresh.
    marker = os.path.join(work, ".revision")
    if os.path.isdir(work):
        before = open(marker).read().strip() if os.path.exists(marker) else ""
        if not before or (before != revision and code_changed(before, entry.get("depends_on") or ["."])):
            shutil.rmtree(work)
    os.makedirs(work, exist_ok=True)
    write_text(marker, revision + "\n")
    stamp = os.path.join(work, ".done")
    key = f"{revision} {commands_hash(entry)}"
    e_env = dict(env, OUT=work)
    timings = []
    done_before = os.path.exists(stamp) and open(stamp).read().split("\n")[0] == key
    load_before = os.getloadavg()[0]
    t_entry = time.time()
    if done_before:
        log(f"{name}: commands already finished at this revision; extracting only")
        timings = json.loads(open(stamp).read().split("\n", 1)[1])
    else:
        with open(os.path.join(work, "commands.log"), "a") as logf:
            for cmd in entry.get("commands", []):
                actual = slurm_command(cmd, args.shards) if args.slurm else None
                log(f"{name}: {actual or cmd}")
                logf.write(f"$ {actual or cmd}\n")
                logf.flush()
                t = time.time()
                r = subprocess.run(["bash", "-c", "set -euo pipefail\n" + (actual or cmd)], cwd=ROOT, env=e_env,
                                   stdout=subprocess.PIPE, stderr=logf, text=True)
                logf.write(r.stdout)
                if r.returncode != 0:
                    raise RuntimeError(f"{name}: exit {r.returncode}: {actual or cmd} (log: {logf.name})")
                if actual:
                    wait_for_slurm(r.stdout)
                timings.append(round(time.time() - t, 3))
        write_text(stamp, key + "\n" + json.dumps(timings) + "\n")
    values = extract(name, entry, work, env)
    result = {
        "revision": revision,
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "commands": entry.get("commands", []),
        "extract_sha256": ledger.extract_sha256(entry),
        "slurm": bool(args.slurm),
        "seeds": entry.get("seeds", [1]),
        "datasets": {d: archive_sha256(d) for d in entry.get("datasets", [])},
        "machine": dict(machine(), load_average_before=round(load_before, 2),
                        load_average_after=round(os.getloadavg()[0], 2)),
        "command_seconds": timings,
        "seconds": round(sum(timings), 1) if timings else round(time.time() - t_entry, 1),
        "values": values,
    }
    return ledger.seal(result)


def extract(name, entry, work, env):
    ex = entry.get("extract") or {}
    fn = getattr(extractors, ex.get("function", ""), None)
    if fn is None:
        raise RuntimeError(f"{name}: unknown extractor {ex.get('function')!r}")
    return fn(work, dict(env, OUT=work), **(ex.get("args") or {}))


def compare_with_ledger(name, entry, values):
    """Lines naming every value that moved beyond the entry's tolerance."""
    old = (entry.get("result") or {}).get("values")
    if old is None:
        return [f"{name}: the ledger has no recorded result to compare with"]
    return [f"{name}: {key}: ledger {a!r}, now {b!r} (beyond tolerance {entry.get('tolerance') or {}})"
            for key, a, b in ledger.differences(old, values, entry.get("tolerance") or {})]


def verify(names, entries, args):
    """Runs entries into a scratch folder and compares with their recorded
    values: the quality guards. 77 (skipped) when data or a result is missing."""
    if os.environ.get("RANDCUTS_CI_EXPERIMENT_SHARD"):
        print("SKIPPED: the quality guards compare release-build results with the ledger; "
              "this is the sanitizer pass (RANDCUTS_CI_EXPERIMENT_SHARD is set)")
        return 77
    env = environment(args)
    need = {"psb-dev": env["PSB"], "poses": env["POSES"], "meshcnn-seg-dev": env["MESHCNN"]}
    problems = []
    for name in names:
        if name not in entries:
            sys.exit(f"reproduce.py: no ledger entry {name}")
        entry = entries[name]
        missing = [need[d] for d in entry.get("datasets", []) if d in need and not os.path.isdir(need[d])]
        if missing:
            print(f"SKIPPED: {name} needs {', '.join(missing)} (set RANDCUTS_DATA_DIR)")
            return 77
        work = os.path.join(args.work or os.path.join(env["BUILD"], "verify"), name)
        subprocess.run(["rm", "-rf", work], check=True)
        os.makedirs(work)
        for cmd in entry.get("commands", []):
            log(f"{name}: {cmd}")
            r = subprocess.run(["bash", "-c", "set -euo pipefail\n" + cmd], cwd=ROOT, env=dict(env, OUT=work),
                               capture_output=True, text=True)
            if r.returncode != 0:
                problems.append(f"{name}: exit {r.returncode}: {cmd}\n{r.stderr[-2000:]}")
                break
        else:
            found = compare_with_ledger(name, entry, extract(name, entry, work, env))
            problems += found
            log(f"{name}: {'agrees with the ledger' if not found else f'{len(found)} values moved'}")
    for line in problems:
        print(line)
    return 1 if problems else 0


def selected(entries, args):
    if args.only:
        missing = [n for n in args.only if n not in entries]
        if missing:
            sys.exit(f"reproduce.py: no ledger entry {', '.join(missing)} (--list shows them)")
        return [n for n in entries if n in args.only]
    keep = {"default"} | ({"full"} if args.full else set())
    return [n for n, e in entries.items() if e.get("profile", "default") in keep]


def check(entries, text):
    problems = ledger.seal_problems(entries) + ledger.readme_problems(text, entries)
    try:
        problems += ledger.stale_problems(entries)
    except ledger.LedgerError as err:
        problems.append(f"staleness not checked: {err}")
    shown = ledger.entries_shown(text, entries)
    problems += [f"{n}: no README marker shows this entry" for n in entries
                 if n not in shown and not entries[n].get("unpublished")]
    return problems


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--only", nargs="+", metavar="NAME")
    p.add_argument("--full", action="store_true", help="also the paper-size entries")
    p.add_argument("--slurm", action="store_true", help="eval and experiment through randcuts submit")
    p.add_argument("--shards", type=int, default=4, help="array tasks per eval/experiment with --slurm")
    p.add_argument("--keep-going", action="store_true", help="go on after an entry fails")
    p.add_argument("--allow-dirty", action="store_true", help="(development) run on an uncommitted tree; "
                   "the entries then record a -dirty revision, which --check rejects")
    p.add_argument("--verify", nargs="+", metavar="NAME",
                   help="run these entries into a scratch folder and compare with the ledger (quality guards)")
    p.add_argument("--work", help="with --verify: the scratch folder (default build/verify)")
    p.add_argument("--list", action="store_true")
    p.add_argument("--check", action="store_true")
    p.add_argument("--render", action="store_true")
    p.add_argument("--check-stale", action="store_true",
                   help="only the staleness check (exit 77 without the git history it needs)")
    args = p.parse_args(argv)

    entries = ledger.load_entries()
    text = open(README).read()
    if args.list:
        for n, e in entries.items():
            r = e.get("result") or {}
            print(f"{n:32s} {e.get('profile', 'default'):8s} {r.get('revision', '-')[:10]:10s} "
                  f"{r.get('seconds', 0):8.0f} s  {e.get('title', '')}")
        return 0
    if args.verify:
        return verify(args.verify, entries, args)
    if args.check_stale:
        shallow = subprocess.run(["git", "rev-parse", "--is-shallow-repository"], cwd=ROOT, capture_output=True,
                                 text=True)
        if shallow.returncode != 0 or shallow.stdout.strip() == "true":
            print("SKIPPED: no full git history here, so staleness cannot be checked")
            return 77
        problems = ledger.stale_problems(entries)
        for line in problems:
            print(line)
        print(f"{len(entries)} ledger entries: {len(problems)} stale")
        return 1 if problems else 0
    if args.check:
        problems = check(entries, text)
        for line in problems:
            print(line)
        print(f"{len(entries)} ledger entries, {len(ledger.markers_used(text))} README markers: "
              f"{len(problems)} problems")
        return 1 if problems else 0
    if args.render:
        write_text(README, ledger.render_readme(text, entries))
        return 0

    dirty = ledger.git("status", "--porcelain", "--untracked-files=no")
    revision = ledger.git("rev-parse", "HEAD")
    if dirty:
        if not args.allow_dirty:
            sys.exit("reproduce.py: the tree has uncommitted changes; commit first (an entry records the revision)")
        revision += "-dirty"
    env = environment(args)
    if not os.path.exists(env["RANDCUTS"]):
        sys.exit(f"reproduce.py: {env['RANDCUTS']} not built (scripts/reproduce.sh builds it)")
    names = selected(entries, args)
    log(f"{len(names)} entries at {revision[:12]}: {' '.join(names)}")
    t0 = time.time()
    changed, failed = [], []
    for name in names:
        entry = entries[name]
        try:
            result = run_entry(name, entry, env, args, revision)
        except Exception as err:  # noqa: BLE001 - report and go on with --keep-going
            failed.append(name)
            log(f"FAILED {err}")
            if not args.keep_going:
                break
            continue
        old = (entry.get("result") or {}).get("values")
        diffs = ledger.differences(old, result["values"], entry.get("tolerance") or {}) if old is not None else []
        for key, a, b in diffs:
            log(f"{name}: {key}: {a} -> {b} (beyond tolerance)")
        if diffs:
            changed.append(name)
        entry["result"] = result
        ledger.save_entry(entry)
        log(f"{name}: done in {result['seconds']:.0f} s" + ("" if old is None else
            f", {len(diffs)} values beyond tolerance"))
    total = time.time() - t0
    write_text(os.path.join(env["BUILD"], "reproduce", "summary.json"),
               json.dumps({"revision": revision, "entries": names, "failed": failed, "changed": changed,
                           "seconds": round(total, 1), "full": args.full, "slurm": args.slurm}, indent=1) + "\n")
    entries = ledger.load_entries()
    write_text(README, ledger.render_readme(open(README).read(), entries))
    log(f"{len(names) - len(failed)} of {len(names)} entries in {total / 60:.1f} min; "
        f"beyond tolerance: {', '.join(changed) or 'none'}; failed: {', '.join(failed) or 'none'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
