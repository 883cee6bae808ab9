#!/usr/bin/env python3
"""CI: `randcuts submit` on a real single-node Slurm cluster.

  test_submit.py SCRATCH_DIR

Starts munged (as the munge user), slurmctld and slurmd (as root) from the
Debian packages slurm-wlm and munge, with tests/slurm/slurm.conf.in on
127.0.0.1, free ports and state under SCRATCH_DIR; stops them at the end, also
when a check fails or the test is killed (the daemons get SIGTERM when this
process dies). Then:

1. `submit eval` over 6 development-half models in 3 shards (needs the
   benchmark data: skipped without it) against a single-process `eval`:
   per_mesh.csv, summary.csv, summary.md and the segmentations byte-identical.
2. `submit experiment convergence` in 2 shards against a single-process run:
   convergence.csv byte-identical except the rows of wall-clock metrics
   (`seconds_*`, measurements by design).
3. Resumption: a second submission has its task 1 cancelled with scancel once
   that task has finished a unit; resubmitting the same command runs only the
   missing units (finished unit files untouched, the other task computes
   nothing) and the merge again equals the single-process run.
4. A submission Slurm refuses (unknown partition) fails with Slurm's message.

Exit code 77 (ctest SKIP_RETURN_CODE) with the reason when the cluster cannot
start; never a pass without the cluster. Standard library only.
"""
import ctypes
import glob
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CLI = os.environ.get("RANDCUTS_CLI", os.path.join(ROOT, "build", "bin", "randcuts"))
EVAL_MODELS = "125,341,342,47,386,185"  # the smallest development-half models, six categories
TERMINAL = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "OUT_OF_MEMORY", "NODE_FAIL", "PREEMPTED", "BOOT_FAIL",
            "DEADLINE"}
failures = []


def log(msg):
    print(msg, flush=True)


def check(ok, what):
    log(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)
    return ok


def die_with_parent():
    # PR_SET_PDEATHSIG: the daemon gets SIGTERM when this test process dies, however it dies.
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)


def free_ports(n):
    socks = [socket.socket() for _ in range(n)]
    for s in socks:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in socks]
    for s in socks:
        s.close()
    return ports


def tail(path, lines=15):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError:
        return f"({path} not readable)\n"


class Cluster:
    def __init__(self, scratch):
        self.scratch = scratch
        self.procs = []
        self.env = dict(os.environ)

    def tool(self, name):
        for d in (os.environ.get("PATH", "").split(":") + ["/usr/sbin", "/usr/bin", "/sbin"]):
            p = os.path.join(d or ".", name)
            if os.access(p, os.X_OK) and not os.path.isdir(p):
                return p
        return None

    def start(self):
        """Returns None when the cluster is up, else why it cannot start."""
        tools = {t: self.tool(t) for t in ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "scancel", "sinfo")}
        missing = [t for t, p in tools.items() if not p]
        if missing:
            return f"not installed: {', '.join(missing)} (scripts/test.sh installs slurm-wlm and munge)"
        if os.geteuid() != 0:
            return "slurmd must run as root"
        key = "/etc/munge/munge.key"
        if not os.path.exists(key):
            return f"{key} does not exist (the munge package creates it)"
        self.t = tools
        s = self.scratch
        shutil.rmtree(s, ignore_errors=True)
        for d in ("munge", "state", "spool", "log"):
            os.makedirs(os.path.join(s, d))
        import pwd
        munge_user = pwd.getpwnam("munge")
        munge_dir = os.path.join(s, "munge")
        os.chown(munge_dir, munge_user.pw_uid, munge_user.pw_gid)
        os.chmod(munge_dir, 0o755)  # munged: the socket folder must be searchable by all
        for d in (s, os.path.dirname(s)):
            os.chmod(d, os.stat(d).st_mode | 0o755)
        sock = os.path.join(munge_dir, "munge.socket")
        node = socket.gethostname().split(".")[0]
        ctld_port, slurmd_port = free_ports(2)
        with open(os.path.join(HERE, "slurm.conf.in")) as f:
            conf = f.read()
        for k, v in {"CLUSTER": "randcutsci", "NODE": node, "CTLD_PORT": ctld_port, "SLURMD_PORT": slurmd_port,
                     "MUNGE_SOCKET": sock, "SCRATCH": s, "CPUS": os.cpu_count() or 1}.items():
            conf = conf.replace(f"@{k}@", str(v))
        self.conf = os.path.join(s, "slurm.conf")
        with open(self.conf, "w") as f:
            f.write(conf)
        self.env["SLURM_CONF"] = self.conf
        for k in list(self.env):
            if k.startswith("SLURM_") and k != "SLURM_CONF":
                del self.env[k]  # a test run inside a Slurm job must not talk to that job's cluster
        self.logs = [os.path.join(munge_dir, "munged.log"), os.path.join(s, "log", "slurmctld.log"),
                     os.path.join(s, "log", "slurmd.log")]

        def daemon(argv, log_name, **kw):
            out = open(os.path.join(s, "log", log_name), "w")
            p = subprocess.Popen(argv, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=self.env,
                                 preexec_fn=die_with_parent, **kw)
            self.procs.append(p)
            return p

        munged = daemon([tools["munged"], "--foreground", "--force", f"--socket={sock}",
                         f"--pid-file={munge_dir}/munged.pid", f"--log-file={munge_dir}/munged.log",
                         f"--seed-file={munge_dir}/munged.seed", f"--key-file={key}"], "munged.out",
                        user="munge", group="munge", extra_groups=[])
        if not self.wait_for(lambda: os.path.exists(sock) or munged.poll() is not None, 15) or munged.poll() is not None:
            return "munged did not start:\n" + tail(self.logs[0]) + tail(os.path.join(s, "log", "munged.out"))
        ctld = daemon([tools["slurmctld"], "-D", "-f", self.conf], "slurmctld.out")
        slurmd = daemon([tools["slurmd"], "-D", "-f", self.conf, "-N", node], "slurmd.out")

        def idle():
            r = subprocess.run([tools["sinfo"], "-h", "-o", "%T"], capture_output=True, text=True, env=self.env)
            return r.returncode == 0 and r.stdout.strip() in ("idle", "mixed", "allocated")

        if not self.wait_for(lambda: idle() or ctld.poll() is not None or slurmd.poll() is not None, 60) or not idle():
            return ("slurmctld/slurmd did not bring the node up within 60 s:\n" + tail(self.logs[1]) +
                    tail(self.logs[2]))
        log(f"cluster up: node {node}, slurmctld port {ctld_port}, slurmd port {slurmd_port}, scratch {s}")
        return None

    @staticmethod
    def wait_for(condition, seconds, interval=0.2):
        end = time.time() + seconds
        while time.time() < end:
            if condition():
                return True
            time.sleep(interval)
        return condition()

    def stop(self):
        if getattr(self, "t", None) and self.procs:
            subprocess.run([self.t["scancel"], "--user", "root"], env=self.env, capture_output=True)
            self.wait_for(lambda: not self.squeue_ids(), 15)
        for p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
        for p in reversed(self.procs):
            try:
                p.wait(15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        if self.procs:
            log("cluster stopped")
        self.procs = []

    def squeue_ids(self):
        r = subprocess.run([self.t["squeue"], "-h", "-o", "%i"], capture_output=True, text=True, env=self.env)
        return r.stdout.split()

    def states(self, ids):
        """{job or array task id: state} of the given jobs (arrays expanded)."""
        r = subprocess.run([self.t["squeue"], "-h", "-r", "-t", "all", "-j", ",".join(ids), "-o", "%i|%T"],
                           capture_output=True, text=True, env=self.env)
        return dict(line.split("|", 1) for line in r.stdout.split())

    def wait_jobs(self, ids, seconds):
        end = time.time() + seconds
        while time.time() < end:
            st = self.states(ids)
            if st and all(v in TERMINAL for v in st.values()):
                return st
            time.sleep(0.5)
        log("timed out; jobs: " + repr(self.states(ids)))
        return self.states(ids)

    def run(self, argv, **kw):
        return subprocess.run(argv, capture_output=True, text=True, env=self.env, **kw)

    def submit(self, args, out, shards, extra=()):
        r = self.run([CLI, "submit", *args, "--out", out, "--shards", str(shards), *extra])
        if r.returncode != 0:
            return r, None, None
        array = re.search(r"^array job: (\d+)", r.stdout, re.M)
        merge = re.search(r"^merge job: (\d+)", r.stdout, re.M)
        return r, array and array.group(1), merge and merge.group(1)


def without_timing_rows(path):
    with open(path) as f:
        return "".join(line for line in f if ",seconds" not in line)


def same_file(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def snapshot(folder):
    return {os.path.basename(p): os.stat(p).st_mtime_ns for p in glob.glob(os.path.join(folder, "*.json"))}


def print_logs(out):
    for p in sorted(glob.glob(os.path.join(out, "slurm", "*.out"))):
        log(f"--- {p}\n{tail(p, 12)}")


def run_and_wait(cluster, name, args, out, shards, seconds=150):
    t = time.time()
    r, array, merge = cluster.submit(args, out, shards)
    if not check(r.returncode == 0 and array and merge,
                 f"{name}: submitted as array job {array} and merge job {merge}" + ("" if array else ": " + r.stderr)):
        return None
    st = cluster.wait_jobs([array, merge], seconds)
    wall = time.time() - t
    ok = check(len(st) == shards + 1 and all(v == "COMPLETED" for v in st.values()),
               f"{name}: {shards} shard tasks and the merge completed ({st})")
    if not ok:
        print_logs(out)
    return wall


def eval_part(cluster, psb, work, cpus):
    args = ["eval", psb, "--models", EVAL_MODELS, "-n", "50"]
    cl, single = os.path.join(work, "eval-cluster"), os.path.join(work, "eval-single")
    wall_cluster = run_and_wait(cluster, "submit eval", args, cl, 3)
    t = time.time()
    r = cluster.run([CLI, *args, "--jobs", str(cpus), "--out", single])
    wall_single = time.time() - t
    check(r.returncode == 0, "single-process eval" + ("" if r.returncode == 0 else ": " + r.stderr[-500:]))
    if wall_cluster is None:
        return
    for f in ("per_mesh.csv", "summary.csv", "summary.md"):
        check(os.path.exists(os.path.join(cl, f)) and same_file(os.path.join(cl, f), os.path.join(single, f)),
              f"eval: merged {f} byte-identical to the single-process run")
    segs = sorted(os.listdir(os.path.join(single, "seg", "mincut")))
    check(len(segs) == 6 and all(same_file(os.path.join(cl, "seg", "mincut", s), os.path.join(single, "seg", "mincut", s))
                                 for s in segs), "eval: the 6 merged segmentations equal the single-process ones")
    models = EVAL_MODELS.split(",")
    for i in range(3):
        with open(os.path.join(cl, "shards", str(i + 1), "per_mesh.csv")) as f:
            ids = sorted({line.split(",")[1] for line in f.readlines()[1:]})
        check(ids == sorted(models[i::3]), f"eval: shard {i + 1} evaluated models {ids}")
    log(f"measured: eval of 6 models, 3 shards on the cluster {wall_cluster:.1f} s (submit to merged), "
        f"single process {wall_single:.1f} s")


def experiment_args(psb, work):
    if psb:
        return ["experiment", "convergence"]  # its 5 default benchmark models
    # Without the benchmark: the embedded elephant and three noisy copies.
    meshes = [os.path.join(ROOT, "datasets", "meshes", "elephant.off")]
    for seed in (1, 2, 3):
        p = os.path.join(work, f"elephant-noise{seed}.off")
        subprocess.run([CLI, "transform", meshes[0], "--noise", "0.05", "--noise-seed", str(seed), "-o", p], check=True,
                       capture_output=True)
        meshes.append(p)
    return ["experiment", "convergence", "--meshes", *meshes]


def experiment_part(cluster, args, work, cpus):
    cl, single = os.path.join(work, "exp-cluster"), os.path.join(work, "exp-single")
    wall_cluster = run_and_wait(cluster, "submit experiment convergence", args, cl, 2)
    t = time.time()
    r = cluster.run([CLI, *args, "--threads", str(cpus), "--out", single])
    wall_single = time.time() - t
    check(r.returncode == 0, "single-process experiment" + ("" if r.returncode == 0 else ": " + r.stderr[-500:]))
    if wall_cluster is None:
        return single
    a, b = os.path.join(cl, "convergence.csv"), os.path.join(single, "convergence.csv")
    check(os.path.exists(a) and without_timing_rows(a) == without_timing_rows(b) and len(without_timing_rows(b)) > 1000,
          "experiment: merged convergence.csv byte-identical to the single-process run (wall-clock rows aside)")
    log(f"measured: experiment convergence, 2 shards on the cluster {wall_cluster:.1f} s (submit to merged), "
        f"single process {wall_single:.1f} s")
    return single


def resume_part(cluster, args, work, single):
    import json
    with open(os.path.join(single, "convergence.json")) as f:
        units = json.load(f)["units"]
    share = [len(range(i, units, 2)) for i in range(2)]
    out = os.path.join(work, "resume")
    r, array, merge = cluster.submit(args, out, 2)
    if not check(r.returncode == 0 and array and merge, "resume: first submission" + ("" if array else ": " + r.stderr)):
        return
    units1 = os.path.join(out, "shards", "1", "units", "convergence")
    units2 = os.path.join(out, "shards", "2", "units", "convergence")
    # Cancel while the task is inside its second unit: a unit takes far longer than this poll.
    started = Cluster.wait_for(lambda: len(snapshot(units1)) >= 1, 120, interval=0.02)
    cluster.run([cluster.t["scancel"], f"{array}_1"])
    st = cluster.wait_jobs([array, merge], 120)
    check(started and st.get(f"{array}_1") == "CANCELLED" and st.get(f"{array}_2") == "COMPLETED" and
          st.get(merge) == "CANCELLED", f"resume: task 1 cancelled after its first unit, task 2 done, merge dropped ({st})")
    before1, before2 = snapshot(units1), snapshot(units2)
    if not check(0 < len(before1) < share[0] and len(before2) == share[1],
                 f"resume: shard 1 has {len(before1)} of {share[0]} units, shard 2 {len(before2)} of {share[1]}"):
        print_logs(out)
        return
    r, array2, merge2 = cluster.submit(args, out, 2)
    if not check(r.returncode == 0 and array2 and merge2, "resume: resubmission" + ("" if array2 else ": " + r.stderr)):
        return
    st = cluster.wait_jobs([array2, merge2], 150)
    check(len(st) == 3 and all(v == "COMPLETED" for v in st.values()), f"resume: resubmitted jobs completed ({st})")
    after1, after2 = snapshot(units1), snapshot(units2)
    check(all(after1.get(k) == v for k, v in before1.items()) and after2 == before2,
          "resume: finished unit files were not rewritten")
    check(len(after1) == share[0], f"resume: shard 1 now has all {share[0]} units")
    logs = {i: tail(os.path.join(out, "slurm", f"randcuts-experiment-{array2}_{i}.out"), 1000) for i in (1, 2)}
    missing = share[0] - len(before1)
    check(f"{missing} to compute" in logs[1] and "0 to compute" in logs[2],
          f"resume: task 1 computed only its {missing} missing units, task 2 none")
    a, b = os.path.join(out, "convergence.csv"), os.path.join(single, "convergence.csv")
    check(os.path.exists(a) and without_timing_rows(a) == without_timing_rows(b),
          "resume: merged convergence.csv byte-identical to the single-process run (wall-clock rows aside)")


def refused_part(cluster, args, work):
    r, _, _ = cluster.submit(args, os.path.join(work, "refused"), 2, ["--partition", "no-such-partition"])
    check(r.returncode == 2 and "sbatch refused" in r.stderr and "partition" in r.stderr.lower(),
          f"refused submission reports Slurm's message: {r.stderr.strip()}")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    scratch = os.path.abspath(sys.argv[1])
    t0 = time.time()
    cluster = Cluster(os.path.join(scratch, "cluster"))
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))  # run the finally below
    try:
        why = cluster.start()
        if why:
            log("SKIPPED: cannot start a single-node Slurm cluster: " + why)
            return SKIP
        work = os.path.join(scratch, "work")
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        cpus = os.cpu_count() or 1
        d = os.environ.get("RANDCUTS_PSB_DIR") or os.path.join(os.environ.get("RANDCUTS_DATA_DIR", ""),
                                                               "MeshsegBenchmark-1.0")
        psb = d if os.path.isdir(os.path.join(d, "data", "off")) else None
        if psb:
            eval_part(cluster, psb, work, cpus)
        else:
            log("SKIP eval part: benchmark data not found (set RANDCUTS_DATA_DIR); the experiment uses the elephant")
        args = experiment_args(psb, work)
        single = experiment_part(cluster, args, work, cpus)
        resume_part(cluster, args, work, single)
        refused_part(cluster, args, work)
    finally:
        cluster.stop()
    log(f"{len(failures)} failures in {time.time() - t0:.0f} s")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
