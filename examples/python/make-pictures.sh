#!/usr/bin/env bash
# Runs every Python example, each writing its picture beside it (examples/python/NN_topic.png),
# and executes the notebook in place, so that its pictures are saved in it.
# Usage: examples/python/make-pictures.sh [BUILD_DIR]   (default build; needs build/python)
set -euo pipefail
build=$(realpath "${1:-$(dirname "$0")/../../build}")
cd "$(dirname "$0")"
export PYTHONPATH="$build/python${PYTHONPATH:+:$PYTHONPATH}" PYDEVD_DISABLE_FILE_VALIDATION=1
python=${PYTHON:-/usr/bin/python3}
for script in [0-9][0-9]_*.py; do
  echo "$script"
  "$python" "$script" >/dev/null
done
"$python" - <<'PY'
import nbformat
from nbclient import NotebookClient
nb = nbformat.read("illumination.ipynb", as_version=4)
NotebookClient(nb, timeout=600, kernel_name="python3", record_timing=False,
               resources={"metadata": {"path": "."}}).execute()
nbformat.write(nb, "illumination.ipynb")
PY
echo "pictures in examples/python/, notebook executed"
