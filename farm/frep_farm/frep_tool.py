"""Running the frep command: its version, a model's hash, the client's checks before any task
is sent, and the worker's check of the same version and model before it renders."""
import hashlib
import os
import shutil
import subprocess
import tempfile

from frep_farm.errors import FarmError


def find_frep(explicit=None):
    """The frep executable: --frep, else $FREP_BIN, else frep on PATH (an absolute path)."""
    path = explicit or os.environ.get("FREP_BIN") or shutil.which("frep")
    if not path or not os.access(path, os.X_OK):
        raise FarmError("cannot find the frep executable (give --frep PATH or set FREP_BIN)")
    return os.path.abspath(path)


def frep_version(frep):
    """`frep --version`'s line: the version and the git commit of the build."""
    r = subprocess.run([frep, "--version"], capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise FarmError("%s --version failed: %s" % (frep, r.stderr.strip()))
    return r.stdout.strip()


def file_hash(path):
    """SHA-256 of a file's bytes ('' for no file)."""
    if not path:
        return ""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def check_model_compiles(frep, model, scene_args):
    """Compiles the model once on the client (a one-pixel render): a model error is reported
    here, with frep's file:line:col diagnostics, before any task is sent."""
    with tempfile.TemporaryDirectory(prefix="frep_farm_check_") as d:
        r = subprocess.run(
            [frep, "render", model, *scene_args, "--size", "1x1", "--backend", "cpu",
             "-o", os.path.join(d, "check.png")],
            capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise FarmError("the model does not render, no task was sent:\n" + r.stderr.rstrip())


def check_output_dir(path):
    """Makes the output folder and checks that files can be made in it."""
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as e:
        raise FarmError("output folder '%s': cannot create it: %s" % (path, e.strerror))
    if not os.path.isdir(path) or not os.access(path, os.W_OK | os.X_OK):
        raise FarmError("output folder '%s': cannot write to it" % path)


class Build:
    """What every task must find on its worker: the same frep build and the same model."""

    def __init__(self, frep, version, model, model_hash, scene, scene_hash):
        self.frep, self.version = frep, version
        self.model, self.model_hash = model, model_hash
        self.scene, self.scene_hash = scene, scene_hash


_seen_versions = {}  # per worker process: frep path -> version line


def check_on_worker(build):
    """Refuses to render with another frep build or another model than the client's."""
    version = _seen_versions.get(build.frep)
    if version is None:
        version = _seen_versions[build.frep] = frep_version(build.frep)
    if version != build.version:
        raise FarmError("frep version mismatch on this worker: '%s', the client has '%s'"
                        % (version, build.version))
    for what, path, want in (("model", build.model, build.model_hash),
                             ("scene", build.scene, build.scene_hash)):
        if path and file_hash(path) != want:
            raise FarmError("%s '%s' on this worker differs from the client's (hash mismatch)"
                            % (what, path))


def death_signal():
    """For subprocess preexec_fn: frep gets SIGTERM when the worker that started it dies, so a
    killed worker leaves no renderer running (SIGTERM lets frep remove its temporary file)."""
    import ctypes
    import signal
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def run_frep(args, timeout=None):
    """Runs frep (args[0] is its path); raises FarmError with its stderr when it fails."""
    r = subprocess.run(args, capture_output=True, text=True, timeout=timeout,
                       preexec_fn=death_signal)
    if r.returncode != 0:
        raise FarmError("%s failed (exit %d):\n%s" % (" ".join(args[:2]), r.returncode,
                                                     r.stderr.rstrip()))
    return r.stdout
