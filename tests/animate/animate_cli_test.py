"""frep animate and frep render --crop from the command line: frame files of a slice, resume
(a rerun renders nothing; a broken frame file is rendered again), the atomic writes (no
temporary left), crops of the CLI stitched equal to the whole render, and the errors."""
import os
import shutil
import subprocess
import tempfile
import unittest

FREP = os.environ.get("FREP_BIN", "frep")
ASSETS = os.environ.get("FREP_ASSETS", os.path.join(os.path.dirname(__file__), "../../assets"))
MODEL = os.path.join(ASSETS, "models/metamorphosis.hf")
SCENE = os.path.join(ASSETS, "scenes/metamorphosis.scene")


def frep(*args):
    return subprocess.run([FREP, *args], capture_output=True, text=True, timeout=300)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def summary(stdout):
    """The frames=... line as a dict."""
    for line in stdout.splitlines():
        if line.startswith("frames="):
            return dict(kv.split("=", 1) for kv in line.split(" ") if "=" in kv)
    raise AssertionError("no summary line in:\n" + stdout)


class Animate(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="frep_animate_")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def animate(self, *extra, out=None):
        return frep("animate", MODEL, "--scene", SCENE, "--vary", "1=0:1", "--count", "6",
                    "--size", "48x48", "--backend", "cpu", "-o", out or self.dir, *extra)

    def frames(self):
        return sorted(f for f in os.listdir(self.dir))

    def test_slice_resume_and_atomic(self):
        r = self.animate("--frames", "2:5")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.frames(), ["frame_0002.exr", "frame_0003.exr", "frame_0004.exr"])
        self.assertEqual(summary(r.stdout)["rendered"], "3")
        # plain progress lines when stderr is not a terminal
        self.assertEqual(r.stderr.count("frep animate: frame "), 3, r.stderr)
        first = read(os.path.join(self.dir, "frame_0003.exr"))

        r = self.animate()
        self.assertEqual(r.returncode, 0, r.stderr)
        s = summary(r.stdout)
        self.assertEqual((s["rendered"], s["skipped"]), ("3", "3"))
        self.assertEqual(len(self.frames()), 6, self.frames())  # no temporaries left
        self.assertEqual(read(os.path.join(self.dir, "frame_0003.exr")), first)

        r = self.animate()  # everything on disk: nothing rendered
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(summary(r.stdout)["rendered"], "0")

        # a truncated frame file does not count as done
        path = os.path.join(self.dir, "frame_0001.exr")
        data = read(path)
        with open(path, "wb") as f:
            f.write(data[: len(data) // 2])
        r = self.animate()
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(summary(r.stdout)["rendered"], "1")
        self.assertEqual(len(read(path)), len(data))

    def test_frames_differ_and_match_a_still(self):
        r = self.animate("--frames", "0:6", "--format", "png")
        self.assertEqual(r.returncode, 0, r.stderr)
        names = self.frames()
        self.assertEqual(len(names), 6)
        blobs = [read(os.path.join(self.dir, n)) for n in names]
        self.assertNotEqual(blobs[0], blobs[5])  # the parameter changes the shape
        # frame 3 of 6 is a[1] = 0.6: the same image as a still with --param 0.6
        still = os.path.join(self.dir, "still.png")
        r = frep("render", MODEL, "--scene", SCENE, "--size", "48x48", "--backend", "cpu",
                 "--param", "0.6", "-o", still)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(read(still), blobs[3])

    def test_orbit_moves_the_camera(self):
        r = self.animate("--frames", "0:2", "--orbit", "90", "--format", "png")
        self.assertEqual(r.returncode, 0, r.stderr)
        plain = os.path.join(self.dir, "plain")
        r = self.animate("--frames", "0:2", "--format", "png", out=plain)
        self.assertEqual(r.returncode, 0, r.stderr)
        a = lambda d, n: read(os.path.join(d, n))
        self.assertEqual(a(self.dir, "frame_0000.png"), a(plain, "frame_0000.png"))
        self.assertNotEqual(a(self.dir, "frame_0001.png"), a(plain, "frame_0001.png"))

    def test_errors(self):
        r = self.animate("--frames", "4:9")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("--frames", r.stderr)
        r = self.animate("--vary", "one")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("--vary", r.stderr)
        blocker = os.path.join(self.dir, "file")
        with open(blocker, "w") as f:
            f.write("x")
        r = self.animate(out=os.path.join(blocker, "sub"))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("output folder", r.stderr)
        bad = os.path.join(self.dir, "bad.hf")
        with open(bad, "w") as f:
            f.write("bad(x[3], a[1]) { bad = x[1] +; }\n")
        r = frep("animate", bad, "--vary", "1=0:1", "--count", "2", "-o", self.dir)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("bad.hf:1:", r.stderr)
        if shutil.which("ffmpeg") is None:
            r = self.animate("--video", os.path.join(self.dir, "v.mp4"))
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("ffmpeg", r.stderr)


class Crop(unittest.TestCase):
    def test_cli_crops_stitch_to_the_whole_render(self):
        import numpy as np  # noqa: F401  (OpenImageIO returns numpy arrays)
        import OpenImageIO as oiio

        d = tempfile.mkdtemp(prefix="frep_crop_")
        try:
            base = ["render", MODEL, "--scene", SCENE, "--size", "64x48", "--backend", "cpu"]
            whole = os.path.join(d, "whole.png")
            self.assertEqual(frep(*base, "-o", whole).returncode, 0)
            want = oiio.ImageInput.open(whole).read_image()
            for i, (x, y, w, h) in enumerate([(0, 0, 30, 48), (30, 0, 34, 21), (30, 21, 34, 27)]):
                out = os.path.join(d, "c%d.png" % i)
                r = frep(*base, "--crop", str(x), str(y), str(w), str(h), "-o", out)
                self.assertEqual(r.returncode, 0, r.stderr)
                got = oiio.ImageInput.open(out).read_image()
                self.assertEqual(got.shape[:2], (h, w))
                self.assertTrue((got == want[y:y + h, x:x + w]).all(), "crop %d" % i)
            r = frep(*base, "--crop", "40", "0", "30", "10", "-o", os.path.join(d, "x.png"))
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("--crop", r.stderr)
        finally:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
