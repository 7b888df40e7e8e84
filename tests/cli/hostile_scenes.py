"""Random valid-looking scenes with boundary values in every numeric field (issue 11), for the
hostile-input sweep of tests/cli/hostile.sh and for fuzzing seeds.

    python3 hostile_scenes.py COUNT SEED FOLDER

writes FOLDER/scene-NNN.json (and the small mesh file they may use). Most values are ordinary,
so that many scenes are accepted and rendered; the others sit at the boundaries: ±0, denormals,
1e-38, 1e-30, 1e-6, 1e6 and beyond, 1e20, 3e38."""
import json
import os
import random
import sys

BOUNDARY = [0.0, -0.0, 5e-324, 1e-45, 1e-38, 1e-30, 1e-7, 1e-6, 1e-3, 0.5, 1.0, 2.0, 179.0, 180.0,
            999999.0, 1e6, 1.0000001e6, 1e7, 1e18, 1.9e18, 1e20, 3e38, -1e-30, -1.0, -1e6, -1e20, -3e38]


RATE = [0.1]  # the share of boundary values, drawn per scene


def number(r, ordinary=(-3.0, 3.0)):
    if r.random() >= RATE[0]:
        return round(r.uniform(*ordinary), 3)
    return r.choice(BOUNDARY)


def unit(r):
    return number(r, (0.0, 1.0))


def vec(r, ordinary=(-3.0, 3.0)):
    return [number(r, ordinary) for _ in range(3)]


def material(r):
    m = {}
    for k in ("ambi", "diff", "spec", "shine", "alpha", "reflection", "transparency"):
        if r.random() < 0.4:
            m[k] = unit(r)
    if r.random() < 0.3:
        m["color"] = [unit(r) for _ in range(3)]
    if r.random() < 0.2:
        m["ior"] = number(r, (0.5, 2.5))
    if r.random() < 0.1:
        m["bump"] = {"waves": number(r, (1, 20)), "scale": number(r, (-1, 1))}
    if r.random() < 0.1:
        m["texture"] = {"checker": {"scale": number(r, (1, 20))}}
    return m


def transform(r):
    steps = []
    for _ in range(r.randint(1, 3)):
        kind = r.choice(["translate", "rotate", "scale", "matrix"])
        if kind == "translate":
            steps.append({"translate": vec(r)})
        elif kind == "rotate":
            steps.append({"rotate": [number(r, (-360, 360))] + vec(r)})
        elif kind == "scale":
            steps.append({"scale": number(r, (0.2, 3)) if r.random() < 0.5 else vec(r, (0.2, 3))})
        else:
            m = [number(r, (-2, 2)) if r.random() < 0.3 else v for v in [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]]
            steps.append({"matrix": m + [0, 0, 0, 1]})
    return steps if len(steps) > 1 or r.random() < 0.5 else steps[0]


def obj(r):
    shape = r.choice(["sphere", "cube", "cylinder", "cone", "torus", "plane", "mesh"])
    o = {"shape": shape}
    if shape == "mesh":
        o["file"] = "tri.obj"
    else:
        if r.random() < 0.5:
            o["center"] = vec(r)
        keys = {"sphere": ["radius"], "cube": ["size"], "plane": ["size"], "cylinder": ["radius", "height"],
                "cone": ["radius", "height"], "torus": ["major", "minor"]}[shape]
        for k in keys:
            if r.random() < 0.6:
                o[k] = number(r, (0.1, 2))
        if r.random() < 0.2:
            o["resolution"] = r.choice([1, 3, 4, 8, 16, 33])
    if r.random() < 0.5:
        o["material"] = material(r)
    if r.random() < 0.4:
        o["transform"] = transform(r)
    return o


def scene(r):
    s = {}
    cam = {}
    if r.random() < 0.5:
        cam["position"] = vec(r, (-8, 8))
    elif r.random() < 0.5:
        for k in ("theta", "phi", "dist"):
            if r.random() < 0.6:
                cam[k] = number(r, (0.2, 10))
    for k, rng in (("target", None), ("fovy", (10, 90)), ("near", (0.1, 2)), ("far", (20, 200)), ("up", None)):
        if r.random() < 0.3:
            cam[k] = vec(r) if rng is None else number(r, rng)
    if cam:
        s["camera"] = cam
    if r.random() < 0.7:
        lights = []
        for _ in range(r.randint(0, 3)):
            l = {}
            if r.random() < 0.7:
                l["position"] = vec(r, (-8, 8))
            for k in ("ambient", "diffuse", "specular"):
                if r.random() < 0.2:
                    l[k] = vec(r, (0, 1))
            if r.random() < 0.2:
                l["intensity"] = number(r, (0, 2))
            if r.random() < 0.2:
                l["radius"] = number(r, (0, 1))
                l["samples"] = r.choice([1, 2, 4])
            lights.append(l)
        s["lights"] = lights
    s["model"] = r.choice(["course", "opengl", "phong", "blinn-phong"])
    s["objects"] = [obj(r) for _ in range(r.randint(0, 4))]
    if r.random() < 0.3:
        overlays = []
        for _ in range(r.randint(1, 3)):
            t = r.choice(["line", "arrow", "point", "axes"])
            if t in ("line", "arrow"):
                overlays.append({"type": t, "from": vec(r), "to": vec(r)})
            elif t == "point":
                overlays.append({"type": t, "position": vec(r)})
            else:
                overlays.append({"type": t, "origin": vec(r), "length": number(r, (0.5, 2))})
        s["overlays"] = overlays
    if r.random() < 0.4:
        s["raytrace"] = {"shadows": r.random() < 0.5, "depth": r.choice([0, 1, 5, 20]),
                         "samples": r.choice([1, 2, 4])}
    return s


def main():
    count, seed, folder = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "tri.obj"), "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    r = random.Random(seed)
    for i in range(count):
        RATE[0] = r.choice([0.0, 0.02, 0.05, 0.2, 0.5])
        with open(os.path.join(folder, "scene-%03d.json" % i), "w") as f:
            json.dump(scene(r), f)
    print(folder)


if __name__ == "__main__":
    main()
