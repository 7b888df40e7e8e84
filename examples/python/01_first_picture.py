"""A scene built in Python, the CPU renderer, a PNG: the README's first picture."""
import os
import sys

import illum

out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))

red = illum.Material((1, 0, 0), 0.1, 0.5, 0.5, 0.8)  # g3x_Material(col, ambi, diff, spec, shine)
scene = illum.Scene(objects=[illum.Sphere((0, 0, 0), 1, red)])  # default camera and light (5,5,5)
img = illum.render(scene, 400, 300)  # a NumPy array (300, 400, 3) of uint8
print(img.shape, img.dtype, "the brightest pixel:", img.max(axis=(0, 1)))
img.save(os.path.join(out, "01_first_picture.png"))
