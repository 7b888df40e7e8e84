"""The parts of a scene built in code: Material, Light, Camera, the shapes, the overlays and the
ray-tracer settings. Each part is a value (a frozen dataclass) that stands for one element of
the scene format (docs/scene-format.md) and is checked when it is made, by the core's own
reader, as that element of a scene file would be: a wrong type is a TypeError naming the field,
a value out of illum's range an InputError (a ValueError), `Material: "shine" must be in [0,1],
got 1.5`. `dataclasses.replace(part, field=value)` (or `part.replace(...)`) makes a changed
copy, checked again."""

from __future__ import annotations  # the annotations stay text: no need to import typing

import dataclasses
import math
import numbers
import os
import threading
from dataclasses import dataclass, field

from . import _document

# The annotations below are read by editors and dataclasses only (as text); the types are in
# __init__.pyi. (typing is not imported: it would add to the import time.)

# While parts are read back from a document the core has read already (Scene.objects, ...),
# they are not checked again (a mesh file would be read once more): a flag of each thread.
_reading_back = threading.local()


def reading_back(make, value):
    """make(value) with the parts it makes left unchecked (they come from a read scene)."""
    _reading_back.on = True
    try:
        return make(value)
    finally:
        _reading_back.on = False


def _number(owner, name, v):
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise TypeError("%s: %r must be a number, got %s %r" % (owner, name, type(v).__name__, v))
    f = float(v)
    if not math.isfinite(f):
        raise TypeError("%s: %r must be a finite number, got %r" % (owner, name, v))
    return f


def _integer(owner, name, v):
    if isinstance(v, bool) or not isinstance(v, numbers.Integral):
        raise TypeError("%s: %r must be an integer, got %s %r" % (owner, name, type(v).__name__, v))
    return int(v)


def _vec3(owner, name, v):
    if hasattr(v, "tolist") and not isinstance(v, (str, bytes)):  # a NumPy array
        v = v.tolist()
    if isinstance(v, (str, bytes)) or not hasattr(v, "__len__") or len(v) != 3:
        raise TypeError("%s: %r must be 3 numbers (x, y, z or r, g, b), got %r" % (owner, name, v))
    return tuple(_number(owner, "%s[%d]" % (name, i), x) for i, x in enumerate(v))


def _boolean(owner, name, v):
    if not isinstance(v, bool):
        raise TypeError("%s: %r must be True or False, got %s %r" % (owner, name, type(v).__name__, v))
    return v


def _string(owner, name, v):
    if isinstance(v, os.PathLike):
        v = os.fspath(v)
    if not isinstance(v, str):
        raise TypeError("%s: %r must be a string, got %s %r" % (owner, name, type(v).__name__, v))
    return v


def _plain(v):
    """A value as the scene format writes it: tuples as lists, parts as their dicts."""
    if isinstance(v, _Part):
        return v.to_dict()
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    return v


class _Part:
    """What every part does: to_dict(), from_dict(), replace(), the check."""

    _key = {}  # field name -> scene-format key where they differ

    def _coerce(self):  # each part's types (TypeError naming the field)
        pass

    def _document(self):  # a scene document holding this part alone
        raise NotImplementedError

    def __post_init__(self):
        self._coerce()
        if not getattr(_reading_back, "on", False):
            _document.check(type(self).__name__, self._document())

    def _set(self, name, value):
        object.__setattr__(self, name, value)

    def to_dict(self) -> dict:
        """The part as the scene format writes it (None fields, the format's defaults, left out)."""
        out = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if v is not None:
                out[self._key.get(f.name, f.name)] = _plain(v)
        return out

    @classmethod
    def from_dict(cls, d: dict):
        """The part of a scene-format element (as to_dict gives it, or from a scene file)."""
        names = {cls._key.get(f.name, f.name): f.name for f in dataclasses.fields(cls)}
        unknown = [k for k in d if k not in names and k != "comment"]
        if unknown:
            raise _document._illum.InputError(
                "%s: unknown key %r; expected one of: %s" % (cls.__name__, unknown[0],
                                                             ", ".join(names)))
        return cls(**{names[k]: v for k, v in d.items() if k in names})

    def replace(self, **changes):
        """A copy with some fields changed, checked again."""
        return dataclasses.replace(self, **changes)

    def __repr__(self):
        # The fields that differ from their defaults, and those without one.
        shown = []
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if f.default is not dataclasses.MISSING:
                default = f.default
            elif f.default_factory is not dataclasses.MISSING:
                default = f.default_factory()
            else:
                default = dataclasses.MISSING
            if v != default:
                shown.append("%s=%r" % (f.name, v))
        return "illum.%s(%s)" % (type(self).__name__, ", ".join(shown))


# --- material -----------------------------------------------------------------------------


@dataclass(frozen=True, repr=False)
class Material(_Part):
    """A surface material, as libg3x's g3x_Material(col, ambi, diff, spec, shine, alpha)
    (docs/model.md §2-§4; every coefficient in [0,1]), and the ray tracer's coefficients.

    color: Col^Ω, the object's colour (default red; white when a texture is given);
    ambi: ambient coefficient (0.1); diff: diffuse, Lambert (0.5); spec: specular (0.5);
    shine: shininess, course exponent 1/(1-shine), OpenGL's 128·shine (0.8); alpha: libg3x's
    pseudo-transparency, 0 opaque (0). reflection (kr), transparency (kt), ior, fresnel,
    texture, bump and normal_map as in docs/scene-format.md."""

    color: Optional[Vec3] = None
    ambi: float = 0.1
    diff: float = 0.5
    spec: float = 0.5
    shine: float = 0.8
    alpha: float = 0.0
    reflection: float = field(default=0.0, kw_only=True)
    transparency: float = field(default=0.0, kw_only=True)
    ior: float = field(default=1.0, kw_only=True)
    fresnel: bool = field(default=False, kw_only=True)
    texture: Union[str, dict, None] = field(default=None, kw_only=True)
    bump: Optional[dict] = field(default=None, kw_only=True)
    normal_map: Optional[str] = field(default=None, kw_only=True)

    def _coerce(self):
        o = "Material"
        if self.texture is not None and not isinstance(self.texture, dict):
            self._set("texture", _string(o, "texture", self.texture))
        if self.normal_map is not None:
            self._set("normal_map", _string(o, "normal_map", self.normal_map))
        if self.color is None:  # the format's default: red, or white under a texture
            self._set("color", (1.0, 1.0, 1.0) if self.texture is not None else (1.0, 0.0, 0.0))
        self._set("color", _vec3(o, "color", self.color))
        for name in ("ambi", "diff", "spec", "shine", "alpha", "reflection", "transparency", "ior"):
            self._set(name, _number(o, name, getattr(self, name)))
        _boolean(o, "fresnel", self.fresnel)

    def _document(self):
        return {"objects": [{"shape": "sphere", "material": self.to_dict()}]}


# --- lights and camera --------------------------------------------------------------------


@dataclass(frozen=True, repr=False)
class Light(_Part):
    """A point light (docs/model.md §4): white at (5,5,5) by default. ambient (La) is used by
    the opengl model only, diffuse (Ld) multiplies the diffuse term, specular (Ls = Col^L) the
    highlight; intensity multiplies the three; radius > 0 makes a spherical area light for soft
    shadows, sampled by `samples` shadow rays."""

    position: Vec3 = (5.0, 5.0, 5.0)
    ambient: Vec3 = (1.0, 1.0, 1.0)
    diffuse: Vec3 = (1.0, 1.0, 1.0)
    specular: Vec3 = (1.0, 1.0, 1.0)
    intensity: float = 1.0
    radius: float = 0.0
    samples: int = 16

    def _coerce(self):
        for name in ("position", "ambient", "diffuse", "specular"):
            self._set(name, _vec3("Light", name, getattr(self, name)))
        self._set("intensity", _number("Light", "intensity", self.intensity))
        self._set("radius", _number("Light", "radius", self.radius))
        self._set("samples", _integer("Light", "samples", self.samples))

    def _document(self):
        return {"lights": [self.to_dict()]}


@dataclass(frozen=True, repr=False)
class Camera(_Part):
    """The pinhole camera (docs/model.md §4, §7): at `position` looking at `target`, up +Z,
    vertical field of view `fovy` in degrees, near and far clipping distances. Default: (5,5,5)
    towards the origin, 40°, near 1, far 100. Camera.spherical(theta, phi, dist, target) places
    it as libg3x's g3x_SetCameraSpheric (radians)."""

    position: Optional[Vec3] = None
    target: Vec3 = (0.0, 0.0, 0.0)
    up: Optional[Vec3] = None
    fovy: float = 40.0
    near: float = 1.0
    far: float = 100.0
    theta: Optional[float] = field(default=None, kw_only=True)
    phi: Optional[float] = field(default=None, kw_only=True)
    dist: Optional[float] = field(default=None, kw_only=True)

    def _coerce(self):
        o = "Camera"
        spherical = any(getattr(self, k) is not None for k in ("theta", "phi", "dist"))
        if self.position is None and not spherical:
            self._set("position", (5.0, 5.0, 5.0))
        for name in ("position", "target", "up"):
            if getattr(self, name) is not None:
                self._set(name, _vec3(o, name, getattr(self, name)))
        for name in ("fovy", "near", "far", "theta", "phi", "dist"):
            if getattr(self, name) is not None:
                self._set(name, _number(o, name, getattr(self, name)))

    @classmethod
    def spherical(cls, theta: float = math.pi / 4, phi: float = math.asin(1 / math.sqrt(3)),
                  dist: float = 5 * math.sqrt(3), target: Vec3 = (0.0, 0.0, 0.0),
                  **kwargs) -> Camera:
        """The camera at target + dist·(cosθ cosφ, sinθ cosφ, sinφ), up (0,0,±1) (model.md §4);
        the defaults give (5,5,5) about the origin."""
        return cls(target=target, theta=theta, phi=phi, dist=dist, **kwargs)

    def _document(self):
        return {"camera": self.to_dict()}


@dataclass(frozen=True, repr=False)
class Raytrace(_Part):
    """The ray tracer's settings (scene key "raytrace"): shadow rays (default off), the depth of
    mirror and refracted rays (5), samples per pixel (1: one ray through each pixel centre)
    and the seed of their jitter (0)."""

    shadows: bool = False
    depth: int = 5
    samples: int = 1
    seed: int = 0

    def _coerce(self):
        _boolean("Raytrace", "shadows", self.shadows)
        for name in ("depth", "samples", "seed"):
            self._set(name, _integer("Raytrace", name, getattr(self, name)))

    def _document(self):
        return {"raytrace": self.to_dict()}


# --- shapes -------------------------------------------------------------------------------


class _Shape(_Part):
    _shape = ""

    def _coerce(self):
        o = type(self).__name__
        if not isinstance(self.material, Material):
            if isinstance(self.material, dict):
                self._set("material", Material.from_dict(self.material))
            else:
                raise TypeError("%s: 'material' must be an illum.Material, got %s %r"
                                % (o, type(self.material).__name__, self.material))
        if self.name is not None:
            self._set("name", _string(o, "name", self.name))
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if v is None or f.name in ("material", "name", "transform", "file"):
                continue
            if f.name == "center":
                self._set("center", _vec3(o, "center", v))
            elif f.name == "resolution":
                self._set("resolution", _integer(o, "resolution", v))
            else:
                self._set(f.name, _number(o, f.name, v))

    def to_dict(self) -> dict:
        return {"shape": self._shape, **super().to_dict()}

    @classmethod
    def from_dict(cls, d: dict):
        return super().from_dict({k: v for k, v in d.items() if k != "shape"})

    def _document(self):
        return {"objects": [self.to_dict()]}


def _material():
    return Material()


_SHAPE_DOC = """
    material: its Material (default Material(): red, ambi 0.1, diff = spec = 0.5, shine 0.8);
    name: shown in messages and probes (default the shape's name); transform: a placement as
    the scene format writes it ({"translate": [x,y,z], "rotate": [angle, ax, ay, az],
    "scale": s} or a list of steps), applied after `center`."""


@dataclass(frozen=True, repr=False)
class Sphere(_Shape):
    _shape = "sphere"
    center: Vec3 = (0.0, 0.0, 0.0)
    radius: float = 1.0
    material: Material = field(default_factory=_material)
    name: Optional[str] = field(default=None, kw_only=True)
    transform: Union[dict, list, None] = field(default=None, kw_only=True)
    resolution: Optional[int] = field(default=None, kw_only=True)


Sphere.__doc__ = ("An exact sphere (docs/model.md §8); with `resolution` a tessellated one "
                  "(`resolution` segments)." + _SHAPE_DOC)


@dataclass(frozen=True, repr=False)
class Cube(_Shape):
    _shape = "cube"
    center: Vec3 = (0.0, 0.0, 0.0)
    size: float = 1.0
    material: Material = field(default_factory=_material)
    name: Optional[str] = field(default=None, kw_only=True)
    transform: Union[dict, list, None] = field(default=None, kw_only=True)
    resolution: Optional[int] = field(default=None, kw_only=True)


Cube.__doc__ = ("An axis-aligned cube of edge `size`, flat faces (as glutSolidCube); a box is a "
                "cube with transform={'scale': [sx, sy, sz]}." + _SHAPE_DOC)


@dataclass(frozen=True, repr=False)
class Plane(_Shape):
    _shape = "plane"
    center: Vec3 = (0.0, 0.0, 0.0)
    size: float = 10.0
    material: Material = field(default_factory=_material)
    name: Optional[str] = field(default=None, kw_only=True)
    transform: Union[dict, list, None] = field(default=None, kw_only=True)
    resolution: Optional[int] = field(default=None, kw_only=True)


Plane.__doc__ = "A square of edge `size` in the z = 0 plane (through `center`), normal +Z." + _SHAPE_DOC


@dataclass(frozen=True, repr=False)
class Cylinder(_Shape):
    _shape = "cylinder"
    center: Vec3 = (0.0, 0.0, 0.0)
    radius: float = 1.0
    height: float = 2.0
    material: Material = field(default_factory=_material)
    name: Optional[str] = field(default=None, kw_only=True)
    transform: Union[dict, list, None] = field(default=None, kw_only=True)
    resolution: Optional[int] = field(default=None, kw_only=True)


Cylinder.__doc__ = "A closed cylinder along Z, from -height/2 to +height/2 about `center`." + _SHAPE_DOC


@dataclass(frozen=True, repr=False)
class Cone(_Shape):
    _shape = "cone"
    center: Vec3 = (0.0, 0.0, 0.0)
    radius: float = 1.0
    height: float = 2.0
    material: Material = field(default_factory=_material)
    name: Optional[str] = field(default=None, kw_only=True)
    transform: Union[dict, list, None] = field(default=None, kw_only=True)
    resolution: Optional[int] = field(default=None, kw_only=True)


Cone.__doc__ = ("A closed cone: base disc at `center`, apex at center + (0,0,height) (as "
                "glutSolidCone)." + _SHAPE_DOC)


@dataclass(frozen=True, repr=False)
class Torus(_Shape):
    _shape = "torus"
    center: Vec3 = (0.0, 0.0, 0.0)
    major: float = 1.0
    minor: float = 0.25
    material: Material = field(default_factory=_material)
    name: Optional[str] = field(default=None, kw_only=True)
    transform: Union[dict, list, None] = field(default=None, kw_only=True)
    resolution: Optional[int] = field(default=None, kw_only=True)


Torus.__doc__ = "A torus about Z: `major` radius of the centre circle, `minor` of the tube." + _SHAPE_DOC


@dataclass(frozen=True, repr=False)
class Mesh(_Shape):
    _shape = "mesh"
    file: str = ""
    material: Material = field(default_factory=_material)
    name: Optional[str] = field(default=None, kw_only=True)
    transform: Union[dict, list, None] = field(default=None, kw_only=True)

    def _coerce(self):
        self._set("file", _string("Mesh", "file", self.file))
        super()._coerce()


Mesh.__doc__ = ("A mesh file read with assimp (OBJ, PLY, STL, OFF, glTF, ...), placed by "
                "`transform` only; a relative path is relative to the working folder."
                + _SHAPE_DOC)

SHAPES = {c._shape: c for c in (Sphere, Cube, Plane, Cylinder, Cone, Torus, Mesh)}


# --- overlays -----------------------------------------------------------------------------


class _Overlay(_Part):
    _type = ""
    _key = {"from_": "from"}

    def _coerce(self):
        o = type(self).__name__
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            self._set(f.name, _number(o, "length", v) if f.name == "length"
                      else _vec3(o, self._key.get(f.name, f.name), v))

    def to_dict(self) -> dict:
        return {"type": self._type, **super().to_dict()}

    @classmethod
    def from_dict(cls, d: dict):
        return super().from_dict({k: v for k, v in d.items() if k != "type"})

    def _document(self):
        return {"overlays": [self.to_dict()]}


@dataclass(frozen=True, repr=False)
class Line(_Overlay):
    """An unlit segment from `from_` to `to` in a flat colour (white), over the lit surfaces
    and hidden where a surface is in front (docs/model.md §4)."""

    _type = "line"
    from_: Vec3
    to: Vec3
    color: Vec3 = (1.0, 1.0, 1.0)


@dataclass(frozen=True, repr=False)
class Arrow(_Overlay):
    """An unlit arrow from `from_` to its tip `to`: a segment and a head 15 % of its length."""

    _type = "arrow"
    from_: Vec3
    to: Vec3
    color: Vec3 = (1.0, 1.0, 1.0)


@dataclass(frozen=True, repr=False)
class Point(_Overlay):
    """An unlit point (a square 6 pixels wide) at `position`."""

    _type = "point"
    position: Vec3
    color: Vec3 = (1.0, 1.0, 1.0)


@dataclass(frozen=True, repr=False)
class Axes(_Overlay):
    """Unlit axes at `origin`: x red, y green, z blue arrows, each `length` long."""

    _type = "axes"
    origin: Vec3 = (0.0, 0.0, 0.0)
    length: float = 1.0


OVERLAYS = {c._type: c for c in (Line, Arrow, Point, Axes)}


def shape_from_dict(d: dict):
    """The shape part of an object of a scene document."""
    return SHAPES[d["shape"]].from_dict(d)


def overlay_from_dict(d: dict):
    """The overlay part of an overlay of a scene document."""
    return OVERLAYS[d["type"]].from_dict(d)
