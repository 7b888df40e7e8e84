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


def doc_code(path, picture):
    """The ```python block of a doc that comes after the comment naming `picture`'s code."""
    text = open(path, encoding="utf-8").read()
    start = text.index("```python\n", text.index("<!-- The picture below is made by this code"))
    return text[start + len("```python\n"):text.index("```", start + 3)]


def test_the_docs_picture_is_made_by_the_code_it_shows(tmp_path):
    doc = os.path.join(SRC, "docs", "python.md")
    code = doc_code(doc, "python-models.png")
    assert "python-models.png" in code
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    made = read_png(tmp_path / "python-models.png")
    committed = read_png(os.path.join(SRC, "docs", "images", "python-models.png"))
    assert made.shape == committed.shape
    near = np.abs(made.astype(int) - committed.astype(int)).max(axis=2) <= 3
    assert near.mean() >= 0.99, "%.2f %% of the pixels within 3/255" % (100 * near.mean())


def test_the_type_stubs_name_the_api_as_it_is():
    # python/illum/__init__.pyi, what editors complete from: every public name, and the
    # parameters of each function and part as the package has them.
    import ast
    import inspect

    import illum
    stub = ast.parse(open(os.path.join(SRC, "python", "illum", "__init__.pyi")).read())
    defs = {n.name: n for n in stub.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    names = set(defs) | {t.id for n in stub.body if isinstance(n, (ast.Assign, ast.AnnAssign))
                         for t in (n.targets if isinstance(n, ast.Assign) else [n.target])}
    missing = [n for n in illum.__all__ if n not in names]
    assert not missing, "not in __init__.pyi: %s" % missing

    def params(fn):
        a = fn.args
        return [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs if x.arg != "self"]

    for name in illum.__all__:
        obj = getattr(illum, name)
        if inspect.isfunction(obj):
            assert params(defs[name]) == list(inspect.signature(obj).parameters), name
        elif inspect.isclass(obj) and hasattr(obj, "__dataclass_fields__"):
            init = next(n for n in defs[name].body
                        if isinstance(n, ast.FunctionDef) and n.name == "__init__")
            assert params(init) == list(inspect.signature(obj).parameters), name
        if callable(obj):
            assert obj.__doc__, "%s has no docstring" % name
