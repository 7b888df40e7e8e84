"""The model term by term: ① ambient, ② diffuse, ③ specular and their sum, as
`illum decompose` shows them, for each model."""
import os
import sys

import numpy as np

import illum

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else here

scene = illum.Scene(os.path.join(here, "..", "..", "scenes", "decompose.json"))
rows = [illum.decompose(scene, 200, 150, model=m) for m in ("course", "opengl")]
illum.Image.save(np.vstack(rows), os.path.join(out, "05_decompose.png"))
