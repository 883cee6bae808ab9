#!/usr/bin/python3
"""Time and memory per stage of `segment`, `partition` and `run` on large meshes.

The embedded elephant is brought to each size by `randcuts transform`
(midpoint subdivision, then OpenMesh's quadric decimation for 100K and 1M
faces; meshoptimizer for 10M, where OpenMesh on the 22.7M-face subdivision
would take hours). Every command runs alone, one after the other, and reports
its stages (seconds, resident and peak memory) in its own metadata (`--meta`,
`run.json`); this script collects them, the whole process's peak resident
memory (GNU time), and the load average before and after each command. Optionally the 1M-face `run`'s viewer page is opened in
headless Chromium (viewer/test/fps.mjs: load time and frames per second while
orbiting).

  harness/benchmarks/large_meshes.py --work DIR [--sizes 100000,1000000,10000000]
      [--meshes MESH_DIR] [--randcuts build/bin/randcuts] [--viewer] [--json OUT.json] [--meshes-only]

Meshes are made once into MESH_DIR (default DIR/meshes) and reused (each row
records its mesh's SHA-256); each command's outputs go to DIR/<size>/.
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "reports"))
from rclib.atomic import write_text  # noqa: E402

LABELS = {100000: "100K", 1000000: "1M", 10000000: "10M"}


def size_label(n):
    return LABELS.get(n, f"{n:,}")


def load():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def run(cmd, log):
    log.write("$ " + " ".join(cmd) + "\n")
    log.flush()
    t = time.time()
    subprocess.run(cmd, check=True, stdout=log, stderr=log)
    return time.time() - t


def make_mesh(randcuts, faces, meshes, log):
    path = os.path.join(meshes, f"elephant-{faces}.off")
    if os.path.exists(path):
        return path, None
    decimator = "meshoptimizer" if faces > 2000000 else "openmesh"
    tmp = path + ".part.off"
    seconds = run([randcuts, "transform", os.path.join(ROOT, "datasets", "meshes", "elephant.off"), "--faces",
                   str(faces), "--decimator", decimator, "-o", tmp], log)
    os.replace(tmp, path)
    return path, {"seconds": seconds, "decimator": decimator}


def commands(faces, exact_samples):
    rows = [("segment", "segment -k 8", ["segment", "{M}", "-k", "8", "-o", "{D}/seg.seg", "--meta", "{D}/seg.json"],
             "{D}/seg.json"),
            ("partition-multires", "partition -n 400 --multires 20000",
             ["partition", "{M}", "-n", "400", "--multires", "20000", "-o", "{D}/pf.csv", "--meta", "{D}/pf.json"],
             "{D}/pf.json")]
    if exact_samples:
        rows.append(("partition-exact", f"partition -n {exact_samples} (exact)",
                     ["partition", "{M}", "-n", str(exact_samples), "-o", "{D}/pfx.csv", "--meta", "{D}/pfx.json"],
                     "{D}/pfx.json"))
    rows.append(("run", "run -n 400 --multires 20000 -k 8",
                 ["run", "{M}", "-n", "400", "--multires", "20000", "-k", "8", "--out", "{D}/run"]
                 + (["--no-view"] if faces > 2000000 else []), "{D}/run/run.json"))
    return rows


def row_from_meta(meta_path, faces_label, command, process_peak_bytes=None):
    with open(meta_path) as f:
        j = json.load(f)
    t = j["timings_seconds"]
    faces = j["input"]["faces"]
    stages = j["stages"]
    peak = max([j.get("peak_rss_bytes") or 0] + [s.get("peak_rss_bytes") or 0 for s in stages])
    by = {s["name"]: s["seconds"] for s in stages}
    read_graph = t["read"] + t["graph"]
    row = {
        "mesh": f"{faces_label} ({faces:,} faces)",
        "faces": faces,
        "command": f"`{command}`",
        "stages": [s["name"] for s in stages],
    }
    row.update({f"{name}_seconds": sec for name, sec in by.items()})
    row.update({
        "total_seconds": t["total"],
        "over_read_graph": t["total"] / read_graph,
        "decimate_over_read": (by["decimate"] / t["read"]) if "decimate" in by and t["read"] > 0 else None,
        # The stages' peak (VmHWM when the metadata was written) and the whole
        # process's (GNU time: also what comes after, e.g. `run`'s viewer page).
        "stages_peak_mib": peak / 2**20,
        "peak_mib": (process_peak_bytes or peak) / 2**20,
        "bytes_per_face": (process_peak_bytes or peak) / faces,
        "mesh_sha256": j["input"]["sha256"],
    })
    return row


def viewer_fps(page):
    """Load time and frames per second while orbiting, in headless Chromium (viewer/test/fps.mjs)."""
    before = load()
    r = subprocess.run(["node", os.path.join(ROOT, "viewer", "test", "fps.mjs"), page, "--seconds", "5"],
                       cwd=os.path.join(ROOT, "viewer"), check=True, capture_output=True, text=True)
    fps = json.loads(r.stdout)
    with open(page) as f:
        text = f.read()
    opening = '<script id="randcuts-data" type="application/json">'
    start = text.index(opening) + len(opening)
    mesh = json.loads(text[start:text.index("</script>", start)])["mesh"]
    return {"page_mb": os.path.getsize(page) / 1e6, "ready_seconds": fps["ready_seconds"],
            "faces_drawn": mesh["faces"], "display": mesh.get("display"),
            "fps": {k: v["fps"] for k, v in fps["fps"].items()},
            "cpu_ms_per_frame": {k: v["cpu_ms_per_frame"] for k, v in fps["fps"].items()},
            "errors": len(fps["errors"]), "renderer": fps["renderer"], "load_before": before, "load_after": load()}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--work", required=True)
    p.add_argument("--sizes", default="100000,1000000,10000000")
    p.add_argument("--randcuts", default=os.path.join(ROOT, "build", "bin", "randcuts"))
    p.add_argument("--viewer", action="store_true", help="open the 1M-face run's page in headless Chromium")
    p.add_argument("--json")
    p.add_argument("--meshes", help="folder of the made meshes (default WORK/meshes)")
    p.add_argument("--meshes-only", action="store_true")
    a = p.parse_args()
    sizes = [int(s) for s in a.sizes.split(",")]
    meshes = a.meshes or os.path.join(a.work, "meshes")
    os.makedirs(meshes, exist_ok=True)
    out = {"rows": {}, "meshes": {}, "viewer": None}
    with open(os.path.join(a.work, "large_meshes.log"), "a") as log:
        paths = {}
        for n in sizes:
            paths[n], made = make_mesh(a.randcuts, n, meshes, log)
            out["meshes"][size_label(n)] = {"path": paths[n], **(made or {})}
        if a.meshes_only:
            return
        for n in sizes:
            d = os.path.join(a.work, size_label(n))
            os.makedirs(d, exist_ok=True)
            exact = 400 if n <= 200000 else (10 if n <= 2000000 else 0)
            for key, label, argv, meta in commands(n, exact):
                fill = lambda s: s.replace("{M}", paths[n]).replace("{D}", d)  # noqa: E731
                before = load()
                peak_file = os.path.join(d, key + ".maxrss")
                run(["/usr/bin/time", "-f", "%M", "-o", peak_file, a.randcuts] + [fill(x) for x in argv]
                    + ["-q", "--no-checkpoint"], log)
                with open(peak_file) as f:
                    kib = int(f.read().split()[-1])
                row = row_from_meta(fill(meta), size_label(n), label, kib * 1024)
                after = load()
                row.update(load_before=before, load_after=after, load=f"{before:.1f} / {after:.1f}")
                out["rows"][f"{size_label(n)}:{key}"] = row
                print(f"{row['mesh']} {label}: {row['total_seconds']:.1f} s, {row['over_read_graph']:.1f}x read+graph, "
                      f"{row['peak_mib']:,.0f} MiB", flush=True)
        if a.viewer and 1000000 in sizes:
            # The page `run` wrote (a decimated display by default) and the full-mesh page.
            run_dir = os.path.join(a.work, "1M", "run")
            full_page = os.path.join(a.work, "1M", "view-full.html")
            run([a.randcuts, "view", run_dir, "--display-faces", "0", "-q", "-o", full_page], log)
            out["viewer"] = {"display": viewer_fps(os.path.join(run_dir, "view.html")), "full": viewer_fps(full_page)}
    if a.json:
        write_text(a.json, json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
