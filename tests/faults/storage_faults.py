#!/usr/bin/env python3
"""Storage faults on the commands that write results: a full device, a full
file system, a file-size limit, an unwritable folder, an output path through a
file, and result folders from another revision or with a changed option.

  storage_faults.py [--cli PATH] [--work DIR]

Every failure must be exit code 2 with one line on stderr naming the file and
the reason, with no partial output left visible and an earlier output intact;
a stale result folder must be recomputed, never mixed in. A case the machine
cannot set up (mounting a tmpfs needs root; dropping to an unprivileged user
for the unwritable folder needs root or a non-root user) is reported SKIPPED
with its reason. Exit 0 when every case that ran passed.
"""
import argparse
import json
import os
import resource
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ELEPHANT = os.path.join(ROOT, "datasets", "meshes", "elephant.off")
results = []


def report(name, ok, detail=""):
    results.append((name, ok))
    print(f"{'ok  ' if ok is True else 'SKIPPED' if ok is None else 'FAIL'} {name}" + (f": {detail}" if detail else ""),
          flush=True)


def run(cli, args, **kw):
    return subprocess.run([cli] + args, capture_output=True, text=True, **kw)


def one_line_error(r, path, reason):
    lines = r.stderr.strip().splitlines()
    return (r.returncode == 2 and len(lines) == 1 and lines[0].startswith("randcuts: error: ")
            and path in lines[0] and reason in lines[0]), f"exit {r.returncode}, stderr {r.stderr.strip()!r}"


def visible_files(folder):
    return sorted(n for n in os.listdir(folder) if not n.startswith("."))


def hidden_temporaries(folder):
    return sorted(n for n in os.listdir(folder) if ".tmp." in n)


def partition_args(out_csv, n=30):
    return ["partition", ELEPHANT, "-n", str(n), "-q", "--threads", "2", "-o", out_csv]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=os.environ.get("RANDCUTS_CLI", os.path.join(ROOT, "build", "bin", "randcuts")))
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "storage-faults"))
    a = ap.parse_args()
    cli = a.cli
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)

    # A full device.
    r = run(cli, partition_args("/dev/full"))
    ok, why = one_line_error(r, "/dev/full", "No space left on device")
    report("partition -o /dev/full", ok, "" if ok else why)
    report("/dev/full is still a device", os.path.exists("/dev/full") and not os.path.isfile("/dev/full"))

    # A file-size limit (RLIMIT_FSIZE): the write fails with EFBIG; the earlier
    # output stays whole, no temporary is left.
    d = os.path.join(a.work, "fsize")
    os.makedirs(d)
    out = os.path.join(d, "pf.csv")
    assert run(cli, partition_args(out, 10)).returncode == 0
    before = open(out, "rb").read()
    limit = 16 * 1024  # the CSV of the elephant is about 100 KB

    def small_files():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    r = run(cli, partition_args(out, 40), preexec_fn=small_files)
    ok, why = one_line_error(r, out, "File too large")
    report("partition over a file-size limit", ok, "" if ok else why)
    report("file-size limit: earlier output intact, no temporary left",
           open(out, "rb").read() == before and not hidden_temporaries(d), str(os.listdir(d)))

    # A full file system: a 64 KiB tmpfs (needs root and mount rights).
    mnt = os.path.join(a.work, "tiny")
    os.makedirs(mnt)
    m = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", mnt], capture_output=True, text=True)
    if m.returncode != 0:
        report("full tmpfs", None, "cannot mount a tmpfs here (" + (m.stderr.strip() or "not root") + ")")
    else:
        try:
            r = run(cli, ["run", ELEPHANT, "--out", os.path.join(mnt, "run"), "-n", "30", "-q", "--threads", "2",
                          "--no-view"])
            ok, why = one_line_error(r, mnt, "No space left on device")
            report("run into a full 64 KiB tmpfs", ok, "" if ok else why)
            left = [os.path.join(p, n) for p, _, ns in os.walk(mnt) for n in ns if ".tmp." in n]
            report("full tmpfs: no temporary left", not left, str(left))
        finally:
            subprocess.run(["umount", mnt])

    # An unwritable folder (as an unprivileged user: root ignores permissions).
    d = os.path.join(a.work, "readonly")
    os.makedirs(d)
    os.chmod(a.work, 0o755)
    os.chmod(d, 0o555)
    drop = None
    if os.geteuid() == 0:
        def drop():
            os.setgid(65534)
            os.setuid(65534)
    probe = subprocess.run(["test", "-x", cli], preexec_fn=drop, capture_output=True)
    if probe.returncode != 0:
        report("unwritable folder", None, f"{cli} is not executable by an unprivileged user here")
    else:
        out = os.path.join(d, "pf.csv")
        r = run(cli, partition_args(out), preexec_fn=drop)
        ok, why = one_line_error(r, d, "Permission denied")
        report("partition into an unwritable folder", ok, "" if ok else why)
        r = run(cli, ["experiment", "convergence", "--out", os.path.join(d, "exp")], preexec_fn=drop)
        ok, why = one_line_error(r, os.path.join(d, "exp"), "Permission denied")
        report("experiment into an unwritable folder", ok, "" if ok else why)
        report("unwritable folder: nothing written", not os.listdir(d), str(os.listdir(d)))

    # An output path through a regular file.
    f = os.path.join(a.work, "a-file")
    open(f, "w").write("x\n")
    out = os.path.join(f, "pf.csv")
    r = run(cli, partition_args(out))
    ok, why = one_line_error(r, f, "")
    report("partition -o FILE/pf.csv", ok and "Not a directory" in r.stderr or "File exists" in r.stderr, why)

    # A result folder with a changed option or from another revision: recomputed.
    d = os.path.join(a.work, "stale")
    meshes = ["--meshes", ELEPHANT]
    r1 = run(cli, ["experiment", "convergence", "--out", d, "-q"] + meshes)
    units = os.path.join(d, "units", "convergence")
    first = sorted(os.listdir(units))
    r2 = run(cli, ["experiment", "convergence", "--out", d, "--set", "s=0.1"] + meshes)
    second = sorted(os.listdir(units))
    report("experiment with a changed option computes new units",
           r1.returncode == 0 and r2.returncode == 0 and "1 to compute" in r2.stderr and len(second) == len(first) + 1,
           r2.stderr.strip().splitlines()[0] if r2.stderr else "")
    unit = os.path.join(units, first[0])
    j = json.load(open(unit))
    j["revision"] = "0123456789ab"
    j["rows"][0]["value"] = -1.0
    open(unit, "w").write(json.dumps(j))
    r3 = run(cli, ["experiment", "convergence", "--out", d] + meshes)
    redone = json.load(open(unit))
    report("experiment unit of another revision is computed again",
           r3.returncode == 0 and "computed again" in r3.stderr and redone["revision"] != "0123456789ab"
           and redone["rows"][0]["value"] != -1.0, r3.stderr.strip())

    failed = [n for n, ok in results if ok is False]
    print(f"{sum(ok is True for _, ok in results)} passed, {len(failed)} failed, "
          f"{sum(ok is None for _, ok in results)} skipped")
    if failed:
        sys.exit("storage faults failed: " + "; ".join(failed))


if __name__ == "__main__":
    main()
