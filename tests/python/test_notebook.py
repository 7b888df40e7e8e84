"""examples/python: the notebook runs from start to end under nbclient (Debian's
python3-nbclient and python3-ipykernel) with no error, and every example script writes its
picture."""
import glob
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import SRC, read_png

EXAMPLES = os.path.join(SRC, "examples", "python")
SCRIPTS = sorted(os.path.basename(p) for p in glob.glob(os.path.join(EXAMPLES, "[0-9][0-9]_*.py")))


def test_the_notebook_runs_without_error(tmp_path):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    pytest.importorskip("ipykernel")
    pytest.importorskip("matplotlib")
    nb = nbformat.read(os.path.join(EXAMPLES, "illumination.ipynb"), as_version=4)
    os.environ["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"  # the kernel's debugger notes
    nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    errors = [o for c in nb.cells for o in c.get("outputs", []) if o.output_type == "error"]
    assert not errors, errors[0].get("evalue")
    pictures = [o for c in nb.cells for o in c.get("outputs", [])
                if "image/png" in o.get("data", {})]
    # The scene itself, the four models, the sweep, the falloff plot, the decomposition.
    assert len(pictures) >= 5


@pytest.mark.parametrize("script", SCRIPTS)
def test_each_example_writes_its_picture(tmp_path, script):
    if script == "06_falloff.py":
        pytest.importorskip("matplotlib")
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), str(tmp_path)],
                       capture_output=True, text=True, cwd=tmp_path, timeout=300)
    assert r.returncode == 0, r.stderr
    png = tmp_path / script.replace(".py", ".png")
    assert png.exists()
    img = read_png(png) if script != "06_falloff.py" else None
    if img is not None:
        assert img.max() > 100  # something is lit
        # The picture committed beside the script is the one the script makes (examples/python/
        # make-pictures.sh): >= 99 % of the pixels within 3/255, the project's tolerance.
        committed = read_png(os.path.join(EXAMPLES, png.name))
        assert committed.shape == img.shape
        near = np.abs(committed.astype(int) - img.astype(int)).max(axis=2) <= 3
        assert near.mean() >= 0.99, "%.2f %% of the pixels within 3/255" % (100 * near.mean())
