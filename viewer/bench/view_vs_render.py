#!/usr/bin/env python3
"""The viewer's cost: `frep view` against `frep render` on the same scene and backend.

steady: for each model, alternately `frep render MODEL --scene S --frames N` and `frep view`
with the script `bench N` (N full-resolution frames on the render thread while the window and
the panel keep drawing), R times each; prints each side's median of the runs' median frame
times and the view/render ratio (the viewer should cost at most 10% more).

drag: `frep view` with a script that orbits a step every window frame for a few seconds; from the HUD lines of the frames shown during the drag (reduced scale) it prints how
many were shown a second, their median scale and render time, R runs.

Both need a display: run it under xvfb-run (`xvfb-run -a -s "-screen 0 1280x1024x24" ...`).

  viewer/bench/view_vs_render.py --frep build/bin/frep steady --backend cpu --runs 5
  viewer/bench/view_vs_render.py --frep build/bin/frep drag --model shikki --backend cpu
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODELS = ["cup", "metamorphosis", "noise_csg", "fractal", "shikki"]


def paths(model):
    return (os.path.join(ROOT, "assets", "models", model + ".hf"),
            os.path.join(ROOT, "assets", "scenes", model + ".scene"))


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr.strip()[-2000:]))
    return p.stdout + p.stderr


def median_ms(text):
    m = re.search(r"median_ms=([0-9.]+)", text)
    if not m:
        sys.exit("no median_ms in:\n" + text[-2000:])
    return float(m.group(1))


def steady(args, tmp):
    script = os.path.join(tmp, "bench.txt")
    with open(script, "w") as f:
        f.write("bench %d\nquit\n" % args.frames)
    print("model            backend  render_ms  view_ms  view/render  (medians of %d runs of %d "
          "frames)" % (args.runs, args.frames))
    for model in args.models:
        hf, scene = paths(model)
        base = ["--scene", scene, "--backend", args.backend]
        render, view = [], []
        for _ in range(args.runs):
            render.append(median_ms(run([args.frep, "render", hf] + base +
                                        ["--frames", str(args.frames)])))
            view.append(median_ms(run([args.frep, "view", hf] + base + ["--script", script])))
        r, v = statistics.median(render), statistics.median(view)
        print("%-16s %-8s %9.2f %8.2f %12.3f   render %s view %s" %
              (model, args.backend, r, v, v / r, " ".join("%.1f" % x for x in render),
               " ".join("%.1f" % x for x in view)), flush=True)


def drag(args, tmp):
    hf, scene = paths(args.model)
    script = os.path.join(tmp, "drag.txt")
    steps = int(args.seconds * 60)
    with open(script, "w") as f:
        f.write("wait 30\n")  # the first full frame and a rest
        f.write("orbit 1 0.25\n" * steps)  # a move every window frame, as a mouse drag
        f.write("quit\n")
    line = re.compile(r"view: frame \d+ scale=([0-9.]+) size=\S+ ms=([0-9.]+) .* t=([0-9.]+) ")
    print("%s, %s backend, target %.0f ms: frames shown a second while dragging" %
          (args.model, args.backend, args.target_ms))
    rates = []
    for i in range(args.runs):
        out = run([args.frep, "view", hf, "--scene", scene, "--backend", args.backend,
                   "--target-ms", str(args.target_ms), "--script", script])
        frames = [(float(s), float(ms), float(t)) for s, ms, t in line.findall(out)]
        # The drag: from the first reduced-scale frame to the last (full frames between
        # them count too: a cheap view may need no reduction).
        reduced = [i for i, f in enumerate(frames) if f[0] < 1.0]
        moving = frames[reduced[0]:reduced[-1] + 1] if reduced else []
        if len(moving) < 3:
            sys.exit("too few reduced-scale frames:\n" + out[-3000:])
        span = moving[-1][2] - moving[0][2]
        rate = (len(moving) - 1) / span if span > 0 else 0
        rates.append(rate)
        print("run %d: %d frames in %.2f s = %.1f fps, scale median %.3f, render ms median %.1f" %
              (i + 1, len(moving), span, rate, statistics.median(f[0] for f in moving),
               statistics.median(f[1] for f in moving)), flush=True)
    print("median %.1f fps over %d runs" % (statistics.median(rates), len(rates)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frep", required=True, help="the frep command")
    sub = ap.add_subparsers(dest="what", required=True)
    s = sub.add_parser("steady", help="bench N in the viewer against frep render --frames N")
    s.add_argument("--backend", default="cpu", choices=["cpu", "gpu"])
    s.add_argument("--models", nargs="+", default=MODELS)
    s.add_argument("--frames", type=int, default=30)
    s.add_argument("--runs", type=int, default=3)
    d = sub.add_parser("drag", help="frames shown a second while the view turns")
    d.add_argument("--model", default="shikki")
    d.add_argument("--backend", default="cpu", choices=["cpu", "gpu"])
    d.add_argument("--seconds", type=float, default=4)
    d.add_argument("--target-ms", type=float, default=33)
    d.add_argument("--runs", type=int, default=3)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        (steady if args.what == "steady" else drag)(args, tmp)


if __name__ == "__main__":
    main()
