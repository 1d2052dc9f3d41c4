"""Benchmark (not a test): wall time of N frames of metamorphosis, serial `frep animate` against
frep_farm on a LocalCluster of W workers of 1 thread, alternating the two, medians over runs;
and the farm's per-task overhead (a task of zero frames to render: every frame on disk).

    /usr/bin/python3 farm/bench_farm.py --frep build/bin/frep [--frames 60] [--size 512x512]
        [--runs 3] [--workers 2] [--frames-per-task 4]
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ASSETS = os.path.join(HERE, "..", "assets")
MODEL = os.path.join(ASSETS, "models/metamorphosis.hf")
SCENE = os.path.join(ASSETS, "scenes/metamorphosis.scene")


def timed(cmd, env=None):
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), r.stderr))
    return time.monotonic() - t0, r.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frep", required=True)
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--size", default="512x512")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--frames-per-task", type=int, default=4)
    o = ap.parse_args()
    frep = os.path.abspath(o.frep)
    common = ["--vary", "1=0:1", "--count", str(o.frames), "--size", o.size, "--backend", "cpu",
              "--scene", SCENE]
    env = dict(os.environ, PYTHONPATH=HERE)
    serial, farm = [], []
    root = tempfile.mkdtemp(prefix="frep_bench_farm_")
    try:
        for run in range(o.runs):
            for side in ("serial", "farm"):
                out = os.path.join(root, "%s_%d" % (side, run))
                if side == "serial":
                    t, _ = timed([frep, "animate", MODEL, *common, "-o", out])
                    serial.append(t)
                else:
                    t, _ = timed([sys.executable, "-m", "frep_farm", "animate", MODEL, *common,
                                  "-o", out, "--local", str(o.workers), "--threads", "1",
                                  "--frames-per-task", str(o.frames_per_task), "--frep", frep],
                                 env)
                    farm.append(t)
                print("run %d %s: %.2f s" % (run, side, t), flush=True)
        # per-task overhead: the same farm run again, every frame on disk, so each task is the
        # version and hash checks plus a frep animate that only reads its frames back
        out = os.path.join(root, "farm_0")
        tasks = -(-o.frames // o.frames_per_task)
        over = []
        for _ in range(o.runs):
            t, _ = timed([sys.executable, "-m", "frep_farm", "animate", MODEL, *common, "-o", out,
                          "--local", str(o.workers), "--threads", "1", "--frames-per-task",
                          str(o.frames_per_task), "--frep", frep], env)
            over.append(t)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    ms, mf, mo = statistics.median(serial), statistics.median(farm), statistics.median(over)
    print("serial median %.2f s (%s)" % (ms, ", ".join("%.2f" % v for v in serial)))
    print("farm   median %.2f s (%s), farm/serial %.3f" % (mf, ", ".join("%.2f" % v for v in farm),
                                                          mf / ms))
    print("rerun (nothing to render) median %.2f s for %d tasks on %d workers" % (mo, tasks,
                                                                                 o.workers))
    print("per-frame %.1f ms serial" % (1000 * ms / o.frames))


if __name__ == "__main__":
    main()
