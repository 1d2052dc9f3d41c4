#!/usr/bin/env python3
"""A/B timing of two frep builds (or two scene files) on a noisy machine.

Runs `frep render MODEL --backend B --frames F` for A and B alternately, R times each, and
prints per side the median of the runs' median frame times, the median CPU time per run
(user + system, which leaves out time the process waited for the cores), their B/A ratios,
and whether the two sides wrote identical images. Alternating and comparing ratios measured
in one sitting is what makes a change's effect visible through other load on the machine.

  bench/render/ab_compare.py --a OLD/bin/frep --b NEW/bin/frep --model cup [--scene FILE]
  bench/render/ab_compare.py --a build/bin/frep --scene-a s1.scene --scene-b s2.scene --model cup
"""
import argparse
import filecmp
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run(frep, model, scene, backend, frames, out):
    # A name from assets/models, or the path of a model file (e.g. a .vm peer model).
    path = model if os.path.isfile(model) else os.path.join(ROOT, "assets", "models", model + ".hf")
    cmd = [frep, "render", path,
           "--backend", backend, "--frames", str(frames), "-o", out]
    if scene:
        cmd += ["--scene", scene]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run(cmd, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    m = re.search(r"median_ms=([0-9.]+)", p.stdout + p.stderr)
    if p.returncode != 0 or not m:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), p.stderr.strip()))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return float(m.group(1)), cpu * 1000.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--a", required=True, help="frep command of side A")
    ap.add_argument("--b", help="frep command of side B (default: the same as A)")
    ap.add_argument("--model", required=True, help="model name in assets/models, or a model file")
    ap.add_argument("--scene", help="scene file for both sides")
    ap.add_argument("--scene-a", help="scene file for side A")
    ap.add_argument("--scene-b", help="scene file for side B")
    ap.add_argument("--backend", default="cpu", choices=["cpu", "gpu"])
    ap.add_argument("--frames", type=int, default=30)
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    sides = {"A": (args.a, args.scene_a or args.scene), "B": (args.b or args.a, args.scene_b or args.scene)}
    results = {"A": [], "B": []}
    with tempfile.TemporaryDirectory() as tmp:
        outs = {k: os.path.join(tmp, k + ".png") for k in sides}
        for _ in range(args.runs):
            for k, (frep, scene) in sides.items():
                results[k].append(run(frep, args.model, scene, args.backend, args.frames, outs[k]))
        same = filecmp.cmp(outs["A"], outs["B"], shallow=False)
    med = {k: (statistics.median(r[0] for r in v), statistics.median(r[1] for r in v))
           for k, v in results.items()}
    print("%s, %s, %d frames, %d alternating runs per side" % (args.model, args.backend, args.frames, args.runs))
    for k in sides:
        print("  %s: median frame %.3f ms, CPU time per run %.0f ms   (frames: %s)" % (
            k, med[k][0], med[k][1], " ".join("%.2f" % r[0] for r in results[k])))
    print("  B/A: frame time %.3f, CPU time %.3f; images %s" % (
        med["B"][0] / med["A"][0], med["B"][1] / med["A"][1], "identical" if same else "DIFFER"))


if __name__ == "__main__":
    main()
