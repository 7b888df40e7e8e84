"""shine from 0 to 0.99 on one sphere: the highlight shrinks and sharpens (docs/model.md §2:
the exponent 1/(1 − shine))."""
import os
import sys

import numpy as np

import illum

out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))

shines = [0.0, 0.3, 0.6, 0.8, 0.9, 0.99]
pictures = []
for shine in shines:
    m = illum.Material((0.85, 0.25, 0.15), 0.1, 0.5, 0.5, shine)
    pictures.append(illum.render(illum.Scene(objects=[illum.Sphere(material=m)]), 160, 160))
    print("shine %.2f: exponent %g" % (shine, 1 / (1 - shine) if shine < 1 else float("inf")))
illum.Image.save(np.hstack(pictures), os.path.join(out, "03_shine_sweep.png"))
