"""frep_farm on a LocalCluster of 2 worker processes: 8 metamorphosis frames through the farm
equal (byte for byte) the same frames of one serial `frep animate`; a worker killed during the
run loses no frame, leaves none partial and gets nothing rendered twice; a rerun renders
nothing; a 4x4-tile poster equals the single render (CPU: every channel bit for bit; GPU: within
frep compare's thresholds), at 256x256 to keep the suite fast; and the errors: an unreachable
scheduler, a model that does not compile (refused on the client before any task), an output
folder that cannot be written."""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

FREP = os.environ.get("FREP_BIN", "frep")
ASSETS = os.environ.get("FREP_ASSETS", os.path.join(os.path.dirname(__file__), "../../assets"))
MODEL = os.path.join(ASSETS, "models/metamorphosis.hf")
SCENE = os.path.join(ASSETS, "scenes/metamorphosis.scene")
FARM = [sys.executable, "-m", "frep_farm"]
ANIM = ["--vary", "1=0:1", "--count", "8", "--size", "64x64", "--backend", "cpu",
        "--scene", SCENE]


def farm(*args, timeout=600):
    return subprocess.run([*FARM, *args, "--frep", FREP], capture_output=True, text=True,
                          timeout=timeout)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def farm_summary(stdout):
    for line in stdout.splitlines():
        if line.startswith(("frames=", "tiles=")):
            return dict(kv.split("=", 1) for kv in line.split(" ") if "=" in kv)
    raise AssertionError("no summary line in:\n" + stdout)


class Farm(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.mkdtemp(prefix="frep_farm_test_")
        cls.serial = os.path.join(cls.root, "serial")
        r = subprocess.run([FREP, "animate", MODEL, *ANIM, "-o", cls.serial],
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    def frames(self, d):
        return sorted(n for n in os.listdir(d) if n.startswith("frame_"))

    def test_farm_equals_serial_and_rerun_renders_nothing(self):
        out = os.path.join(self.root, "farm")
        r = farm("animate", MODEL, *ANIM, "-o", out, "--local", "2", "--frames-per-task", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(farm_summary(r.stdout)["rendered"], "8")
        self.assertEqual(self.frames(out), self.frames(self.serial))
        self.assertEqual(sorted(os.listdir(out)), self.frames(out))  # nothing else left behind
        for n in self.frames(out):
            self.assertEqual(read(os.path.join(out, n)), read(os.path.join(self.serial, n)), n)
        r = farm("animate", MODEL, *ANIM, "-o", out, "--local", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(farm_summary(r.stdout)["rendered"], "0")

    def test_killed_worker_loses_no_frame(self):
        out = os.path.join(self.root, "killed")
        os.makedirs(out)
        # Slow enough frames (secondary-ray scene at 96x96) that the kill lands mid-run.
        args = ["animate", MODEL, "--vary", "1=0:1", "--count", "8", "--size", "96x96",
                "--backend", "cpu", "--scene", SCENE, "-o", out, "--local", "2",
                "--frames-per-task", "4"]
        proc = subprocess.Popen([*FARM, *args, "--frep", FREP], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        seen = {}  # frame name -> inode of the first whole file seen (a re-render renames anew)
        stop = threading.Event()

        def watch():
            while not stop.is_set():
                for n in os.listdir(out):
                    if n.startswith("frame_") and n.endswith(".exr"):
                        try:
                            seen.setdefault(n, os.stat(os.path.join(out, n)).st_ino)
                        except FileNotFoundError:
                            pass
                time.sleep(0.01)

        watcher = threading.Thread(target=watch)
        watcher.start()
        try:
            killed = None
            deadline = time.time() + 300
            while killed is None and time.time() < deadline and proc.poll() is None:
                if seen:  # a frame exists: a task is mid-slice; kill the worker running frep
                    killed = kill_a_rendering_worker(proc.pid)
                time.sleep(0.02)
            stdout, stderr = proc.communicate(timeout=600)
        finally:
            stop.set()
            watcher.join()
        self.assertIsNotNone(killed, "no worker rendering frep was found to kill")
        self.assertEqual(proc.returncode, 0, stderr)
        names = self.frames(out)
        self.assertEqual(len(names), 8, names)
        self.assertEqual(sorted(os.listdir(out)), names)  # no temporary left
        sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../farm"))
        import OpenImageIO as oiio
        for n in names:
            inp = oiio.ImageInput.open(os.path.join(out, n))
            self.assertIsNotNone(inp, n)
            self.assertIsNotNone(inp.read_image(), n)
            inp.close()
        # no frame was written twice: every file is the one first seen
        for n in names:
            self.assertEqual(os.stat(os.path.join(out, n)).st_ino, seen.get(n, os.stat(
                os.path.join(out, n)).st_ino), n)
        # the tasks that finished rendered only what the lost attempt had not written
        self.assertLessEqual(int(farm_summary(stdout)["rendered"]), 8)

    def test_poster_equals_single_render(self):
        import numpy as np
        import OpenImageIO as oiio
        for backend in ("cpu", "gpu"):
            with self.subTest(backend=backend):
                if backend == "gpu" and not gpu_available():
                    continue
                single = os.path.join(self.root, "single_%s.exr" % backend)
                r = subprocess.run([FREP, "render", MODEL, "--scene", SCENE, "--size", "256x256",
                                    "--backend", backend, "-o", single], capture_output=True,
                                   text=True, timeout=300)
                self.assertEqual(r.returncode, 0, r.stderr)
                poster = os.path.join(self.root, "poster_%s.exr" % backend)
                r = farm("poster", MODEL, "--scene", SCENE, "--size", "256x256", "--tiles",
                         "4x4", "--backend", backend, "-o", poster, "--local", "2")
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertFalse(os.path.exists(poster + ".tiles"))
                a = oiio.ImageBuf(single)
                b = oiio.ImageBuf(poster)
                self.assertEqual(list(a.spec().channelnames), list(b.spec().channelnames))
                pa, pb = a.get_pixels(oiio.FLOAT), b.get_pixels(oiio.FLOAT)
                if backend == "cpu":
                    self.assertTrue(np.array_equal(pa.view(np.uint32), pb.view(np.uint32)))
                else:
                    c = subprocess.run([FREP, "compare", single, poster], capture_output=True,
                                       text=True)
                    self.assertEqual(c.returncode, 0, c.stdout + c.stderr)

    def test_errors(self):
        r = farm("animate", MODEL, *ANIM, "-o", os.path.join(self.root, "x"), "--scheduler",
                 "tcp://127.0.0.1:1", timeout=120)
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertIn("cannot reach the Dask scheduler", r.stderr)

        bad = os.path.join(self.root, "bad.hf")
        with open(bad, "w") as f:
            f.write("bad(x[3], a[1]) {\n  bad = x[1] +;\n}\n")
        t0 = time.time()
        r = farm("animate", bad, "--vary", "1=0:1", "--count", "4", "-o",
                 os.path.join(self.root, "bad_out"), "--local", "2")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("bad.hf:2:", r.stderr)
        self.assertIn("no task was sent", r.stderr)

        blocker = os.path.join(self.root, "blocker")
        with open(blocker, "w") as f:
            f.write("x")
        r = farm("animate", MODEL, *ANIM, "-o", os.path.join(blocker, "out"), "--local", "2")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("output folder", r.stderr)

        r = farm("poster", MODEL, "--size", "64x64", "--tiles", "2by2", "-o",
                 os.path.join(self.root, "p.exr"))
        self.assertEqual(r.returncode, 2, r.stderr)


def gpu_available():
    r = subprocess.run([FREP, "render", MODEL, "--size", "8x8", "--backend", "gpu", "-o",
                        os.devnull + ".png"], capture_output=True, text=True)
    return r.returncode == 0


def parent_of(pid):
    try:
        return int(read("/proc/%d/stat" % pid).decode().rsplit(")", 1)[1].split()[1])
    except (OSError, ValueError, IndexError):
        return 0


def kill_a_rendering_worker(farm_pid):
    """SIGKILLs a Dask worker process of the farm run farm_pid whose child is `frep animate`;
    returns the worker's pid, or None when none is rendering now."""
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            cmd = read("/proc/%s/cmdline" % pid).split(b"\0")
        except OSError:
            continue
        if len(cmd) < 2 or cmd[0] != FREP.encode() or cmd[1] != b"animate":
            continue
        worker = parent_of(int(pid))
        ancestor = parent_of(worker)
        while ancestor > 1 and ancestor != farm_pid:
            ancestor = parent_of(ancestor)
        if ancestor != farm_pid:
            continue  # not a worker of this run
        try:
            os.kill(worker, signal.SIGKILL)
        except OSError:
            continue
        return worker
    return None


if __name__ == "__main__":
    unittest.main()
