"""Runs one pytest file of the Python module's tests (tests/python), as a ctest:
    run.py PYTHONPATH ILLUM SOURCE_DIR SCRATCH_DIR TEST_FILE
PYTHONPATH is build/python (the package in the build tree), ILLUM the `illum` executable the
arrays are compared with. Exits 77 (a skip) when pytest or NumPy is missing."""
import os
import shutil
import sys

pythonpath, illum, src, scratch = map(os.path.abspath, sys.argv[1:5])
test = sys.argv[5]
try:
    import numpy  # noqa: F401
    import pytest
except ImportError as e:
    print("SKIP: %s (Debian: python3-pytest, python3-numpy)" % e)
    sys.exit(77)
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
os.environ.update(ILLUM_EXE=illum, ILLUM_SOURCE_DIR=src, ILLUM_TEST_TMP=scratch)
os.environ["PYTHONPATH"] = os.pathsep.join(
    [pythonpath] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
sys.path.insert(0, pythonpath)
sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", "--basetemp", os.path.join(scratch, "t"),
                      "--rootdir", os.path.dirname(os.path.abspath(__file__)),
                      os.path.join(os.path.dirname(os.path.abspath(__file__)), test)]))
