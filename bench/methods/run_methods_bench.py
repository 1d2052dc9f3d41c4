#!/usr/bin/env python3
"""The methods benchmark (speed against accuracy), now `frep bench accuracy` (docs/bench.md):
each model x method x backend with the knobs swept, the error against the CPU reference mode,
the Pareto charts. The GPU(S) figures are in `frep bench table1`.

  bench/methods/run_methods_bench.py [--build DIR] [--backend cpu|gpu|both] [--frames N]
                                     [--size S] [--models m1,m2] [--out DIR] [--quick]
Prints the Markdown table the command wrote.
"""
import argparse
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--backend", default="both", choices=["cpu", "gpu", "both"])
    ap.add_argument("--frames", type=int, default=3)
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--models", default=None)
    ap.add_argument("--out", default=os.path.join("bench-out", "accuracy"))
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    frep = os.path.join(a.build, "bin", "frep")
    if not os.access(frep, os.X_OK):
        sys.exit("no frep command at " + frep)
    cmd = [frep, "bench", "accuracy", "--frames", str(a.frames), "--size", "%dx%d" % (a.size, a.size),
           "--backends", "gpu,cpu" if a.backend == "both" else a.backend, "-o", a.out]
    if a.models:
        cmd += ["--models", a.models]
    if a.quick:
        cmd += ["--quick"]
    rc = subprocess.call(cmd)
    md = os.path.join(a.out, "accuracy.md")
    if os.path.exists(md):
        print(open(md).read())
    sys.exit(rc)


if __name__ == "__main__":
    main()
