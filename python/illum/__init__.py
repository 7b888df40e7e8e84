"""illum: the classic illumination models (ambient, Lambert, the course's Phong), exactly as
the course defines them, in Python. The pictures are those of the `illum` command: the same
C++ library draws them (docs/python.md).

    import illum
    scene = illum.Scene(objects=[illum.Sphere(material=illum.Material((1, 0, 0), 0.1, 0.5, 0.5, 0.8))])
    img = illum.render(scene, 400, 300)          # a NumPy array (300, 400, 3) of uint8
    p = illum.probe(scene, 200, 150, 400, 300)   # N, w, w_r, -u and the terms at that pixel

Scenes come from a dict, JSON text or a file in the scene format (docs/scene-format.md), or
are built from parts: Material, Light, Camera, Raytrace, the shapes Sphere, Cube, Plane,
Cylinder, Cone, Torus, Mesh, and the overlays Line, Arrow, Point, Axes. Bad input raises
InputError (a ValueError) saying where, as the command line does."""

import copy
import json
import os
from collections.abc import Mapping

from . import _document, _illum
from ._illum import BackendError, Error, IllumWarning, InputError, LightProbe, Probe, has_gl
from ._image import Image, picture
from ._parts import (Arrow, Axes, Camera, Cone, Cube, Cylinder, Light, Line, Material, Mesh,
                     Plane, Point, Raytrace, Sphere, Torus, overlay_from_dict, shape_from_dict)
from . import _parts

__version__ = _illum.__version__

for _c in (Image, Material, Light, Camera, Raytrace, Sphere, Cube, Plane, Cylinder, Cone, Torus,
           Mesh, Line, Arrow, Point, Axes, Probe, LightProbe):
    try:
        _c.__module__ = "illum"  # the public name, in reprs and help()
    except (AttributeError, TypeError):
        pass

__all__ = [
    "Scene", "render", "probe", "figure", "decompose", "to8bit", "Image",
    "Material", "Light", "Camera", "Raytrace",
    "Sphere", "Cube", "Plane", "Cylinder", "Cone", "Torus", "Mesh",
    "Line", "Arrow", "Point", "Axes",
    "Probe", "LightProbe", "Error", "InputError", "BackendError", "IllumWarning",
    "MODELS", "COMPONENTS", "has_gl",
]

#: The illumination models (docs/model.md §2, §3).
MODELS = ("course", "opengl", "phong", "blinn-phong")
#: The terms of a model, for `components` (docs/model.md §2).
COMPONENTS = ("ambient", "diffuse", "specular")

_PARTS = ("camera", "lights", "model", "background", "ambient", "objects", "overlays", "raytrace")
_FILE_KEYS = ("file", "texture", "normal_map", "image")


def _resolved(d, base_dir):
    """A document element with the relative file names it holds resolved against base_dir."""
    if isinstance(d, dict):
        out = {}
        for k, v in d.items():
            if k in _FILE_KEYS and isinstance(v, str) and v and not os.path.isabs(v):
                out[k] = os.path.normpath(os.path.join(base_dir, v))
            else:
                out[k] = _resolved(v, base_dir)
        return out
    if isinstance(d, list):
        return [_resolved(x, base_dir) for x in d]
    return d


class Scene:
    """A scene: camera, lights, model, background, ambient light, objects, overlays and the
    ray tracer's settings (docs/scene-format.md), read by illum's C++ reader.

    Scene()                      the scene {}: the default camera and light, no objects
    Scene("scene.json")          a scene file (a str or os.PathLike), as `illum render` reads it
    Scene('{"objects": [...]}')  JSON text (a str starting with '{')
    Scene({"objects": [...]})    a dict in the scene format
    Scene(objects=[illum.Sphere()], lights=[illum.Light((0, 5, 5))], model="phong")

    Keywords given with a source replace its keys. Mesh and image files named by a dict or
    JSON text are relative to base_dir (default the working folder), by a file to its folder.
    Errors are InputError, located as the command line locates them ('scene.json:12:5: ...',
    '<string>:3:9: ...'), or, for a dict and parts, by their place in it
    ("scene['objects'][0]['material']['shine']: ..."). A Scene is a value: replace() makes a
    changed copy. In Jupyter a Scene shows itself as a small picture."""

    def __init__(self, source=None, *, camera=None, lights=None, model=None, background=None,
                 ambient=None, objects=None, overlays=None, raytrace=None, base_dir=None):
        self._doc = None  # the document (a dict), read from the file or text when first asked
        self._text = None
        self._path = None
        self._base_dir = os.fspath(base_dir) if base_dir is not None else "."
        if isinstance(source, Scene):
            self._native, self._doc, self._text = source._native, source._doc, source._text
            self._path, self._base_dir = source._path, source._base_dir
        elif source is None:
            self._doc = {}
        elif isinstance(source, Mapping):
            self._doc = copy.deepcopy(dict(source))
        elif isinstance(source, str) and source.lstrip().startswith("{"):
            self._text = source
            self._native = _illum.parse_scene(source, "<string>", self._base_dir)
        elif isinstance(source, (str, os.PathLike)):
            self._path = os.fspath(source)
            self._native = _illum.load_scene(self._path)
            self._base_dir = os.path.dirname(self._path) or "."
        else:
            raise TypeError("Scene(source): expected a dict, JSON text, a file name or a Scene, "
                            "got %s" % type(source).__name__)
        given = dict(camera=camera, lights=lights, model=model, background=background,
                     ambient=ambient, objects=objects, overlays=overlays, raytrace=raytrace)
        changes = {k: v for k, v in given.items() if v is not None}
        if changes or self._doc is not None and not isinstance(source, Scene):
            doc = dict(self.to_dict(), **{k: _parts._plain(v) for k, v in changes.items()})
            self._native = _document.parse(doc, self._base_dir)
            self._doc, self._text, self._path = doc, None, None

    # --- the document and its parts ------------------------------------------------------

    def to_dict(self) -> dict:
        """The scene as a dict in the scene format (a copy)."""
        if self._doc is None:
            if self._text is None:
                with open(self._path, encoding="utf-8-sig") as f:
                    self._text = f.read()
            self._doc = json.loads(self._text)
        return copy.deepcopy(self._doc)

    def to_json(self, indent=2) -> str:
        """The scene as JSON text in the scene format."""
        return json.dumps(self.to_dict(), indent=indent)

    def replace(self, **changes) -> "Scene":
        """A copy with some keys replaced (camera=, lights=, model=, objects=, ...), read again."""
        unknown = [k for k in changes if k not in _PARTS]
        if unknown:
            raise TypeError("Scene.replace(): unknown key %r; expected one of: %s"
                            % (unknown[0], ", ".join(_PARTS)))
        return Scene(self, **changes)

    def _part(self, key):
        d = self._doc if self._doc is not None else self.to_dict()
        return d.get(key)

    def _read_back(self, make, value):
        if self._base_dir != ".":  # the files it names, as paths that hold anywhere
            value = _resolved(value, self._base_dir)
        return _parts.reading_back(make, value)

    @property
    def camera(self) -> Camera:
        """The camera (a Camera)."""
        return self._read_back(Camera.from_dict, self._part("camera") or {})

    @property
    def lights(self) -> tuple:
        """The lights (Light values; the default scene has one)."""
        v = self._part("lights")
        if v is None:
            return (Light(),)
        return tuple(self._read_back(Light.from_dict, x) for x in v)

    @property
    def model(self) -> str:
        """The illumination model: course, opengl, phong or blinn-phong."""
        return self._part("model") or "course"

    @property
    def background(self) -> tuple:
        """The colour of pixels that hit nothing."""
        return tuple(float(x) for x in (self._part("background") or (0, 0, 0)))

    @property
    def ambient(self) -> tuple:
        """The scene's ambient light (course, phong and blinn-phong models)."""
        v = self._part("ambient")
        return tuple(float(x) for x in (v if v is not None else (1, 1, 1)))

    @property
    def objects(self) -> tuple:
        """The objects, as shape parts (Sphere, Cube, ..., Mesh)."""
        return tuple(self._read_back(shape_from_dict, x) for x in self._part("objects") or ())

    @property
    def overlays(self) -> tuple:
        """The overlays (Line, Arrow, Point, Axes)."""
        return tuple(self._read_back(overlay_from_dict, x) for x in self._part("overlays") or ())

    @property
    def raytrace(self) -> Raytrace:
        """The ray tracer's settings."""
        return self._read_back(Raytrace.from_dict, self._part("raytrace") or {})

    @property
    def source_files(self) -> tuple:
        """The files the scene was read from: the scene file, its meshes and images."""
        return self._native.source_files

    # --- pictures ------------------------------------------------------------------------

    def render(self, width=800, height=600, **options) -> Image:
        """illum.render(self, width, height, **options)."""
        return render(self, width, height, **options)

    def probe(self, x, y, width=800, height=600, **options):
        """illum.probe(self, x, y, width, height, **options)."""
        return probe(self, x, y, width, height, **options)

    def _repr_png_(self):
        return render(self, 320, 240).to_png()

    def __repr__(self):
        names = self._native.object_names
        where = " from %r" % self._path if self._path else ""
        return "<illum.Scene%s: %d object%s%s>" % (
            where, len(names), "" if len(names) == 1 else "s",
            (" (" + ", ".join(names[:6]) + (", ..." if len(names) > 6 else "") + ")") if names
            else "")


def _scene(scene):
    if isinstance(scene, Scene):
        return scene._native
    return Scene(scene)._native


def _components(components):
    if components is None:
        return "all"
    if isinstance(components, str):
        return components
    try:
        return ",".join(components)
    except TypeError:
        raise TypeError("components: expected 'all', 'ambient,diffuse' or a list of names, got %r"
                        % (components,)) from None


def render(scene, width=800, height=600, *, renderer="cpu", model=None, components=None,
           spp=None, linear=False, shading="per-pixel", srgb=False, max_memory=4096) -> Image:
    """The picture of a scene as an Image, a NumPy array (height, width, 3), row 0 at the top.

    scene: a Scene (or what Scene() takes: a dict, JSON text, a file name).
    width, height: in pixels, 1 to 32768 (default 800 x 600, as `illum render`).
    renderer: "cpu", the exact reference (ray casting; with the scene's raytrace settings a
        Whitted ray tracer), or "gl", the OpenGL 3.3 renderer, headless (EGL).
    model: "course", "opengl", "phong" or "blinn-phong" instead of the scene's (default None).
    components: the terms kept: "ambient,diffuse", ["specular"], ... (default all three).
    spp: samples per pixel, stratified and jittered (CPU renderer; default the scene's).
    linear: False (default): uint8 as the PNG files of `illum render` (clamp, round); True:
        the linear float32 values, unclamped at one sample per pixel.
    shading: "per-pixel" (default) or "per-vertex" (Gouraud, with renderer="gl").
    srgb: apply the sRGB curve before rounding (default off: values as computed).
    max_memory: MiB the picture may take (default 4096, as --max-memory).

    The array is the renderer's own buffer, not a copy. The GIL is released while the renderer
    works, and Ctrl-C (KeyboardInterrupt, or any exception a signal handler raises) stops it
    within a tile: nothing is returned then. Raises InputError for bad arguments."""
    return picture(_illum.render(_scene(scene), width, height, renderer, model,
                                 _components(components), spp, linear, shading, srgb, max_memory))


def probe(scene, x, y, width=800, height=600, *, model=None, components=None):
    """The surface point under pixel (x, y) of a width x height picture of the scene, and the
    terms of the model there, as the viewer's probe shows them: a Probe with P, N, w, w_r,
    minus_u (−u), the ambient, diffuse and specular terms (summed over the lights) and each
    light's (lights[i]), or None when the pixel sees no surface. The ray passes through the
    pixel's centre (x + 0.5, y + 0.5), as the renderers shoot it, so that probe(...).rgb is
    render(...)[y, x] (to the order of float additions). The local model only: no shadows,
    mirrors or textures, as in the viewer. model and components as in render()."""
    return _illum.probe(_scene(scene), x, y, width, height, model, _components(components))


def figure(name, width=None, height=None, *, linear=False, srgb=False) -> Image:
    """A figure of the course, as `illum figure NAME`: "shine" (the four spheres of shine 0.2,
    0.5, 0.8, 0.99, labelled; default 1600 x 600) or "falloff" (the highlight's falloff
    (cos α)^(1/(1−shine)) against α; default 900 x 600)."""
    return picture(_illum.figure(name, width, height, linear, srgb))


def decompose(scene, width=400, height=300, *, model=None, components=None, spp=None,
              linear=False, srgb=False) -> Image:
    """The four panels of `illum decompose`, side by side: ① ambient, ② diffuse, ③ specular
    alone, and their sum, each width x height (default 400 x 300), labelled."""
    return picture(_illum.decompose(_scene(scene), width, height, model, _components(components),
                                    spp, linear, srgb))


def to8bit(image, srgb=False) -> Image:
    """The image in 8 bits as the renderers write it: clamp to [0,1], then round to the nearest
    of 0..255 (docs/model.md §7); srgb applies the sRGB curve first."""
    import numpy as np
    return picture(_illum.to8bit(np.asarray(image), srgb))


def _at_exit():
    _illum._stop_log_routing()


import atexit as _atexit  # noqa: E402

_atexit.register(_at_exit)
