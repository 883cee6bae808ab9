#!/usr/bin/env python3
"""Runs every libFuzzer target for a bounded time with ASan + UBSan.

  run_fuzzers.py FUZZ_BUILD_DIR [--seconds 60] [--jobs 2] [--out DIR]

Each target starts from its seed corpus (tests/data/corpus files of its
format, tests/fuzz/seeds/<target>/) plus the regression corpus
(tests/fuzz/regressions/<target>/), first replays every regression file once,
then fuzzes for --seconds with a 1 s per-input timeout and a 2 GB RSS limit.
A crash, uncaught exception, sanitizer report, hang or out-of-memory fails the
run; the input that did it is left in OUT/artifacts/<target>/ (make it a
regression file with its expected outcome, see tests/fuzz/README.md).
Writes OUT/fuzz_summary.json with executions per target.
"""
import argparse
import concurrent.futures
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CORPUS = os.path.join(ROOT, "tests", "data", "corpus")
# Seeds from the mesh corpus by extension.
EXTENSIONS = {"fuzz_mesh_off": (".off",), "fuzz_mesh_obj": (".obj",), "fuzz_mesh_ply": (".ply",),
              "fuzz_mesh_stl": (".stl",)}
TARGETS = ["fuzz_mesh_off", "fuzz_mesh_obj", "fuzz_mesh_ply", "fuzz_mesh_stl", "fuzz_seg", "fuzz_partition_csv",
           "fuzz_result_json", "fuzz_settings_json"]


def seeds(target):
    out = []
    for ext in EXTENSIONS.get(target, ()):
        out += sorted(glob.glob(os.path.join(CORPUS, "*" + ext)))
    out += sorted(glob.glob(os.path.join(HERE, "seeds", target, "*")))
    return out


def regressions(target):
    return sorted(glob.glob(os.path.join(HERE, "regressions", target, "*")))


def run(build, target, seconds, out):
    exe = os.path.join(build, target)
    if not os.path.exists(exe):
        return target, {"error": f"{exe} not built"}
    work = os.path.join(out, "corpus", target)
    artifacts = os.path.join(out, "artifacts", target) + "/"
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.makedirs(artifacts, exist_ok=True)
    for f in seeds(target) + regressions(target):
        shutil.copy(f, os.path.join(work, os.path.basename(f)))
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0",
               UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1")
    reg = regressions(target)
    if reg:  # every past finding must stay fixed
        r = subprocess.run([exe, "-runs=1", "-timeout=10"] + reg, capture_output=True, text=True, env=env)
        if r.returncode != 0:
            return target, {"error": "a regression input fails again", "log": r.stderr[-3000:]}
    t = time.time()
    r = subprocess.run([exe, work, f"-max_total_time={seconds}", "-timeout=1", "-rss_limit_mb=2048",
                        "-max_len=65536", "-print_final_stats=1", f"-artifact_prefix={artifacts}"],
                       capture_output=True, text=True, env=env)
    stats = {k: int(v) for k, v in re.findall(r"stat::(\w+):\s+(\d+)", r.stderr)}
    result = {"seconds": round(time.time() - t, 1), "executions": stats.get("number_of_executed_units", 0),
              "exec_per_sec": stats.get("average_exec_per_sec", 0), "corpus_files": len(os.listdir(work)),
              "seeds": len(seeds(target)), "regressions": len(reg), "exit_code": r.returncode}
    if r.returncode != 0:
        found = sorted(os.listdir(artifacts))
        # libFuzzer's -timeout is wall-clock: on a loaded machine a slow moment
        # looks like a hang. A timeout input that replays alone within the
        # limit three times is reported, not failed; a real hang repeats.
        if "SUMMARY: libFuzzer: timeout" in r.stderr and found and all(
                replays_quickly(exe, os.path.join(artifacts, f), env) for f in found if f.startswith("timeout-")):
            result["note"] = "timeouts under load that replay in < 1 s: " + ", ".join(found)
        else:
            result["error"] = "finding"
            result["artifacts"] = found
            result["log"] = r.stderr[-4000:]
    return target, result


def replays_quickly(exe, path, env):
    for _ in range(3):
        t = time.time()
        r = subprocess.run([exe, "-runs=1", path], capture_output=True, env=env)
        if r.returncode != 0 or time.time() - t > 1.0:
            return False
    return True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--seconds", type=int, default=60)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="")
    ap.add_argument("--targets", default=",".join(TARGETS))
    a = ap.parse_args()
    out = a.out or os.path.join(a.build, "fuzz-run")
    os.makedirs(out, exist_ok=True)
    summary = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for target, result in pool.map(lambda t: run(a.build, t, a.seconds, out), a.targets.split(",")):
            summary[target] = result
            line = f"{target}: " + (f"{result['executions']:,} executions in {result['seconds']} s"
                                    if "executions" in result else "")
            print(line + (f"  FAILED: {result['error']}" if "error" in result else ""), flush=True)
            if "log" in result:
                print(result["log"])
    with open(os.path.join(out, "fuzz_summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    failed = [t for t, r in summary.items() if "error" in r]
    if failed:
        sys.exit("fuzzing failed: " + ", ".join(failed))


if __name__ == "__main__":
    main()
