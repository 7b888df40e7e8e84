"""The highlight's falloff measured on a rendered picture against the formula: along a row of
a specular-only render, the probe gives −u·w_r = cos α at each pixel, and the linear value
there is spec × shine × (cos α)^(1/(1−shine)) (docs/model.md §2). Plotted with matplotlib."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import illum  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))

W, H = 400, 300
fig, ax = plt.subplots(figsize=(6, 3.6), dpi=100)
alpha = np.linspace(0, 90, 200)
for shine, color in ((0.2, "tab:blue"), (0.5, "tab:green"), (0.8, "tab:orange"), (0.99, "tab:red")):
    m = illum.Material((1, 1, 1), 0.1, 0.5, 0.5, shine)
    scene = illum.Scene(objects=[illum.Sphere(material=m)])
    img = illum.render(scene, W, H, components="specular", linear=True)
    measured = []
    for x in range(0, W, 4):
        p = illum.probe(scene, x, H // 2, W, H)
        if p is not None:
            cos_a = float(np.dot(p.minus_u, p.w_r))
            if cos_a > 0:
                measured.append((np.degrees(np.arccos(min(cos_a, 1))), img[H // 2, x, 0] / (0.5 * shine)))
    a, v = np.array(measured).T
    ax.plot(alpha, np.cos(np.radians(alpha)) ** (1 / (1 - shine)), color=color,
            label="shine %g" % shine)
    ax.plot(a, v, "o", color=color, markersize=3)
ax.set_xlabel("α = angle between −u and w_r (degrees)")
ax.set_ylabel("(cos α)^(1/(1−shine))")
ax.set_title("lines: the formula; dots: the rendered pixels")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "06_falloff.png"))
