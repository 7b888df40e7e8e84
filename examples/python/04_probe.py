"""The probe: N, w, w_r and −u at a pixel and each term's value there (docs/model.md §1-§2),
drawn back into the scene as unlit arrows, as the viewer draws them."""
import os
import sys

import numpy as np

import illum

out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))

scene = illum.Scene(camera=illum.Camera((6, 2, 3)), lights=[illum.Light((2, 6, 5))],
                    objects=[illum.Sphere(material=illum.Material((0.3, 0.5, 1.0)))])
W, H = 480, 360
p = illum.probe(scene, 250, 150, W, H)
for name in ("P", "N", "w", "w_r", "minus_u", "ambient", "diffuse", "specular", "color"):
    print("%-8s %s" % (name, np.round(getattr(p, name), 4)))
print("rgb     ", p.rgb, "= the rendered pixel", tuple(illum.render(scene, W, H)[150, 250]))

k = 0.8  # the unit vectors, drawn 0.8 long from P
arrows = [illum.Arrow(p.P, p.P + k * v, c) for v, c in (
    (p.N, (0.2, 1, 0.2)), (p.w, (1, 1, 0.2)), (p.w_r, (1, 0.3, 1)), (p.minus_u, (0.2, 1, 1)))]
shown = scene.replace(overlays=arrows + [illum.Line(p.P, scene.lights[0].position, (0.6, 0.6, 0.2))])
illum.render(shown, W, H).save(os.path.join(out, "04_probe.png"))
