"""One scene file, the four models side by side: course, opengl, phong, blinn-phong."""
import os
import sys

import numpy as np

import illum

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else here

scene = illum.Scene(os.path.join(here, "..", "..", "scenes", "two-lights.json"))
row = np.hstack([illum.render(scene, 240, 180, model=m) for m in illum.MODELS])
illum.Image.save(row, os.path.join(out, "02_four_models.png"))  # any (H, W, 3) array
