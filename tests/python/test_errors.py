"""Bad input raises InputError (a ValueError) located as the command line locates it, or a
TypeError naming the field; never a crash, never half a picture."""
import json

import numpy as np
import pytest

import illum
from conftest import cli, scene_path

BAD_SCENES = {
    "shine.json": '{\n  "objects": [\n    {"shape": "sphere",\n     "material": {"shine": 1.5}}\n  ]\n}\n',
    "key.json": '{"objects": [{"shape": "sphere", "radus": 2}]}',
    "syntax.json": '{"model": "course",\n}',
    "model.json": '{"model": "gouraud"}',
    "mesh.json": '{"objects": [{"shape": "mesh", "file": "missing.obj"}]}',
    "range.json": '{"camera": {"position": [1e19, 0, 0]}}',
    "duplicate.json": '{"model": "course",\n "model": "phong"}',
}


@pytest.mark.parametrize("name", sorted(BAD_SCENES))
def test_scene_file_errors_are_the_command_lines(tmp_path, monkeypatch, name):
    (tmp_path / name).write_text(BAD_SCENES[name])
    monkeypatch.chdir(tmp_path)
    r = cli("render", name, "-o", "out.png", cwd=tmp_path, check=False)
    assert r.returncode == 1
    expected = r.stderr.strip()
    assert expected.startswith("illum: " + name + ":")
    with pytest.raises(illum.InputError) as e:
        illum.Scene(name)
    assert "illum: " + str(e.value) == expected
    assert isinstance(e.value, ValueError) and isinstance(e.value, illum.Error)
    assert not (tmp_path / "out.png").exists()


def test_missing_file_is_located(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = cli("render", "nope.json", "-o", "out.png", check=False)
    with pytest.raises(illum.InputError) as e:
        illum.render("nope.json", 8, 8)
    assert "illum: " + str(e.value) == r.stderr.strip()


def test_json_text_errors_are_located_in_the_text():
    with pytest.raises(illum.InputError) as e:
        illum.Scene('{\n "objects": [{"shape": "sphere",\n   "material": {"shine": 1.5}}]}')
    assert str(e.value) == '<string>:3:26: "shine" must be in [0,1], got 1.5'


def test_dict_errors_name_the_key():
    d = {"objects": [{"shape": "sphere", "material": {"color": [1, 0, 0], "shine": 1.5}}]}
    with pytest.raises(illum.InputError) as e:
        illum.Scene(d)
    assert str(e.value) == ("scene['objects'][0]['material']['shine']: "
                            '"shine" must be in [0,1], got 1.5')
    with pytest.raises(illum.InputError, match=r"^scene\['objects'\]\[0\]\['radus'\]: unknown key"):
        illum.Scene({"objects": [{"shape": "sphere", "radus": 1}]})
    with pytest.raises(illum.InputError, match=r"^scene\['camera'\]\['position'\]\[1\]: "):
        illum.Scene({"camera": {"position": [0, 1e9, 0]}})
    with pytest.raises(illum.InputError, match=r"^scene\['objects'\]\[1\]: object has no \"shape\""):
        illum.Scene({"objects": [{"shape": "cube"}, {}]})
    with pytest.raises(illum.InputError, match=r"^scene\['lights'\]\[0\]\['position'\]\[0\]: nan"):
        illum.Scene({"lights": [{"position": [float("nan"), 0, 0]}]})
    with pytest.raises(TypeError, match=r"scene\['model'\]: expected"):
        illum.Scene({"model": object()})


def test_parts_are_checked_by_the_scene_reader():
    with pytest.raises(illum.InputError) as e:
        illum.Material((1, 0, 0), 0.1, 0.5, 0.5, 1.5)
    assert str(e.value) == 'Material: "shine" must be in [0,1], got 1.5'
    with pytest.raises(illum.InputError, match=r'^Sphere: "radius" must be in \[1e-06,1e\+06\]'):
        illum.Sphere(radius=0)
    with pytest.raises(illum.InputError, match=r'^Camera: camera "position" must differ'):
        illum.Camera((0, 0, 0))
    with pytest.raises(illum.InputError, match=r'^Torus: "minor" \(2\) must be smaller'):
        illum.Torus(major=1, minor=2)
    with pytest.raises(illum.InputError, match=r'^Light: "samples" must be'):
        illum.Light(samples=0)
    with pytest.raises(illum.InputError, match=r'^Mesh: cannot load mesh "missing.obj"'):
        illum.Mesh("missing.obj")
    with pytest.raises(illum.InputError, match=r'^Cube: the object\'s "transform" flattens it'):
        illum.Cube(transform={"matrix": [1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1e-7, 0, 0, 0, 0, 1]})
    m = illum.Material()
    with pytest.raises(illum.InputError):
        m.replace(diff=-0.5)
    assert m.diff == 0.5  # parts are values: unchanged
    with pytest.raises(Exception):
        m.diff = 0.7


def test_wrong_types_are_type_errors_naming_the_field():
    with pytest.raises(TypeError, match="'shine' must be a number, got str 'high'"):
        illum.Material(shine="high")
    with pytest.raises(TypeError, match="'position' must be 3 numbers"):
        illum.Light(position=(1, 2))
    with pytest.raises(TypeError, match="'material' must be an illum.Material"):
        illum.Sphere(material="red")
    with pytest.raises(TypeError, match=r"'ambi' must be a finite number, got inf"):
        illum.Material(ambi=float("inf"))
    with pytest.raises(TypeError, match="'resolution' must be an integer"):
        illum.Sphere(resolution=3.5)
    with pytest.raises(TypeError):
        illum.Scene(42)
    with pytest.raises(TypeError):
        illum.render(illum.Scene(), "wide", 10)
    assert illum.Light(position=np.array([1, 2, 3])).position == (1.0, 2.0, 3.0)


@pytest.mark.parametrize("kwargs,message", [
    (dict(width=0), "width must be in [1, 32768], got 0"),
    (dict(height=40000), "height must be in [1, 32768], got 40000"),
    (dict(renderer="vulkan"), 'renderer must be "cpu" or "gl", got "vulkan"'),
    (dict(model="gouraud"), 'unknown model "gouraud"; expected one of: course, opengl, phong, '
                            'blinn-phong'),
    (dict(components="shiny"), "shiny"),
    (dict(spp=0), "spp must be in [1, 65536], got 0"),
    (dict(shading="flat"), 'shading must be "per-pixel" or "per-vertex", got "flat"'),
    (dict(shading="per-vertex"), 'shading="per-vertex" needs renderer="gl"'),
    (dict(renderer="gl", spp=4), "spp needs the CPU renderer"),
    (dict(width=32768, height=32768), "a picture of 32768x32768 needs about 15360 MiB of memory"),
])
def test_bad_render_arguments_say_which_and_why(kwargs, message):
    args = dict(width=16, height=16)
    args.update(kwargs)
    with pytest.raises(illum.InputError) as e:
        illum.render(illum.Scene(scene_path("sphere.json")), **args)
    assert message in str(e.value)


def test_bad_figure_probe_and_image_arguments():
    with pytest.raises(illum.InputError, match='unknown figure "shiny"; expected one of: shine, '
                                               'falloff'):
        illum.figure("shiny")
    with pytest.raises(illum.InputError, match=r"the pixel \(800, 10\) is outside the 800x600"):
        illum.probe(scene_path("sphere.json"), 800, 10)
    with pytest.raises(illum.InputError, match=r"shape \(height, width, 3\)"):
        illum.to8bit(np.zeros((4, 4)))
    with pytest.raises(illum.InputError, match="uint8, float32 or float64"):
        illum.to8bit(np.zeros((4, 4, 3), np.int32))
    with pytest.raises(illum.InputError, match="cannot"):
        illum.render(scene_path("sphere.json"), 8, 8).save("/nonexistent-folder/x.png")


def test_a_failed_scene_change_keeps_the_scene():
    s = illum.Scene(objects=[illum.Sphere()])
    with pytest.raises(illum.InputError):
        s.replace(model="gouraud")
    with pytest.raises(TypeError, match="unknown key 'shapes'"):
        s.replace(shapes=[])
    assert s.model == "course" and len(s.objects) == 1
    assert json.loads(s.to_json()) == s.to_dict()
