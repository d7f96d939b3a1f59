"""vkbtf from Python: open, compress, synthesize, tile and render BTF materials with the vkbtf engine.

Every call runs the engine itself (the library the `vkbtf` command links); images are float32
numpy arrays in linear radiance, row 0 on top, as the command's EXR files. See docs/python.md.
"""
from __future__ import annotations

import os
from typing import Callable, Iterable, Optional, Sequence, Tuple

from ._vkbtf import Error, Material, UsageError, __version__, set_quiet, validation_messages
from . import _vkbtf

__all__ = ["Error", "UsageError", "UnsupportedError", "Material", "open", "compress", "render", "synthesize",
           "tile", "read_image", "set_quiet", "validation_messages", "__version__"]

Progress = Optional[Callable[[str, int, int], None]]


class UnsupportedError(Error):
    """A feature this build of the engine does not have."""


def open(path: "str | os.PathLike") -> Material:  # noqa: A001 (vkbtf.open, as the issue names it)
    """Opens an image folder, a Bonn .btf (DFMF or PVF), a vkbtf compressed .exr or a tile set."""
    return _vkbtf.open(os.fspath(path))


def compress(source, *, out: "str | os.PathLike", components: int = 5, storage: str = "half",
             backend: str = "auto", verify: bool = False, views=None, lights=None,
             progress: Progress = None) -> dict:
    """Per-view PCA of `source` into the compressed file `out` (`vkbtf compress SOURCE --out OUT`).

    source: a path, a Material, or a float32 numpy array (V, L, H, W, 3) with views= and lights=
    (V, 2) and (L, 2) arrays of (theta, phi) in degrees. Returns the report, with the keys of
    `vkbtf compress --report`. backend: auto (the GPU on a hardware device, else the CPU kernels)
    | gpu | cpu; verify=True rebuilds every image from the stored file for the report (--verify).
    """
    if isinstance(source, (list, tuple)) or hasattr(source, "__array__"):
        import numpy as np
        source = np.asarray(source)
    elif not isinstance(source, Material):
        source = os.fspath(source)
    return _vkbtf._compress(source, os.fspath(out), components, storage, backend, verify, views, lights,
                            progress)


def render(material, *, mesh: str = None, size: Tuple[int, int] = None, camera=None, target=None,
           lights: Sequence = None, env=None, env_intensity: float = None, env_rotate: float = None,
           env_lights: int = None, texture_space: bool = False, view=None, mapping: str = None,
           uv_scale: float = None, uv_rotate: float = None, nearest_mip_level: bool = None,
           shading: str = None, light_blend: str = None, alpha: bool = False, progress: Progress = None):
    """Renders a compressed BTF or tile set (a Material or a path) as `vkbtf render` does.

    Returns float32 (h, w, 3): the colour channels of the command's EXR output (alpha=True: (h, w, 4)
    with the coverage). Keywords are the command's options (None: its default); lights are in its
    syntax ("dir:AZ,EL[,I]", "point:X,Y,Z[,I]"; with texture_space=True one (theta, phi)); camera is
    "AZ,EL[,DIST|auto]" or a tuple; env is an environment map (.exr/.hdr, as --env), which alone
    lights the scene when no light is given.
    """
    if isinstance(lights, str):
        lights = [lights]
    if texture_space and lights is not None and len(lights) == 2 and not isinstance(lights[0], str):
        lights = [lights]  # one (theta, phi) pair
    options = dict(mesh=mesh, size=size, camera=camera, target=target, lights=lights, view=view, mapping=mapping,
                   uv_scale=uv_scale, uv_rotate=uv_rotate, nearest_mip_level=nearest_mip_level, shading=shading,
                   light_blend=light_blend, texture_space=texture_space, env=env, env_intensity=env_intensity,
                   env_rotate=env_rotate, env_lights=env_lights)
    if not isinstance(material, Material):
        material = os.fspath(material)
    return _vkbtf._render(material, options, alpha, progress)


def synthesize(source, *, out: "str | os.PathLike", tile_size: int = None, overlap: int = None,
               epsilon: float = None, tries: int = None, seed: int = None, feather: int = None,
               interiors: bool = None, interior_tries: int = None, edge_strip_tolerance: float = None,
               view_weights: str = None, backend: str = None, pictures: bool = None,
               progress: Progress = None) -> dict:
    """The Wang-tile set of a compressed BTF (`vkbtf synthesize SOURCE --out OUT`); returns the report
    with the keys of `--report`. None: the engine's default (tile size, overlap, epsilon: auto)."""
    options = dict(tile_size=tile_size, overlap=overlap, epsilon=epsilon, tries=tries, seed=seed, feather=feather,
                   interiors=interiors, interior_tries=interior_tries, edge_strip_tolerance=edge_strip_tolerance,
                   view_weights=view_weights, backend=backend, pictures=pictures)
    return _vkbtf._synthesize(_path(source), os.fspath(out), options, progress)


def tile(source, *, size: Tuple[int, int], out: "str | os.PathLike", seed: int = None,
         progress: Progress = None) -> Material:
    """The hashed tiling of a tile set as a compressed BTF (`vkbtf tile SOURCE --size WxH --out OUT`);
    returns the written file, opened."""
    _vkbtf._tile(_path(source), os.fspath(out), tuple(size), seed, progress)
    return open(out)


def read_image(path: "str | os.PathLike"):
    """An image file (PNG, JPEG, OpenEXR, Radiance HDR) as float32 (H, W, 3) linear RGB, row 0 on top,
    as the engine reads it (e.g. an EXR written by the `vkbtf` command)."""
    return _vkbtf.read_image(os.fspath(path))


def _path(source) -> str:
    return source.path if isinstance(source, Material) else os.fspath(source)
