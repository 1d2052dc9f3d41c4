"""`frep_farm poster`: one large image as tiles (`frep render --crop`, one task a tile) stitched
with OpenImageIO (its Python binding, else `oiiotool`) into the output, written atomically.
Tiles are kept in OUTPUT.tiles/ until the poster is written, so a rerun after a failure renders
only the missing ones."""
import os
import shutil
import subprocess

from frep_farm.cluster import dask_client, progress_bar
from frep_farm.errors import FarmError
from frep_farm.frep_tool import (Build, check_model_compiles, check_on_worker, check_output_dir,
                                 file_hash, find_frep, frep_version, run_frep)


def parse_pair(text, sep, what):
    try:
        a, b = (int(v) for v in text.lower().split(sep))
    except ValueError:
        raise FarmError("%s: expected A%sB, got '%s'" % (what, sep, text), 2)
    if a < 1 or b < 1:
        raise FarmError("%s: both numbers must be at least 1, got '%s'" % (what, text), 2)
    return a, b


def tile_windows(width, height, cols, rows):
    """(x, y, w, h) of each tile, rows from the top; edges split as evenly as integers allow."""
    xs = [width * c // cols for c in range(cols + 1)]
    ys = [height * r // rows for r in range(rows + 1)]
    return [(xs[c], ys[r], xs[c + 1] - xs[c], ys[r + 1] - ys[r])
            for r in range(rows) for c in range(cols)]


def tile_whole(path, w, h):
    """Whether a tile file exists and reads back completely at w x h."""
    if not os.path.isfile(path):
        return False
    try:
        import OpenImageIO as oiio
    except ImportError:
        return False
    inp = oiio.ImageInput.open(path)
    if inp is None:
        return False
    try:
        spec = inp.spec()
        return spec.width == w and spec.height == h and inp.read_image() is not None
    finally:
        inp.close()


def render_tile(build, args, size, window, path):
    """One task: the tile's window of the image into path (skipped when already whole)."""
    check_on_worker(build)
    x, y, w, h = window
    if tile_whole(path, w, h):
        return path, False
    run_frep([build.frep, "render", build.model, *args, "--size", size, "--crop", str(x), str(y),
              str(w), str(h), "-o", path])
    return path, True


def stitch(tiles, width, height, out):
    """Pastes the tiles (path, (x, y, w, h)) into one width x height image at out (atomic)."""
    base, ext = os.path.splitext(out)
    temp = "%s.part%d%s" % (base, os.getpid(), ext)
    try:
        try:
            import OpenImageIO as oiio
        except ImportError:
            oiio = None
        if oiio is not None:
            first = oiio.ImageBuf(tiles[0][0])
            spec = oiio.ImageSpec(first.spec())
            spec.width, spec.height, spec.full_width, spec.full_height = width, height, width, height
            spec.x = spec.y = spec.full_x = spec.full_y = 0
            dst = oiio.ImageBuf(spec)
            for path, (x, y, w, h) in tiles:
                if not oiio.ImageBufAlgo.paste(dst, x, y, 0, 0, oiio.ImageBuf(path)):
                    raise FarmError("stitching %s: %s" % (path, oiio.geterror()))
            if not dst.write(temp):
                raise FarmError("writing %s: %s" % (out, dst.geterror()))
        else:
            tool = shutil.which("oiiotool")
            if not tool:
                raise FarmError("stitching needs OpenImageIO: python3-openimageio or oiiotool")
            # oiiotool: a canvas of the first tile's channels, then each tile pasted in turn
            cmd = [tool, tiles[0][0], "--fullsize", "%dx%d" % (width, height), "--croptofull"]
            for path, (x, y, w, h) in tiles[1:]:
                cmd += [path, "--paste", "+%d+%d" % (x, y)]
            cmd += ["-o", temp]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                raise FarmError("oiiotool failed: " + r.stderr.strip())
        os.replace(temp, out)
    finally:
        if os.path.exists(temp):
            os.remove(temp)


def run(o):
    frep = find_frep(o.frep)
    model = os.path.abspath(o.model)
    if not os.path.isfile(model):
        raise FarmError("cannot read model '%s'" % o.model)
    width, height = parse_pair(o.size, "x", "--size")
    cols, rows = parse_pair(o.tiles, "x", "--tiles")
    if cols > width or rows > height:
        raise FarmError("--tiles %s: more tiles than pixels" % o.tiles, 2)
    out = os.path.abspath(o.out)
    if os.path.splitext(out)[1].lower() not in (".exr", ".png"):
        raise FarmError("the poster must end in .exr or .png, got '%s'" % o.out, 2)
    tiles_dir = out + ".tiles"
    check_output_dir(os.path.dirname(out) or ".")
    check_output_dir(tiles_dir)
    scene = os.path.abspath(o.scene) if o.scene else None
    scene_args = ["--scene", scene] if scene else []
    check_model_compiles(frep, model, scene_args)
    build = Build(frep, frep_version(frep), model, file_hash(model), scene, file_hash(scene))
    args = list(scene_args)
    if o.backend:
        args += ["--backend", o.backend]
    if o.param:
        args += ["--param", o.param]
    ext = os.path.splitext(out)[1]
    windows = tile_windows(width, height, cols, rows)
    paths = [os.path.join(tiles_dir, "tile_%d_%d_%dx%d%s" % (x, y, w, h, ext))
             for x, y, w, h in windows]
    with dask_client(o.scheduler, o.local, o.threads) as client:
        import distributed
        futures = [client.submit(render_tile, build, args, o.size, win, p, pure=False,
                                 key="frep-tile-%d-%d-%s" % (win[0], win[1], build.model_hash[:12]))
                   for win, p in zip(windows, paths)]
        bar = progress_bar(len(futures), "tiles")
        rendered = 0
        try:
            for f in distributed.as_completed(futures):
                rendered += 1 if f.result()[1] else 0
                bar.update(1)
        except FarmError:
            raise
        except Exception as e:
            raise FarmError(str(e))
        finally:
            bar.close()
    stitch(list(zip(paths, windows)), width, height, out)
    if not o.keep_tiles:
        shutil.rmtree(tiles_dir, ignore_errors=True)
    print("tiles=%d rendered=%d wrote %s" % (len(windows), rendered, out), flush=True)
    return 0
