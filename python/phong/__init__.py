"""phong: the classic Phong lighting model, from Python.

The functions run phong's C++ library: the lighting equation on numpy arrays (shade), the
renderer (render), the pixel probe (explain), the model loaders (load_mesh) and the
interpolation toolkit (lerp, inverse_lerp, barycentric). Bad input raises InputError, a
ValueError carrying the command line's message. See docs/python.md.
"""

from collections import namedtuple as _namedtuple

InverseLerp = _namedtuple("InverseLerp", ["alpha", "closest", "distance", "degenerate"])
InverseLerp.__doc__ = ("The answer of inverse_lerp: alpha, the closest point of the line, the "
                       "distance from u to it, and degenerate (\"\" or why).")
Barycentric = _namedtuple("Barycentric", ["coords", "inside", "point", "degenerate"])
Barycentric.__doc__ = ("The answer of barycentric: coords (alpha, beta, gamma), inside, the "
                       "point they give, and degenerate (\"\" or why).")

from ._phong import (InputError, barycentric, explain, inverse_lerp, lerp, load_mesh, render,
                     shade)

__all__ = ["InputError", "InverseLerp", "Barycentric", "shade", "render", "explain",
           "load_mesh", "lerp", "inverse_lerp", "barycentric"]
