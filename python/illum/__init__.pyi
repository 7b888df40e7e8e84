# Type stubs of the illum package (docs/python.md), for editors and type checkers.
import os
from typing import Any, Iterable, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
has_gl: bool
MODELS: Tuple[str, str, str, str]
COMPONENTS: Tuple[str, str, str]

Vec3 = Union[Tuple[float, float, float], Sequence[float], npt.NDArray[Any]]
ModelName = Literal["course", "opengl", "phong", "blinn-phong"]
Components = Union[str, Iterable[str], None]
Transform = Union[Mapping[str, Any], Sequence[Mapping[str, Any]], None]
SceneSource = Union["Scene", Mapping[str, Any], str, os.PathLike[str]]

class Error(Exception):
    """The base of every error illum raises; its message is one line."""

class InputError(Error, ValueError):
    """Bad input, located: 'scene.json:12:5: "shine" must be in [0,1], got 1.5'."""

class BackendError(Error, RuntimeError):
    """Embree, zlib or OpenGL failed (no context); the message says which and why."""

class IllumWarning(UserWarning):
    """A message of the library that is not an error."""

class Image(np.ndarray):
    """A picture: (height, width, 3), uint8 or linear float32; shows itself in Jupyter."""
    def to_png(self, srgb: bool = ...) -> bytes:
        """The PNG file bytes (floats clamped and rounded as the renderers do)."""
    def save(self, path: Union[str, os.PathLike[str]], srgb: bool = ...) -> None:
        """Writes a PNG file atomically."""
    def _repr_png_(self) -> Optional[bytes]: ...

class Material:
    """A surface material, as g3x_Material(col, ambi, diff, spec, shine, alpha)."""
    color: Tuple[float, float, float]
    ambi: float
    diff: float
    spec: float
    shine: float
    alpha: float
    reflection: float
    transparency: float
    ior: float
    fresnel: bool
    texture: Union[str, Mapping[str, Any], None]
    bump: Optional[Mapping[str, Any]]
    normal_map: Optional[str]
    def __init__(self, color: Optional[Vec3] = ..., ambi: float = 0.1, diff: float = 0.5,
                 spec: float = 0.5, shine: float = 0.8, alpha: float = 0.0, *,
                 reflection: float = 0.0, transparency: float = 0.0, ior: float = 1.0,
                 fresnel: bool = False, texture: Union[str, Mapping[str, Any], None] = None,
                 bump: Optional[Mapping[str, Any]] = None,
                 normal_map: Optional[str] = None) -> None: ...
    def to_dict(self) -> dict: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Material": ...
    def replace(self, **changes: Any) -> "Material": ...

class Light:
    """A point light: white at (5,5,5) by default."""
    position: Tuple[float, float, float]
    ambient: Tuple[float, float, float]
    diffuse: Tuple[float, float, float]
    specular: Tuple[float, float, float]
    intensity: float
    radius: float
    samples: int
    def __init__(self, position: Vec3 = (5.0, 5.0, 5.0), ambient: Vec3 = (1.0, 1.0, 1.0),
                 diffuse: Vec3 = (1.0, 1.0, 1.0), specular: Vec3 = (1.0, 1.0, 1.0),
                 intensity: float = 1.0, radius: float = 0.0, samples: int = 16) -> None: ...
    def to_dict(self) -> dict: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Light": ...
    def replace(self, **changes: Any) -> "Light": ...

class Camera:
    """The pinhole camera: (5,5,5) towards the origin, fovy 40°, near 1, far 100."""
    position: Optional[Tuple[float, float, float]]
    target: Tuple[float, float, float]
    up: Optional[Tuple[float, float, float]]
    fovy: float
    near: float
    far: float
    theta: Optional[float]
    phi: Optional[float]
    dist: Optional[float]
    def __init__(self, position: Optional[Vec3] = ..., target: Vec3 = (0.0, 0.0, 0.0),
                 up: Optional[Vec3] = None, fovy: float = 40.0, near: float = 1.0,
                 far: float = 100.0, *, theta: Optional[float] = None,
                 phi: Optional[float] = None, dist: Optional[float] = None) -> None: ...
    @classmethod
    def spherical(cls, theta: float = ..., phi: float = ..., dist: float = ...,
                  target: Vec3 = (0.0, 0.0, 0.0), **kwargs: Any) -> "Camera":
        """At target + dist·(cosθ cosφ, sinθ cosφ, sinφ), as g3x_SetCameraSpheric."""
    def to_dict(self) -> dict: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Camera": ...
    def replace(self, **changes: Any) -> "Camera": ...

class Raytrace:
    """The ray tracer's settings: shadows, depth, samples per pixel, seed."""
    shadows: bool
    depth: int
    samples: int
    seed: int
    def __init__(self, shadows: bool = False, depth: int = 5, samples: int = 1,
                 seed: int = 0) -> None: ...
    def to_dict(self) -> dict: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Raytrace": ...
    def replace(self, **changes: Any) -> "Raytrace": ...

class _Shape:
    material: Material
    name: Optional[str]
    transform: Transform
    def to_dict(self) -> dict: ...
    def replace(self, **changes: Any) -> Any: ...

class Sphere(_Shape):
    """An exact sphere; with `resolution` a tessellated one."""
    center: Tuple[float, float, float]
    radius: float
    resolution: Optional[int]
    def __init__(self, center: Vec3 = (0.0, 0.0, 0.0), radius: float = 1.0,
                 material: Material = ..., *, name: Optional[str] = None,
                 transform: Transform = None, resolution: Optional[int] = None) -> None: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Sphere": ...

class Cube(_Shape):
    """An axis-aligned cube of edge `size` (a box: transform={'scale': [sx, sy, sz]})."""
    center: Tuple[float, float, float]
    size: float
    resolution: Optional[int]
    def __init__(self, center: Vec3 = (0.0, 0.0, 0.0), size: float = 1.0,
                 material: Material = ..., *, name: Optional[str] = None,
                 transform: Transform = None, resolution: Optional[int] = None) -> None: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Cube": ...

class Plane(_Shape):
    """A square of edge `size` in the z = 0 plane, normal +Z."""
    center: Tuple[float, float, float]
    size: float
    resolution: Optional[int]
    def __init__(self, center: Vec3 = (0.0, 0.0, 0.0), size: float = 10.0,
                 material: Material = ..., *, name: Optional[str] = None,
                 transform: Transform = None, resolution: Optional[int] = None) -> None: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Plane": ...

class Cylinder(_Shape):
    """A closed cylinder along Z."""
    center: Tuple[float, float, float]
    radius: float
    height: float
    resolution: Optional[int]
    def __init__(self, center: Vec3 = (0.0, 0.0, 0.0), radius: float = 1.0, height: float = 2.0,
                 material: Material = ..., *, name: Optional[str] = None,
                 transform: Transform = None, resolution: Optional[int] = None) -> None: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Cylinder": ...

class Cone(_Shape):
    """A closed cone, base at `center`, apex at center + (0,0,height)."""
    center: Tuple[float, float, float]
    radius: float
    height: float
    resolution: Optional[int]
    def __init__(self, center: Vec3 = (0.0, 0.0, 0.0), radius: float = 1.0, height: float = 2.0,
                 material: Material = ..., *, name: Optional[str] = None,
                 transform: Transform = None, resolution: Optional[int] = None) -> None: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Cone": ...

class Torus(_Shape):
    """A torus about Z."""
    center: Tuple[float, float, float]
    major: float
    minor: float
    resolution: Optional[int]
    def __init__(self, center: Vec3 = (0.0, 0.0, 0.0), major: float = 1.0, minor: float = 0.25,
                 material: Material = ..., *, name: Optional[str] = None,
                 transform: Transform = None, resolution: Optional[int] = None) -> None: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Torus": ...

class Mesh(_Shape):
    """A mesh file (OBJ, PLY, STL, OFF, glTF, ...) read with assimp."""
    file: str
    def __init__(self, file: Union[str, os.PathLike[str]], material: Material = ..., *,
                 name: Optional[str] = None, transform: Transform = None) -> None: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Mesh": ...

Shape = Union[Sphere, Cube, Plane, Cylinder, Cone, Torus, Mesh]

class Line:
    """An unlit segment."""
    from_: Tuple[float, float, float]
    to: Tuple[float, float, float]
    color: Tuple[float, float, float]
    def __init__(self, from_: Vec3, to: Vec3, color: Vec3 = (1.0, 1.0, 1.0)) -> None: ...
    def to_dict(self) -> dict: ...

class Arrow:
    """An unlit arrow from `from_` to its tip `to`."""
    from_: Tuple[float, float, float]
    to: Tuple[float, float, float]
    color: Tuple[float, float, float]
    def __init__(self, from_: Vec3, to: Vec3, color: Vec3 = (1.0, 1.0, 1.0)) -> None: ...
    def to_dict(self) -> dict: ...

class Point:
    """An unlit point."""
    position: Tuple[float, float, float]
    color: Tuple[float, float, float]
    def __init__(self, position: Vec3, color: Vec3 = (1.0, 1.0, 1.0)) -> None: ...
    def to_dict(self) -> dict: ...

class Axes:
    """Unlit x, y, z axes (red, green, blue)."""
    origin: Tuple[float, float, float]
    length: float
    def __init__(self, origin: Vec3 = (0.0, 0.0, 0.0), length: float = 1.0) -> None: ...
    def to_dict(self) -> dict: ...

Overlay = Union[Line, Arrow, Point, Axes]

class Scene:
    """A scene (docs/scene-format.md), from a dict, JSON text, a file or parts."""
    def __init__(self, source: Optional[SceneSource] = None, *,
                 camera: Optional[Camera] = None, lights: Optional[Sequence[Light]] = None,
                 model: Optional[ModelName] = None, background: Optional[Vec3] = None,
                 ambient: Optional[Vec3] = None, objects: Optional[Sequence[Shape]] = None,
                 overlays: Optional[Sequence[Overlay]] = None,
                 raytrace: Optional[Raytrace] = None,
                 base_dir: Union[str, os.PathLike[str], None] = None) -> None: ...
    @property
    def camera(self) -> Camera: ...
    @property
    def lights(self) -> Tuple[Light, ...]: ...
    @property
    def model(self) -> str: ...
    @property
    def background(self) -> Tuple[float, float, float]: ...
    @property
    def ambient(self) -> Tuple[float, float, float]: ...
    @property
    def objects(self) -> Tuple[Shape, ...]: ...
    @property
    def overlays(self) -> Tuple[Overlay, ...]: ...
    @property
    def raytrace(self) -> Raytrace: ...
    @property
    def source_files(self) -> Tuple[str, ...]: ...
    def to_dict(self) -> dict: ...
    def to_json(self, indent: Optional[int] = 2) -> str: ...
    def replace(self, **changes: Any) -> "Scene":
        """A copy with some keys replaced (camera=, lights=, model=, objects=, ...)."""
    def render(self, width: int = 800, height: int = 600, **options: Any) -> Image: ...
    def probe(self, x: float, y: float, width: int = 800, height: int = 600,
              **options: Any) -> Optional["Probe"]: ...
    def _repr_png_(self) -> bytes: ...

class LightProbe:
    """One light at a probed point."""
    @property
    def lit(self) -> bool: ...
    @property
    def N(self) -> npt.NDArray[np.float32]: ...
    @property
    def w(self) -> npt.NDArray[np.float32]: ...
    @property
    def w_r(self) -> npt.NDArray[np.float32]: ...
    @property
    def minus_u(self) -> npt.NDArray[np.float32]: ...
    @property
    def v(self) -> npt.NDArray[np.float32]: ...
    @property
    def ambient(self) -> npt.NDArray[np.float32]: ...
    @property
    def diffuse(self) -> npt.NDArray[np.float32]: ...
    @property
    def specular(self) -> npt.NDArray[np.float32]: ...

class Probe:
    """The surface point under a pixel and the model's terms there."""
    @property
    def x(self) -> float: ...
    @property
    def y(self) -> float: ...
    @property
    def P(self) -> npt.NDArray[np.float32]: ...
    @property
    def N(self) -> npt.NDArray[np.float32]: ...
    @property
    def w(self) -> npt.NDArray[np.float32]: ...
    @property
    def w_r(self) -> npt.NDArray[np.float32]: ...
    @property
    def minus_u(self) -> npt.NDArray[np.float32]: ...
    @property
    def lights(self) -> Tuple[LightProbe, ...]: ...
    @property
    def object(self) -> int: ...
    @property
    def object_name(self) -> str: ...
    @property
    def t(self) -> float: ...
    @property
    def ambient(self) -> npt.NDArray[np.float32]: ...
    @property
    def diffuse(self) -> npt.NDArray[np.float32]: ...
    @property
    def specular(self) -> npt.NDArray[np.float32]: ...
    @property
    def color(self) -> npt.NDArray[np.float32]: ...
    @property
    def rgb(self) -> Tuple[int, int, int]: ...

def render(scene: SceneSource, width: int = 800, height: int = 600, *,
           renderer: Literal["cpu", "gl"] = "cpu", model: Optional[ModelName] = None,
           components: Components = None, spp: Optional[int] = None, linear: bool = False,
           shading: Literal["per-pixel", "per-vertex"] = "per-pixel", srgb: bool = False,
           max_memory: int = 4096) -> Image:
    """The picture of a scene: (height, width, 3) uint8, or float32 with linear=True."""

def probe(scene: SceneSource, x: float, y: float, width: int = 800, height: int = 600, *,
          model: Optional[ModelName] = None, components: Components = None) -> Optional[Probe]:
    """N, w, w_r, −u and the terms at pixel (x, y), or None where no surface is seen."""

def figure(name: Literal["shine", "falloff"], width: Optional[int] = None,
           height: Optional[int] = None, *, linear: bool = False, srgb: bool = False) -> Image:
    """A figure of the course, as `illum figure NAME`."""

def decompose(scene: SceneSource, width: int = 400, height: int = 300, *,
              model: Optional[ModelName] = None, components: Components = None,
              spp: Optional[int] = None, linear: bool = False, srgb: bool = False) -> Image:
    """Ambient, diffuse, specular and their sum side by side, as `illum decompose`."""

def to8bit(image: npt.ArrayLike, srgb: bool = False) -> Image:
    """The image in 8 bits as the renderers write it (clamp, round)."""
