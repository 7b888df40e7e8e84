"""Shared by the Python module's tests: the `illum` executable, the source tree, PNG reading
(tests/cli/png.py) and running the command line."""
import os
import subprocess
import sys

import numpy as np
import pytest

SRC = os.environ.get("ILLUM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("ILLUM_EXE", os.path.join(SRC, "build", "illum"))
sys.path.insert(0, os.path.join(SRC, "tests", "cli"))
import png  # noqa: E402  (tests/cli/png.py: a reader with no third-party modules)


def scene_path(name):
    """A scene of scenes/."""
    return os.path.join(SRC, "scenes", name)


def read_png(path):
    """A PNG file as a uint8 array (height, width, 3)."""
    w, h, rows = png.read(path)
    return np.frombuffer(b"".join(bytes(r) for r in rows), np.uint8).reshape(h, w, 3)


def cli(*args, cwd=None, check=True):
    """Runs `illum ARGS`; returns the completed process (stderr as text)."""
    r = subprocess.run([EXE, *map(str, args)], cwd=cwd, capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError("illum %s: exit %d: %s" % (" ".join(map(str, args)), r.returncode,
                                                        r.stderr))
    return r


@pytest.fixture(scope="session")
def gl_available(tmp_path_factory):
    """Whether `illum render --renderer gl` can make a context here (EGL)."""
    out = tmp_path_factory.mktemp("gl") / "probe.png"
    r = cli("render", scene_path("sphere.json"), "-o", out, "--width", "8", "--height", "8",
            "--renderer", "gl", "-q", check=False)
    return r.returncode == 0
