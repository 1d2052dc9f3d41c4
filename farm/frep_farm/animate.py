"""`frep_farm animate`: the frames of `frep animate` as Dask tasks of a few frames each; each
task runs `frep animate --frames I:J` on a worker, which skips the frames already on disk, so
a task retried after its worker was lost renders only what the lost attempt had not written."""
import os
import re
import time

from frep_farm.cluster import dask_client, progress_bar
from frep_farm.errors import FarmError
from frep_farm.frep_tool import (Build, check_model_compiles, check_on_worker, check_output_dir,
                                 file_hash, find_frep, frep_version, run_frep)


def slices(count, per_task, first=0, end=None):
    """[first, end) cut into consecutive (i, j) ranges of per_task frames."""
    end = count if end is None else end
    return [(i, min(i + per_task, end)) for i in range(first, end, per_task)]


def render_slice(build, args, i, j):
    """One task: frames i..j-1 on this worker. Returns (i, j, rendered, seconds)."""
    check_on_worker(build)
    t0 = time.monotonic()
    out = run_frep([build.frep, "animate", build.model, *args, "--frames", "%d:%d" % (i, j)])
    m = re.search(r"rendered=(\d+)", out)
    return i, j, int(m.group(1)) if m else -1, time.monotonic() - t0


def frep_args(o):
    """The `frep animate` options every task shares."""
    a = ["--vary", o.vary, "--count", str(o.count), "-o", o.out, "--format", o.format]
    if o.orbit:
        a += ["--orbit", str(o.orbit)]
    if o.scene:
        a += ["--scene", o.scene]
    if o.size:
        a += ["--size", o.size]
    if o.backend:
        a += ["--backend", o.backend]
    if o.param:
        a += ["--param", o.param]
    return a


def run(o):
    frep = find_frep(o.frep)
    model = os.path.abspath(o.model)
    if not os.path.isfile(model):
        raise FarmError("cannot read model '%s'" % o.model)
    o.out = os.path.abspath(o.out)
    o.scene = os.path.abspath(o.scene) if o.scene else None
    scene_args = ["--scene", o.scene] if o.scene else []
    check_output_dir(o.out)
    check_model_compiles(frep, model, scene_args)
    build = Build(frep, frep_version(frep), model, file_hash(model), o.scene, file_hash(o.scene))
    first, end = 0, o.count
    if o.frames:
        first, end = (int(v) for v in o.frames.split(":"))
    workers = o.local
    per_task = o.frames_per_task or max(1, min(8, (end - first) // (4 * (workers or 2)) or 1))
    args = frep_args(o)
    tasks = slices(o.count, per_task, first, end)
    t0 = time.monotonic()
    with dask_client(o.scheduler, workers, o.threads) as client:
        import distributed
        futures = [client.submit(render_slice, build, args, i, j, key="frep-animate-%d-%d-%s"
                                 % (i, j, build.model_hash[:12]), pure=False,
                                 retries=o.retries) for i, j in tasks]
        bar = progress_bar(len(futures), "frames")
        rendered = 0
        try:
            for f in distributed.as_completed(futures):
                i, j, n, _ = f.result()
                rendered += max(n, 0)
                bar.update(1)
        except FarmError:
            raise
        except Exception as e:  # a task's own failure, as Dask re-raises it
            raise FarmError(str(e))
        finally:
            bar.close()
    seconds = time.monotonic() - t0
    print("frames=%d tasks=%d rendered=%d seconds=%.3f" % (end - first, len(tasks), rendered,
                                                          seconds), flush=True)
    return 0
