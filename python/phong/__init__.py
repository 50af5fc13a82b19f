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

from . import _phong
from ._phong import InputError

__version__ = _phong.__version__  # as `phong --version` prints it


# pybind11 (before 3.0) makes functions that cannot be pickled ("cannot pickle 'PyCapsule'
# object"), and process pools and Dask pickle the function they run. So each public function is
# a plain Python function that calls the extension's: pickle stores it as "phong.render", and a
# worker finds it by importing phong. The docstring is the extension's.
def _exported(name):
    native = getattr(_phong, name)

    def call(*args, **kwargs):
        return native(*args, **kwargs)

    call.__name__ = call.__qualname__ = name
    call.__module__ = __name__
    call.__doc__ = native.__doc__
    return call


shade = _exported("shade")
render = _exported("render")
explain = _exported("explain")
load_mesh = _exported("load_mesh")
lerp = _exported("lerp")
inverse_lerp = _exported("inverse_lerp")
barycentric = _exported("barycentric")

__all__ = ["InputError", "InverseLerp", "Barycentric", "shade", "render", "explain",
           "load_mesh", "lerp", "inverse_lerp", "barycentric"]
