#!/usr/bin/env python3
"""The methods benchmark (speed against accuracy): `frep render --frames N` for each model x method x
backend at 256x256, median ms and the error against the CPU reference mode (frep compare),
plus the GPU(S) mode (shadows, one reflection and one refraction bounce) per model.

  bench/methods/run_methods_bench.py [--build DIR] [--backend cpu|gpu|both] [--frames N]
                                     [--size S] [--models m1,m2] [--methods approx,...]
                                     [--error-size S] [--timeout SEC]
                                     [--no-secondary] [--secondary-methods scene,approx,paper]
                                     [--keep DIR]

The reference frames (frep render --reference, CPU double) are rendered once per model and
size; methods that do not apply (analytic on a non-polynomial model) show "n/a". The
reference mode is slow (double, one ray at a time): --error-size renders the error columns at a
smaller size (each method once more at that size) while the timings stay at --size. A render
that runs past --timeout seconds shows "timeout". --methods "" prints the GPU(S) table only;
--secondary-methods picks its methods (default scene: each scene file's method, analytic for
the cup and approx for the others; auto picks analytic for the cup; paper is each model's
method in the paper's Table 1: analytic for the cup, interval for noise_csg, approx for the
others).
Prints markdown tables.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
MODELS = ["cup", "metamorphosis", "fractal", "noise_csg", "shikki"]
METHODS = ["approx", "analytic", "interval"]
# Table 1 of the paper (shared/reference/benchmark-models.md), GPU(S) column (fps)
PAPER_GPU_S = {"cup": 60, "metamorphosis": 20, "fractal": 8, "noise_csg": 30, "shikki": 3}
# The method the paper rendered each model with (section 5: "The Cup model was rendered using
# the analytical ray-surface intersection method; the Noise model ... interval analysis").
PAPER_METHOD = {"cup": "analytic", "noise_csg": "interval"}


def method_for(model, method):
    """The method to run: `paper` names the paper's method for the model."""
    return PAPER_METHOD.get(model, "approx") if method == "paper" else method
# GPU(S) (shared/reference/benchmark-models.md): primary rays, shadow rays, one reflection and
# one refraction bounce, and an environment map (the textured box of assets/env/box).
SECONDARY = ("\n# GPU(S) mode (bench/methods)\nshadows\nreflection_depth = 1\nrefraction_depth = 1\n"
             "material.reflectivity = 0.25\nmaterial.transparency = 0.25\nmaterial.ior = 1.5\n"
             "environment = " + os.path.join(ROOT, "assets", "env", "box") + "\n")


TIMEOUT = 300


def run(cmd, timeout=None):
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           timeout=timeout or TIMEOUT)
    except subprocess.TimeoutExpired:
        return 124, "timeout after %d s" % (timeout or TIMEOUT)
    return p.returncode, p.stdout


def scene_for(model):
    s = os.path.join(ROOT, "assets", "scenes", model + ".scene")
    return s if os.path.exists(s) else None


def render(frep, model, backend, method, frames, size, out, scene=None, reference=False):
    cmd = [frep, "render", os.path.join(ROOT, "assets", "models", model + ".hf"),
           "--size", "%dx%d" % (size, size), "-o", out]
    if reference:
        cmd += ["--reference"]
    else:
        cmd += ["--backend", backend, "--frames", str(frames)]
        if method != "scene":  # scene: the scene file's method
            cmd += ["--method", method]
    if scene:
        cmd += ["--scene", scene]
    rc, text = run(cmd)
    m = re.search(r"median_ms=([0-9.]+)", text)
    used = re.search(r"^method: (\w+)", text, re.M)
    return rc, (float(m.group(1)) if m else None), (used.group(1) if used else None), text


def timed(frep, model, backend, method, frames, size, out, devices, scene=None):
    """One timed render: (median ms, method used, None), or (None, None, why) when it failed.
    The device line it printed goes to devices[backend]."""
    rc, ms, used, text = render(frep, model, backend, method, frames, size, out, scene=scene)
    dev = re.search(r"device=(.*)$", text, re.M)
    if dev:
        devices[backend] = dev.group(1)
    if rc != 0 or ms is None:
        why = text.strip().splitlines()[-1] if text.strip() else "rc %d" % rc
        return None, None, why[:80]
    return ms, used, None


def compare(frep, a, b):
    rc, text = run([frep, "compare", a, b])
    mask = re.search(r"mask\s+\d+ disagree \(([0-9.]+)%", text)
    depth = re.search(r"depth .* max ([0-9.eE+-]+|nan|inf) at", text)
    color = re.search(r"color\s+([0-9.]+)% of pixels over", text)
    return (mask.group(1) + "%" if mask else "?", depth.group(1) if depth else "?",
            color.group(1) + "%" if color else "?")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--backend", default="both", choices=["cpu", "gpu", "both"])
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--models", default=",".join(MODELS))
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--error-size", type=int, default=None)
    ap.add_argument("--timeout", type=int, default=300)
    ap.add_argument("--no-secondary", action="store_true")
    ap.add_argument("--secondary-methods", default="scene")
    ap.add_argument("--keep", default=None, help="folder for the EXR frames (default: temporary)")
    a = ap.parse_args()
    global TIMEOUT
    TIMEOUT = a.timeout
    esize = a.error_size or a.size
    frep = os.path.join(a.build, "bin", "frep")
    if not os.access(frep, os.X_OK):
        sys.exit("no frep command at " + frep)
    backends = ["cpu", "gpu"] if a.backend == "both" else [a.backend]
    models = a.models.split(",")
    work = a.keep or tempfile.mkdtemp(prefix="frep_methods_")
    os.makedirs(work, exist_ok=True)
    devices = {}

    methods = [m for m in a.methods.split(",") if m]  # --methods "": GPU(S) table only
    if methods:
        print("## Methods, %dx%d, median of %d frames; error against the CPU reference mode at %dx%d\n"
              % (a.size, a.size, a.frames, esize, esize))
        print("| model | backend | method | used | median ms | fps | mask differs | depth max rel | colour over |")
        print("|---|---|---|---|---:|---:|---:|---:|---:|")
    for model in (models if methods else []):
        ref = os.path.join(work, "%s_ref_%d.exr" % (model, esize))
        if not os.path.exists(ref):
            rc, _, _, text = render(frep, model, "cpu", "approx", 1, esize, ref, reference=True)
            if rc != 0:
                print("| %s | reference failed: %s |" % (model, text.strip().splitlines()[-1:]))
                continue
        for backend in backends:
            for method in methods:
                out = os.path.join(work, "%s_%s_%s.exr" % (model, backend, method))
                ms, used, why = timed(frep, model, backend, method, a.frames, a.size, out, devices)
                if why:
                    print("| %s | %s | %s | n/a | | | | | %s |" % (model, backend, method, why))
                    continue
                if esize != a.size:
                    out = os.path.join(work, "%s_%s_%s_%d.exr" % (model, backend, method, esize))
                    render(frep, model, backend, method, 1, esize, out)
                mask, depth, color = compare(frep, out, ref)
                print("| %s | %s | %s | %s | %.1f | %.1f | %s | %s | %s |"
                      % (model, backend, method, used, ms, 1000.0 / ms, mask, depth, color))

    if not a.no_secondary:
        smethods = [m for m in a.secondary_methods.split(",") if m]
        print("\n## GPU(S) mode: shadows, reflection_depth 1, refraction_depth 1 (reflectivity 0.25,"
              " transparency 0.25), environment assets/env/box, method %s, %dx%d, median of %d"
              " frames\n" % (" / ".join(smethods), a.size, a.size, a.frames))
        print("| model | backend | method | used | median ms | fps | paper GPU(S) fps |")
        print("|---|---|---|---|---:|---:|---:|")
        for model in models:
            base = scene_for(model)
            scene = os.path.join(work, model + "_secondary.scene")
            with open(scene, "w") as f:
                if base:
                    f.write(open(base).read())
                f.write(SECONDARY)
            for backend in backends:
                for asked in smethods:
                    method = method_for(model, asked)
                    if asked == "paper":
                        method_label = "paper: " + method
                    else:
                        method_label = method
                    out = os.path.join(work, "%s_%s_%s_secondary.exr" % (model, backend, method))
                    ms, used, why = timed(frep, model, backend, method, a.frames, a.size, out,
                                          devices, scene=scene)
                    if why:
                        print("| %s | %s | %s | n/a | | | %s |" % (model, backend, method_label, why))
                        continue
                    print("| %s | %s | %s | %s | %.1f | %.1f | %s |"
                          % (model, backend, method_label, used, ms, 1000.0 / ms,
                             PAPER_GPU_S.get(model, "")))
    print()
    for b, d in devices.items():
        print("%s: %s" % (b, d))


if __name__ == "__main__":
    main()
