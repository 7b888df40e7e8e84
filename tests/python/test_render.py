"""illum.render, figure and decompose give the arrays of the command line's PNG files, pixel
for pixel, without copying the renderer's picture."""
import glob
import json
import os

import numpy as np
import pytest

import illum
from conftest import cli, read_png, scene_path

W, H = 160, 120
SCENES = sorted(os.path.basename(p) for p in glob.glob(scene_path("*.json")))


def cli_png(tmp_path, *args):
    out = tmp_path / "cli.png"
    cli(*args, "-o", out, "-q")
    return read_png(out)


def assert_same(a, b):
    assert a.shape == b.shape and a.dtype == b.dtype
    diff = np.argwhere(np.any(a != b, axis=2))
    assert len(diff) == 0, "%d pixels differ, first at (x, y) = %s: %s vs %s" % (
        len(diff), tuple(diff[0][::-1]), a[tuple(diff[0])], b[tuple(diff[0])])


@pytest.mark.parametrize("name", SCENES)
def test_every_scene_equals_illum_render(tmp_path, name):
    path = scene_path(name)
    expected = cli_png(tmp_path, "render", path, "--width", W, "--height", H)
    assert_same(illum.render(illum.Scene(path), W, H), expected)


@pytest.mark.parametrize("model", illum.MODELS)
def test_models_equal_illum_render(tmp_path, model):
    path = scene_path("two-lights.json")
    expected = cli_png(tmp_path, "render", path, "--width", W, "--height", H, "--model", model)
    assert_same(illum.render(path, W, H, model=model), expected)


@pytest.mark.parametrize("components", ["ambient", "diffuse", "specular", "ambient,specular"])
def test_components_equal_illum_render(tmp_path, components):
    path = scene_path("primitives.json")
    expected = cli_png(tmp_path, "render", path, "--width", W, "--height", H,
                       "--components", components)
    assert_same(illum.render(path, W, H, components=components), expected)
    assert_same(illum.render(path, W, H, components=components.split(",")), expected)


def test_spp_and_srgb_equal_illum_render(tmp_path):
    path = scene_path("mirrors.json")
    expected = cli_png(tmp_path, "render", path, "--width", W, "--height", H, "--spp", 4)
    assert_same(illum.render(path, W, H, spp=4), expected)
    expected = cli_png(tmp_path, "render", scene_path("sphere.json"), "--width", W, "--height", H,
                       "--srgb")
    assert_same(illum.render(scene_path("sphere.json"), W, H, srgb=True), expected)


def test_scene_built_in_code_equals_its_file(tmp_path):
    red = illum.Material((1, 0, 0), 0.1, 0.5, 0.5, 0.8)
    scene = illum.Scene(
        camera=illum.Camera((6, 3, 4), fovy=35),
        lights=[illum.Light((5, 5, 5)), illum.Light((-4, 2, 3), specular=(0.2, 0.4, 1))],
        objects=[illum.Sphere((0, 0, 0.5), 1, red),
                 illum.Cube((2, -1, 0.5), 1, illum.Material((0.2, 0.6, 1), shine=0.5),
                            transform={"rotate": [30, 0, 0, 1]}),
                 illum.Torus((-1.5, 1.5, 0.3), 0.8, 0.25, illum.Material((1, 0.8, 0.2))),
                 illum.Plane(size=12, material=illum.Material((0.8, 0.8, 0.8), spec=0))],
        overlays=[illum.Axes(length=1.5), illum.Arrow((0, 0, 1.5), (0, 0, 2.5), (0.2, 1, 0.2))])
    path = tmp_path / "scene.json"
    path.write_text(scene.to_json())
    expected = cli_png(tmp_path, "render", path, "--width", W, "--height", H)
    assert_same(illum.render(scene, W, H), expected)
    assert_same(illum.render(scene.to_dict(), W, H), expected)
    assert_same(illum.render(json.dumps(scene.to_dict()), W, H), expected)


@pytest.mark.parametrize("shading", ["per-pixel", "per-vertex"])
@pytest.mark.parametrize("name", ["sphere.json", "primitives.json", "overlays.json"])
def test_gl_renderer_equals_illum_render(tmp_path, gl_available, name, shading):
    if not gl_available:
        pytest.skip("no OpenGL context here (illum render --renderer gl fails)")
    path = scene_path(name)
    expected = cli_png(tmp_path, "render", path, "--width", W, "--height", H, "--renderer", "gl",
                       "--shading", shading)
    assert_same(illum.render(path, W, H, renderer="gl", shading=shading), expected)


@pytest.mark.parametrize("name,size", [("shine", (400, 150)), ("falloff", (300, 200))])
def test_figures_equal_illum_figure(tmp_path, name, size):
    expected = cli_png(tmp_path, "figure", name, "--width", size[0], "--height", size[1])
    assert_same(illum.figure(name, *size), expected)


def test_decompose_equals_illum_decompose(tmp_path):
    path = scene_path("decompose.json")
    expected = cli_png(tmp_path, "decompose", path, "--width", W, "--height", H)
    assert_same(illum.decompose(path, W, H), expected)
    expected = cli_png(tmp_path, "decompose", path, "--width", W, "--height", H, "--model",
                       "phong")
    assert_same(illum.decompose(path, W, H, model="phong"), expected)


def test_the_array_is_the_renderers_buffer():
    scene = illum.Scene(scene_path("sphere.json"))
    for linear, dtype in ((False, np.uint8), (True, np.float32)):
        img = illum.render(scene, 64, 48, linear=linear)
        assert isinstance(img, np.ndarray) and isinstance(img, illum.Image)
        assert img.shape == (48, 64, 3) and img.dtype == dtype and img.flags.c_contiguous
        # The Image is a view of the module's array, whose memory a capsule owns: the C++
        # picture itself, not a copy of it.
        assert img.base is not None and not img.flags.owndata
        assert type(img.base.base).__name__ == "PyCapsule"
    a, b = illum.render(scene, 64, 48), illum.render(scene, 64, 48)
    assert not np.shares_memory(a, b)


def test_linear_floats_round_to_the_bytes():
    path = scene_path("two-lights.json")
    lin = illum.render(path, W, H, linear=True)
    assert lin.dtype == np.float32 and lin.max() > 0
    assert_same(illum.to8bit(lin), illum.render(path, W, H))
    assert_same(illum.to8bit(lin, srgb=True), illum.render(path, W, H, srgb=True))
    # model.md §7: clamp, then round to nearest, halves up.
    v = np.array([[[-1, 0, 0.5 / 255], [1.5 / 255, 0.5, 2]]], np.float32)
    assert illum.to8bit(v).tolist() == [[[0, 0, 1], [2, 128, 255]]]


def test_images_show_themselves_as_png(tmp_path):
    img = illum.render(scene_path("sphere.json"), W, H)
    png = img._repr_png_()
    assert png.startswith(b"\x89PNG\r\n\x1a\n")
    (tmp_path / "repr.png").write_bytes(png)
    assert_same(read_png(tmp_path / "repr.png"), img)
    img.save(tmp_path / "saved.png")
    assert_same(read_png(tmp_path / "saved.png"), img)
    lin = illum.render(scene_path("sphere.json"), W, H, linear=True)
    (tmp_path / "lin.png").write_bytes(lin._repr_png_())
    assert_same(read_png(tmp_path / "lin.png"), img)
    scene_png = illum.Scene(scene_path("sphere.json"))._repr_png_()
    (tmp_path / "scene.png").write_bytes(scene_png)
    assert read_png(tmp_path / "scene.png").shape == (240, 320, 3)
    # Only whole pictures are Images: a channel or a number is a plain array or number.
    assert type(img[..., 0]) is np.ndarray and not isinstance(img.mean(), np.ndarray)
    assert isinstance(img[10:20, 5:50], illum.Image)


@pytest.mark.parametrize("name", SCENES)
def test_a_scene_read_back_into_parts_renders_the_same(tmp_path, monkeypatch, name):
    # Every scene file read back as parts (file names made to hold from any folder) and built
    # again from them, elsewhere, draws the same picture.
    scene = illum.Scene(scene_path(name))
    monkeypatch.chdir(tmp_path)
    again = illum.Scene(camera=scene.camera, lights=scene.lights, model=scene.model,
                        background=scene.background, ambient=scene.ambient,
                        objects=scene.objects, overlays=scene.overlays, raytrace=scene.raytrace)
    assert_same(illum.render(again, W, H), illum.render(scene, W, H))
