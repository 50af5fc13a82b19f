# Type stub of the phong package (the extension phong._phong and its namedtuples).
import os
from typing import Any, Iterable, Literal, NamedTuple, Optional, Union, overload

import numpy as np
import numpy.typing as npt

SceneArg = Union[None, str, os.PathLike[str], dict[str, Any]]
ArrayLike = npt.ArrayLike

__version__: str

class InputError(ValueError):
    """Bad input, with the command line's message (file:line:column or a JSON pointer)."""

class InverseLerp(NamedTuple):
    alpha: npt.NDArray[np.float64]
    closest: npt.NDArray[np.float64]
    distance: npt.NDArray[np.float64]
    degenerate: npt.NDArray[np.str_]

class Barycentric(NamedTuple):
    coords: npt.NDArray[np.float64]
    inside: npt.NDArray[np.bool_]
    point: npt.NDArray[np.float64]
    degenerate: npt.NDArray[np.str_]

Profile = Literal["notes", "opengl", "mesa"]
Shading = Literal["flat", "gouraud", "phong"]
View = Literal["three-quarter", "front", "back", "left", "right", "top", "bottom", "iso"]
Aov = Literal["emissive", "ambient", "diffuse", "specular", "normal", "depth", "uv", "albedo",
              "window_depth", "coverage", "object_id", "instance_id", "material_id",
              "camera_normal"]

NanPolicy = Literal["raise", "propagate"]

@overload
def shade(scene: SceneArg, points: ArrayLike, normals: ArrayLike, eye: ArrayLike,
          material: Optional[str] = ..., profile: Optional[Profile] = ...,
          terms: Literal[False] = ..., *, threads: Optional[int] = ...,
          diffuse: Optional[ArrayLike] = ..., specular: Optional[ArrayLike] = ...,
          shininess: Optional[ArrayLike] = ..., nan_policy: NanPolicy = ...
          ) -> npt.NDArray[np.float32]:
    """The lighting equation at points (..., 3): a float32 array of colours (..., 3)."""
@overload
def shade(scene: SceneArg, points: ArrayLike, normals: ArrayLike, eye: ArrayLike,
          material: Optional[str] = ..., profile: Optional[Profile] = ...,
          *, terms: Literal[True], threads: Optional[int] = ...,
          diffuse: Optional[ArrayLike] = ..., specular: Optional[ArrayLike] = ...,
          shininess: Optional[ArrayLike] = ..., nan_policy: NanPolicy = ...) -> dict[str, Any]:
    """Every term of the equation at the points, named as in `phong shade --json`."""

@overload
def render(scene: SceneArg = ..., width: Optional[int] = ..., height: Optional[int] = ...,
           shading: Optional[Shading] = ..., samples: Optional[int] = ...,
           threads: Optional[int] = ..., aovs: tuple[()] = ..., *, view: Optional[View] = ...,
           up: Optional[str] = ..., set: Optional[dict[str, Any]] = ...,
           camera: Optional[dict[str, Any]] = ..., with_camera: Literal[False] = ...,
           confine: Optional[Union[str, os.PathLike[str]]] = ...) -> npt.NDArray[np.float32]:
    """The frame as an (H, W, 3) float32 array, unclamped."""
@overload
def render(scene: SceneArg = ..., width: Optional[int] = ..., height: Optional[int] = ...,
           shading: Optional[Shading] = ..., samples: Optional[int] = ...,
           threads: Optional[int] = ..., *, aovs: Iterable[Aov], view: Optional[View] = ...,
           up: Optional[str] = ..., set: Optional[dict[str, Any]] = ...,
           camera: Optional[dict[str, Any]] = ..., with_camera: Literal[False] = ...,
           confine: Optional[Union[str, os.PathLike[str]]] = ...
           ) -> tuple[npt.NDArray[np.float32], dict[str, Any]]:
    """The frame and the requested AOVs (term images, normals, depths and coverage as float32,
    ids as uint32; with material_id also "material_names", with instance_id
    "instance_objects" and "instance_nodes")."""
@overload
def render(scene: SceneArg = ..., width: Optional[int] = ..., height: Optional[int] = ...,
           shading: Optional[Shading] = ..., samples: Optional[int] = ...,
           threads: Optional[int] = ..., aovs: Iterable[Aov] = ..., *,
           view: Optional[View] = ..., up: Optional[str] = ...,
           set: Optional[dict[str, Any]] = ..., camera: Optional[dict[str, Any]] = ...,
           with_camera: Literal[True],
           confine: Optional[Union[str, os.PathLike[str]]] = ...) -> tuple[Any, ...]:
    """(image, camera), or (image, aovs, camera) when AOVs are asked for."""

def explain(scene: SceneArg, x: int, y: int, width: Optional[int] = ...,
            height: Optional[int] = ..., shading: Optional[Shading] = ...,
            samples: Optional[int] = ..., *, view: Optional[View] = ...,
            up: Optional[str] = ..., set: Optional[dict[str, Any]] = ...,
            confine: Optional[Union[str, os.PathLike[str]]] = ...) -> dict[str, Any]:
    """The dict of `phong explain --json` for pixel (x, y), row 0 at the top."""

def load_mesh(path: Union[str, os.PathLike[str]],
              crease_angle_deg: Optional[float] = ..., *,
              confine: Optional[Union[str, os.PathLike[str]]] = ...
              ) -> dict[str, Optional[npt.NDArray[Any]]]:
    """positions (V, 3), normals (V, 3) or None, indices (T, 3) uint32, colors (V, 3) or None,
    uvs (V, 2) or None."""

def lerp(x1: ArrayLike, x2: ArrayLike, alpha: ArrayLike) -> npt.NDArray[np.float64]:
    """(1 - alpha) x1 + alpha x2, broadcast over all but the last axis."""

def inverse_lerp(x1: ArrayLike, x2: ArrayLike, u: ArrayLike) -> InverseLerp:
    """alpha of the point of the line x1 x2 nearest u, that point, the distance, degeneracy."""

def barycentric(a: ArrayLike, b: ArrayLike, c: ArrayLike, p: ArrayLike) -> Barycentric:
    """Barycentric coordinates of p in triangle abc (2D or 3D)."""
