#!/usr/bin/env python3
"""Writes the seed corpora of tests/fuzz/corpus/<harness>/ and the small mesh files of
tests/fuzz/data/ (which generated scenes reference). Run from anywhere:

    python3 tests/fuzz/make_seeds.py

Deterministic; the files are committed, so this only needs to run again when seeds change.
Seeds: the scenes of scenes/*.json and the JSON literals of the tests (fuzz_scene,
fuzz_scene_gl); meshes of every format written here, plus a few small BSD-licensed models of
Debian's assimp-testmodels when installed (fuzz_mesh; the first byte of a seed picks the
extension); images of every PNG colour type, PNM P1-P6, BMP, TGA, GIF and JPEG (fuzz_image);
choice streams for the generator (fuzz_scene_gen, fuzz_g3x).
"""

import base64
import glob
import hashlib
import json
import os
import re
import shutil
import struct
import subprocess
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CORPUS = os.path.join(HERE, "corpus")
DATA = os.path.join(HERE, "data")
ASSIMP = "/usr/share/assimp/models"
EXTENSIONS = [".obj", ".ply", ".off", ".stl", ".gltf", ".glb"]  # fuzz_mesh.cpp's order


def write(harness, name, data):
    folder = os.path.join(CORPUS, harness)
    os.makedirs(folder, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


# --- meshes ---------------------------------------------------------------------------------

CUBE_OBJ = """# a unit cube with uv and normals
v -0.5 -0.5 -0.5
v 0.5 -0.5 -0.5
v 0.5 0.5 -0.5
v -0.5 0.5 -0.5
v -0.5 -0.5 0.5
v 0.5 -0.5 0.5
v 0.5 0.5 0.5
v -0.5 0.5 0.5
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 -1
vn 0 0 1
vn 0 -1 0
vn 0 1 0
vn -1 0 0
vn 1 0 0
g cube
f 1/1/1 4/4/1 3/3/1 2/2/1
f 5/1/2 6/2/2 7/3/2 8/4/2
f 1/1/3 2/2/3 6/3/3 5/4/3
f 4/1/4 8/2/4 7/3/4 3/4/4
f 1/1/5 5/2/5 8/3/5 4/4/5
f 2/1/6 3/2/6 7/3/6 6/4/6
"""

NEGATIVE_OBJ = """o tri
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
f -4 -3 -2
f -4 -2 -1
l 1 2
p 3
"""

TETRA_OFF = """OFF
# a tetrahedron
4 4 6
0 0 0
1 0 0
0 1 0
0 0 1
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
"""

COFF = """COFF
4 2 0
0 0 0 255 0 0 255
1 0 0 0 255 0 255
1 1 0 0 0 255 255
0 1 0 255 255 255 255
4 0 1 2 3
3 0 2 1
"""

QUAD_PLY = """ply
format ascii 1.0
comment a quad with uv
element vertex 4
property float x
property float y
property float z
property float s
property float t
element face 1
property list uchar int vertex_indices
end_header
0 0 0 0 0
1 0 0 1 0
1 1 0 1 1
0 1 0 0 1
4 0 1 2 3
"""


def ply_binary():
    head = (
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        "element face 1\nproperty list uchar uint vertex_indices\nend_header\n"
    ).encode()
    body = b""
    for v in [(0, 0, 0), (1, 0, 0), (0, 1, 0)]:
        body += struct.pack("<3f3B", *v, 200, 100, 50)
    body += struct.pack("<B3I", 3, 0, 1, 2)
    return head + body


TRIANGLE_STL = """solid triangle
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 0 1 0
    endloop
  endfacet
endsolid triangle
"""


def stl_binary():
    out = b"binary stl seed".ljust(80, b" ") + struct.pack("<I", 2)
    for tri in [((0, 0, 1), (0, 0, 0), (1, 0, 0), (0, 1, 0)), ((0, 0, 1), (1, 0, 0), (1, 1, 0), (0, 1, 0))]:
        out += struct.pack("<12fH", *(c for v in tri for c in v), 0)
    return out


def gltf_parts():
    """A one-triangle glTF 2.0: positions, normals, uv, indices in one buffer."""
    pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    nor = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)
    uv = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
    idx = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    buf = pos + nor + uv + idx
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "translation": [0, 0, 0.5]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "mode": 4}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 36},
            {"buffer": 0, "byteOffset": 72, "byteLength": 24},
            {"buffer": 0, "byteOffset": 96, "byteLength": 6},
        ],
        "buffers": [{"byteLength": len(buf)}],
    }
    return doc, buf


def gltf_embedded():
    doc, buf = gltf_parts()
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(buf).decode()
    return json.dumps(doc, separators=(",", ":"))


def glb():
    doc, buf = gltf_parts()
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    buf += b"\0" * (-len(buf) % 4)
    body = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(buf), b"BIN\0") + buf
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def meshes():
    files = {
        "cube.obj": CUBE_OBJ,
        "negative_indices.obj": NEGATIVE_OBJ,
        "tetra.off": TETRA_OFF,
        "colour.off": COFF,
        "quad.ply": QUAD_PLY,
        "binary.ply": ply_binary(),
        "triangle.stl": TRIANGLE_STL,
        "binary.stl": stl_binary(),
        "triangle.gltf": gltf_embedded(),
        "triangle.glb": glb(),
    }
    os.makedirs(DATA, exist_ok=True)
    for name in ["cube.obj", "tetra.off", "quad.ply", "triangle.stl", "triangle.gltf"]:
        data = files[name]
        with open(os.path.join(DATA, name), "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
    for name, data in files.items():
        ext = os.path.splitext(name)[1]
        if isinstance(data, str):
            data = data.encode()
        write("fuzz_mesh", name, bytes([EXTENSIONS.index(ext)]) + data)
    # Small models of assimp's test suite (BSD-3-Clause, Debian's assimp-testmodels).
    for rel in ["OBJ/box.obj", "OBJ/number_formats.obj", "OBJ/testmixed.obj",
                "OBJ/cube_with_vertexcolors.obj", "OFF/Cube.off", "OFF/invalid.off",
                "PLY/cube.ply", "PLY/cube_binary.ply", "PLY/cube_uv.ply", "PLY/float-color.ply",
                "STL/triangle_with_two_solids.stl",
                "glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb",
                "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
                "glTF2/RecursiveNodes/RecursiveNodes.gltf"]:
        path = os.path.join(ASSIMP, rel)
        if not os.path.isfile(path) or os.path.getsize(path) > 4096:
            continue
        ext = os.path.splitext(path)[1].lower()
        with open(path, "rb") as f:
            write("fuzz_mesh", "assimp_" + os.path.basename(path).lower(),
                  bytes([EXTENSIONS.index(ext)]) + f.read())


# --- images ---------------------------------------------------------------------------------

def png(width, height, colour_type, depth, rows, palette=None, interlace=0):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    raw = b"".join(b"\0" + r for r in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, colour_type, 0, 0, interlace))
    if palette:
        out += chunk(b"PLTE", palette)
    return out + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def images():
    w, h = 4, 3
    rgb_rows = [bytes(c for x in range(w) for c in (x * 60, y * 80, 128)) for y in range(h)]
    write("fuzz_image", "rgb8.png", png(w, h, 2, 8, rgb_rows))
    write("fuzz_image", "grey8.png", png(w, h, 0, 8, [bytes(range(y * 10, y * 10 + w)) for y in range(h)]))
    write("fuzz_image", "grey1.png", png(8, 2, 0, 1, [b"\xa5", b"\x5a"]))
    write("fuzz_image", "grey_alpha.png", png(2, 2, 4, 8, [b"\x10\xff\x20\x80", b"\x30\x00\x40\xff"]))
    write("fuzz_image", "rgba16.png", png(2, 1, 6, 16, [b"\xff\xff\x00\x00\x80\x00\xff\xff" * 2]))
    write("fuzz_image", "palette.png", png(4, 1, 3, 2, [b"\x1b"], palette=b"\xff\x00\x00\x00\xff\x00\x00\x00\xff\xff\xff\xff"))
    write("fuzz_image", "interlaced.png", png(3, 3, 2, 8, [b"\x80" * 9] * 3, interlace=1))
    write("fuzz_image", "p1.pbm", "P1\n# bits\n4 2\n0 1 0 1\n1 0 1 0\n")
    write("fuzz_image", "p2.pgm", "P2\n3 2\n255\n0 128 255\n255 128 0\n")
    write("fuzz_image", "p3.ppm", "P3\n2 2\n15\n15 0 0  0 15 0\n0 0 15  15 15 15\n")
    write("fuzz_image", "p4.pbm", b"P4\n9 2\n\xa5\x80\x5a\x00")
    write("fuzz_image", "p5.pgm", b"P5\n3 2\n255\n\x00\x80\xff\xff\x80\x00")
    write("fuzz_image", "p6.ppm", b"P6\n2 2\n255\n" + bytes(range(12)))
    write("fuzz_image", "p6_16x16.ppm", b"P6\n# MPEG size\n16 17\n255\n" + bytes(16 * 17 * 3))
    # BMP, 24 bits, 2x2 (rows padded to 4 bytes, bottom up).
    pixels = (b"\x00\x00\xff\x00\xff\x00" + b"\0\0") + (b"\xff\x00\x00\xff\xff\xff" + b"\0\0")
    bmp = b"BM" + struct.pack("<IHHI", 54 + len(pixels), 0, 0, 54) + struct.pack(
        "<IiiHHIIiiII", 40, 2, 2, 1, 24, 0, len(pixels), 2835, 2835, 0, 0) + pixels
    write("fuzz_image", "rgb24.bmp", bmp)
    # TGA, uncompressed 24 bits, 2x1.
    write("fuzz_image", "rgb24.tga", struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, 2, 1, 24, 0) + b"\x00\x00\xff\x00\xff\x00")
    # GIF 1x1 (a minimal valid one).
    write("fuzz_image", "one.gif", base64.b64decode("R0lGODlhAQABAIAAAP///wAAACH5BAEAAAAALAAAAAABAAEAAAICRAEAOw=="))
    # The project's own small textures, and a JPEG made by ImageMagick when it is there.
    for p in glob.glob(os.path.join(ROOT, "scenes", "textures", "*.png")):
        if os.path.getsize(p) <= 4096:
            shutil.copy(p, os.path.join(CORPUS, "fuzz_image", "texture_" + os.path.basename(p)))
    jpg = os.path.join(CORPUS, "fuzz_image", "small.jpg")
    if not os.path.exists(jpg) and shutil.which("convert"):
        subprocess.run(["convert", "-size", "8x8", "gradient:red-blue", "-quality", "60", jpg], check=False)
        subprocess.run(["convert", "-size", "8x8", "gradient:green-white", "-interlace", "JPEG",
                        os.path.join(CORPUS, "fuzz_image", "progressive.jpg")], check=False)


# --- scenes ---------------------------------------------------------------------------------

def test_literals():
    """The JSON literals R"(...)" of the tests that are scenes or objects of scenes."""
    out = []
    for path in sorted(glob.glob(os.path.join(ROOT, "tests", "**", "*.cpp"), recursive=True)):
        if os.sep + "fuzz" + os.sep in path:
            continue
        text = open(path, encoding="utf-8").read()
        for m in re.finditer(r'R"\((\{.*?)\)"', text, re.S):
            lit = m.group(1)
            try:
                doc = json.loads(lit)
            except ValueError:
                out.append(lit)  # an invalid scene of an error test: a seed for the reader too
                continue
            if isinstance(doc, dict) and "shape" in doc:
                lit = '{"objects": [' + lit + "]}"
            out.append(lit)
    return out


def scenes():
    for p in sorted(glob.glob(os.path.join(ROOT, "scenes", "*.json"))):
        data = open(p, "rb").read()
        write("fuzz_scene", os.path.basename(p), data)
        write("fuzz_scene_gl", os.path.basename(p), data)
    seen = set()
    for lit in test_literals():
        if len(lit) > 4096 or lit in seen:
            continue
        seen.add(lit)
        name = "test_" + hashlib.sha1(lit.encode()).hexdigest()[:12] + ".json"
        write("fuzz_scene", name, lit)
    # A scene of every shape, with a mesh object of each format of tests/fuzz/data/.
    every = {"camera": {"position": [4, -6, 3], "target": [0, 0, 0.5]},
             "lights": [{"position": [3, -2, 5], "radius": 0.2, "samples": 4}],
             "raytrace": {"shadows": True, "depth": 3, "samples": 2},
             "objects": [{"shape": s, "center": [i - 3, 0, 0]} for i, s in
                         enumerate(["sphere", "cube", "cylinder", "cone", "torus", "plane"])] +
                        [{"shape": "mesh", "file": "../tests/fuzz/data/" + f}
                         for f in ["cube.obj", "tetra.off", "quad.ply", "triangle.stl", "triangle.gltf"]],
             "overlays": [{"type": "axes"}, {"type": "point", "position": [0, 0, 2]}]}
    text = json.dumps(every, indent=1)
    write("fuzz_scene", "every_shape.json", text)
    write("fuzz_scene_gl", "every_shape.json", text)
    # The CPU renderer's regressions (the reproducers) are seeds of the GL harness.
    for p in sorted(glob.glob(os.path.join(HERE, "regressions", "fuzz_scene", "*.json"))):
        write("fuzz_scene_gl", os.path.basename(p), open(p, "rb").read())


def choices():
    """Choice streams for the generators: a few fixed byte patterns and seeded random ones."""
    state = 12345

    def rand_bytes(n):
        nonlocal state
        out = bytearray()
        for _ in range(n):
            state = (state * 1103515245 + 12345) & 0x7FFFFFFF
            out.append(state >> 16 & 0xFF)
        return bytes(out)

    for harness, count, size in [("fuzz_scene_gen", 24, 256), ("fuzz_scene_gl", 8, 256), ("fuzz_g3x", 16, 128)]:
        write(harness, "zeros", bytes(64))
        write(harness, "ones", b"\x01" * 64)
        write(harness, "ramp", bytes(range(256)))
        for i in range(count):
            data = rand_bytes(size)
            if harness == "fuzz_scene_gl" and data[:1] == b"{":
                data = b"\0" + data
            write(harness, "random_%02d" % i, data)


if __name__ == "__main__":
    meshes()
    images()
    scenes()
    choices()
