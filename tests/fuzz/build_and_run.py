#!/usr/bin/env python3
"""ctest fuzz.all: configure and build the fuzz targets with clang-14, then
run_fuzzers.py. Exits 77 (SKIPPED) when clang++-14 or libFuzzer is absent."""
import argparse
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--cmake", default="cmake")
    ap.add_argument("--seconds", type=int, default=45)
    a = ap.parse_args()
    clang = shutil.which("clang++-14")
    if not clang:
        print("SKIPPED: clang++-14 not found (apt-get install clang-14 libclang-rt-14-dev)")
        return 77
    probe = os.path.join(a.build, "probe")
    os.makedirs(probe, exist_ok=True)
    with open(os.path.join(probe, "p.cpp"), "w") as f:
        f.write('extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n')
    if subprocess.run([clang, "-fsanitize=fuzzer", os.path.join(probe, "p.cpp"), "-o", os.path.join(probe, "p")],
                      capture_output=True).returncode != 0:
        print("SKIPPED: clang++-14 cannot link libFuzzer (apt-get install libclang-rt-14-dev)")
        return 77
    r = subprocess.run([a.cmake, "-S", a.source, "-B", a.build, f"-DCMAKE_CXX_COMPILER={clang}",
                        "-DCMAKE_BUILD_TYPE=RelWithDebInfo"], capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout[-3000:], r.stderr[-3000:])
        return 1
    r = subprocess.run([a.cmake, "--build", a.build, "-j", str(os.cpu_count() or 2)], capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout[-5000:], r.stderr[-3000:])
        return 1
    return subprocess.run([sys.executable, os.path.join(HERE, "run_fuzzers.py"), a.build, "--seconds",
                           str(a.seconds)]).returncode


if __name__ == "__main__":
    sys.exit(main())
